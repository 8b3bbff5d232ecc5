/*
 * manikin: learned shape models, stored in model files (docs/model-format.md).
 *
 * A model file is a versioned, checksummed container of named sections (the template mesh, its
 * landmarks and measurement definitions, and per gender the sample data and maps the synthesis
 * needs). Opening one validates its structure and, by default, every section checksum; damaged
 * files are refused with MNK_ECORRUPT, files that are no model at all with MNK_EFORMAT, files
 * of a newer major format version with MNK_EVERSION. Every message says what and where.
 *
 * Thread-safety: an mnk_model is immutable once opened. Any number of threads may use one
 * model at once, including with MNK_MODEL_VERIFY_ON_ACCESS (the first-access checks are
 * synchronized). mnk_model_free needs the model to be unused by every thread; an mnk_synth made
 * from the model keeps what it needs, so the model may be freed before it.
 */
#ifndef MANIKIN_MODEL_H
#define MANIKIN_MODEL_H

#include "manikin/common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mnk_model mnk_model;

typedef enum mnk_model_verify_mode {
  MNK_MODEL_VERIFY_ON_OPEN = 0,   /* hash every section before mnk_model_open returns (default) */
  MNK_MODEL_VERIFY_ON_ACCESS = 1  /* hash each section when it is first used; damage in a section
                                     shows as MNK_ECORRUPT from the call that first needs it */
} mnk_model_verify_mode;

typedef enum mnk_model_load_mode {
  MNK_MODEL_LOAD_AUTO = 0,  /* verifying on open: read the file into memory (every byte is hashed
                               anyway, and reading is the cheaper way to touch them all); verifying
                               on access: memory-map it, or read it if mapping fails (default) */
  MNK_MODEL_LOAD_MMAP = 1,  /* memory-map only; MNK_EIO when the platform or file does not allow it.
                               Do not truncate or rewrite a mapped file in place while it is open */
  MNK_MODEL_LOAD_READ = 2   /* read the whole file into memory */
} mnk_model_load_mode;

#define MNK_MODEL_OPTIONS_VERSION 1
typedef struct mnk_model_options {
  uint32_t version; /* MNK_MODEL_OPTIONS_VERSION */
  int verify;       /* mnk_model_verify_mode; default MNK_MODEL_VERIFY_ON_OPEN */
  int load;         /* mnk_model_load_mode; default MNK_MODEL_LOAD_AUTO */
} mnk_model_options;
#define MNK_MODEL_OPTIONS_INIT { MNK_MODEL_OPTIONS_VERSION, MNK_MODEL_VERIFY_ON_OPEN, MNK_MODEL_LOAD_AUTO }
MNK_API int mnk_model_options_init(mnk_model_options *opts, uint32_t version);

/* Open a model file (UTF-8 path). opts may be NULL. Errors: MNK_EIO (cannot read), MNK_EFORMAT
 * (not a model file), MNK_EVERSION (newer major format version or an unknown required feature;
 * the message names both versions), MNK_ECORRUPT (truncated, inconsistent or a checksum
 * mismatch; the message names the section and the expected and found values), MNK_EPARSE
 * (the provenance section is malformed). The small provenance section is verified and parsed
 * at open in either verification mode. */
MNK_API int mnk_model_open(mnk_model **out, const char *path, const mnk_model_options *opts);

MNK_API void mnk_model_free(mnk_model *model);

/* The file's format version. major or minor may be NULL. A reader accepts every minor version
 * of its major version: minor versions only add what older readers may skip. */
MNK_API int mnk_model_format_version(const mnk_model *model, uint32_t *major, uint32_t *minor);

/* This library's format version, which mnk_model_open accepts up to any minor version. */
MNK_API void mnk_model_format_supported(uint32_t *major, uint32_t *minor);

/* Verify every section not verified yet (useful with MNK_MODEL_VERIFY_ON_ACCESS);
 * MNK_ECORRUPT names the first damaged section. */
MNK_API int mnk_model_verify(const mnk_model *model);

/* Sections, in file order; 0 for a NULL model. */
MNK_API size_t mnk_model_section_count(const mnk_model *model);

/* The name of section `index` as a NUL-terminated string; capacity and *needed count bytes
 * including the NUL. MNK_EINVAL when index is not below the count. */
MNK_API int mnk_model_section_name(const mnk_model *model, size_t index, char *buffer, size_t capacity,
                                   size_t *needed);

#define MNK_MODEL_SECTION_INFO_VERSION 1
typedef struct mnk_model_section_info {
  uint32_t version;   /* set by the caller: MNK_MODEL_SECTION_INFO_VERSION */
  uint32_t type;      /* element type code of docs/model-format.md (10 = float32, 11 = float64,
                         6 = int32, 9 = float16, 14 = row-quantized int16, 12 = text, ...) */
  uint32_t rank;      /* 0..4 */
  uint32_t flags;
  uint64_t dims[4];   /* shape; entries past rank are 0 */
  uint64_t offset;    /* byte offset in the file, a multiple of 64 */
  uint64_t size;      /* payload bytes */
} mnk_model_section_info;
#define MNK_MODEL_SECTION_INFO_INIT { MNK_MODEL_SECTION_INFO_VERSION, 0, 0, 0, { 0, 0, 0, 0 }, 0, 0 }
MNK_API int mnk_model_section_info_init(mnk_model_section_info *info, uint32_t version);

/* A short static name of a section type code ("f32", "i32", "q16", "text", ...; "unknown" for a
 * code this library does not know); never NULL. */
MNK_API const char *mnk_model_type_name(uint32_t type);

/* Describe section `index` (info->version must be set). */
MNK_API int mnk_model_section_describe(const mnk_model *model, size_t index, mnk_model_section_info *info);

/* Provenance: the key-value pairs of the model's "provenance" section (input hashes, build
 * options, versions), keys in ascending byte order; count 0 when the model has none. */
MNK_API size_t mnk_model_provenance_count(const mnk_model *model);

/* Key number `index` (NUL-terminated, capacity and *needed in bytes including the NUL). */
MNK_API int mnk_model_provenance_key(const mnk_model *model, size_t index, char *buffer, size_t capacity,
                                     size_t *needed);

/* The value of `key`; MNK_ENOTFOUND when the model's provenance has no such key. */
MNK_API int mnk_model_provenance_value(const mnk_model *model, const char *key, char *buffer, size_t capacity,
                                       size_t *needed);

/* ---- The shape model ------------------------------------------------------------------------
 * A model file may hold a learned shape model (section "model.size_items" and the per-gender
 * sections of docs/model-format.md); mnk_model_open then loads and checks it (reading every
 * section it uses, so with MNK_MODEL_VERIFY_ON_ACCESS those are verified at open as well), and
 * the queries below describe it. A shape model is what mnk_synth (manikin/synth.h) makes bodies from. */

/* Gender of a body: the model holds one sub-model per gender. Values are pinned. */
typedef enum mnk_gender {
  MNK_GENDER_FEMALE = 0,
  MNK_GENDER_MALE = 1
} mnk_gender;

/* 1 when the model file holds a shape model, 0 when it does not or model is NULL. */
MNK_API int mnk_model_has_shape(const mnk_model *model);

/* Size items: the body sizes a request may give ("age" first, then the measured items such as
 * "stature" or "hip_circumference"); 0 for a NULL model or one without a shape model. */
MNK_API size_t mnk_model_item_count(const mnk_model *model);

/* The id of size item `index` (NUL-terminated; capacity and *needed in bytes including the NUL).
 * MNK_EINVAL when the model has no shape model or index is not below the count. */
MNK_API int mnk_model_item_id(const mnk_model *model, size_t index, char *buffer, size_t capacity,
                              size_t *needed);

#define MNK_MODEL_ITEM_INFO_VERSION 1
typedef struct mnk_model_item_info {
  uint32_t version;     /* set by the caller: MNK_MODEL_ITEM_INFO_VERSION */
  const char *id;       /* "hip_circumference"; strings are borrowed from the model */
  const char *name;     /* "hip circumference, maximum" */
  const char *unit;     /* "mm", "kg" or "years" */
  double iso_limit_mm;  /* ISO 20685 maximum allowable error; 0 when the item has none */
} mnk_model_item_info;
#define MNK_MODEL_ITEM_INFO_INIT { MNK_MODEL_ITEM_INFO_VERSION, NULL, NULL, NULL, 0.0 }
MNK_API int mnk_model_item_info_init(mnk_model_item_info *info, uint32_t version);

/* Describe size item `index` (info->version must be set). */
MNK_API int mnk_model_item_describe(const mnk_model *model, size_t index, mnk_model_item_info *info);

/* The accepted range of size item `id` for `gender` (an mnk_gender), in the item's unit: the
 * gender's train people's survey values and the tape's values on the model's sample bodies
 * together; the values a request may give without extrapolation. min or max may be NULL.
 * MNK_ENOTFOUND for an unknown id, MNK_EINVAL for an invalid gender or a model without a shape. */
MNK_API int mnk_model_item_range(const mnk_model *model, int gender, const char *id, double *min, double *max);

/* The number of sample bodies the model learned `gender` from. */
MNK_API int mnk_model_sample_count(const mnk_model *model, int gender, size_t *out);

/* ---- Building a shape model ----------------------------------------------------------------- */

#define MNK_MODEL_BUILD_OPTIONS_VERSION 1
typedef struct mnk_model_build_options {
  uint32_t version;                /* MNK_MODEL_BUILD_OPTIONS_VERSION */
  uint32_t spectrum_k;             /* MDS descriptor length, >= 2; default 30 */
  uint32_t neighbors;              /* samples per local space, >= 4; default 12 */
  uint32_t dimension;              /* manifold dimension, 1..neighbors-2; 0 (default) estimates it */
  uint32_t max_samples_per_gender; /* use at most this many train bodies per gender, spread evenly
                                      over the subject ids; 0 = all; default 1500 */
  uint32_t threads;                /* worker threads, 1..64; default 2. The model does not depend on it */
  mnk_progress_cb progress;        /* optional; called on the calling thread with the stage name
                                      ("spectra", "manifold female", ...); non-zero return stops */
  void *payload;                   /* passed to progress */
} mnk_model_build_options;
#define MNK_MODEL_BUILD_OPTIONS_INIT { MNK_MODEL_BUILD_OPTIONS_VERSION, 30, 12, 0, 1500, 2, NULL, NULL }
MNK_API int mnk_model_build_options_init(mnk_model_build_options *opts, uint32_t version);

/* Builds a shape model from the train split of a population file (mnk_population_build) and the
 * template under `shared_dir` (the folder holding data/makehuman-hm08), and writes it to
 * `output_path` (written to a temporary file and renamed, so readers never see a partial file).
 * The defaults are the settings of the built-in model (scripts/build-default-model.sh); the
 * provenance records them and a fingerprint of the data under shared_dir.
 * opts may be NULL. With threads = 1 the same inputs and options give the same file; with more
 * threads the order of the eigensolves may change the last digits of some values. Errors: MNK_EIO/MNK_EPARSE/MNK_ECORRUPT for unreadable inputs, MNK_ETOPOLOGY
 * when the population does not match the template, MNK_EINVAL for an option out of its range or a
 * gender with too few train bodies, MNK_ECANCELLED when the progress callback stopped it. */
MNK_API int mnk_model_build(const char *population_path, const char *shared_dir, const char *output_path,
                            const mnk_model_build_options *opts);

#ifdef __cplusplus
}
#endif

#endif
