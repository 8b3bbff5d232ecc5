/*
 * The reference body for the bindings' bit-identity tests: the C API's body for the reference
 * request (female, age 34, stature 1640 mm, hip circumference 1010 mm), written as raw
 * little-endian doubles: every vertex coordinate, then each item's target and achieved value.
 * Each binding makes the same request and compares its doubles with these, bit for bit.
 *   reference_body MODEL.mnk OUT.bin
 */
#include <manikin/manikin.h>
#include <stdio.h>
#include <stdlib.h>

static int fail(const char *what) {
  fprintf(stderr, "%s: %s\n", what, mnk_error_last()->message);
  return EXIT_FAILURE;
}

int main(int argc, char **argv) {
  mnk_synth_item items[] = {{"age", 34}, {"stature", 1640}, {"hip_circumference", 1010}};
  mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
  mnk_model *model = NULL;
  mnk_synth *synth = NULL;
  mnk_body *body = NULL;
  mnk_mesh *mesh = NULL;
  double *vertices = NULL;
  size_t needed = 0, k;
  FILE *out;

  if (argc != 3) {
    fprintf(stderr, "usage: %s MODEL OUT\n", argv[0]);
    return 2;
  }
  if (mnk_model_open(&model, argv[1], NULL) != MNK_OK) return fail("open");
  if (mnk_synth_new(&synth, model) != MNK_OK) return fail("synth");
  req.gender = MNK_GENDER_FEMALE;
  req.items = items;
  req.item_count = sizeof items / sizeof items[0];
  if (mnk_synth_generate(&body, synth, &req) != MNK_OK) return fail("generate");
  if (mnk_body_mesh(&mesh, body) != MNK_OK) return fail("mesh");
  if (mnk_mesh_vertices(mesh, NULL, 0, &needed) != MNK_EBUFS) return fail("size");
  vertices = malloc(needed * sizeof *vertices);
  if (!vertices || mnk_mesh_vertices(mesh, vertices, needed, &needed) != MNK_OK) return fail("vertices");

  out = fopen(argv[2], "wb");
  if (!out) {
    perror(argv[2]);
    return EXIT_FAILURE;
  }
  fwrite(vertices, sizeof *vertices, needed, out);
  for (k = 0; k < mnk_body_item_count(body); ++k) {
    mnk_body_item_info info = MNK_BODY_ITEM_INFO_INIT;
    if (mnk_body_item(body, k, &info) != MNK_OK) return fail("item");
    fwrite(&info.target, sizeof info.target, 1, out);
    fwrite(&info.achieved, sizeof info.achieved, 1, out);
  }
  if (fclose(out) != 0) {
    perror(argv[2]);
    return EXIT_FAILURE;
  }
  printf("reference body: %zu vertices, %zu items -> %s\n", needed / 3, mnk_body_item_count(body), argv[2]);
  free(vertices);
  mnk_mesh_free(mesh);
  mnk_body_free(body);
  mnk_synth_free(synth);
  mnk_model_free(model);
  return EXIT_SUCCESS;
}
