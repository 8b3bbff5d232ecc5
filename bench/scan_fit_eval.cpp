// Accuracy and time of scan fitting on virtual scans of known truth (issue 18): random
// MakeHuman bodies (seed independent of the shape space prior's) scanned as
//   clean   points sampled from the surface, moved rigidly (any heading, tilt up to 20 deg)
//   noisy   the same with Gaussian noise sigma = 2 mm
//   holes   noisy plus holes at the soles, top of the head, crotch and armpits
//   metres  clean, written in metres
//   proxy   the closed MakeHuman proxy meshes (male_muscle_13290 / female_muscle_13442) and the
//           741-vertex proxy, deformed with the body through their .proxy bindings, moved
// For each scenario: mean and 95th percentile of the vertex error against the truth (all
// vertices, mm), and the share of scans with each of the tape's items within its ISO 20685
// limit of the truth's value (and the share of scans with every item within). Time per scan
// is the fitting thread's CPU time (the machine is shared).
//
// usage: scan_fit_eval [--count N] [--no-prior] [--no-fine] [--scenario NAME] [--points N] [--dump DIR]
//                      [--components K] [--samples N]
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "body/template.h"
#include "io/mesh_io.h"
#include "core/splitmix64.h"
#include "makehuman/body_model.h"
#include "makehuman/local_modifiers.h"
#include "makehuman/proxy_binding.h"
#include "measure/items.h"
#include "measure/tape.h"
#include "scan/random_bodies.h"
#include "scan/scan_fitter.h"
#include "scan/virtual_scan.h"
#include "support/test_data.h"

using namespace mnk;

namespace {

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  int count = 10, points = 40000, components = 0, samples = 0;
  bool prior = true, no_fine = false;
  std::string only, dump;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--count") && i + 1 < argc) count = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--points") && i + 1 < argc) points = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--no-prior")) prior = false;
    else if (!std::strcmp(argv[i], "--scenario") && i + 1 < argc) only = argv[++i];
    else if (!std::strcmp(argv[i], "--no-fine")) no_fine = true;
    else if (!std::strcmp(argv[i], "--components") && i + 1 < argc) components = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--samples") && i + 1 < argc) samples = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--dump") && i + 1 < argc) dump = argv[++i];
    else {
      std::fprintf(stderr, "usage: scan_fit_eval [--count N] [--no-prior] [--scenario NAME] [--points N]\n");
      return 2;
    }
  }
  const std::string shared = test::shared_dir();
  const double tl0 = thread_seconds();
  scan::ScanFitOptions opt;
  opt.shape_prior = prior;
  if (no_fine) opt.fine.stages.clear();
  if (components > 0) opt.prior_components = components;
  if (samples > 0) opt.prior_samples = samples;
  const scan::ScanFitter fitter(shared, opt);
  std::printf("fitter ready in %.1f s CPU (template%s)\n", thread_seconds() - tl0,
              prior ? " + MakeHuman targets + shape space" : "");
  const body::Template& t = fitter.template_body();
  makehuman::BodyModelOptions mo;
  mo.min_age_years = 18;
  const makehuman::BodyModel model(shared + "/data/makehuman-hm08", makehuman::fitting_modifiers(), mo);
  const std::string pdir = shared + "/data/makehuman-proxies";
  const auto nv = static_cast<int32_t>(t.mesh.V.rows());
  const makehuman::ProxyBinding male = makehuman::load_proxy(pdir, "male_muscle_13290", nv);
  const makehuman::ProxyBinding female = makehuman::load_proxy(pdir, "female_muscle_13442", nv);
  const makehuman::ProxyBinding low = makehuman::load_proxy(pdir, "proxy741", nv);
  const measure::Tape tape(t.mesh.F, t.mesh.V.rows(), t.landmarks);
  const auto& items = tape.items();

  struct Scenario {
    const char* name;
    double noise;
    bool holes, metres;
    int proxy;  // 0 points, 1 muscle proxies, 2 proxy741
  };
  const Scenario scenarios[] = {{"clean", 0, false, false, 0},  {"noisy", 2, false, false, 0},
                                {"holes", 2, true, false, 0},   {"metres", 0, false, true, 0},
                                {"proxy", 0, false, false, 1},  {"proxy741", 0, false, false, 2}};
  SplitMix64 rng(20260417);  // the truth bodies; the prior uses ScanFitOptions::prior_seed
  std::vector<MatrixX3d> truths;
  std::vector<bool> males;
  for (int k = 0; k < count; ++k) {
    const auto p = scan::random_body_params(model, rng);
    MatrixX3d V = body::to_body_frame(model.compose(p), t);
    V.col(1).array() -= V.col(1).minCoeff();
    truths.push_back(V);
    males.push_back(p.macro.gender > 0.5);
  }
  std::vector<measure::MeasureResult> truth_items;
  for (const auto& V : truths) truth_items.push_back(tape.measure(V));

  std::printf("\n| scenario | scans | failed | mean vertex error (mm) | p95 vertex error (mm) | all %zu items within ISO | "
              "worst item (share within ISO) | CPU s per scan (median) |\n|---|---|---|---|---|---|---|---|\n",
              items.size());
  for (const Scenario& sc : scenarios) {
    if (!only.empty() && only != sc.name) continue;
    std::vector<double> errors, means, seconds;
    std::vector<int> within(items.size(), 0), measured(items.size(), 0);
    int all_within = 0, failed = 0;
    for (int k = 0; k < count; ++k) {
      scan::VirtualScanOptions vo;
      vo.noise_sd_mm = sc.noise;
      vo.holes = sc.holes;
      vo.metres = sc.metres;
      vo.points = points;
      vo.seed = 1000 + static_cast<uint64_t>(k);
      if (sc.proxy == 1) vo.proxy = males[static_cast<std::size_t>(k)] ? &male : &female;
      if (sc.proxy == 2) vo.proxy = &low;
      const scan::VirtualScan v = scan::make_virtual_scan(truths[static_cast<std::size_t>(k)], t, vo);
      const double c0 = thread_seconds();
      const scan::ScanFit fit = fitter.fit(v.scan);
      seconds.push_back(thread_seconds() - c0);
      if (!fit.ok) ++failed;
      double sum = 0;
      for (Eigen::Index i = 0; i < v.truth.rows(); ++i) {
        const double e = (fit.in_scan.row(i) - v.truth.row(i)).norm();
        errors.push_back(e);
        sum += e;
      }
      means.push_back(sum / static_cast<double>(v.truth.rows()));
      const auto got = tape.measure(fit.body);
      bool all = true;
      for (std::size_t j = 0; j < items.size(); ++j) {
        const auto& a = truth_items[static_cast<std::size_t>(k)].results[j];
        const auto& b = got.results[j];
        const double lim = measure::iso_limit_mm(items[j].iso_class);
        if (a.status != measure::ItemStatus::Ok || lim <= 0) continue;
        ++measured[j];
        const bool ok = b.status == measure::ItemStatus::Ok && std::abs(a.value - b.value) <= lim;
        within[j] += ok;
        all = all && ok;
      }
      all_within += all;
      if (!dump.empty()) {
        const std::string stem = dump + "/" + sc.name + "-" + std::to_string(k);
        TriMesh m = t.mesh;
        m.V = fit.in_scan;
        io::write_mesh(m, stem + "-fit.obj");
        m.V = v.truth;
        io::write_mesh(m, stem + "-truth.obj");
        TriMesh sm = v.scan;
        io::write_mesh(sm, stem + "-scan.ply");
      }
      std::fprintf(stderr, "%s %d: mean %.2f mm, alignment %.1f mm, %s %s, %.1f s\n", sc.name, k, means.back(),
                   fit.alignment_distance, fit.ok ? "ok" : "FAILED", fit.failure.c_str(), seconds.back());
    }
    double worst = 1;
    std::string worst_id;
    for (std::size_t j = 0; j < items.size(); ++j)
      if (measured[j] > 0 && within[j] / static_cast<double>(measured[j]) < worst) {
        worst = within[j] / static_cast<double>(measured[j]);
        worst_id = items[j].id;
      }
    double mean = 0;
    for (double m : means) mean += m;
    mean /= std::max<std::size_t>(1, means.size());
    std::printf("| %s | %d | %d | %.2f | %.2f | %.0f%% | %s (%.0f%%) | %.2f |\n", sc.name, count, failed, mean,
                quantile(errors, 0.95), 100.0 * all_within / count, worst_id.c_str(), 100 * worst, quantile(seconds, 0.5));
    std::fflush(stdout);
  }
  return 0;
}
