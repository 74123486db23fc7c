/* dump_floor IN.3ds TEXT_BYTES — the input and output work of `phong3ds dump --materials` with
 * nothing decoded or formatted: walks the chunk headers of IN with pread (the root, its MDATA,
 * every child of MDATA; a mesh is skipped by its length, as the reader skips it), reads every
 * MAT_ENTRY whole, then writes TEXT_BYTES bytes to stdout (the size of the text `dump
 * --materials` prints for IN, so the pages written are the same) and exits. bench_scale.sh times
 * it beside `dump --materials`: no program that finds the materials behind the meshes and prints
 * that much text can be faster than this one on this machine. Plain C with no allocation, linked
 * statically when the system can: the most favourable floor, not a fair rival. */
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static char mat[1 << 20];  /* one MAT_ENTRY at a time; untouched pages cost nothing */
static char text[4 << 20]; /* the text written */

static int header(int fd, uint64_t at, unsigned* id, uint64_t* len) {
  unsigned char h[6];
  if (pread(fd, h, 6, (off_t)at) != 6) return 0;
  *id = (unsigned)h[0] | (unsigned)h[1] << 8;
  *len = (uint64_t)h[2] | (uint64_t)h[3] << 8 | (uint64_t)h[4] << 16 | (uint64_t)h[5] << 24;
  return *len >= 6;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: dump_floor IN.3ds TEXT_BYTES\n");
    return 2;
  }
  const size_t n_text = (size_t)strtoull(argv[2], NULL, 10);
  if (n_text > sizeof text) {
    fprintf(stderr, "dump_floor: TEXT_BYTES above %zu\n", sizeof text);
    return 2;
  }
  const int fd = open(argv[1], O_RDONLY | O_CLOEXEC);
  unsigned id;
  uint64_t root_len;
  if (fd < 0 || !header(fd, 0, &id, &root_len) || id != 0x4D4D) {
    fprintf(stderr, "dump_floor: %s: not a 3DS file\n", argv[1]);
    return 1;
  }
  unsigned materials = 0;
  for (uint64_t at = 6; at + 6 <= root_len;) {
    uint64_t len;
    if (!header(fd, at, &id, &len)) break;
    if (id == 0x3D3D) { /* MDATA: walk its children */
      for (uint64_t c = at + 6; c + 6 <= at + len;) {
        unsigned cid;
        uint64_t clen;
        if (!header(fd, c, &cid, &clen)) break;
        if (cid == 0xAFFF && clen <= sizeof mat) {
          if (pread(fd, mat, (size_t)clen, (off_t)c) != (ssize_t)clen) break;
          ++materials;
        }
        c += clen;
      }
    }
    at += len;
  }
  close(fd);
  for (size_t i = 0; i < n_text; ++i) text[i] = (char)('a' + (i + materials) % 26);
  for (size_t done = 0; done < n_text;) {
    const ssize_t w = write(1, text + done, n_text - done);
    if (w <= 0) return 1;
    done += (size_t)w;
  }
  return materials ? 0 : 1;
}
