/*
 * manikin SDK example: read a mesh (optionally one OBJ group), check it, and save a copy.
 *
 *   cc mesh_report.c $(pkg-config --cflags --libs manikin) -o mesh_report
 *   ./mesh_report ../shared/data/makehuman-hm08/base.obj body body.obj
 */
#include <manikin/manikin.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Print what failed and why, as every manikin host should. */
static int fail(const char *what) {
  const mnk_error *e = mnk_error_last();
  fprintf(stderr, "%s: %s [%s]\n", what, e->message, mnk_strerror(e->code));
  return EXIT_FAILURE;
}

int main(int argc, char **argv) {
  mnk_read_options read_opts = MNK_READ_OPTIONS_INIT;
  mnk_mesh_report report = MNK_MESH_REPORT_INIT;
  mnk_mesh *mesh = NULL;
  double *positions = NULL;
  size_t needed = 0;

  if (argc < 2) {
    fprintf(stderr, "usage: %s MESH [GROUP] [OUT]\n", argv[0]);
    return 2;
  }
  if (strcmp(mnk_version(), MNK_VERSION_STRING) != 0)
    fprintf(stderr, "warning: built against manikin %s, running %s\n", MNK_VERSION_STRING, mnk_version());

  if (argc > 2) read_opts.group = argv[2];
  if (mnk_mesh_read(&mesh, argv[1], &read_opts) != MNK_OK) return fail("read");
  if (mnk_mesh_validate(mesh, &report) != MNK_OK) return fail("validate");

  /* Ask for the size first, then copy the positions into our own buffer. */
  if (mnk_mesh_vertices(mesh, NULL, 0, &needed) != MNK_EBUFS && needed > 0) return fail("size query");
  positions = malloc(needed * sizeof *positions);
  if (!positions || mnk_mesh_vertices(mesh, positions, needed, &needed) != MNK_OK) return fail("vertices");

  printf("manikin %s\n", mnk_version());
  printf("vertices: %zu, triangles: %zu\n", mnk_mesh_vertex_count(mesh), mnk_mesh_face_count(mesh));
  printf("first vertex: %g %g %g\n", positions[0], positions[1], positions[2]);
  printf("height (y extent): %g\n", report.bbox_max[1] - report.bbox_min[1]);
  printf("genus: %lld, watertight: %s\n", (long long)report.genus, report.is_watertight ? "yes" : "no");

  if (argc > 3 && mnk_mesh_write(mesh, argv[3], NULL) != MNK_OK) {
    free(positions);
    mnk_mesh_free(mesh);
    return fail("write");
  }
  free(positions);
  mnk_mesh_free(mesh);
  return EXIT_SUCCESS;
}
