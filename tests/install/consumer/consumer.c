/* Checks that the installed headers and library agree, and that a mesh round-trips. */
#include <manikin/manikin.h>
#include <stdio.h>
#include <string.h>

int main(void) {
  const double v[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const int32_t f[] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  mnk_mesh *mesh = NULL;
  mnk_mesh_report report = MNK_MESH_REPORT_INIT;
  if (strcmp(mnk_version(), MNK_VERSION_STRING) != 0) {
    fprintf(stderr, "header %s but library %s\n", MNK_VERSION_STRING, mnk_version());
    return 1;
  }
  if (mnk_mesh_new(&mesh, v, 4, f, 4) != MNK_OK || mnk_mesh_validate(mesh, &report) != MNK_OK) {
    fprintf(stderr, "%s\n", mnk_error_last()->message);
    return 1;
  }
  mnk_mesh_free(mesh);
  if (!report.is_watertight || report.genus != 0) return 1;
  printf("consumer ok: manikin %s, tetrahedron watertight\n", mnk_version());
  return 0;
}
