/*
 * manikin: glTF 2.0 files of bodies, for CAD and 3-D tools (.glb, or .gltf with its buffer in
 * a .bin file of the same stem beside it).
 *
 * The file holds the mesh with vertex normals (metres: glTF's unit; Y up, the body facing +Z, +X
 * its left, as manikin's frame) and, on request, the skeleton as glTF joints (the rig's 163
 * bones, each at its head and oriented by its frame, with inverse bind matrices) with the rig's
 * skin weights (each vertex's 4 heaviest, renormalized to sum 1), the landmarks as named nodes
 * under a "landmarks" node, and the body's item values in the body node's `extras`. The mesh is
 * bound in the pose it is in. Files pass the Khronos glTF validator with 0 errors.
 *
 * Thread-safety: mnk_gltf_write only reads its arguments; any number of threads may write at once.
 */
#ifndef MANIKIN_GLTF_H
#define MANIKIN_GLTF_H

#include "manikin/common.h"
#include "manikin/measure.h"
#include "manikin/mesh.h"
#include "manikin/pose.h"
#include "manikin/synth.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MNK_GLTF_OPTIONS_VERSION 1
typedef struct mnk_gltf_options {
  uint32_t version;             /* MNK_GLTF_OPTIONS_VERSION */
  const char *name;             /* the body node's name; NULL: "manikin" */
  const mnk_poser *poser;       /* the skeleton and skin of a body at rest (its joints regressed from
                                   the mesh); NULL: none unless `posed` is given */
  const mnk_posed_body *posed;  /* the skeleton and skin in this pose; the mesh must be this posed body's */
  const mnk_template *tmpl;     /* landmarks: the template's (surface landmarks and joint points) */
  const mnk_body *body;         /* a synthesized body: its gender and items (unit, requested, target,
                                   achieved, status) go to extras; its model's landmarks when no tmpl */
  const char *extras_json;      /* a JSON object whose members are added to extras (after the body's);
                                   NULL: none */
} mnk_gltf_options;
#define MNK_GLTF_OPTIONS_INIT { MNK_GLTF_OPTIONS_VERSION, NULL, NULL, NULL, NULL, NULL, NULL }
MNK_API int mnk_gltf_options_init(mnk_gltf_options *opts, uint32_t version);

/* Writes `mesh` as a glTF file, .glb or .gltf by the path's extension (any case). mesh may be
 * NULL when opts->posed is given (its mesh is written). opts may be NULL (the mesh alone).
 * MNK_EFORMAT for another extension, MNK_ETOPOLOGY when a skeleton or landmarks are asked for a
 * mesh of another vertex count than the template's, MNK_EINVAL when the mesh is not opts->posed's
 * (vertices differ) or extras_json is not a JSON object (the message says where), MNK_EIO when a
 * file cannot be written (an existing file keeps its old bytes). */
MNK_API int mnk_gltf_write(const mnk_mesh *mesh, const char *path, const mnk_gltf_options *opts);

#ifdef __cplusplus
}
#endif

#endif
