/* The volume-mesh part of the C API: tetgen run, buffers, files and the errors. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>

#include "manikin/manikin.h"

/* A closed box of 8 corners, 12 outward triangles: volume 2 x 3 x 4 = 24. */
static const double kBoxV[] = {0, 0, 0, 2, 0, 0, 2, 3, 0, 0, 3, 0, 0, 0, 4, 2, 0, 4, 2, 3, 4, 0, 3, 4};
static const int32_t kBoxF[] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};

static int have_tetgen(void) { return system("command -v tetgen >/dev/null 2>&1") == 0; }

static void box_volume_is_kept(void **state) {
  mnk_mesh *box = NULL;
  mnk_tetmesh *tets = NULL;
  mnk_tetra_options o;
  size_t needed = 0, i;
  double *v;
  int32_t *t;
  (void)state;
  if (!have_tetgen()) skip();
  assert_int_equal(mnk_mesh_new(&box, kBoxV, 8, kBoxF, 12), MNK_OK);
  assert_int_equal(mnk_tetra_options_init(&o, MNK_TETRA_OPTIONS_VERSION), MNK_OK);
  o.max_volume = 0.05;
  assert_int_equal(mnk_tetrahedralize(&tets, box, &o), MNK_OK);
  assert_true(fabs(mnk_tetmesh_volume(tets) - 24.0) < 24.0 * 1e-9);
  assert_true(mnk_tetmesh_tet_count(tets) >= 24.0 / 0.05);
  assert_int_equal(mnk_tetmesh_tets(tets, NULL, 0, &needed), MNK_EBUFS);
  assert_int_equal(needed, 4 * mnk_tetmesh_tet_count(tets));
  t = malloc(needed * sizeof *t);
  assert_int_equal(mnk_tetmesh_tets(tets, t, needed, NULL), MNK_OK);
  for (i = 0; i < needed; ++i) assert_true(t[i] >= 0 && (size_t)t[i] < mnk_tetmesh_vertex_count(tets));
  v = malloc(3 * mnk_tetmesh_vertex_count(tets) * sizeof *v);
  assert_int_equal(mnk_tetmesh_vertices(tets, v, 3 * mnk_tetmesh_vertex_count(tets), NULL), MNK_OK);
  for (i = 0; i < 3 * mnk_tetmesh_vertex_count(tets); i += 3)
    assert_true(v[i] >= 0 && v[i] <= 2 && v[i + 1] >= 0 && v[i + 1] <= 3 && v[i + 2] >= 0 && v[i + 2] <= 4);
  assert_true(mnk_tetmesh_boundary_face_count(tets) >= 12);
  assert_int_equal(mnk_tetmesh_write(tets, "capi-tetra-box.vtk"), MNK_OK);
  assert_int_equal(mnk_tetmesh_write(tets, "capi-tetra-box.node"), MNK_OK);
  assert_int_equal(access("capi-tetra-box.ele", R_OK), 0);
  assert_int_equal(mnk_tetmesh_write(tets, "capi-tetra-box.stl"), MNK_EFORMAT);
  free(v);
  free(t);
  mnk_tetmesh_free(tets);
  mnk_mesh_free(box);
}

static void errors_are_precise(void **state) {
  mnk_mesh *box = NULL, *open_mesh = NULL;
  mnk_tetmesh *tets = (mnk_tetmesh *)&tets;
  mnk_tetra_options o = MNK_TETRA_OPTIONS_INIT;
  (void)state;
  assert_int_equal(mnk_mesh_new(&box, kBoxV, 8, kBoxF, 12), MNK_OK);
  assert_int_equal(mnk_mesh_new(&open_mesh, kBoxV, 8, kBoxF, 11), MNK_OK);
  assert_int_equal(mnk_tetrahedralize(&tets, NULL, NULL), MNK_EINVAL);
  assert_null(tets);
  assert_int_equal(mnk_tetrahedralize(&tets, open_mesh, NULL), MNK_EMESH);
  assert_non_null(strstr(mnk_error_last()->message, "not watertight"));
  o.quality = 0.5;
  assert_int_equal(mnk_tetrahedralize(&tets, box, &o), MNK_EINVAL);
  assert_non_null(strstr(mnk_error_last()->message, "quality"));
  o = (mnk_tetra_options)MNK_TETRA_OPTIONS_INIT;
  o.program = "/nonexistent/tetgen";
  assert_int_equal(mnk_tetrahedralize(&tets, box, &o), MNK_ENOTFOUND);
  assert_non_null(strstr(mnk_error_last()->message, "apt-get install tetgen"));
  o.version = 99;
  assert_int_equal(mnk_tetrahedralize(&tets, box, &o), MNK_EVERSION);
  assert_int_equal(mnk_tetra_options_init(&o, 2), MNK_EVERSION);
  assert_int_equal(mnk_tetmesh_tet_count(NULL), 0);
  assert_true(mnk_tetmesh_volume(NULL) == 0.0);
  mnk_tetmesh_free(NULL);
  mnk_mesh_free(open_mesh);
  mnk_mesh_free(box);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(box_volume_is_kept),
      cmocka_unit_test(errors_are_precise),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
