/*
 * manikin: the template body, its landmarks, and the virtual tape measure.
 *
 * The template is MakeHuman hm08's body (13,380 vertices, 26,756 triangles) in manikin's body
 * frame: millimetres, Y up, floor y = 0 at the lowest vertex, facing +Z, +X the body's left.
 * A tape measures the 29 items of the anthropometry table (ids such as "hip_circumference"), or
 * with MNK_TAPE_TABLE_PROTOCOL every one of the 93 measured ANSUR II columns (id = the column
 * name, e.g. "buttockcircumference", each in its protocol posture; the thesis ids are aliases)
 * plus the thesis' tape-only items, on any body with the template's topology, given as an
 * mnk_mesh. docs/measurements.md describes every item.
 *
 * Thread-safety: an mnk_template and an mnk_tape are immutable once made; any number of threads
 * may use one at once. A tape does not refer to its template after mnk_tape_new: either may be
 * freed first.
 */
#ifndef MANIKIN_MEASURE_H
#define MANIKIN_MEASURE_H

#include "manikin/common.h"
#include "manikin/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mnk_template mnk_template;
typedef struct mnk_tape mnk_tape;

/* Loads the template from shared_dir (the folder holding data/makehuman-hm08): base.obj, group
 * body, and hm08.mirror; the landmark table is built into the library. MNK_EIO / MNK_EPARSE for
 * missing or malformed files, MNK_EMESH when the body is not closed and manifold. */
MNK_API int mnk_template_load(mnk_template **out, const char *shared_dir);
MNK_API void mnk_template_free(mnk_template *tmpl);

typedef enum mnk_up_axis {
  MNK_UP_Y = 0, /* the body frame */
  MNK_UP_Z = 1  /* rotated +90 degrees about X: (x, y, z) -> (x, -z, y); faces -Y */
} mnk_up_axis;

/* A copy of the template mesh (caller frees it) in the chosen up-axis convention. */
MNK_API int mnk_template_mesh(mnk_mesh **out, const mnk_template *tmpl, int up_axis);

/* Landmarks: the surface landmarks of the table (face + barycentric coordinates) and the joint
 * points (virtual, face = -1). */
MNK_API size_t mnk_template_landmark_count(const mnk_template *tmpl);

typedef struct mnk_landmark_info {
  const char *id;      /* e.g. "acromion_l"; borrowed, lives as long as the template */
  const char *rule;    /* how it was placed; borrowed */
  int32_t face;        /* triangle of the template, or -1 for a virtual (joint) point */
  double bary[3];      /* barycentric coordinates on that face (0 for a virtual point) */
  double position[3];  /* on the template, mm */
} mnk_landmark_info;

MNK_API int mnk_template_landmark(const mnk_template *tmpl, size_t index, mnk_landmark_info *out);

/* The item tables a tape can take. */
#define MNK_TAPE_TABLE_THESIS   0 /* the 29 items of the anthropometry table (the model's items) */
#define MNK_TAPE_TABLE_PROTOCOL 1 /* the 93 ANSUR II columns in their postures + the tape-only items;
                                     reads the rig (data/makehuman-rig) from the template's shared_dir */

#define MNK_TAPE_OPTIONS_VERSION 2
typedef struct mnk_tape_options {
  uint32_t version;        /* MNK_TAPE_OPTIONS_VERSION */
  double density_kg_per_l; /* weight = volume x density; > 0; default 1.0 */
  /* version >= 2: */
  uint32_t table;          /* MNK_TAPE_TABLE_*; default MNK_TAPE_TABLE_THESIS */
} mnk_tape_options;
#define MNK_TAPE_OPTIONS_INIT { MNK_TAPE_OPTIONS_VERSION, 1.0, MNK_TAPE_TABLE_THESIS }
MNK_API int mnk_tape_options_init(mnk_tape_options *opts, uint32_t version);

/* A tape for bodies with the template's topology. opts may be NULL. */
MNK_API int mnk_tape_new(mnk_tape **out, const mnk_template *tmpl, const mnk_tape_options *opts);
MNK_API void mnk_tape_free(mnk_tape *tape);

/* The items: count, and item `index` described. */
MNK_API size_t mnk_tape_item_count(const mnk_tape *tape);

typedef struct mnk_item_info {
  const char *id;           /* "hip_circumference"; strings are borrowed from the tape */
  const char *name;         /* "hip circumference, maximum" */
  const char *unit;         /* "mm", "kg", "years" or "-" */
  const char *ansur_column; /* ANSUR II column or derivation; "" when ANSUR II has none */
  const char *iso_class;    /* ISO 20685 class ("large girth"), "-" when none */
  double iso_limit_mm;      /* its maximum allowable error; 0 when none */
  const char *how;          /* one line: how the tape takes it */
} mnk_item_info;

MNK_API int mnk_tape_item_info(const mnk_tape *tape, size_t index, mnk_item_info *out);

/* How ANSUR II takes item `index` (docs/measurements.md). Strings are borrowed from the tape. */
#define MNK_ITEM_PROTOCOL_VERSION 1
typedef struct mnk_item_protocol {
  uint32_t version;         /* MNK_ITEM_PROTOCOL_VERSION, set by the caller */
  const char *posture;      /* "standing", "seated", "standing_elbow_flexed", ...; "" = the body as given */
  const char *instrument;   /* "anthropometer", "tape", "caliper", "wall chart", "scale"; "" = none */
  const char *aliases;      /* other ids of the same item, space-separated ("hip_circumference"); "" = none */
  const char *grade;        /* evidence of the protocol description: "P", "P1", "S", "N", "-"; "" = not ANSUR II */
  double ansur_scale;       /* ANSUR II column x ansur_scale = the item in its unit (weightkg: 0.1) */
} mnk_item_protocol;
#define MNK_ITEM_PROTOCOL_INIT { MNK_ITEM_PROTOCOL_VERSION, NULL, NULL, NULL, NULL, 1.0 }

MNK_API int mnk_tape_item_protocol(const mnk_tape *tape, size_t index, mnk_item_protocol *out);

/* Index of item `id` (or of the item that has `id` as an alias); MNK_ENOTFOUND when there is none. */
MNK_API int mnk_tape_find_item(const mnk_tape *tape, const char *id, size_t *out_index);

/* Per-item outcome of a measurement. Values are pinned. */
#define MNK_ITEM_OK                  0
#define MNK_ITEM_NOT_MEASURED        1 /* gender, age: model inputs, no value on a mesh */
#define MNK_ITEM_OPEN_MESH           2 /* volume or weight of a mesh with boundary edges */
#define MNK_ITEM_PLANE_MISSES        3 /* the slicing plane does not cut the body near the anchor */
#define MNK_ITEM_SEVERAL_LOOPS       4 /* two or more slice loops are equally near the anchor */
#define MNK_ITEM_LOOP_OPEN           5 /* the slice or path runs into the mesh boundary */
#define MNK_ITEM_DEGENERATE_LANDMARK 6 /* a landmark on a zero-area face, or an undefined plane */
#define MNK_ITEM_PATH_NOT_FOUND      7 /* no surface path joins two waypoints */
#define MNK_ITEM_EMPTY_REGION        8 /* a breadth region holds no vertex */
#define MNK_ITEM_INVALID_BODY        9 /* wrong vertex count or non-finite coordinates */
#define MNK_ITEM_LOOP_OUTSIDE_REGION 10 /* a girth's loop leaves its region (e.g. arm merged with torso) */
#define MNK_ITEM_POSE_FAILED         11 /* the item's posture could not be posed on this body */

typedef struct mnk_item_value {
  double value;       /* in the item's unit; NaN unless status is MNK_ITEM_OK */
  int status;         /* MNK_ITEM_* */
  char message[200];  /* empty when OK, else what went wrong (UTF-8, NUL-terminated, truncated) */
} mnk_item_value;

/* A short static description of an MNK_ITEM_* status; never NULL. */
MNK_API const char *mnk_item_status_string(int status);

/* Measures `body` (template topology, body frame, mm). items: n_items item indices, or NULL for
 * every item (then n_items must be mnk_tape_item_count). out: n_items results. A body with the
 * wrong vertex count is not an error of the call: every result is MNK_ITEM_INVALID_BODY. */
MNK_API int mnk_tape_measure(const mnk_tape *tape, const mnk_mesh *body, const size_t *items, size_t n_items,
                             mnk_item_value *out);

/* Positions of the template's landmarks on `body` (same order as mnk_template_landmark):
 * 3 doubles each; capacity and *needed count doubles. MNK_ETOPOLOGY for a wrong vertex count. */
MNK_API int mnk_tape_landmark_positions(const mnk_tape *tape, const mnk_mesh *body, double *buffer,
                                        size_t capacity, size_t *needed);

#ifdef __cplusplus
}
#endif

#endif
