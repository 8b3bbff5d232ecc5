// C API of glTF export (include/manikin/gltf.h): a mesh, optionally with its skeleton (at rest
// or posed), landmarks and items, as a src/gltf scene.
#include <cmath>
#include <nlohmann/json.hpp>

#include "capi/guard.h"
#include "capi/handles.h"
#include "capi/measure_handles.h"
#include "capi/pose_handles.h"
#include "capi/synth_handles.h"
#include "gltf/body_scene.h"
#include "gltf/gltf_writer.h"
#include "manikin/gltf.h"
#include "manikin/version.h"

using mnk::capi::guard;
using mnk::capi::require;

namespace {

// Numbers as JSON, null when not finite (NaN: not requested, not measured).
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json body_extras(const mnk_body& body) {
  nlohmann::json items = nlohmann::json::object();
  for (std::size_t k = 0; k < body.result.items.size(); ++k) {
    const auto& o = body.result.items[k];
    mnk_body_item_info info = MNK_BODY_ITEM_INFO_INIT;
    mnk_body_item(&body, k, &info);
    items[o.id] = {{"unit", info.unit},
                   {"requested", number(o.requested ? o.requested_value : NAN)},
                   {"target", number(o.target)},
                   {"achieved", number(o.achieved)},
                   {"status", mnk_item_status_string(info.status)}};
  }
  return {{"gender", body.result.gender == mnk::model::Gender::Male ? "male" : "female"}, {"items", std::move(items)}};
}

void check_topology(const mnk::TriMesh& mesh, std::size_t expected, const char* what) {
  if (static_cast<std::size_t>(mesh.V.rows()) != expected)
    throw mnk::TopologyError(std::string(what) + " need a body in template topology (" + std::to_string(expected) +
                             " vertices); this one has " + std::to_string(mesh.V.rows()));
}

}  // namespace

extern "C" {

int mnk_gltf_options_init(mnk_gltf_options* opts, uint32_t version) {
  return mnk::capi::init_struct(__func__, opts, "opts", version, MNK_GLTF_OPTIONS_VERSION, "mnk_gltf_options",
                                mnk_gltf_options MNK_GLTF_OPTIONS_INIT);
}

int mnk_gltf_write(const mnk_mesh* mesh, const char* path, const mnk_gltf_options* opts) {
  return guard(__func__, [&] {
    require(path, "path");
    const mnk_gltf_options o = mnk::capi::options_or_defaults(opts, MNK_GLTF_OPTIONS_VERSION, "mnk_gltf_options",
                                                              mnk_gltf_options MNK_GLTF_OPTIONS_INIT);
    if (!mesh && !o.posed) throw mnk::InvalidInputError("mesh is NULL (and no opts->posed to write)");
    const mnk::TriMesh& m = mesh ? mesh->mesh : o.posed->mesh;
    if (o.posed && mesh && (mesh->mesh.V.rows() != o.posed->mesh.V.rows() ||
                            (mesh->mesh.V - o.posed->mesh.V).cwiseAbs().maxCoeff() > 1e-9))
      throw mnk::InvalidInputError("the mesh is not opts->posed's posed body (pass NULL to write the posed body)");
    mnk::gltf::Scene scene;
    if (o.name) scene.name = o.name;
    scene.V = m.V;
    scene.F = m.F;
    if (o.posed) {
      mnk::gltf::add_skeleton(scene, *o.posed->poser, o.posed->posed);
      scene.extras["posture"] = o.posed->posed.posture;
    } else if (o.poser) {
      const mnk::pose::Poser& poser = *o.poser->poser;
      check_topology(m, static_cast<std::size_t>(poser.regressor().vertex_count()), "a skeleton and skin");
      mnk::pose::PoseOptions at_rest;
      at_rest.keep_floor = false;
      mnk::gltf::add_skeleton(scene, poser, poser.pose(m.V, "rest", {}, at_rest));
    }
    if (o.tmpl) {
      check_topology(m, static_cast<std::size_t>(o.tmpl->t.mesh.V.rows()), "the template's landmarks");
      mnk::gltf::add_landmarks(scene, o.tmpl->t.landmarks.all());
    } else if (o.body) {
      check_topology(m, static_cast<std::size_t>(o.body->result.V.rows()), "the body's landmarks");
      mnk::gltf::add_landmarks(scene, o.body->model->landmarks.all());
    }
    if (o.body) scene.extras.update(body_extras(*o.body));
    if (o.extras_json) {
      nlohmann::json extra;
      try {
        extra = nlohmann::json::parse(o.extras_json);
      } catch (const nlohmann::json::exception& e) {
        throw mnk::InvalidInputError(std::string("opts->extras_json: ") + e.what());
      }
      if (!extra.is_object()) throw mnk::InvalidInputError("opts->extras_json is not a JSON object");
      scene.extras.update(extra);
    }
    mnk::gltf::write_gltf(scene, path, std::string("manikin ") + MNK_VERSION_STRING);
  });
}

}  // extern "C"
