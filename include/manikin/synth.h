/*
 * manikin: bodies from body sizes (thesis ch. 8).
 *
 * An mnk_synth makes bodies from a shape model (an mnk_model that holds one: mnk_model_has_shape).
 * A request gives the gender and any subset of the model's size items (mnk_model_item_id: "age",
 * "stature", "hip_circumference", ...); the missing items are completed from the population,
 * the shape manifold gives the body, and an optional refinement moves the requested items onto
 * their values. The result, an mnk_body, holds the mesh (template topology, mm, Y up, floor at
 * y = 0, facing +Z), every item's requested, target and achieved value, and the landmarks.
 *
 * Thread-safety: an mnk_synth keeps working state and is used by one thread at a time; any
 * number of synthesizers, on any threads, may be made from one mnk_model. A synthesizer keeps
 * the model's shape model alive: the mnk_model may be freed before it. An mnk_body is immutable
 * and independent of its synthesizer: any number of threads may read one at once.
 */
#ifndef MANIKIN_SYNTH_H
#define MANIKIN_SYNTH_H

#include "manikin/common.h"
#include "manikin/measure.h"
#include "manikin/mesh.h"
#include "manikin/model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mnk_synth mnk_synth;
typedef struct mnk_body mnk_body;

/* A synthesizer for `model`. MNK_EINVAL when the model holds no shape model. */
MNK_API int mnk_synth_new(mnk_synth **out, const mnk_model *model);
MNK_API void mnk_synth_free(mnk_synth *synth);

/* How the items a request leaves out are completed. Values are pinned. */
typedef enum mnk_completion {
  MNK_COMPLETION_GAUSSIAN = 0,     /* the conditional mean of the gender's body sizes given the
                                      requested ones (default) */
  MNK_COMPLETION_LOCAL_AVERAGE = 1 /* the thesis: the mean over the chosen local space */
} mnk_completion;

/* How the chosen sample bodies are blended. Values are pinned. */
typedef enum mnk_blend {
  MNK_BLEND_IIC = 0,   /* the thesis: blend their intrinsic coordinates and decode (default) */
  MNK_BLEND_LINEAR = 1 /* blend vertex positions: faster, the baseline the thesis improves on */
} mnk_blend;

/* One requested body size: a size item id and its value in the item's unit (mm, kg, years). */
typedef struct mnk_synth_item {
  const char *id;
  double value;
} mnk_synth_item;

#define MNK_SYNTH_REQUEST_VERSION 1
typedef struct mnk_synth_request {
  uint32_t version;             /* MNK_SYNTH_REQUEST_VERSION */
  int gender;                   /* mnk_gender; default MNK_GENDER_FEMALE */
  const mnk_synth_item *items;  /* item_count requested sizes, each id at most once; may be NULL
                                   when item_count is 0 (a body of average sizes) */
  size_t item_count;
  int completion;               /* mnk_completion; default MNK_COMPLETION_GAUSSIAN */
  double extrapolation;         /* values may lie this fraction of the population range beyond
                                   its ends (mnk_model_item_range); 0..0.5, default 0 */
  int refine_iterations;        /* 0..10; 0 = the plain thesis pipeline; default 3 */
  double refine_tolerance;      /* refinement stops when every requested item is within this
                                   fraction of its ISO 20685 limit (1 kg for weight); (0, 1],
                                   default 0.2 */
  int blend;                    /* mnk_blend; default MNK_BLEND_IIC */
} mnk_synth_request;
#define MNK_SYNTH_REQUEST_INIT \
  { MNK_SYNTH_REQUEST_VERSION, MNK_GENDER_FEMALE, NULL, 0, MNK_COMPLETION_GAUSSIAN, 0.0, 3, 0.2, MNK_BLEND_IIC }
MNK_API int mnk_synth_request_init(mnk_synth_request *req, uint32_t version);

/* Makes a body. Errors: MNK_ENOTFOUND for an unknown item id, MNK_EINVAL for a duplicated or
 * non-finite item, "gender" among the items, an invalid gender, completion or blend, or a knob
 * out of its range, MNK_ERANGE when a value lies outside the allowed range (the message names the item
 * and the range). Every message names the item. */
MNK_API int mnk_synth_generate(mnk_body **out, mnk_synth *synth, const mnk_synth_request *req);

MNK_API void mnk_body_free(mnk_body *body);

/* The body's gender (an mnk_gender); -1 for a NULL body. */
MNK_API int mnk_body_gender(const mnk_body *body);

/* A copy of the body's mesh (caller frees it): template topology, mm, Y up, floor at y = 0. */
MNK_API int mnk_body_mesh(mnk_mesh **out, const mnk_body *body);

/* Items: every item of the model's measurement table (gender, age, then the measured items),
 * in its order; 0 for a NULL body. */
MNK_API size_t mnk_body_item_count(const mnk_body *body);

#define MNK_BODY_ITEM_INFO_VERSION 1
typedef struct mnk_body_item_info {
  uint32_t version;        /* set by the caller: MNK_BODY_ITEM_INFO_VERSION */
  const char *id;          /* strings are borrowed from the body */
  const char *unit;        /* "mm", "kg", "years" or "-" */
  int requested;           /* 1 when the request gave the item */
  double requested_value;  /* NaN when not requested */
  double target;           /* the requested or completed value the body aimed at (NaN for gender) */
  double achieved;         /* measured on the body; NaN unless status is MNK_ITEM_OK */
  int status;              /* MNK_ITEM_* (manikin/measure.h); MNK_ITEM_NOT_MEASURED for gender, age */
  const char *message;     /* "" when OK, else why the tape could not take the item */
} mnk_body_item_info;
#define MNK_BODY_ITEM_INFO_INIT { MNK_BODY_ITEM_INFO_VERSION, NULL, NULL, 0, 0.0, 0.0, 0.0, 0, NULL }
MNK_API int mnk_body_item_info_init(mnk_body_item_info *info, uint32_t version);

/* Describe item `index` (info->version must be set); MNK_EINVAL past the count. */
MNK_API int mnk_body_item(const mnk_body *body, size_t index, mnk_body_item_info *info);

/* Landmarks: the landmarks of the template the model was built from (as mnk_template_landmark
 * lists them), placed on this body; 0 for a NULL body. */
MNK_API size_t mnk_body_landmark_count(const mnk_body *body);

#define MNK_BODY_LANDMARK_INFO_VERSION 1
typedef struct mnk_body_landmark_info {
  uint32_t version;    /* set by the caller: MNK_BODY_LANDMARK_INFO_VERSION */
  const char *id;      /* e.g. "acromion_l"; borrowed from the body */
  double position[3];  /* on the body, mm */
} mnk_body_landmark_info;
#define MNK_BODY_LANDMARK_INFO_INIT { MNK_BODY_LANDMARK_INFO_VERSION, NULL, { 0.0, 0.0, 0.0 } }
MNK_API int mnk_body_landmark_info_init(mnk_body_landmark_info *info, uint32_t version);

/* Landmark `index` (info->version must be set); MNK_EINVAL past the count. */
MNK_API int mnk_body_landmark(const mnk_body *body, size_t index, mnk_body_landmark_info *info);

#ifdef __cplusplus
}
#endif

#endif
