/*
 * manikin: the shape manifold (thesis chapter 6). N shape descriptors in R^n are parameterized
 * by m parameters (Algorithm 6.1: local tangent spaces of k nearest neighbours aligned by the
 * eigenvectors of a sparse matrix); any parameter maps back to a descriptor (Algorithm 6.2) as
 * an affine combination of the samples of one local space, whose weights are available so that
 * the same combination can be applied to other per-sample data.
 *
 * Parameters have mean 0 and root-mean-square 1 per axis over the samples.
 *
 * Thread-safety: an mnk_manifold is immutable after mnk_manifold_learn; any number of threads
 * may query one at once.
 */
#ifndef MANIKIN_MANIFOLD_H
#define MANIKIN_MANIFOLD_H

#include "manikin/common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mnk_manifold mnk_manifold;

typedef enum mnk_eigensolver {
  MNK_EIGENSOLVER_AUTO = 0,         /* shift-invert unless its sparse factor fills in, then Lanczos */
  MNK_EIGENSOLVER_SHIFT_INVERT = 1, /* ARPACK on (A A^T + delta I)^{-1}: one sparse Cholesky */
  MNK_EIGENSOLVER_LANCZOS = 2       /* ARPACK on A A^T: no factorization, more iterations */
} mnk_eigensolver;

typedef enum mnk_manifold_centering {
  MNK_CENTERING_SAMPLE = 0, /* local spaces offset by their own sample (the thesis; exact at samples) */
  MNK_CENTERING_MEAN = 1    /* offset by the neighbourhood mean (LTSA); for comparison */
} mnk_manifold_centering;

#define MNK_MANIFOLD_OPTIONS_VERSION 1
typedef struct mnk_manifold_options {
  uint32_t version;          /* MNK_MANIFOLD_OPTIONS_VERSION */
  int32_t neighbors;         /* k, the sample itself included; 3 <= k <= N - 1; default 8 */
  int32_t dimension;         /* m, 1 <= m <= k - 2; 0 (default) = the intrinsic-dimension estimate */
  double explained_variance; /* local variance the estimate must explain, (0, 1); default 0.95 */
  int32_t centering;         /* mnk_manifold_centering; default MNK_CENTERING_SAMPLE */
  int32_t precompute;        /* non-zero (default): keep F_i for reconstruction, N n m doubles;
                                0: reconstruct through the weights (same result, N n m doubles less) */
  int32_t eigensolver;       /* mnk_eigensolver; default MNK_EIGENSOLVER_AUTO */
} mnk_manifold_options;
#define MNK_MANIFOLD_OPTIONS_INIT { MNK_MANIFOLD_OPTIONS_VERSION, 8, 0, 0.95, MNK_CENTERING_SAMPLE, 1, \
                                    MNK_EIGENSOLVER_AUTO }
MNK_API int mnk_manifold_options_init(mnk_manifold_options *opts, uint32_t version);

/* Learn the manifold of n_samples descriptors of `dimension` doubles each.
 * samples  n_samples by dimension doubles, row-major; copied. Finite, pairwise distinct.
 * Errors: MNK_EINVAL (NULL, NaN, duplicate samples, k or m out of range: the message names
 * them), MNK_ESOLVER (a neighbourhood spans fewer than m directions, or the neighbour graph is
 * disconnected), MNK_ENOCONV (the eigensolver did not converge). opts may be NULL. */
MNK_API int mnk_manifold_learn(mnk_manifold **out, const double *samples, size_t n_samples, size_t dimension,
                               const mnk_manifold_options *opts);

MNK_API void mnk_manifold_free(mnk_manifold *manifold);

/* Sizes and the dimension estimate. An output struct: set `version` before the call. */
#define MNK_MANIFOLD_INFO_VERSION 1
typedef struct mnk_manifold_info {
  uint32_t version;
  uint64_t sample_count;          /* N */
  uint64_t descriptor_dimension;  /* n */
  uint32_t neighbors;             /* k */
  uint32_t dimension;             /* m in use */
  uint32_t estimated_dimension;   /* median local dimension explaining explained_variance */
  double explained_variance;      /* the threshold of the estimate */
  double explained_at_dimension;  /* mean local variance fraction explained by m axes */
  double smallest_eigenvalue;     /* lambda_2 of A A^T */
  double largest_eigenvalue;      /* lambda_{m+1} of A A^T */
  int32_t eigensolver;            /* the mnk_eigensolver that produced them (never AUTO) */
} mnk_manifold_info;
#define MNK_MANIFOLD_INFO_INIT { MNK_MANIFOLD_INFO_VERSION, 0, 0, 0, 0, 0, 0.0, 0.0, 0.0, 0.0, 0 }
MNK_API int mnk_manifold_info_init(mnk_manifold_info *info, uint32_t version);
MNK_API int mnk_manifold_get_info(const mnk_manifold *manifold, mnk_manifold_info *info);

/* Mean fraction of local variance explained by the first 1, 2, ..., k axes (k doubles). */
MNK_API int mnk_manifold_explained_variance(const mnk_manifold *manifold, double *buffer, size_t capacity,
                                            size_t *needed);

/* The samples' parameters, N by m doubles row-major. */
MNK_API int mnk_manifold_parameters(const mnk_manifold *manifold, double *buffer, size_t capacity, size_t *needed);

/* The local spaces, N by k sample indices row-major; row i starts with i. */
MNK_API int mnk_manifold_neighbors(const mnk_manifold *manifold, int32_t *buffer, size_t capacity, size_t *needed);

/* The descriptor f(s) of a parameter s (m doubles) into buffer (n doubles). Exact at the
 * samples' parameters with MNK_CENTERING_SAMPLE. MNK_ESOLVER if the local space is singular. */
MNK_API int mnk_manifold_reconstruct(const mnk_manifold *manifold, const double *parameter, size_t m,
                                     double *buffer, size_t capacity, size_t *needed);

/* The affine weights of f(s) over its local space: f(s) = sum_j weights[j] x_{indices[j]},
 * sum_j weights[j] = 1. Both buffers hold `capacity` elements; k are needed. local_space
 * (may be NULL) receives the sample whose parameter is nearest to s. */
MNK_API int mnk_manifold_weights(const mnk_manifold *manifold, const double *parameter, size_t m,
                                 int32_t *indices, double *weights, size_t capacity, size_t *needed,
                                 int32_t *local_space);

/* The parameter of a new descriptor x (n doubles) into buffer (m doubles): its nearest sample's
 * local space, s = s_i + P_i Q_i^T (x - x_i). */
MNK_API int mnk_manifold_project(const mnk_manifold *manifold, const double *descriptor, size_t n,
                                 double *buffer, size_t capacity, size_t *needed);

#ifdef __cplusplus
}
#endif

#endif
