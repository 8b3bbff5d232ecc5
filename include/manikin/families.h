/*
 * manikin: the population behind a shape model, for CAD workflows: percentile manikins,
 * boundary families (multivariate accommodation) and population samples.
 *
 * Every function works on a gender's body-size distribution as the model holds it: the
 * multivariate Gaussian (mean, covariance) of its sample people's size items, in the order of
 * mnk_model_item_id ("age" first), which is also what completes partial requests. The people
 * and points these functions give are size vectors; mnk_synth_generate makes their bodies.
 *
 * Thread-safety: all functions only read the model; any number of threads may call them.
 */
#ifndef MANIKIN_FAMILIES_H
#define MANIKIN_FAMILIES_H

#include "manikin/common.h"
#include "manikin/model.h"
#include "manikin/synth.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The gender's size Gaussian: mean (p doubles) and covariance (p by p, row-major), p =
 * mnk_model_item_count. Either buffer may be NULL with capacity 0 to skip it; *p (may be NULL)
 * receives p. MNK_EBUFS when a non-NULL buffer is too small. */
MNK_API int mnk_model_size_gaussian(const mnk_model *model, int gender, double *mean, size_t mean_capacity,
                                    double *covariance, size_t covariance_capacity, size_t *p);

/* The `percent`-th percentile (0 < percent < 100) of item `id` for the gender: mean + z sd,
 * z the standard normal quantile. A percentile manikin is a request with this value (the other
 * items completed conditionally by the synthesizer). */
MNK_API int mnk_percentile_value(const mnk_model *model, int gender, const char *id, double percent,
                                 double *value);

#define MNK_BOUNDARY_OPTIONS_VERSION 1
typedef struct mnk_boundary_options {
  uint32_t version;            /* MNK_BOUNDARY_OPTIONS_VERSION */
  int gender;                  /* mnk_gender; default MNK_GENDER_FEMALE */
  const char *const *items;    /* item_count key item ids (distinct; not "age" only) */
  size_t item_count;           /* k >= 1 (<= 8 with diagonals) */
  double accommodation;        /* the share of the population inside, in (0, 1); default 0.9 */
  int diagonals;               /* non-zero: also the 2^k diagonal points; default 0 */
} mnk_boundary_options;
#define MNK_BOUNDARY_OPTIONS_INIT { MNK_BOUNDARY_OPTIONS_VERSION, 0, NULL, 0, 0.9, 0 }
MNK_API int mnk_boundary_options_init(mnk_boundary_options *opts, uint32_t version);

/* The boundary family: the points of the ellipsoid (x - mu)^T S^{-1} (x - mu) = c^2 of the key
 * items' Gaussian (the model's sample people's mean and covariance), with c calibrated on those
 * people: c^2 is the ceil(a (n + 1))-th smallest of their n leave-one-out Mahalanobis distances,
 * so that about the share a of the population falls inside whatever the shape of its
 * distribution (body sizes have heavier tails than a Gaussian: the chi-square quantile of a for
 * k degrees of freedom, exact for a Gaussian, holds fewer people than asked at 95% and 99%). The
 * chi-square family is this one scaled about mu by sqrt(chi2_k(a)) / c. MNK_EINVAL when the
 * model has too few people for the level (a > n / (n + 1), or n <= k + 2). First the 2k axis
 * points ("axis1+", "axis1-", ... along the principal axes by decreasing variance), then with
 * diagonals the 2^k diagonal points ("diag++...", in binary order, + before -). `points`
 * receives n_points by k values (row-major, key item order); capacity and *needed count doubles;
 * *radius (may be NULL) receives c. */
MNK_API int mnk_boundary_family(const mnk_model *model, const mnk_boundary_options *opts, double *points,
                                size_t capacity, size_t *needed, double *radius);

/* A target marginal for reweighting: the item's mean and standard deviation in another
 * population (e.g. a civilian survey), in the item's unit. */
typedef struct mnk_marginal_target {
  const char *id;
  double mean;
  double sd;  /* > 0 */
} mnk_marginal_target;

#define MNK_SAMPLE_OPTIONS_VERSION 1
typedef struct mnk_sample_options {
  uint32_t version;                    /* MNK_SAMPLE_OPTIONS_VERSION */
  int gender;                          /* mnk_gender; default MNK_GENDER_FEMALE */
  size_t count;                        /* people to draw, >= 1; default 1 */
  uint64_t seed;                       /* the same seed gives the same people everywhere; default 1 */
  const mnk_synth_item *given;         /* condition on these items (each at most once); may be NULL */
  size_t given_count;
  const mnk_marginal_target *targets;  /* reweight to these marginals (before conditioning) */
  size_t target_count;
  int within_range;                    /* non-zero (default): redraw people with an item outside the
                                          range the synthesizer accepts (mnk_model_item_range,
                                          widened by `extrapolation`) */
  double extrapolation;                /* the share of each range the people may lie beyond its
                                          ends, as mnk_synth_request.extrapolation (pass the same
                                          value there); 0..0.5, default 0.2 */
} mnk_sample_options;
#define MNK_SAMPLE_OPTIONS_INIT { MNK_SAMPLE_OPTIONS_VERSION, 0, 1, 1, NULL, 0, NULL, 0, 1, 0.2 }
MNK_API int mnk_sample_options_init(mnk_sample_options *opts, uint32_t version);

/* Draws count people from the gender's size Gaussian (reweighted to the targets, then
 * conditioned on the given items): new people, not copies of the model's sample people. Age,
 * when neither given nor a target, is drawn from the ages of the model's sample people (its
 * distribution is far from normal: a Gaussian puts 7% of women below 17) and the other items
 * from their conditional Gaussian given it, which keeps every mean, variance and correlation.
 * `sizes` receives count by p values (row-major, mnk_model_item_id order); capacity and *needed
 * count doubles. *rejected (may be NULL) receives how many draws within_range redrew.
 * MNK_ERANGE when fewer than 1 in 1000 draws fall inside the ranges. */
MNK_API int mnk_sample_sizes(const mnk_model *model, const mnk_sample_options *opts, double *sizes,
                             size_t capacity, size_t *needed, size_t *rejected);

#ifdef __cplusplus
}
#endif

#endif
