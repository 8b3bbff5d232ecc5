/*
 * manikin: shape spectra of triangle meshes (thesis ch. 5).
 *
 * The metric dependent signature (MDS) is the spectrum of L f = lambda M f with L the graph
 * Laplacian weighted by inverse edge lengths (L = D - W, W_ij = 1/|e_ij|) and M = diag(vertex
 * degree); the Laplace-Beltrami (LB) spectrum uses cotangent weights and mixed Voronoi areas.
 * Both are reported as the descriptor Lambda = [lambda_3 ... lambda_{k+2}] / lambda_2, where
 * lambda_1 = 0 <= lambda_2 <= ... are the smallest eigenvalues. The mesh must be one connected,
 * edge-manifold, consistently oriented component in which every vertex is used.
 *
 * Thread-safety: computing a spectrum only reads the mesh; any number of threads may compute
 * spectra of one mesh at once.
 */
#ifndef MANIKIN_SPECTRUM_H
#define MANIKIN_SPECTRUM_H

#include "manikin/common.h"
#include "manikin/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum mnk_spectrum_kind {
  MNK_SPECTRUM_MDS = 0,              /* metric dependent signature (eq. 5.10-5.11) */
  MNK_SPECTRUM_LAPLACE_BELTRAMI = 1  /* cotangent weights, mixed Voronoi areas (Meyer et al. 2002) */
} mnk_spectrum_kind;

#define MNK_SPECTRUM_OPTIONS_VERSION 1
typedef struct mnk_spectrum_options {
  uint32_t version;    /* MNK_SPECTRUM_OPTIONS_VERSION */
  int kind;            /* mnk_spectrum_kind; default MNK_SPECTRUM_MDS */
  uint32_t k;          /* descriptor length, 1 <= k <= n_vertices - 3; default 500 */
  int raw;             /* 0 (default): the k values of Lambda; 1: the k + 2 eigenvalues
                          lambda_1 ... lambda_{k+2} themselves, unnormalized */
  uint32_t slice_size; /* eigenvalues per spectrum slice, >= 4, default 32; 0 asks for one
                          shift-invert run for all values (a slow reference solve) */
  double tol;          /* Lanczos residual tolerance in [0, 1e-3]; eigenvalues come out about
                          tol^2 accurate (default 1e-5: within ~2e-12 of a machine-precision
                          solve on a 13,380-vertex body); 0 = machine precision */
} mnk_spectrum_options;
#define MNK_SPECTRUM_OPTIONS_INIT { MNK_SPECTRUM_OPTIONS_VERSION, MNK_SPECTRUM_MDS, 500, 0, 32, 1e-5 }
MNK_API int mnk_spectrum_options_init(mnk_spectrum_options *opts, uint32_t version);

/* The spectrum of `mesh` into buffer (capacity and *needed in doubles: k values, or k + 2 with
 * raw). The size is checked before any work: a NULL buffer with capacity 0 returns MNK_EBUFS
 * with *needed set at no cost. opts may be NULL (defaults).
 * Errors: MNK_EINVAL (NULL mesh, bad option), MNK_ERANGE (k + 2 >= vertex count), MNK_EMESH
 * (non-manifold, several components, an unused vertex, a zero-length edge (MDS) or zero-area
 * face (LB)), MNK_ENOCONV (the eigensolver did not converge; the message says how many values
 * did), MNK_ESOLVER. */
MNK_API int mnk_mesh_spectrum(const mnk_mesh *mesh, const mnk_spectrum_options *opts, double *buffer,
                              size_t capacity, size_t *needed);

#ifdef __cplusplus
}
#endif

#endif
