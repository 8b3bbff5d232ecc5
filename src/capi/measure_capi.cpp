// C API of the template, its landmarks and the tape (include/manikin/measure.h).
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <cstring>
#include <memory>

#include "capi/guard.h"
#include "capi/handles.h"
#include "body/protocol_tape.h"
#include "capi/measure_handles.h"
#include "manikin/measure.h"

using mnk::capi::guard;
using mnk::capi::require;

static_assert(MNK_ITEM_LOOP_OUTSIDE_REGION == static_cast<int>(mnk::measure::ItemStatus::LoopOutsideRegion),
              "MNK_ITEM_* must match mnk::measure::ItemStatus");
static_assert(MNK_ITEM_POSE_FAILED == static_cast<int>(mnk::measure::ItemStatus::PoseFailed),
              "MNK_ITEM_* must match mnk::measure::ItemStatus");

extern "C" {

int mnk_template_load(mnk_template** out, const char* shared_dir) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(shared_dir, "shared_dir");
    auto h = std::make_unique<mnk_template>();
    h->t = mnk::body::load_template(shared_dir);
    h->shared_dir = shared_dir;
    *out = h.release();
  });
}

void mnk_template_free(mnk_template* tmpl) {
  delete tmpl;
}

int mnk_template_mesh(mnk_mesh** out, const mnk_template* tmpl, int up_axis) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(tmpl, "tmpl");
    if (up_axis != MNK_UP_Y && up_axis != MNK_UP_Z)
      throw mnk::InvalidInputError("up_axis " + std::to_string(up_axis) + " is not an mnk_up_axis");
    auto h = std::make_unique<mnk_mesh>();
    h->mesh = tmpl->t.mesh;
    h->mesh.V = mnk::body::to_up_axis(tmpl->t.mesh.V, static_cast<mnk::body::UpAxis>(up_axis));
    *out = h.release();
  });
}

size_t mnk_template_landmark_count(const mnk_template* tmpl) {
  return tmpl ? tmpl->t.landmarks.size() : 0;
}

int mnk_template_landmark(const mnk_template* tmpl, size_t index, mnk_landmark_info* out) {
  return guard(__func__, [&] {
    require(tmpl, "tmpl");
    require(out, "out");
    const auto& L = tmpl->t.landmarks;
    if (index >= L.size())
      throw mnk::RangeError("landmark index " + std::to_string(index) + " is outside [0, " + std::to_string(L.size()) +
                            ")");
    const auto& l = L[index];
    out->id = l.id.c_str();
    out->rule = l.rule.c_str();
    out->face = l.face;
    for (int k = 0; k < 3; ++k) out->bary[k] = l.bary[k];
    const Eigen::Vector3d p = mnk::measure::landmark_position(l, tmpl->t.mesh.V);
    for (int k = 0; k < 3; ++k) out->position[k] = p[k];
  });
}

int mnk_tape_options_init(mnk_tape_options* opts, uint32_t version) {
  // A version-1 struct ends before `table`.
  return mnk::capi::init_struct(__func__, opts, "opts", version, MNK_TAPE_OPTIONS_VERSION, "mnk_tape_options",
                                mnk_tape_options MNK_TAPE_OPTIONS_INIT, {offsetof(mnk_tape_options, table)});
}

int mnk_tape_new(mnk_tape** out, const mnk_template* tmpl, const mnk_tape_options* opts) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(tmpl, "tmpl");
    mnk::measure::DensityModel density;
    uint32_t table = MNK_TAPE_TABLE_THESIS;
    if (opts) {
      mnk::capi::check_struct_version(opts->version, MNK_TAPE_OPTIONS_VERSION, "mnk_tape_options");
      density.kg_per_litre = opts->density_kg_per_l;
      if (opts->version >= 2) table = opts->table;
    }
    if (table != MNK_TAPE_TABLE_THESIS && table != MNK_TAPE_TABLE_PROTOCOL)
      throw mnk::InvalidInputError("mnk_tape_options.table is " + std::to_string(table) +
                                   "; expected MNK_TAPE_TABLE_THESIS (0) or MNK_TAPE_TABLE_PROTOCOL (1)");
    auto h = std::make_unique<mnk_tape>();
    if (table == MNK_TAPE_TABLE_PROTOCOL)
      h->tape = std::make_shared<const mnk::measure::Tape>(
          mnk::body::protocol_tape(tmpl->t, mnk::skeleton::load_body_rig(tmpl->shared_dir), density));
    else
      h->tape = std::make_shared<const mnk::measure::Tape>(tmpl->t.mesh.F, tmpl->t.mesh.V.rows(), tmpl->t.landmarks,
                                                     mnk::measure::standard_items(), density);
    for (const auto& it : h->tape->items()) {
      std::string a;
      for (const auto& x : it.aliases) a += (a.empty() ? "" : " ") + x;
      h->aliases.push_back(std::move(a));
    }
    *out = h.release();
  });
}

void mnk_tape_free(mnk_tape* tape) {
  delete tape;
}

size_t mnk_tape_item_count(const mnk_tape* tape) {
  return tape ? tape->tape->items().size() : 0;
}

int mnk_tape_item_info(const mnk_tape* tape, size_t index, mnk_item_info* out) {
  return guard(__func__, [&] {
    require(tape, "tape");
    require(out, "out");
    const auto& items = tape->tape->items();
    if (index >= items.size())
      throw mnk::RangeError("item index " + std::to_string(index) + " is outside [0, " + std::to_string(items.size()) +
                            ")");
    const auto& it = items[index];
    out->id = it.id.c_str();
    out->name = it.name.c_str();
    out->unit = it.unit.c_str();
    out->ansur_column = it.ansur_column.c_str();
    out->iso_class = mnk::measure::iso_class_name(it.iso_class);
    out->iso_limit_mm = mnk::measure::iso_limit_mm(it.iso_class);
    out->how = it.how.c_str();
  });
}

int mnk_tape_item_protocol(const mnk_tape* tape, size_t index, mnk_item_protocol* out) {
  return guard(__func__, [&] {
    require(tape, "tape");
    require(out, "out");
    mnk::capi::check_struct_version(out->version, MNK_ITEM_PROTOCOL_VERSION, "mnk_item_protocol");
    const auto& items = tape->tape->items();
    if (index >= items.size())
      throw mnk::RangeError("item index " + std::to_string(index) + " is outside [0, " + std::to_string(items.size()) +
                            ")");
    const auto& it = items[index];
    out->posture = it.posture.c_str();
    out->instrument = it.instrument.c_str();
    out->aliases = tape->aliases[index].c_str();
    out->grade = it.grade.c_str();
    out->ansur_scale = it.ansur_scale;
  });
}

int mnk_tape_find_item(const mnk_tape* tape, const char* id, size_t* out_index) {
  return guard(__func__, [&] {
    require(tape, "tape");
    require(id, "id");
    require(out_index, "out_index");
    const int i = tape->tape->find_item(id);
    if (i < 0) throw mnk::NotFoundError(std::string("no measurement item '") + id + "'");
    *out_index = static_cast<size_t>(i);
  });
}

const char* mnk_item_status_string(int status) {
  if (status < MNK_ITEM_OK || status > MNK_ITEM_POSE_FAILED) return "unknown item status";
  return mnk::measure::item_status_name(static_cast<mnk::measure::ItemStatus>(status));
}

int mnk_tape_measure(const mnk_tape* tape, const mnk_mesh* body, const size_t* items, size_t n_items,
                     mnk_item_value* out) {
  return guard(__func__, [&] {
    require(tape, "tape");
    require(body, "body");
    const std::size_t count = tape->tape->items().size();
    std::vector<int> which;
    if (items) {
      for (size_t k = 0; k < n_items; ++k) {
        if (items[k] >= count)
          throw mnk::RangeError("items[" + std::to_string(k) + "] = " + std::to_string(items[k]) + " is outside [0, " +
                                std::to_string(count) + ")");
        which.push_back(static_cast<int>(items[k]));
      }
    } else {
      if (n_items != count)
        throw mnk::InvalidInputError("items is NULL but n_items is " + std::to_string(n_items) + ", not the " +
                                     std::to_string(count) + " items of the tape");
      for (size_t k = 0; k < count; ++k) which.push_back(static_cast<int>(k));
    }
    if (n_items > 0) require(out, "out");
    const auto r = tape->tape->measure(body->mesh.V, which);
    for (size_t k = 0; k < n_items; ++k) {
      out[k].value = r.results[k].value;
      out[k].status = static_cast<int>(r.results[k].status);
      std::snprintf(out[k].message, sizeof out[k].message, "%s", r.results[k].message.c_str());
    }
  });
}

int mnk_tape_landmark_positions(const mnk_tape* tape, const mnk_mesh* body, double* buffer, size_t capacity,
                                size_t* needed) {
  return guard(__func__, [&] {
    require(tape, "tape");
    require(body, "body");
    const mnk::MatrixX3d L = tape->tape->landmark_positions(body->mesh.V);
    mnk::capi::copy_out(__func__, L.data(), static_cast<std::size_t>(L.size()), buffer, capacity, needed);
  });
}

}  // extern "C"
