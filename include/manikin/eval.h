/*
 * manikin: the accuracy evaluation on the ANSUR II test split (issue 9, item 3).
 *
 * For every test person and scenario, each method is given the person's gender and some of
 * their items and produces a body; each item the body has is compared with the person's
 * real ANSUR II value: as fidelity for the items it was given, as prediction for the others.
 * Scenarios: (a) all 27 items with an ANSUR II value; (b) gender, stature, weight; (c) gender,
 * age, stature, weight, chest, waist, hip circumference; (d) gender + 5 items drawn per
 * person from the seed. Methods: the baselines, fitted on the train split only: "ols"
 * (ordinary least squares from the given items to each other item, per gender) and
 * "pca<rank>" (PCA of the population file's train bodies + ridge regression from the given
 * items to the coefficients; the body is measured with the tape).
 *
 * Outputs in out_dir: eval_metrics.csv (one row per scenario x method x item x kind),
 * eval_latency.csv and eval_summary.md.
 *
 * Threading: no global state; the evaluation runs on the calling thread.
 */
#ifndef MANIKIN_EVAL_H
#define MANIKIN_EVAL_H

#include "manikin/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Scenario bits of mnk_eval_options.scenarios. */
#define MNK_EVAL_SCENARIO_A 0x1u
#define MNK_EVAL_SCENARIO_B 0x2u
#define MNK_EVAL_SCENARIO_C 0x4u
#define MNK_EVAL_SCENARIO_D 0x8u
#define MNK_EVAL_SCENARIOS_ALL 0xFu

#define MNK_EVAL_GENDERS_BOTH   0
#define MNK_EVAL_GENDERS_FEMALE 1
#define MNK_EVAL_GENDERS_MALE   2

/* Version 2 appended model_path and synth_ablations (the synthesizer as a further method);
 * a version-1 struct is still accepted and evaluates the baselines only. */
#define MNK_EVAL_OPTIONS_VERSION 2
typedef struct mnk_eval_options {
  uint32_t version;              /* MNK_EVAL_OPTIONS_VERSION */
  const char *ansur_dir;         /* required: the two ANSUR II CSVs and split.csv */
  const char *shared_dir;        /* the folder holding data/makehuman-hm08 (template for the tape);
                                    NULL: ansur_dir/../.. (the shared/data/ansur2 layout) */
  const char *population_path;   /* a population file (.mnkp, may be unfinished); NULL: no PCA baseline */
  const char *out_dir;           /* required: where the CSV and Markdown files go (created if missing) */
  uint32_t subjects;             /* test people, spread evenly over the split; 0 = all */
  int genders;                   /* MNK_EVAL_GENDERS_*: which test people; default both */
  uint64_t seed;                 /* scenario (d)'s draws; default 1 */
  uint32_t scenarios;            /* MNK_EVAL_SCENARIO_* bits; default MNK_EVAL_SCENARIOS_ALL */
  uint32_t pca_rank;             /* PCA components, >= 1; default 40 (clamped to bodies - 1) */
  uint32_t pca_max_bodies;       /* train bodies the PCA uses at most; 0 = all; default 2000 */
  mnk_progress_cb progress;      /* optional; stage "eval", after each person of each scenario;
                                    non-zero return stops with MNK_ECANCELLED */
  void *payload;                 /* passed to progress */
  /* Version 2: */
  const char *model_path;        /* a shape model file (manikin build): evaluates the synthesis
                                    ("manikin"); NULL: baselines only */
  int synth_ablations;           /* non-zero: also "manikin-local" (the thesis' local-average
                                    completion), "manikin-raw" (no refinement) and "linear-blend"
                                    (vertex blend of the same samples, for latency) */
} mnk_eval_options;
#define MNK_EVAL_OPTIONS_INIT { MNK_EVAL_OPTIONS_VERSION, NULL, NULL, NULL, NULL, 0, MNK_EVAL_GENDERS_BOTH, 1, MNK_EVAL_SCENARIOS_ALL, 40, 2000, NULL, NULL, NULL, 0 }
MNK_API int mnk_eval_options_init(mnk_eval_options *opts, uint32_t version);

typedef struct mnk_eval_summary {
  uint32_t subjects;   /* test people evaluated */
  uint32_t methods;    /* methods evaluated */
  uint64_t rows;       /* rows of eval_metrics.csv */
  double seconds;      /* wall time, training included */
} mnk_eval_summary;

/* Runs the evaluation and writes its files. `out` may be NULL. MNK_EINVAL for missing paths,
 * no scenario bit or bad PCA settings; MNK_EIO/MNK_EPARSE/MNK_ENOTFOUND/MNK_ECORRUPT for
 * unreadable data; MNK_ECANCELLED when the progress callback stopped it. */
MNK_API int mnk_eval_run(mnk_eval_summary *out, const mnk_eval_options *options);

#ifdef __cplusplus
}
#endif

#endif
