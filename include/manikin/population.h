/*
 * manikin: the population, one fitted body per ANSUR II subject.
 *
 * mnk_population_build fits the MakeHuman target space (../shared/data/makehuman-hm08) to the
 * ANSUR II measurements of each chosen subject (../shared/data/ansur2) and writes a
 * versioned, checksummed population file (.mnkp) that the model builder reads. A build can
 * be interrupted (or cancelled through the progress callback) and resumed: subjects already
 * in the file are skipped.
 *
 * Threading: the functions hold no global state; two builds must not write the same file.
 */
#ifndef MANIKIN_POPULATION_H
#define MANIKIN_POPULATION_H

#include "manikin/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Which ANSUR II subjects (split.csv) to build. */
#define MNK_SPLIT_ALL   0
#define MNK_SPLIT_TRAIN 1
#define MNK_SPLIT_TEST  2

#define MNK_POPULATION_OPTIONS_VERSION 2
typedef struct mnk_population_options {
  uint32_t version;              /* MNK_POPULATION_OPTIONS_VERSION */
  int split;                     /* MNK_SPLIT_*; default MNK_SPLIT_ALL */
  uint32_t limit;                /* at most this many subjects of the split, in file order; 0 = all */
  uint32_t threads;              /* fitting threads, 1..64; default 2 */
  int resume;                    /* non-zero (default): continue an existing file; 0: replace it */
  double density_kg_per_litre;   /* weight = volume x density; 0 = the calibrated per-gender defaults;
                                    else one density for everyone, in (0.5, 1.5) */
  mnk_progress_cb progress;      /* optional; called on the calling thread after each subject
                                    (stage "population"); non-zero return stops the build */
  void *payload;                 /* passed to progress */
  /* version >= 2: */
  int adjust;                    /* non-zero: after its fit, each body is adjusted onto every ANSUR II
                                    value of its person that the protocol tape takes (each item in
                                    its ANSUR II posture; docs/population.md); a body the change would
                                    make cross itself stays as fitted. Default 0. A file is resumed
                                    only by a build with the same setting. */
} mnk_population_options;
#define MNK_POPULATION_OPTIONS_INIT { MNK_POPULATION_OPTIONS_VERSION, MNK_SPLIT_ALL, 0, 2, 1, 0.0, NULL, NULL, 0 }
MNK_API int mnk_population_options_init(mnk_population_options *opts, uint32_t version);

/* The body density (kg per litre) the build uses for women (male = 0) or men (male != 0) when
 * the options give 0: calibrated on the ANSUR II train split (docs/population.md). */
MNK_API double mnk_population_default_density(int male);

typedef struct mnk_population_summary {
  uint64_t total;    /* subjects chosen */
  uint64_t skipped;  /* already in the file (resume) */
  uint64_t fitted;   /* fitted by this call; total - skipped - fitted subjects could not be
                        fitted and are listed in `output_path`.failed.csv (id, reason) */
  double seconds;    /* wall time of fitting and writing */
} mnk_population_summary;

/* Builds or resumes `output_path` from the data under `shared_dir` (the folder holding
 * data/ansur2 and data/makehuman-hm08). `out` may be NULL. MNK_ECANCELLED when the progress
 * callback stopped it (the file is then resumable); MNK_EIO/MNK_EPARSE/MNK_ENOTFOUND for
 * missing or malformed data; MNK_ECORRUPT when a file to resume is damaged. */
MNK_API int mnk_population_build(mnk_population_summary *out, const char *shared_dir, const char *output_path,
                                 const mnk_population_options *options);

/* Verifies a population file and writes its fit report: per item and split, the mean, 95th
 * percentile and maximum of |body - ANSUR II| beside the ISO 20685 limit, as CSV and/or
 * Markdown (either path may be NULL). An unfinished file is reported as such. */
MNK_API int mnk_population_report(const char *population_path, const char *csv_path, const char *markdown_path);

/* A population file from a folder of body scans (docs/scan-fitting.md): every scan listed in
 * people_csv (header `file,gender,age[,item...]`; gender female or male; items are tape ids in
 * mm / kg, empty when not measured) is fitted with the scan fitter (manikin/scan.h, its
 * default options, threads from `options`) and written in template topology; `manikin build`
 * then makes a model from it. Scans that cannot be read or fitted are left out and listed in
 * output_path + ".failed.csv". options: only threads, progress and payload are used (stage
 * "scans"); the file is always rebuilt. out may be NULL; its skipped count is 0. */
MNK_API int mnk_population_from_scans(mnk_population_summary *out, const char *shared_dir, const char *scans_dir,
                                      const char *people_csv, const char *output_path,
                                      const mnk_population_options *options);

#ifdef __cplusplus
}
#endif

#endif
