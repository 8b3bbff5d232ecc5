#include "body_batch.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>

#include "cli_common.h"

namespace cli {

void add_batch_options(CLI::App& app, BatchOptions& o, const std::string& out_dir_help) {
  app.add_option("--out-dir", o.out_dir, out_dir_help)->required();
  app.add_option("--format", o.format, "body file format: obj, stl, ply, off, glb or gltf (default obj)")
      ->check(CLI::IsMember({"obj", "stl", "ply", "off", "glb", "gltf"}));
  add_number(app, "--extrapolate", o.extrapolation,
             "the share of each item's range a body may lie beyond it (as generate; default 0.2)");
  app.add_option("--threads", o.threads, "threads for the bodies (default 0: all cores)");
  app.add_option("--model", o.model, "the model (default: $MANIKIN_MODEL or the built-in default)");
}

namespace {

// One job's body: writes its mesh, fills the achieved values by item id.
std::string make_one(mnk_synth* synth, const BodyJob& job, const std::vector<std::string>& ids, bool keep,
                     const BodyWriter& writer, const PoseRequest* pose, const mnk_poser* poser,
                     const mnk_synth_request& base, BodyOutcome& out) {
  std::vector<mnk_synth_item> items;
  for (std::size_t k = 0; k < job.ids.size(); ++k) items.push_back({job.ids[k].c_str(), job.values[k]});
  mnk_synth_request req = base;
  req.gender = job.gender;
  req.items = items.data();
  req.item_count = items.size();
  req.extrapolation = job.extrapolation;
  mnk_body* body = nullptr;
  mnk_mesh* mesh = nullptr;
  mnk_posed_body* posed = nullptr;
  std::string error;
  mnk_pose_options po = MNK_POSE_OPTIONS_INIT;
  const bool posing = pose && !pose->posture.empty();
  if (posing) po = pose->options("rest");
  if (mnk_synth_generate(&body, synth, &req) != MNK_OK || mnk_body_mesh(&mesh, body) != MNK_OK ||
      (posing && mnk_body_pose(&posed, poser, mesh, &po) != MNK_OK) ||
      (!job.file.empty() && writer.write(job.file, mesh, {body, posed, "", ""}) != MNK_OK)) {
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
  if (error.empty() && posed && !std::isnan(mnk_posed_body_seat_height(posed)) && writer.loaded_tmpl()) {
    out.seated = mnk_posed_body_seat_report(posed, writer.loaded_tmpl(), &out.seat) == MNK_OK;
    if (!out.seated) error = mnk_error_last()->message;
  }
  if (keep && error.empty() && posed) {
    mnk_mesh_free(mesh);
    mesh = nullptr;
    if (mnk_posed_body_mesh(&mesh, posed) != MNK_OK) error = mnk_error_last()->message;
  }
  if (keep && error.empty()) out.mesh = mesh;
  else mnk_mesh_free(mesh);
  mnk_posed_body_free(posed);
  mnk_body_free(body);
  return error;
}

// The calling thread's CPU and run-queue waiting time so far, s (0 when /proc has no schedstat).
void thread_schedstat(double& cpu, double& waiting) {
  cpu = waiting = 0;
  if (std::FILE* f = std::fopen("/proc/thread-self/schedstat", "r")) {
    unsigned long long on_cpu = 0, on_queue = 0;
    if (std::fscanf(f, "%llu %llu", &on_cpu, &on_queue) == 2) cpu = on_cpu * 1e-9, waiting = on_queue * 1e-9;
    std::fclose(f);
  }
}

}  // namespace

std::vector<BodyOutcome> make_bodies(const mnk_model* model, const std::vector<BodyJob>& jobs, unsigned threads,
                                     bool keep_meshes, const char* stage, const BodyWriter& writer,
                                     const PoseRequest* pose, const mnk_poser* poser,
                                     std::vector<ThreadTiming>* timing, const mnk_synth_request* base) {
  mnk_synth_request knobs = MNK_SYNTH_REQUEST_INIT;
  if (base) knobs = *base;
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
  std::vector<ThreadTiming> times(threads);
  // One synthesizer per thread (an mnk_synth keeps working state); the model is shared.
  auto work = [&](ThreadTiming& time) {
    const auto start = std::chrono::steady_clock::now();
    double cpu0 = 0, wait0 = 0;
    thread_schedstat(cpu0, wait0);
    mnk_synth* synth = nullptr;
    const bool ok = mnk_synth_new(&synth, model) == MNK_OK;
    const std::string failure = ok ? "" : mnk_error_last()->message;
    for (std::size_t j; (j = next++) < jobs.size();) {
      out[j].error = ok ? make_one(synth, jobs[j], ids, keep_meshes, writer, pose, poser, knobs, out[j]) : failure;
      const std::size_t d = ++done;
      std::lock_guard<std::mutex> lock(bar_mutex);
      draw_progress(stage, d, jobs.size(), &bar);
    }
    mnk_synth_free(synth);
    thread_schedstat(time.cpu, time.waiting);
    time.cpu -= cpu0;
    time.waiting -= wait0;
    time.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work, std::ref(times[t]));
  for (auto& t : pool) t.join();
  if (timing) *timing = times;
  end_progress(bar);
  return out;
}

void print_thread_timing(const std::vector<ThreadTiming>& times, std::size_t bodies) {
  double cpu = 0, free_cores = 0;
  for (std::size_t t = 0; t < times.size(); ++t) {
    const ThreadTiming& x = times[t];
    std::printf("thread %zu: wall %.2f s = cpu %.2f + waiting for a core %.2f + blocked %.2f\n", t + 1, x.wall, x.cpu,
                x.waiting, x.blocked());
    cpu += x.cpu;
    free_cores = std::max(free_cores, x.cpu + x.blocked());
  }
  const auto n = static_cast<double>(bodies);
  std::printf("CPU %.2f s (%.3f s per body); on free cores: %.2f s (%.2f bodies/s)\n", cpu, cpu / n, free_cores,
              n / free_cores);
}

bool write_contact_sheet(const std::vector<mnk_mesh*>& meshes, const std::string& path, double gap, int view,
                         int height) {
  std::vector<double> V;
  std::vector<int32_t> F;
  const int axis = view == MNK_VIEW_SIDE ? 2 : 0;  // the image's horizontal axis
  double at = 0;
  for (mnk_mesh* m : meshes) {
    if (!m) continue;
    std::vector<double> v(3 * mnk_mesh_vertex_count(m));
    std::vector<int32_t> f(3 * mnk_mesh_face_count(m));
    mnk_mesh_vertices(m, v.data(), v.size(), nullptr);
    mnk_mesh_faces(m, f.data(), f.size(), nullptr);
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = axis; i < v.size(); i += 3) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
    const auto base = static_cast<int32_t>(V.size() / 3);
    for (std::size_t i = 0; i < v.size(); i += 3)
      // Side view: +z is to the image's left, so the row runs towards -z (the first body leftmost).
      for (int c = 0; c < 3; ++c) V.push_back(c != axis ? v[i + c] : axis == 2 ? v[i + c] - hi - at : v[i + c] - lo + at);
    for (int32_t c : f) F.push_back(c + base);
    at += hi - lo + gap;
  }
  if (F.empty()) {
    std::fprintf(stderr, "manikin: no body for the contact sheet %s\n", path.c_str());
    return false;
  }
  mnk_mesh* sheet = nullptr;
  mnk_render_options ro = MNK_RENDER_OPTIONS_INIT;
  ro.height = height;
  ro.view = view;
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
