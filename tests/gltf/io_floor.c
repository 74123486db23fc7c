/* io_floor IN OUT.gltf — the input and output work of a .3ds -> .gltf conversion with no
 * conversion in between: reads IN, writes its bytes as OUT.bin and a JSON text of the same size
 * as OUT.gltf, each under a temporary name renamed into place (as 3ds2gltf does, so that a
 * reader never sees half a file), and exits. bench_convert.sh times it beside 3ds2gltf and
 * Assimp: no converter that reads the file and writes both outputs can be faster than this
 * program, so Assimp's time over this one's is the highest ratio any converter can reach on
 * this machine ("ceiling" in the table). Plain C with no allocation, linked statically when the
 * system can: the most favourable floor, not a fair rival. */
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char buf[32 << 20]; /* untouched pages cost nothing */

static int put(const char* path, const char* data, size_t n) {
  char tmp[4096];
  if ((size_t)snprintf(tmp, sizeof tmp, "%s.tmp", path) >= sizeof tmp) return 1;
  const int fd = open(tmp, O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0) return 1;
  const int ok = write(fd, data, n) == (ssize_t)n;
  return close(fd) != 0 || !ok || rename(tmp, path) != 0;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: io_floor IN OUT.gltf\n");
    return 2;
  }
  const size_t len = strlen(argv[2]);
  char bin[4096];
  if (len < 5 || len >= sizeof bin || strcmp(argv[2] + len - 5, ".gltf") != 0) {
    fprintf(stderr, "io_floor: %s: the output must end in .gltf\n", argv[2]);
    return 2;
  }
  memcpy(bin, argv[2], len - 5);
  memcpy(bin + len - 5, ".bin", 5);
  const int fd = open(argv[1], O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    perror(argv[1]);
    return 2;
  }
  ssize_t n = 0, got;
  while ((got = read(fd, buf + n, sizeof buf - (size_t)n)) > 0) n += got;
  close(fd);
  if (got < 0) {
    perror(argv[1]);
    return 2;
  }
  if (n == (ssize_t)sizeof buf) {
    fprintf(stderr, "io_floor: %s: bigger than %zu bytes\n", argv[1], sizeof buf);
    return 2;
  }
  if (put(bin, buf, (size_t)n)) return perror(bin), 1;
  memset(buf, ' ', (size_t)n); /* a JSON text of the input's size: "{" spaces "}" */
  buf[0] = '{';
  if (n > 1) buf[n - 1] = '}';
  if (put(argv[2], buf, (size_t)(n > 1 ? n : 1))) return perror(argv[2]), 1;
  return 0;
}
