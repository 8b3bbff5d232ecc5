#include "body_batch.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>

#include "cli_common.h"

namespace cli {

void add_batch_options(CLI::App& app, BatchOptions& o, const std::string& out_dir_help) {
  app.add_option("--out-dir", o.out_dir, out_dir_help)->required();
  app.add_option("--format", o.format, "body file format: obj, stl, ply or off (default obj)");
  add_number(app, "--extrapolate", o.extrapolation,
             "the share of each item's range a body may lie beyond it (as generate; default 0.2)");
  app.add_option("--threads", o.threads, "threads for the bodies (default 0: all cores)");
  app.add_option("--model", o.model, "the model (default: $MANIKIN_MODEL or the built-in default)");
}

namespace {

// One job's body: writes its mesh, fills the achieved values by item id.
std::string make_one(mnk_synth* synth, const BodyJob& job, const std::vector<std::string>& ids, bool keep,
                     BodyOutcome& out) {
  std::vector<mnk_synth_item> items;
  for (std::size_t k = 0; k < job.ids.size(); ++k) items.push_back({job.ids[k].c_str(), job.values[k]});
  mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
  req.gender = job.gender;
  req.items = items.data();
  req.item_count = items.size();
  req.extrapolation = job.extrapolation;
  mnk_body* body = nullptr;
  mnk_mesh* mesh = nullptr;
  std::string error;
  if (mnk_synth_generate(&body, synth, &req) != MNK_OK || mnk_body_mesh(&mesh, body) != MNK_OK ||
      (!job.file.empty() && mnk_mesh_write(mesh, job.file.c_str(), nullptr) != MNK_OK)) {
    error = mnk_error_last()->message;
  } else {
    out.achieved.assign(ids.size(), NAN);
    out.target.assign(ids.size(), NAN);
    for (std::size_t k = 0; k < mnk_body_item_count(body); ++k) {
      mnk_body_item_info info = MNK_BODY_ITEM_INFO_INIT;
      if (mnk_body_item(body, k, &info) != MNK_OK) continue;
      const auto it = std::find(ids.begin(), ids.end(), info.id);
      if (it == ids.end()) continue;
      out.achieved[static_cast<std::size_t>(it - ids.begin())] = info.achieved;
      out.target[static_cast<std::size_t>(it - ids.begin())] = info.target;
    }
  }
  if (keep && error.empty()) out.mesh = mesh;
  else mnk_mesh_free(mesh);
  mnk_body_free(body);
  return error;
}

}  // namespace

std::vector<BodyOutcome> make_bodies(const mnk_model* model, const std::vector<BodyJob>& jobs, unsigned threads,
                                     bool keep_meshes, const char* stage) {
  std::vector<std::string> ids;
  for (std::size_t k = 0; k < mnk_model_item_count(model); ++k) {
    char id[128] = "";
    mnk_model_item_id(model, k, id, sizeof id, nullptr);
    ids.push_back(id);
  }
  std::vector<BodyOutcome> out(jobs.size());
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, jobs.size())));
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex bar_mutex;
  ProgressBar bar;
  bar.unit = "bodies";
  draw_progress(stage, 0, jobs.size(), &bar);
  // One synthesizer per thread (an mnk_synth keeps working state); the model is shared.
  auto work = [&] {
    mnk_synth* synth = nullptr;
    const bool ok = mnk_synth_new(&synth, model) == MNK_OK;
    const std::string failure = ok ? "" : mnk_error_last()->message;
    for (std::size_t j; (j = next++) < jobs.size();) {
      out[j].error = ok ? make_one(synth, jobs[j], ids, keep_meshes, out[j]) : failure;
      const std::size_t d = ++done;
      std::lock_guard<std::mutex> lock(bar_mutex);
      draw_progress(stage, d, jobs.size(), &bar);
    }
    mnk_synth_free(synth);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  end_progress(bar);
  return out;
}

bool write_contact_sheet(const std::vector<mnk_mesh*>& meshes, const std::string& path, double gap) {
  std::vector<double> V;
  std::vector<int32_t> F;
  double x = 0;
  for (mnk_mesh* m : meshes) {
    if (!m) continue;
    std::vector<double> v(3 * mnk_mesh_vertex_count(m));
    std::vector<int32_t> f(3 * mnk_mesh_face_count(m));
    mnk_mesh_vertices(m, v.data(), v.size(), nullptr);
    mnk_mesh_faces(m, f.data(), f.size(), nullptr);
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < v.size(); i += 3) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
    const auto base = static_cast<int32_t>(V.size() / 3);
    for (std::size_t i = 0; i < v.size(); i += 3) {
      V.push_back(v[i] - lo + x);
      V.push_back(v[i + 1]);
      V.push_back(v[i + 2]);
    }
    for (int32_t c : f) F.push_back(c + base);
    x += hi - lo + gap;
  }
  if (F.empty()) {
    std::fprintf(stderr, "manikin: no body for the contact sheet %s\n", path.c_str());
    return false;
  }
  mnk_mesh* sheet = nullptr;
  mnk_render_options ro = MNK_RENDER_OPTIONS_INIT;
  ro.height = 600;
  const bool ok = mnk_mesh_new(&sheet, V.data(), V.size() / 3, F.data(), F.size() / 3) == MNK_OK &&
                  mnk_render_png(sheet, path.c_str(), &ro) == MNK_OK;
  if (!ok) report_failure("cannot write the contact sheet " + path);
  mnk_mesh_free(sheet);
  return ok;
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace cli
