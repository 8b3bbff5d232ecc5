// C API of the synthesis (include/manikin/synth.h).
#include "manikin/synth.h"

#include <memory>
#include <string>

#include "capi/guard.h"
#include "capi/handles.h"
#include "capi/model_handles.h"
#include "capi/synth_handles.h"

using mnk::capi::guard;
using mnk::capi::require;

namespace {

mnk::synth::Request to_request(const mnk_synth_request& r) {
  mnk::capi::check_struct_version(r.version, MNK_SYNTH_REQUEST_VERSION, "mnk_synth_request");
  mnk::synth::Request q;
  q.gender = mnk::capi::to_gender(r.gender);
  if (r.completion != MNK_COMPLETION_GAUSSIAN && r.completion != MNK_COMPLETION_LOCAL_AVERAGE)
    throw mnk::InvalidInputError("mnk_synth_request.completion is " + std::to_string(r.completion) +
                                 ", not an mnk_completion");
  q.completion = r.completion == MNK_COMPLETION_GAUSSIAN ? mnk::synth::Completion::ConditionalGaussian
                                                         : mnk::synth::Completion::LocalAverage;
  if (r.blend != MNK_BLEND_IIC && r.blend != MNK_BLEND_LINEAR)
    throw mnk::InvalidInputError("mnk_synth_request.blend is " + std::to_string(r.blend) + ", not an mnk_blend");
  q.blend = r.blend == MNK_BLEND_IIC ? mnk::synth::Blend::Iic : mnk::synth::Blend::Linear;
  if (r.item_count > 0 && !r.items)
    throw mnk::InvalidInputError("mnk_synth_request.items is NULL but item_count is " + std::to_string(r.item_count));
  for (std::size_t k = 0; k < r.item_count; ++k) {
    if (!r.items[k].id) throw mnk::InvalidInputError("mnk_synth_request.items[" + std::to_string(k) + "].id is NULL");
    q.items.emplace_back(r.items[k].id, r.items[k].value);
  }
  q.extrapolation = r.extrapolation;
  q.refine_iterations = r.refine_iterations;
  q.refine_tolerance = r.refine_tolerance;
  return q;
}

// The checks of an mnk_body_* accessor once the body is known: entry `index` of `count` entries
// named `what`, and the caller's info struct (version in [1, newest]).
template <class Info>
void check_entry(std::size_t index, std::size_t count, const char* what, const Info* info, uint32_t newest,
                 const char* info_name) {
  if (index >= count)
    throw mnk::InvalidInputError(std::string(what) + " index " + std::to_string(index) + " is not below the count " +
                                 std::to_string(count));
  require(info, "info");
  mnk::capi::check_struct_version(info->version, newest, info_name);
}

}  // namespace

extern "C" {

int mnk_synth_new(mnk_synth** out, const mnk_model* model) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    mnk::capi::shape_of(model);
    *out = new mnk_synth(model->shape);
  });
}

void mnk_synth_free(mnk_synth* synth) { delete synth; }

MNK_CAPI_DEFINE_INIT(mnk_synth_request, MNK_SYNTH_REQUEST, req)

int mnk_synth_generate(mnk_body** out, mnk_synth* synth, const mnk_synth_request* req) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(synth, "synth");
    const mnk::synth::Request request = to_request(*require(req, "req"));
    auto body = std::make_unique<mnk_body>();
    body->result = synth->synth.synthesize(request);
    const mnk::model::ShapeModel& m = synth->synth.model();
    body->landmarks.resize(static_cast<Eigen::Index>(m.landmarks.size()), 3);
    for (std::size_t i = 0; i < m.landmarks.size(); ++i)
      body->landmarks.row(static_cast<Eigen::Index>(i)) =
          mnk::measure::landmark_position(m.landmarks[i], body->result.V).transpose();
    body->model = synth->model;
    *out = body.release();
  });
}

void mnk_body_free(mnk_body* body) { delete body; }

int mnk_body_gender(const mnk_body* body) { return body ? static_cast<int>(body->result.gender) : -1; }

int mnk_body_mesh(mnk_mesh** out, const mnk_body* body) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(body, "body");
    auto mesh = std::make_unique<mnk_mesh>();
    mesh->mesh.V = body->result.V;
    mesh->mesh.F = body->model->faces;
    *out = mesh.release();
  });
}

size_t mnk_body_item_count(const mnk_body* body) { return body ? body->result.items.size() : 0; }

MNK_CAPI_DEFINE_INIT(mnk_body_item_info, MNK_BODY_ITEM_INFO, info)

int mnk_body_item(const mnk_body* body, size_t index, mnk_body_item_info* info) {
  return guard(__func__, [&] {
    require(body, "body");
    check_entry(index, body->result.items.size(), "item", info, MNK_BODY_ITEM_INFO_VERSION, "mnk_body_item_info");
    const mnk::synth::ItemOutcome& o = body->result.items[index];
    info->id = o.id.c_str();
    // Result::items follows the model's item table.
    info->unit = body->model->items.at(index).unit.c_str();
    info->requested = o.requested ? 1 : 0;
    info->requested_value = o.requested_value;
    info->target = o.target;
    info->achieved = o.achieved;
    info->status = static_cast<int>(o.status);
    info->message = o.message.c_str();
  });
}

size_t mnk_body_landmark_count(const mnk_body* body) {
  return body ? static_cast<size_t>(body->landmarks.rows()) : 0;
}

MNK_CAPI_DEFINE_INIT(mnk_body_landmark_info, MNK_BODY_LANDMARK_INFO, info)

int mnk_body_landmark(const mnk_body* body, size_t index, mnk_body_landmark_info* info) {
  return guard(__func__, [&] {
    require(body, "body");
    check_entry(index, static_cast<std::size_t>(body->landmarks.rows()), "landmark", info,
                MNK_BODY_LANDMARK_INFO_VERSION, "mnk_body_landmark_info");
    info->id = body->model->landmarks[index].id.c_str();
    for (int c = 0; c < 3; ++c) info->position[c] = body->landmarks(static_cast<Eigen::Index>(index), c);
  });
}

}  // extern "C"
