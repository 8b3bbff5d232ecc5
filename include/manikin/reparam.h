/*
 * manikin: body-size reparameterization of the shape manifold (thesis chapter 7). A piecewise
 * radial-basis-function map psi from p body sizes u to the m shape parameters s, one RBF per
 * local space of the manifold (eq. 7.5): psi_i(u) = s_i + sum_j w_ij Phi(|u - u_N(j)|), with
 * the local space i of the sample whose body sizes are nearest to u. psi_i(u_i) = s_i exactly.
 *
 * Body sizes are standardized per item (z-scores over the N samples) before distances are
 * taken, so sigma is measured in standard deviations of the items.
 *
 * Ill-conditioning: a local RBF matrix whose 1-norm condition number exceeds condition_limit
 * (default 1e10) is never solved into a map: fitting fails with MNK_ESOLVER.
 *
 * Thread-safety: an mnk_reparam is immutable after fitting; any number of threads may evaluate
 * one at once.
 */
#ifndef MANIKIN_REPARAM_H
#define MANIKIN_REPARAM_H

#include "manikin/common.h"
#include "manikin/manifold.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mnk_reparam mnk_reparam;

typedef enum mnk_rbf_kernel {
  MNK_RBF_AUTO = -1,                /* choose kernel and sigma by leave-one-out cross-validation */
  MNK_RBF_GAUSSIAN = 0,             /* exp(-r^2 / sigma^2) */
  MNK_RBF_MULTIQUADRIC = 1,         /* sqrt(r^2 + sigma^2) */
  MNK_RBF_INVERSE_MULTIQUADRIC = 2, /* 1 / sqrt(r^2 + sigma^2) */
  MNK_RBF_INVERSE_QUADRATIC = 3,    /* 1 / (r^2 + sigma^2) */
  MNK_RBF_THIN_PLATE = 4,           /* (r / sigma)^2 log(r / sigma) */
  MNK_RBF_POLYHARMONIC3 = 5         /* (r / sigma)^3 */
} mnk_rbf_kernel;

#define MNK_REPARAM_OPTIONS_VERSION 1
typedef struct mnk_reparam_options {
  uint32_t version;        /* MNK_REPARAM_OPTIONS_VERSION */
  int32_t kernel;          /* mnk_rbf_kernel; default MNK_RBF_AUTO */
  double sigma;            /* > 0, standard deviations; used unless kernel is AUTO; default 1 */
  double sigma_min;        /* AUTO sweep: log grid from sigma_min ... default 1e-2 */
  double sigma_max;        /* ... to sigma_max, default 1e5 */
  int32_t per_decade;      /* ... with this many points per factor 10, >= 1; default 10 */
  double condition_limit;  /* >= 1; default 1e10 */
} mnk_reparam_options;
#define MNK_REPARAM_OPTIONS_INIT { MNK_REPARAM_OPTIONS_VERSION, MNK_RBF_AUTO, 1.0, 1e-2, 1e5, 10, 1e10 }
MNK_API int mnk_reparam_options_init(mnk_reparam_options *opts, uint32_t version);

/* Fit the map over the manifold's local spaces.
 * body_sizes  n_samples by n_items doubles, row-major, one row per manifold sample (same order).
 * Errors: MNK_EINVAL (NULL, NaN, n_samples differs from the manifold's, a constant item),
 * MNK_ESOLVER (ill-conditioned local RBF matrix; with AUTO: no setting is well-conditioned).
 * opts may be NULL. The map does not keep the manifold alive: it copies what it needs. */
MNK_API int mnk_reparam_fit(mnk_reparam **out, const mnk_manifold *manifold, const double *body_sizes,
                            size_t n_samples, size_t n_items, const mnk_reparam_options *opts);

/* The same over explicit data: parameters (n_samples by m), local spaces (n_samples by k
 * indices, row i starting with i). */
MNK_API int mnk_reparam_fit_local(mnk_reparam **out, const double *body_sizes, size_t n_samples, size_t n_items,
                                  const double *parameters, size_t m, const int32_t *local_spaces, size_t k,
                                  const mnk_reparam_options *opts);

MNK_API void mnk_reparam_free(mnk_reparam *reparam);

/* s = psi(u): body_sizes (n_items doubles, raw units) to buffer (m doubles). local_space (may be
 * NULL) receives the local space used. */
MNK_API int mnk_reparam_evaluate(const mnk_reparam *reparam, const double *body_sizes, size_t n_items,
                                 double *buffer, size_t capacity, size_t *needed, int32_t *local_space);

/* The fitted setting and its leave-one-out error. An output struct: set `version` first. */
#define MNK_REPARAM_REPORT_VERSION 1
typedef struct mnk_reparam_report {
  uint32_t version;
  int32_t kernel;          /* mnk_rbf_kernel in use (never AUTO) */
  double sigma;
  double mean_loocv;       /* mean over local spaces of sum_l |psi^(l)(u_l) - s_l|^2 (eq. 7.6, Rippa) */
  double max_condition;    /* largest 1-norm condition number of the local RBF matrices */
  double condition_limit;
  uint64_t sweep_rows;     /* rows of mnk_reparam_sweep (0 unless kernel was AUTO) */
} mnk_reparam_report;
#define MNK_REPARAM_REPORT_INIT { MNK_REPARAM_REPORT_VERSION, 0, 0.0, 0.0, 0.0, 0.0, 0 }
MNK_API int mnk_reparam_report_init(mnk_reparam_report *report, uint32_t version);
MNK_API int mnk_reparam_get_report(const mnk_reparam *reparam, mnk_reparam_report *report);

/* One kernel and sigma of the AUTO sweep. The layout of this array element is fixed. */
typedef struct mnk_reparam_sweep_row {
  int32_t kernel;
  uint32_t ill_conditioned;  /* local spaces whose condition number exceeds the limit */
  uint32_t spaces;
  uint32_t chosen;           /* 1 for the setting in use */
  double sigma;
  double mean_loocv;         /* over the well-conditioned local spaces; NaN if none */
  double median_loocv;
  double median_condition;
  double max_condition;
} mnk_reparam_sweep_row;

/* The AUTO sweep, kernel-major and sigma ascending; capacity and *needed count rows. */
MNK_API int mnk_reparam_sweep(const mnk_reparam *reparam, mnk_reparam_sweep_row *buffer, size_t capacity,
                              size_t *needed);

/* The same as CSV (UTF-8 path): kernel,sigma,mean_loocv,median_loocv,median_condition,
 * max_condition,ill_conditioned,spaces,chosen. MNK_ENOTFOUND when there was no sweep. The file
 * is written whole: on MNK_EIO (the message names the path and the reason) `path` keeps what
 * it held before, and no partial file is left. */
MNK_API int mnk_reparam_write_sweep_csv(const mnk_reparam *reparam, const char *path);

#ifdef __cplusplus
}
#endif

#endif
