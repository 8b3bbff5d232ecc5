/*
 * manikin: tetrahedral volume meshes of closed surfaces (for FE models), made by TetGen.
 *
 * TetGen is AGPL: manikin never links it. mnk_tetrahedralize writes the surface to a private
 * temporary directory, runs Debian's `tetgen` program (package tetgen) as a separate process
 * and reads its result back; the directory is removed afterwards, also on failure. Steiner
 * points on the boundary lie on the surface's triangles, so the tet volume equals the volume
 * the surface encloses.
 *
 * Thread-safety: calls on different meshes may run at once; an mnk_tetmesh is immutable.
 */
#ifndef MANIKIN_TETRA_H
#define MANIKIN_TETRA_H

#include "manikin/common.h"
#include "manikin/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A tetrahedral mesh: double node positions, 4 int32 corners per tet (every tet positively
 * oriented, (v1 - v0) . ((v2 - v0) x (v3 - v0)) > 0, as VTK_TETRA), and its boundary
 * triangles (outward). */
typedef struct mnk_tetmesh mnk_tetmesh;

#define MNK_TETRA_MIN_QUALITY 1.0      /* smallest radius-edge bound; TetGen may not end below */
#define MNK_TETRA_DEFAULT_QUALITY 2.0  /* TetGen's own default for -q */

#define MNK_TETRA_OPTIONS_VERSION 1
typedef struct mnk_tetra_options {
  uint32_t version;        /* MNK_TETRA_OPTIONS_VERSION */
  double quality;          /* max radius-edge ratio of a tet (TetGen -q); 0 = no quality
                              refinement, else >= MNK_TETRA_MIN_QUALITY; default 2.0 */
  double max_volume;       /* max tet volume in surface units cubed (mm^3 for bodies; -a);
                              0 = unbounded (the default) */
  int keep_surface;        /* non-zero: no Steiner points on the surface (-Y): the surface's
                              triangles are the boundary faces exactly; default 0 */
  double timeout_seconds;  /* > 0; tetgen is killed after this; default 600 */
  const char *program;     /* the tetgen program: a name looked up on PATH or a path;
                              NULL = "tetgen" */
} mnk_tetra_options;
#define MNK_TETRA_OPTIONS_INIT { MNK_TETRA_OPTIONS_VERSION, MNK_TETRA_DEFAULT_QUALITY, 0.0, 0, 600.0, NULL }
MNK_API int mnk_tetra_options_init(mnk_tetra_options *opts, uint32_t version);

/* The volume mesh of a closed surface. opts may be NULL (the defaults).
 * Errors: MNK_EMESH when the surface is not watertight (tetgen is not run) or when tetgen
 * rejects it, e.g. self-intersections (its message is quoted); MNK_ENOTFOUND when the tetgen
 * program is not found (the message says how to install it); MNK_ERROR on the timeout;
 * MNK_EINVAL for an option out of its range. */
MNK_API int mnk_tetrahedralize(mnk_tetmesh **out, const mnk_mesh *surface, const mnk_tetra_options *opts);

MNK_API void mnk_tetmesh_free(mnk_tetmesh *mesh);

/* Counts; 0 for a NULL mesh. */
MNK_API size_t mnk_tetmesh_vertex_count(const mnk_tetmesh *mesh);
MNK_API size_t mnk_tetmesh_tet_count(const mnk_tetmesh *mesh);
MNK_API size_t mnk_tetmesh_boundary_face_count(const mnk_tetmesh *mesh);

/* Copy out node positions (3 doubles per node), tets (4 int32 per tet) or boundary triangles
 * (3 int32 per face). capacity and *needed count elements, not bytes. */
MNK_API int mnk_tetmesh_vertices(const mnk_tetmesh *mesh, double *buffer, size_t capacity, size_t *needed);
MNK_API int mnk_tetmesh_tets(const mnk_tetmesh *mesh, int32_t *buffer, size_t capacity, size_t *needed);
MNK_API int mnk_tetmesh_boundary_faces(const mnk_tetmesh *mesh, int32_t *buffer, size_t capacity,
                                       size_t *needed);

/* Sum of the tets' volumes (surface units cubed); 0 for a NULL mesh. */
MNK_API double mnk_tetmesh_volume(const mnk_tetmesh *mesh);

/* Write a volume mesh: a path ending in .vtk writes a legacy VTK unstructured grid (ASCII,
 * VTK_TETRA cells); a path ending in .node writes TetGen's .node, .ele and .face beside each
 * other (0-based). Other extensions: MNK_EFORMAT. */
MNK_API int mnk_tetmesh_write(const mnk_tetmesh *mesh, const char *path);

#ifdef __cplusplus
}
#endif

#endif
