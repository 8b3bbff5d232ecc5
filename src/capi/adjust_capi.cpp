// C API of the body adjustment (include/manikin/adjust.h).
#include <memory>
#include <string>
#include <vector>

#include "adjust/adjuster.h"
#include "capi/guard.h"
#include "capi/handles.h"
#include "capi/measure_handles.h"
#include "manikin/adjust.h"

using mnk::capi::guard;
using mnk::capi::require;

struct mnk_adjuster {
  std::shared_ptr<const mnk::adjust::Adjuster> adjuster;
};

struct mnk_adjustment {
  mnk::adjust::AdjustResult result;
  mnk::MatrixX3i faces;
  bool allow_partial = false;
  std::vector<std::string> units;
};

namespace {

mnk::adjust::ItemMode to_mode(int m, const char* what) {
  if (m < MNK_ADJUST_KEEP || m > MNK_ADJUST_TARGET)
    throw mnk::InvalidInputError(std::string(what) + ": mode " + std::to_string(m) + " is not an mnk_adjust_mode");
  return static_cast<mnk::adjust::ItemMode>(m);
}

}  // namespace

extern "C" {

MNK_CAPI_DEFINE_INIT(mnk_adjuster_options, MNK_ADJUSTER_OPTIONS, opts)

int mnk_adjuster_new(mnk_adjuster** out, const mnk_template* tmpl, const mnk_tape* tape,
                     const mnk_adjuster_options* opts) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(tmpl, "tmpl");
    require(tape, "tape");
    mnk_adjuster_options o = MNK_ADJUSTER_OPTIONS_INIT;
    if (opts) {
      mnk::capi::check_struct_version(opts->version, MNK_ADJUSTER_OPTIONS_VERSION, "mnk_adjuster_options");
      o = *opts;
    }
    if (!(o.max_energy > 0)) throw mnk::RangeError("max_energy must be a positive number");
    mnk::adjust::BasisOptions bo;
    bo.eigenfunctions = o.eigenfunctions;
    bo.symmetric = o.symmetric != 0;
    bo.energy_order = o.energy_order;
    const auto& t = tmpl->t;
    auto measurer = std::make_shared<const mnk::adjust::TapeMeasurer>(tape->tape, t.mesh.V.rows());
    auto basis = std::make_shared<const mnk::adjust::DeformationBasis>(t.mesh, t.mirror, bo);
    mnk::adjust::AdjusterOptions ao;
    ao.max_energy = o.max_energy;
    auto h = std::make_unique<mnk_adjuster>();
    h->adjuster = std::make_shared<const mnk::adjust::Adjuster>(measurer, basis, t.mesh, ao);
    *out = h.release();
  });
}

void mnk_adjuster_free(mnk_adjuster* adjuster) {
  delete adjuster;
}

MNK_CAPI_DEFINE_INIT(mnk_adjust_request, MNK_ADJUST_REQUEST, req)

int mnk_adjust_mesh(mnk_adjustment** out, const mnk_adjuster* adjuster, const mnk_mesh* body,
                    const mnk_adjust_request* req) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(adjuster, "adjuster");
    require(body, "body");
    mnk_adjust_request r = MNK_ADJUST_REQUEST_INIT;
    if (req) {
      mnk::capi::check_struct_version(req->version, MNK_ADJUST_REQUEST_VERSION, "mnk_adjust_request");
      r = *req;
    }
    if (r.item_count > 0) require(r.items, "req->items");
    const auto& a = *adjuster->adjuster;
    const mnk::TriMesh& m = body->mesh;
    const auto& F = a.faces();
    if (m.V.rows() != a.basis().vertex_count() || m.F.rows() != F.rows() || m.F != F)
      throw mnk::TopologyError("the body has " + std::to_string(m.V.rows()) + " vertices and " +
                               std::to_string(m.F.rows()) + " faces, not the template's " +
                               std::to_string(a.basis().vertex_count()) + " and " + std::to_string(F.rows()) +
                               " in the same order");
    mnk::adjust::AdjustRequest ar;
    for (size_t k = 0; k < r.item_count; ++k) {
      const mnk_adjust_item& it = r.items[k];
      mnk::adjust::ItemRequest ir;
      ir.id = require(it.id, "an item's id");
      ir.mode = to_mode(it.mode, it.id);
      ir.value = it.value;
      ir.weight = it.weight;
      ir.tolerance = it.tolerance;
      ar.items.push_back(std::move(ir));
    }
    ar.unnamed = to_mode(r.unnamed, "unnamed");
    ar.tolerance_fraction = r.tolerance_fraction;
    ar.keep_tolerance_fraction = r.keep_tolerance_fraction;
    ar.max_iterations = r.max_iterations;
    ar.check_intersections = r.check_intersections != 0;
    auto h = std::make_unique<mnk_adjustment>();
    h->result = a.adjust(m.V, ar);
    h->faces = F;
    h->allow_partial = r.allow_partial != 0;
    for (const auto& info : a.measurer().items()) h->units.push_back(info.unit);
    *out = h.release();
  });
}

void mnk_adjustment_free(mnk_adjustment* adjustment) {
  delete adjustment;
}

int mnk_adjustment_reached(const mnk_adjustment* adjustment) {
  return adjustment && adjustment->result.reached ? 1 : 0;
}

int mnk_adjustment_mesh(mnk_mesh** out, const mnk_adjustment* adjustment) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(adjustment, "adjustment");
    const auto& res = adjustment->result;
    if (!res.reached && !adjustment->allow_partial) {
      std::string msg = "the adjustment did not reach its targets (allow_partial hands the body out anyway):";
      for (const auto& p : res.problems) msg += " " + p + ";";
      throw mnk::RangeError(msg);
    }
    auto h = std::make_unique<mnk_mesh>();
    h->mesh.V = res.V;
    h->mesh.F = adjustment->faces;
    *out = h.release();
  });
}

MNK_CAPI_DEFINE_INIT(mnk_adjust_summary, MNK_ADJUST_SUMMARY, summary)

int mnk_adjustment_summary(const mnk_adjustment* adjustment, mnk_adjust_summary* out) {
  return guard(__func__, [&] {
    require(adjustment, "adjustment");
    require(out, "out");
    mnk::capi::check_struct_version(out->version, MNK_ADJUST_SUMMARY_VERSION, "mnk_adjust_summary");
    const auto& r = adjustment->result;
    out->reached = r.reached ? 1 : 0;
    out->iterations = r.iterations;
    out->energy = r.energy;
    out->energy_bounded = r.energy_bounded ? 1 : 0;
    out->max_displacement_mm = r.max_displacement;
    out->rms_displacement_mm = r.rms_displacement;
    out->intersections_introduced = r.intersections_introduced;
    out->problem_count = r.problems.size();
  });
}

const char* mnk_adjustment_problem(const mnk_adjustment* adjustment, size_t index) {
  if (!adjustment || index >= adjustment->result.problems.size()) return nullptr;
  return adjustment->result.problems[index].c_str();
}

size_t mnk_adjustment_item_count(const mnk_adjustment* adjustment) {
  return adjustment ? adjustment->result.items.size() : 0;
}

MNK_CAPI_DEFINE_INIT(mnk_adjust_item_report, MNK_ADJUST_ITEM_REPORT, report)

int mnk_adjustment_item(const mnk_adjustment* adjustment, size_t index, mnk_adjust_item_report* out) {
  return guard(__func__, [&] {
    require(adjustment, "adjustment");
    require(out, "out");
    mnk::capi::check_struct_version(out->version, MNK_ADJUST_ITEM_REPORT_VERSION, "mnk_adjust_item_report");
    const auto& items = adjustment->result.items;
    if (index >= items.size())
      throw mnk::InvalidInputError("item " + std::to_string(index) + " of " + std::to_string(items.size()));
    const auto& r = items[index];
    out->id = r.id.c_str();
    out->mode = static_cast<int>(r.mode);
    out->target = r.target;
    out->before = r.before;
    out->after = r.after;
    out->tolerance = r.tolerance;
    out->weight = r.weight;
    out->reached = r.reached ? 1 : 0;
    out->note = r.note.c_str();
  });
}

}  // extern "C"
