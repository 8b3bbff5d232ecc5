/*
 * manikin: fitting the template to a body scan of any topology (Baek 2014, ch. 3), so that
 * every scan becomes a body in template topology (docs/scan-fitting.md).
 *
 * A scan is an mnk_mesh read from PLY, OBJ, STL or OFF: a triangle mesh of any topology or
 * points only, in millimetres or metres (detected, or forced by the options), standing, with
 * any heading about the vertical and up to 30 degrees off vertical, with noise and holes.
 * Optional landmarks (template landmark index + position on the scan, in the scan's units)
 * fix the initial alignment; without them it is found automatically.
 *
 * Thread-safety: an mnk_scan_fitter is immutable once made; any number of threads may fit
 * scans with one at once. Progress callbacks run on the fitting thread.
 */
#ifndef MANIKIN_SCAN_H
#define MANIKIN_SCAN_H

#include "manikin/common.h"
#include "manikin/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mnk_scan_fitter mnk_scan_fitter;
typedef struct mnk_scan_fit mnk_scan_fit;

/* Units of a scan. Values are pinned. */
#define MNK_SCAN_UNITS_AUTO 0 /* detected from the scan's height: 0.3..3 is m, 300..3000 mm */
#define MNK_SCAN_UNITS_MM   1
#define MNK_SCAN_UNITS_M    2

#define MNK_SCAN_FITTER_OPTIONS_VERSION 1
typedef struct mnk_scan_fitter_options {
  uint32_t version;           /* MNK_SCAN_FITTER_OPTIONS_VERSION */
  int units;                  /* MNK_SCAN_UNITS_*; default AUTO */
  int shape_prior;            /* 1: fit the MakeHuman shape space first (default), 0: the template alone */
  uint32_t prior_components;  /* principal components of the shape space; default 120, >= 1 */
  int rough_registration;     /* 1: embedded deformation graph stage (needs the tetgen program); default 0 */
  const char *tetgen_program; /* NULL: "tetgen" on PATH */
  double max_median_mm;       /* the fit fails when the median vertex-to-scan distance exceeds this; default 6 */
  double max_unsupported;     /* ... or when this share of the template has no scan support; default 0.35 */
  uint32_t threads;           /* threads that load the MakeHuman targets; default 2, >= 1 */
  mnk_progress_cb progress;   /* stages "align", "prior", "rough", "fine"; may be NULL */
  void *payload;              /* passed to progress */
} mnk_scan_fitter_options;
#define MNK_SCAN_FITTER_OPTIONS_INIT \
  { MNK_SCAN_FITTER_OPTIONS_VERSION, MNK_SCAN_UNITS_AUTO, 1, 120, 0, NULL, 6.0, 0.35, 2, NULL, NULL }
MNK_API int mnk_scan_fitter_options_init(mnk_scan_fitter_options *opts, uint32_t version);

/* A fitter: loads the template and, with the shape prior, the MakeHuman targets from
 * shared_dir (the folder holding data/makehuman-hm08) and builds the shape space (a few
 * seconds, once). opts may be NULL. The progress callback of opts is used by every fit. */
MNK_API int mnk_scan_fitter_new(mnk_scan_fitter **out, const char *shared_dir, const mnk_scan_fitter_options *opts);
MNK_API void mnk_scan_fitter_free(mnk_scan_fitter *fitter);

/* A landmark on the scan: the template landmark (index as in mnk_template_landmark) and its
 * position in the scan's frame and units. */
typedef struct mnk_scan_landmark {
  size_t landmark;
  double position[3];
} mnk_scan_landmark;

/* Reads a landmark CSV (rows "name,x,y,z" with the template's landmark names, '#' comments,
 * optional header "name,x,y,z") into a caller buffer (capacity and *needed count landmarks).
 * MNK_EIO, MNK_EPARSE with the line, MNK_ENOTFOUND naming a name the template does not have. */
MNK_API int mnk_scan_landmarks_read(const mnk_scan_fitter *fitter, const char *path, mnk_scan_landmark *buffer,
                                    size_t capacity, size_t *needed);

/* Fits the template to `scan`. landmarks: n_landmarks entries (0, or at least 3), may be NULL
 * when n_landmarks is 0. On MNK_OK *out is a fit the caller frees with mnk_scan_fit_free.
 * A scan that does not fit a standing human or is too incomplete gives MNK_ENOCONV with the
 * reason in mnk_error_last(), and still hands back *out (its summary says why, ok = 0), so
 * that a report can be written; MNK_ERANGE for units that are neither mm nor m, MNK_EINVAL
 * for too few points, MNK_ECANCELLED when the progress callback asked to stop. */
MNK_API int mnk_scan_fitter_fit(const mnk_scan_fitter *fitter, const mnk_mesh *scan,
                                const mnk_scan_landmark *landmarks, size_t n_landmarks, mnk_scan_fit **out);
MNK_API void mnk_scan_fit_free(mnk_scan_fit *fit);

/* Frames of the fitted body. Values are pinned. */
#define MNK_SCAN_FRAME_BODY 0 /* manikin's body frame: mm, Y up, floor y = 0, facing +Z */
#define MNK_SCAN_FRAME_SCAN 1 /* the scan's own axes and origin, in mm */

/* The fitted body in template topology (caller frees it). */
MNK_API int mnk_scan_fit_body(const mnk_scan_fit *fit, int frame, mnk_mesh **out);

#define MNK_SCAN_FIT_SUMMARY_VERSION 1
typedef struct mnk_scan_fit_summary {
  uint32_t version;            /* MNK_SCAN_FIT_SUMMARY_VERSION */
  int ok;                      /* 1 when the fit met its limits */
  int units;                   /* MNK_SCAN_UNITS_MM or _M: the scan's units */
  int units_detected;          /* 1 when detected, 0 when forced by the options */
  double mean_distance_mm;     /* vertex to nearest scan point, over supported vertices */
  double median_distance_mm;
  double p95_distance_mm;
  double unsupported_share;    /* share of template vertices without scan support (holes) */
  double alignment_distance_mm;/* trimmed mean scan-to-template distance after the initial alignment */
  double scan_to_body[16];     /* row-major 4x4 rigid motion: scan frame (mm) -> body frame */
  double seconds;              /* wall time of the fit */
  char failure[240];           /* why ok = 0; empty otherwise */
} mnk_scan_fit_summary;
MNK_API int mnk_scan_fit_summary_init(mnk_scan_fit_summary *summary, uint32_t version);
MNK_API int mnk_scan_fit_get_summary(const mnk_scan_fit *fit, mnk_scan_fit_summary *summary);

/* Per template vertex: the distance to the nearest scan point (mm) and whether the vertex was
 * supported by the scan (1) or filled by the regularizer (0). Caller buffers of #V elements. */
MNK_API int mnk_scan_fit_distances(const mnk_scan_fit *fit, double *buffer, size_t capacity, size_t *needed);
MNK_API int mnk_scan_fit_support(const mnk_scan_fit *fit, uint8_t *buffer, size_t capacity, size_t *needed);

#ifdef __cplusplus
}
#endif

#endif
