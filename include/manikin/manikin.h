/*
 * manikin: statistically plausible 3-D human body meshes from body measurements.
 *
 * This umbrella header includes the whole public C API. Conventions (status codes, errors,
 * options, buffers, ownership) are described in manikin/common.h.
 */
#ifndef MANIKIN_MANIKIN_H
#define MANIKIN_MANIKIN_H

#include "manikin/version.h"
#include "manikin/common.h"
#include "manikin/mesh.h"
#include "manikin/measure.h"
#include "manikin/pose.h"
#include "manikin/gltf.h"
#include "manikin/render.h"
#include "manikin/model.h"
#include "manikin/manifold.h"
#include "manikin/reparam.h"
#include "manikin/iic.h"
#include "manikin/population.h"
#include "manikin/eval.h"
#include "manikin/spectrum.h"
#include "manikin/synth.h"
#include "manikin/table.h"
#include "manikin/tetra.h"
#include "manikin/families.h"
#include "manikin/adjust.h"
#include "manikin/scan.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The version of the library actually loaded, as "MAJOR.MINOR.PATCH"; compare it with
 * MNK_VERSION_STRING to check that a host runs against the library it was built with. */
MNK_API const char *mnk_version(void);

/* The loaded library's MNK_VERSION_NUMBER. */
MNK_API int mnk_version_number(void);

/* Build configuration of the loaded library, e.g. "sparse=CHOLMOD" or "sparse=EIGEN". */
MNK_API const char *mnk_build_info(void);

#ifdef __cplusplus
}
#endif

#endif
