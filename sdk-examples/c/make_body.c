/*
 * manikin SDK example: a body from a few measurements. Opens a model, makes a body from the
 * measurements given on the command line, prints every item's requested, target and achieved
 * value and writes the body (STL, PLY, OBJ or OFF, from the extension). The C#, Java and Rust
 * examples (sdk-examples/csharp, java, rust) are the same program.
 *
 *   cc make_body.c $(pkg-config --cflags --libs manikin) -o make_body
 *   ./make_body models/default.mnk female body.stl age=34 stature=1640 hip_circumference=1010
 */
#include <manikin/manikin.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(const char *what) {
  const mnk_error *e = mnk_error_last();
  fprintf(stderr, "%s: %s [%s]\n", what, e->message, mnk_strerror(e->code));
  return EXIT_FAILURE;
}

int main(int argc, char **argv) {
  mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
  mnk_synth_item items[64];
  mnk_model *model = NULL;
  mnk_synth *synth = NULL;
  mnk_body *body = NULL;
  mnk_mesh *mesh = NULL;
  size_t n = 0, k;
  int i;

  if (argc < 4 || argc - 4 > 64 || (strcmp(argv[2], "female") != 0 && strcmp(argv[2], "male") != 0)) {
    fprintf(stderr, "usage: %s MODEL female|male OUT.stl [ITEM=VALUE ...]\n", argv[0]);
    return 2;
  }
  for (i = 4; i < argc; ++i) {
    char *eq = strchr(argv[i], '=');
    if (!eq) {
      fprintf(stderr, "not ITEM=VALUE: %s\n", argv[i]);
      return 2;
    }
    *eq = '\0';
    items[n].id = argv[i];
    items[n].value = atof(eq + 1);
    ++n;
  }
  if (mnk_model_open(&model, argv[1], NULL) != MNK_OK) return fail("open");
  if (mnk_synth_new(&synth, model) != MNK_OK) return fail("synthesizer");
  req.gender = strcmp(argv[2], "male") == 0 ? MNK_GENDER_MALE : MNK_GENDER_FEMALE;
  req.items = items;
  req.item_count = n;
  if (mnk_synth_generate(&body, synth, &req) != MNK_OK) return fail("generate");

  printf("%-28s %10s %10s %10s  %s\n", "item", "requested", "target", "achieved", "unit");
  for (k = 0; k < mnk_body_item_count(body); ++k) {
    mnk_body_item_info info = MNK_BODY_ITEM_INFO_INIT;
    if (mnk_body_item(body, k, &info) != MNK_OK) return fail("item");
    if (isnan(info.target)) continue; /* gender */
    if (info.requested)
      printf("%-28s %10.1f %10.1f %10.1f  %s\n", info.id, info.requested_value, info.target, info.achieved, info.unit);
    else
      printf("%-28s %10s %10.1f %10.1f  %s\n", info.id, "-", info.target, info.achieved, info.unit);
  }
  if (mnk_body_mesh(&mesh, body) != MNK_OK || mnk_mesh_write(mesh, argv[3], NULL) != MNK_OK) return fail("write");
  printf("wrote %s: %zu vertices, %zu triangles\n", argv[3], mnk_mesh_vertex_count(mesh), mnk_mesh_face_count(mesh));
  mnk_mesh_free(mesh);
  mnk_body_free(body);
  mnk_synth_free(synth);
  mnk_model_free(model);
  return EXIT_SUCCESS;
}
