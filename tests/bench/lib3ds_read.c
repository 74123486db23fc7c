/* lib3ds_read IN.3ds — the peer of `phong3ds dump --json` in tests/bench/bench_scale.sh (a
 * benchmark helper, never part of the product): loads the whole file with Debian's lib3ds
 * (lib3ds_file_load decodes every chunk it knows: materials, meshes with their points, faces
 * and UVs, lights, cameras, the keyframer) and prints a JSON summary on stdout: each material's
 * name and colours, each mesh's name and counts, and a checksum over every point so that no
 * decoded array can be skipped. Exit 2 when lib3ds cannot read the file. */
#include <lib3ds/file.h>
#include <lib3ds/material.h>
#include <lib3ds/mesh.h>
#include <stdio.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: lib3ds_read IN.3ds\n");
    return 1;
  }
  Lib3dsFile* f = lib3ds_file_load(argv[1]);
  if (!f) {
    fprintf(stderr, "lib3ds_read: %s: lib3ds cannot read it\n", argv[1]);
    return 2;
  }
  printf("{\n  \"file\": \"%s\",\n  \"materials\": [", argv[1]);
  int first = 1;
  for (Lib3dsMaterial* m = f->materials; m; m = m->next, first = 0)
    printf(
        "%s\n    {\"name\": \"%s\", \"ambient\": [%g, %g, %g], \"diffuse\": [%g, %g, %g], \"specular\": [%g, "
        "%g, %g], "
        "\"shininess\": %g, \"texture\": \"%s\"}",
        first ? "" : ",", m->name, m->ambient[0], m->ambient[1], m->ambient[2], m->diffuse[0], m->diffuse[1],
        m->diffuse[2], m->specular[0], m->specular[1], m->specular[2], m->shininess, m->texture1_map.name);
  printf("\n  ],\n  \"objects\": [");
  first = 1;
  for (Lib3dsMesh* m = f->meshes; m; m = m->next, first = 0) {
    double sum = 0;
    for (Lib3dsDword i = 0; i < m->points; ++i)
      sum += m->pointL[i].pos[0] + m->pointL[i].pos[1] + m->pointL[i].pos[2];
    printf("%s\n    {\"name\": \"%s\", \"points\": %u, \"faces\": %u, \"uvs\": %u, \"point_sum\": %.6g}",
           first ? "" : ",", m->name, (unsigned)m->points, (unsigned)m->faces, (unsigned)m->texels, sum);
  }
  printf("\n  ]\n}\n");
  lib3ds_file_free(f);
  return 0;
}
