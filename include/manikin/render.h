/*
 * manikin: pictures of bodies. A small software rasterizer (z-buffer, flat Lambert shading,
 * orthographic front or side view) that writes PNG files, with optional points drawn as dots.
 *
 * Thread-safety: calls share no state; render different meshes or the same const mesh from any
 * number of threads.
 */
#ifndef MANIKIN_RENDER_H
#define MANIKIN_RENDER_H

#include "manikin/common.h"
#include "manikin/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum mnk_view {
  MNK_VIEW_FRONT = 0, /* looking along -Z at a Y-up body that faces +Z */
  MNK_VIEW_SIDE = 1   /* looking along -X, from the body's left */
} mnk_view;

#define MNK_RENDER_OPTIONS_VERSION 1
typedef struct mnk_render_options {
  uint32_t version;     /* MNK_RENDER_OPTIONS_VERSION */
  int view;             /* mnk_view; default MNK_VIEW_FRONT */
  int height;           /* image height in pixels, [16, 8192]; default 800; width follows */
  const double *points; /* n_points x 3 doubles drawn as dots (mesh units), or NULL */
  size_t n_points;
} mnk_render_options;
#define MNK_RENDER_OPTIONS_INIT { MNK_RENDER_OPTIONS_VERSION, MNK_VIEW_FRONT, 800, NULL, 0 }
MNK_API int mnk_render_options_init(mnk_render_options *opts, uint32_t version);

/* Renders `mesh` (Y up) to a PNG file at `path`. opts may be NULL. */
MNK_API int mnk_render_png(const mnk_mesh *mesh, const char *path, const mnk_render_options *opts);

#ifdef __cplusplus
}
#endif

#endif
