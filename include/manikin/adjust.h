/*
 * manikin: measurement-driven body adjustment.
 *
 * An mnk_adjuster deforms bodies of the template's topology so that the tape reads the values
 * asked for: any subset of the tape's items onto targets (each within a tolerance, by default
 * 0.25 x the item's ISO 20685 limit, 0.25 kg for weight), the items not named kept where they
 * were (or left free), by the smallest smooth change in a space of low-frequency
 * Laplace-Beltrami eigenfunctions of the template (left/right symmetric by default), found by
 * Gauss-Newton on the tape's derivatives. docs/adjustment.md describes the method and what was
 * measured.
 *
 * A request that cannot be met (targets that conflict, or lie beyond how far the space may bend
 * a body) is not a call error: the adjustment reports, per item, the target, the value before
 * and after, and why it was missed, and mnk_adjustment_mesh refuses to hand out the body
 * (MNK_ERANGE) unless the request allowed a partial result.
 *
 * Thread-safety: an mnk_adjuster is immutable once made; any number of threads may adjust with
 * one at once. It keeps its tape alive (the mnk_tape and mnk_template may be freed first). An
 * mnk_adjustment is immutable.
 */
#ifndef MANIKIN_ADJUST_H
#define MANIKIN_ADJUST_H

#include "manikin/common.h"
#include "manikin/measure.h"
#include "manikin/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mnk_adjuster mnk_adjuster;
typedef struct mnk_adjustment mnk_adjustment;

#define MNK_ADJUSTER_OPTIONS_VERSION 1
typedef struct mnk_adjuster_options {
  uint32_t version;   /* MNK_ADJUSTER_OPTIONS_VERSION */
  int eigenfunctions; /* Laplace-Beltrami eigenfunctions spanning the space, 4..600; default 120 */
  int symmetric;      /* 1: left/right symmetric changes only (default); 0: any */
  int energy_order;   /* 1: membrane (Dirichlet) energy (default), 2: thin plate (bi-Laplacian) */
  double max_energy;  /* largest energy of a change, > 0 (docs/adjustment.md); default 1e5 */
} mnk_adjuster_options;
#define MNK_ADJUSTER_OPTIONS_INIT { MNK_ADJUSTER_OPTIONS_VERSION, 120, 1, 1, 1.0e5 }
MNK_API int mnk_adjuster_options_init(mnk_adjuster_options *opts, uint32_t version);

/* An adjuster for bodies of tmpl's topology, measured by `tape` (made from the same template).
 * Computes the eigenfunctions and the tape's derivatives at the template: about a second.
 * opts may be NULL. MNK_ERANGE for knobs out of their range, MNK_ENOCONV when the eigensolver
 * does not converge. */
MNK_API int mnk_adjuster_new(mnk_adjuster **out, const mnk_template *tmpl, const mnk_tape *tape,
                             const mnk_adjuster_options *opts);
MNK_API void mnk_adjuster_free(mnk_adjuster *adjuster);

/* What an item does during an adjustment. Values are pinned. */
typedef enum mnk_adjust_mode {
  MNK_ADJUST_KEEP = 0,  /* stays at its value on the input body, within its tolerance (default:
                           its ISO limit, keep_tolerance_fraction) */
  MNK_ADJUST_FREE = 1,  /* may change */
  MNK_ADJUST_TARGET = 2 /* onto `value` */
} mnk_adjust_mode;

/* One named item of a request. */
typedef struct mnk_adjust_item {
  const char *id;   /* a tape item id ("waist_circumference"), each at most once per request */
  int mode;         /* mnk_adjust_mode */
  double value;     /* MNK_ADJUST_TARGET: the value, in the item's unit (mm, kg) */
  double weight;    /* MNK_ADJUST_TARGET: 0 = must be reached; > 0 = a soft pull whose residual
                       r costs (weight r / tolerance)^2 against the energy of the change */
  double tolerance; /* in the item's unit; 0 = tolerance_fraction x the item's ISO limit */
} mnk_adjust_item;

#define MNK_ADJUST_REQUEST_VERSION 1
typedef struct mnk_adjust_request {
  uint32_t version;             /* MNK_ADJUST_REQUEST_VERSION */
  const mnk_adjust_item *items; /* item_count items; may be NULL when item_count is 0 */
  size_t item_count;
  int unnamed;                  /* MNK_ADJUST_KEEP (default) or MNK_ADJUST_FREE for the rest */
  double tolerance_fraction;    /* of each item's ISO limit (1 kg for weight); 0.01..2, default 0.25 */
  int max_iterations;           /* Gauss-Newton steps, 1..50; default 10 */
  int check_intersections;      /* 1 (default): refuse a change that makes the body cross itself */
  int allow_partial;            /* 1: mnk_adjustment_mesh hands out an unreached result too */
  double keep_tolerance_fraction; /* kept items count as unchanged within this fraction of their
                                     ISO limit; 0.01..2, default 1 */
} mnk_adjust_request;
#define MNK_ADJUST_REQUEST_INIT { MNK_ADJUST_REQUEST_VERSION, NULL, 0, MNK_ADJUST_KEEP, 0.25, 10, 1, 0, 1.0 }
MNK_API int mnk_adjust_request_init(mnk_adjust_request *req, uint32_t version);

/* Adjusts `body` (template topology, mm, body frame). Errors: MNK_ETOPOLOGY for a body of
 * another vertex count, MNK_ENOTFOUND for an unknown item, MNK_EINVAL for a repeated item, a
 * non-finite target, weight or tolerance, a mode out of range, a target for gender or age, a
 * knob out of its range or non-finite coordinates, MNK_EMESH when the tape cannot take a kept
 * or targeted item on the input body. Every message names the item. An unreachable request
 * succeeds: read mnk_adjustment_reached and the report. */
MNK_API int mnk_adjust_mesh(mnk_adjustment **out, const mnk_adjuster *adjuster, const mnk_mesh *body,
                            const mnk_adjust_request *req);
MNK_API void mnk_adjustment_free(mnk_adjustment *adjustment);

/* 1 when every target of weight 0 and every kept item is within its tolerance and the body does
 * not cross itself where the input did not; 0 otherwise (and for NULL). */
MNK_API int mnk_adjustment_reached(const mnk_adjustment *adjustment);

/* The adjusted body (caller frees it). MNK_ERANGE when the adjustment was not reached and the
 * request did not allow a partial result (the message lists the problems). */
MNK_API int mnk_adjustment_mesh(mnk_mesh **out, const mnk_adjustment *adjustment);

#define MNK_ADJUST_SUMMARY_VERSION 1
typedef struct mnk_adjust_summary {
  uint32_t version;             /* set by the caller: MNK_ADJUST_SUMMARY_VERSION */
  int reached;
  int iterations;               /* Gauss-Newton steps taken */
  double energy;                /* of the change (max_energy bounds it) */
  int energy_bounded;           /* 1 when the change hit max_energy */
  double max_displacement_mm;   /* largest vertex move */
  double rms_displacement_mm;
  int intersections_introduced; /* pairs of triangles that cross after but not before */
  size_t problem_count;         /* lines of mnk_adjustment_problem */
} mnk_adjust_summary;
#define MNK_ADJUST_SUMMARY_INIT { MNK_ADJUST_SUMMARY_VERSION, 0, 0, 0.0, 0, 0.0, 0.0, 0, 0 }
MNK_API int mnk_adjust_summary_init(mnk_adjust_summary *summary, uint32_t version);
MNK_API int mnk_adjustment_summary(const mnk_adjustment *adjustment, mnk_adjust_summary *out);

/* Problem `index` in words ("waist_circumference: asked for 900 mm, got 871.3 ..."); borrowed
 * from the adjustment; NULL past the count. */
MNK_API const char *mnk_adjustment_problem(const mnk_adjustment *adjustment, size_t index);

/* The report: one entry per tape item, in the tape's order. */
MNK_API size_t mnk_adjustment_item_count(const mnk_adjustment *adjustment);

#define MNK_ADJUST_ITEM_REPORT_VERSION 1
typedef struct mnk_adjust_item_report {
  uint32_t version;  /* set by the caller: MNK_ADJUST_ITEM_REPORT_VERSION */
  const char *id;    /* borrowed from the adjustment */
  int mode;          /* mnk_adjust_mode (gender and age: MNK_ADJUST_FREE) */
  double target;     /* TARGET: asked for; KEEP: the value before; FREE: NaN */
  double before;     /* on the input body; NaN when the tape could not take it */
  double after;      /* on the result; NaN when the tape could not take it */
  double tolerance;  /* TARGET / KEEP; 0 for FREE */
  double weight;     /* TARGET: 0 for a hard target, else its weight */
  int reached;       /* 1 when |after - target| <= tolerance, or the item is free or soft */
  const char *note;  /* "" or why it was missed and which items it moves with; borrowed */
} mnk_adjust_item_report;
#define MNK_ADJUST_ITEM_REPORT_INIT { MNK_ADJUST_ITEM_REPORT_VERSION, NULL, 0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, NULL }
MNK_API int mnk_adjust_item_report_init(mnk_adjust_item_report *report, uint32_t version);
MNK_API int mnk_adjustment_item(const mnk_adjustment *adjustment, size_t index, mnk_adjust_item_report *out);

#ifdef __cplusplus
}
#endif

#endif
