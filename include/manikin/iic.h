/*
 * manikin: isometry-invariant intrinsic coordinates (IIC, Baek 2014 thesis, chapter 4).
 *
 * A mesh of a fixed topology is described per edge by its length and two angles; blending
 * coordinate sets and decoding the blend gives "most isometric" in-betweens, and decoding with
 * handles deforms a shape.
 *
 * Conventions (exact):
 * - Edges are those of mnk_iic_topology_edges(): rows (i, j) with i < j, sorted
 *   lexicographically. Coordinates are one row (l, theta, phi) per edge, in that order.
 * - Face frame of face (c0, c1, c2), corners counter-clockwise seen from outside: a is the unit
 *   vector along c0 -> c1, n the unit normal (c1 - c0) x (c2 - c0), b = n x a. Frames are given
 *   as 3x3 matrices with columns a, b, n, stored row-major (9 doubles).
 * - For edge (i, j): L is the face in which the edge runs i -> j, R the face in which it runs
 *   j -> i (mnk_iic_topology_edge_faces() gives L, R). The axis is e = (v_j - v_i) / |v_j - v_i|.
 * - l = |v_j - v_i|.
 * - theta in [-pi, pi): the right-handed angle about e that turns n_R into n_L: 0 where the
 *   surface is flat, < 0 where it is convex (normals diverge, as everywhere on a sphere with
 *   outward normals), > 0 where it is concave.
 * - phi in [0, 2pi): the right-handed angle about n_R from a_R to a_L', where L' is L turned
 *   about e by -theta (so that it has R's normal). Then L = Rot(e, theta) Rot(n_R, phi) R.
 * - Boundary edges carry the length only; their theta and phi are 0 and ignored.
 *
 * Decoding solves the least-squares frame problem of the thesis's eq. 4.5, orthonormalizes the
 * frames (QR, Gram-Schmidt or SVD), and solves the least-squares vertex problem of eq. 4.6.
 * Without handles, face 0's frame is fixed to the identity and vertex 0 to the origin, so a
 * decoded encoding equals the mesh up to a rigid motion (use mnk_iic_face_frame() and hard
 * handles to place it). See mnk_iic_decode_options for the solver.
 *
 * Threading: an mnk_iic_topology and an mnk_iic_coords are immutable and may be shared by any
 * number of threads. An mnk_iic_decoder keeps scratch state: use it from one thread at a time
 * (create one decoder per thread; they may share a topology).
 */
#ifndef MANIKIN_IIC_H
#define MANIKIN_IIC_H

#include "manikin/common.h"
#include "manikin/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mnk_iic_topology mnk_iic_topology;
typedef struct mnk_iic_coords mnk_iic_coords;
typedef struct mnk_iic_decoder mnk_iic_decoder;

/* Precomputes everything decoding needs that depends only on the connectivity of `mesh`
 * (its faces and vertex count; positions are not used). Fails with MNK_EMESH for a
 * non-manifold or inconsistently oriented mesh or a zero-area face pattern, MNK_ETOPOLOGY when
 * the faces are not edge-connected or a vertex belongs to no face. */
MNK_API int mnk_iic_topology_new(mnk_iic_topology **out, const mnk_mesh *mesh);
MNK_API void mnk_iic_topology_free(mnk_iic_topology *topology);
MNK_API size_t mnk_iic_topology_vertex_count(const mnk_iic_topology *topology);
MNK_API size_t mnk_iic_topology_face_count(const mnk_iic_topology *topology);
MNK_API size_t mnk_iic_topology_edge_count(const mnk_iic_topology *topology);
/* #E by 2 int32 (i, j), i < j. */
MNK_API int mnk_iic_topology_edges(const mnk_iic_topology *topology, int32_t *buffer, size_t capacity,
                                   size_t *needed);
/* #E by 2 int32 (L, R) as defined above; -1 where a boundary edge has no such face. */
MNK_API int mnk_iic_topology_edge_faces(const mnk_iic_topology *topology, int32_t *buffer,
                                        size_t capacity, size_t *needed);

/* The frame (row-major 3x3, columns a, b, n) of `face` for positions `vertices`
 * (n_vertices by 3 doubles, row-major). MNK_EMESH when the face has zero area. */
MNK_API int mnk_iic_face_frame(double out[9], const mnk_iic_topology *topology, const double *vertices,
                               size_t n_vertices, int32_t face);

/* Storage of a coordinate set: doubles, or floats (half the memory, about 1e-7 relative
 * precision, for large collections). Computations always run in double. */
typedef enum mnk_iic_storage {
  MNK_IIC_FLOAT64 = 0,
  MNK_IIC_FLOAT32 = 1
} mnk_iic_storage;

/* Encodes positions (n_vertices by 3 doubles, row-major; n_vertices must be the topology's).
 * The set keeps the topology alive. MNK_EINVAL for a wrong count or non-finite positions,
 * MNK_EMESH for a zero-length edge or zero-area face. */
MNK_API int mnk_iic_encode(mnk_iic_coords **out, const mnk_iic_topology *topology, const double *vertices,
                           size_t n_vertices, int storage);
/* A coordinate set from raw rows (l, theta, phi), n_edges by 3 doubles. Lengths must be > 0
 * and all values finite; angles may lie outside their ranges (they are wrapped). */
MNK_API int mnk_iic_coords_new(mnk_iic_coords **out, const mnk_iic_topology *topology, const double *values,
                               size_t n_edges, int storage);
MNK_API void mnk_iic_coords_free(mnk_iic_coords *coords);
MNK_API size_t mnk_iic_coords_edge_count(const mnk_iic_coords *coords);
/* The mnk_iic_storage of `coords`, or -1 for NULL. */
MNK_API int mnk_iic_coords_storage(const mnk_iic_coords *coords);
/* The rows (l, theta, phi) as doubles: #E * 3 values. */
MNK_API int mnk_iic_coords_values(const mnk_iic_coords *coords, double *buffer, size_t capacity,
                                  size_t *needed);

/* Blends n sets of one topology with weights that sum to 1 (within 1e-9); negative weights
 * extrapolate. Lengths blend linearly. Each angle blends on the circle (thesis 4.3.1): the
 * differences to a reference angle are wrapped into [-pi, pi) and blended linearly; the
 * reference is the angle of the input with the largest weight (ties: the smallest angle), so
 * the result does not depend on the order of the inputs (blend(A, B, t) = blend(B, A, 1 - t)).
 * A blended length <= 0 fails with MNK_ERANGE; sets of different topologies with
 * MNK_ETOPOLOGY. */
MNK_API int mnk_iic_blend(mnk_iic_coords **out, const mnk_iic_coords *const *sets, const double *weights,
                          size_t n, int storage);

typedef enum mnk_iic_orthonormalization {
  MNK_IIC_ORTHO_QR = 0,            /* a kept, then b and n orthogonalized (default) */
  MNK_IIC_ORTHO_GRAM_SCHMIDT = 1,  /* the thesis's order: n kept, a = b x n, b = n x a */
  MNK_IIC_ORTHO_SVD = 2            /* nearest rotation U V^T */
} mnk_iic_orthonormalization;

typedef enum mnk_iic_frame_solver {
  /* Default. Solves eq. 4.5 by conjugate gradients in a rotation gauge found by spanning-tree
   * propagation and Gauss-Newton steps, preconditioned by the face Laplacian factorized once
   * per topology; nothing is factorized per decode. Converges to the same least-squares
   * solution as the direct solver (to cg_tolerance). */
  MNK_IIC_SOLVER_GAUGED = 0,
  /* Assembles and factorizes the full frame system for every decode (slow; a reference). */
  MNK_IIC_SOLVER_DIRECT = 1
} mnk_iic_frame_solver;

#define MNK_IIC_DECODE_OPTIONS_VERSION 1
typedef struct mnk_iic_decode_options {
  uint32_t version;           /* MNK_IIC_DECODE_OPTIONS_VERSION */
  int orthonormalization;     /* mnk_iic_orthonormalization; default QR */
  int frame_solver;           /* mnk_iic_frame_solver; default GAUGED */
  double cg_tolerance;        /* relative residual, in [1e-14, 1e-2]; default 1e-5 */
  int cg_max_iterations;      /* in [1, 100000]; default 300 */
  int gauge_steps;            /* Gauss-Newton gauge steps, in [0, 20]; default 1 */
  int direct_fallback;        /* non-zero: solve directly when CG does not converge, else fail
                                 with MNK_ENOCONV; default 1 */
  int refine_max_iterations;  /* edge-length refinement rounds (thesis 4.1.2), >= 0; default 0 */
  double refine_epsilon;      /* stop when the mean relative length error e(k), or its change,
                                 is <= this (eq. 4.7); > 0; default 1e-4 */
  double refine_weight;       /* pull of the current frames in the refinement, > 0; default 1 */
} mnk_iic_decode_options;
#define MNK_IIC_DECODE_OPTIONS_INIT \
  { MNK_IIC_DECODE_OPTIONS_VERSION, MNK_IIC_ORTHO_QR, MNK_IIC_SOLVER_GAUGED, 1e-5, 300, 1, 1, 0, 1e-4, 1.0 }
MNK_API int mnk_iic_decode_options_init(mnk_iic_decode_options *opts, uint32_t version);

/* Handles (thesis 4.3.2). hard != 0: met exactly; else a soft handle adding
 * weight * squared distance (Frobenius for frames) to the least squares; weight > 0. */
typedef struct mnk_iic_frame_handle {
  int32_t face;
  int hard;
  double weight;
  double frame[9];  /* a rotation: row-major 3x3 with columns a, b, n */
} mnk_iic_frame_handle;
typedef struct mnk_iic_position_handle {
  int32_t vertex;
  int hard;
  double weight;
  double position[3];
} mnk_iic_position_handle;

#define MNK_IIC_HANDLES_VERSION 1
typedef struct mnk_iic_handles {
  uint32_t version;                          /* MNK_IIC_HANDLES_VERSION */
  const mnk_iic_frame_handle *frames;        /* none: face 0 fixed to the identity frame */
  size_t n_frames;
  const mnk_iic_position_handle *positions;  /* none: vertex 0 fixed at the origin */
  size_t n_positions;
} mnk_iic_handles;
#define MNK_IIC_HANDLES_INIT { MNK_IIC_HANDLES_VERSION, NULL, 0, NULL, 0 }
MNK_API int mnk_iic_handles_init(mnk_iic_handles *handles, uint32_t version);

/* What a decode did. An output struct: set `version` (MNK_IIC_DECODE_REPORT_INIT). */
#define MNK_IIC_DECODE_REPORT_VERSION 1
typedef struct mnk_iic_decode_report {
  uint32_t version;
  int cg_iterations;            /* of the first frame solve */
  int gauge_steps;
  double cg_relative_residual;
  int used_direct;              /* the direct frame solver ran (chosen or as fallback) */
  int refine_iterations;
  double length_error;          /* mean relative edge-length error of the result (eq. 4.7) */
  size_t flat_triangles;        /* faces whose lengths broke the triangle inequality */
} mnk_iic_decode_report;
#define MNK_IIC_DECODE_REPORT_INIT { MNK_IIC_DECODE_REPORT_VERSION, 0, 0, 0.0, 0, 0, 0.0, 0 }
MNK_API int mnk_iic_decode_report_init(mnk_iic_decode_report *report, uint32_t version);

/* A decoder for one topology (kept alive by the decoder). One thread at a time. */
MNK_API int mnk_iic_decoder_new(mnk_iic_decoder **out, const mnk_iic_topology *topology);
MNK_API void mnk_iic_decoder_free(mnk_iic_decoder *decoder);

/* Decodes `coords` into vertex positions: #V by 3 doubles, row-major, into `vertices`
 * (capacity in doubles; MNK_EBUFS with *needed when too small). opts, handles and report may be
 * NULL. MNK_ETOPOLOGY when coords belong to another topology, MNK_EINVAL for bad handles. */
MNK_API int mnk_iic_decode(mnk_iic_decoder *decoder, const mnk_iic_coords *coords,
                           const mnk_iic_decode_options *opts, const mnk_iic_handles *handles,
                           double *vertices, size_t capacity, size_t *needed,
                           mnk_iic_decode_report *report);

#ifdef __cplusplus
}
#endif

#endif
