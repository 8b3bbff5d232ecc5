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
// --rough both runs every scan through the fitter without and with the rough stage (the
// embedded deformation graph), interleaved, so that the comparison is on the same scans in the
// same run; --items adds the per-item table (share of scans within ISO, per scenario).
//
// usage: scan_fit_eval [--count N] [--no-prior] [--no-fine] [--rough off|on|both] [--items]
//                      [--graph-vertices N] [--graph-quality Q] [--scenario NAME] [--points N] [--components K] [--samples N] [--dump DIR]
//                      [--prior-weight W] [--tangent-share MU]   (PriorFitOptions::prior_weight, FineOptions::tangent_share)

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/cpu_clock.h"
#include "body/protocol_tape.h"
#include "body/template.h"
#include "skeleton/body_rig.h"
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

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  int count = 10, points = 40000, components = 0, samples = 0;
  bool prior = true, no_fine = false, items_table = false;
  int graph_vertices = 0;
  double graph_quality = -1, prior_weight = -1, tangent_share = -1;
  std::string only, dump, rough = "off";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--count") && i + 1 < argc) count = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--points") && i + 1 < argc) points = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--no-prior")) prior = false;
    else if (!std::strcmp(argv[i], "--scenario") && i + 1 < argc) only = argv[++i];
    else if (!std::strcmp(argv[i], "--no-fine")) no_fine = true;
    else if (!std::strcmp(argv[i], "--rough") && i + 1 < argc) rough = argv[++i];
    else if (!std::strcmp(argv[i], "--items")) items_table = true;
    else if (!std::strcmp(argv[i], "--graph-vertices") && i + 1 < argc) graph_vertices = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--graph-quality") && i + 1 < argc) graph_quality = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--components") && i + 1 < argc) components = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--samples") && i + 1 < argc) samples = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--dump") && i + 1 < argc) dump = argv[++i];
    else if (!std::strcmp(argv[i], "--prior-weight") && i + 1 < argc) prior_weight = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--tangent-share") && i + 1 < argc) tangent_share = std::atof(argv[++i]);
    else {
      std::fprintf(stderr,
                   "usage: scan_fit_eval [--count N] [--no-prior] [--no-fine] [--rough off|on|both] [--items]\n"
                   "                     [--graph-vertices N] [--graph-quality Q]\n"
                   "                     [--scenario NAME] [--points N] [--components K] [--samples N] [--dump DIR]\n"
                   "                     [--prior-weight W] [--tangent-share MU]\n");
      return 2;
    }
  }
  if (rough != "off" && rough != "on" && rough != "both") {
    std::fprintf(stderr, "--rough: off, on or both\n");
    return 2;
  }
  const std::string shared = test::shared_dir();
  const double tl0 = thread_cpu_seconds();
  scan::ScanFitOptions opt;
  opt.shape_prior = prior;
  if (no_fine) opt.fine.stages.clear();
  if (components > 0) opt.prior_components = components;
  if (samples > 0) opt.prior_samples = samples;
  if (prior_weight >= 0) opt.prior.prior_weight = prior_weight;
  if (tangent_share >= 0) opt.fine.tangent_share = tangent_share;
  opt.rough = rough == "on";
  if (graph_vertices > 0) opt.graph.surface_vertices = graph_vertices;
  if (graph_quality >= 0) opt.graph.tet_quality = graph_quality;
  if (const char* st = std::getenv("MNK_ROUGH_STAGES")) {  // tuning: "d,s,r,max,it;..."
    opt.rough_fit.stages.clear();
    for (const char* c = st; *c;) {
      scan::RoughStage r{};
      r.marker = 10;
      int used = 0;
      if (std::sscanf(c, "%lf,%lf,%lf,%lf,%d%n", &r.data, &r.smooth, &r.rigid, &r.max_distance, &r.iterations, &used) != 5) break;
      opt.rough_fit.stages.push_back(r);
      c += used;
      if (*c == ';') ++c;
    }
  }
  if (const char* k = std::getenv("MNK_ROUGH_K")) opt.rough_fit.neighbours = std::atoi(k);
  const scan::ScanFitter first(shared, opt);
  std::printf("fitter ready in %.1f s CPU (template%s%s)\n", thread_cpu_seconds() - tl0,
              prior ? " + MakeHuman targets + shape space" : "", opt.rough ? " + deformation graph" : "");
  // The variants compared on the same scans, interleaved: without and with the rough stage.
  struct Variant {
    std::string name;
    const scan::ScanFitter* fitter;
  };
  std::vector<Variant> variants = {{opt.rough ? "rough" : "no rough", &first}};
  std::unique_ptr<scan::ScanFitter> second;
  if (rough == "both") {
    scan::ScanFitOptions o2 = opt;
    o2.rough = true;
    const double g0 = thread_cpu_seconds();
    second = std::make_unique<scan::ScanFitter>(first.template_body(), first.shared_shape_space(), o2);
    const auto& g = *second->graph();
    std::printf("deformation graph in %.1f s CPU: %zu surface nodes (%d faces), %lld nodes, %zu edges, %d tets, "
                "mean edge %.1f mm\n",
                thread_cpu_seconds() - g0, g.surface_source.size(), g.surface_faces, static_cast<long long>(g.nodes.rows()),
                g.edges.size(), g.tets, g.mean_edge);
    variants.push_back({"rough", second.get()});
  }
  const body::Template& t = first.template_body();
  makehuman::BodyModelOptions mo;
  mo.min_age_years = 18;
  const makehuman::BodyModel model(shared + "/data/makehuman-hm08", makehuman::fitting_modifiers(), mo);
  const std::string pdir = shared + "/data/makehuman-proxies";
  const auto nv = static_cast<int32_t>(t.mesh.V.rows());
  const makehuman::ProxyBinding male = makehuman::load_proxy(pdir, "male_muscle_13290", nv);
  const makehuman::ProxyBinding female = makehuman::load_proxy(pdir, "female_muscle_13442", nv);
  const makehuman::ProxyBinding low = makehuman::load_proxy(pdir, "proxy741", nv);
  // The protocol tape (93 ANSUR II items and the thesis' tape-only ones), as the model build
  // measures bodies.
  const measure::Tape tape = body::protocol_tape(t, skeleton::load_body_rig(shared));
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

  struct Row {
    std::string label;
    std::vector<int> within, measured;
  };
  std::vector<Row> item_rows;
  std::printf("\n| scenario | variant | scans | failed | mean vertex error (mm) | p95 vertex error (mm) | all %zu items "
              "within ISO | items within ISO for >= 95%% of scans | worst item (share within ISO) | CPU s per scan "
              "(median) | rough stage wall s (median) |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
              items.size());
  for (const Scenario& sc : scenarios) {
    if (!only.empty() && only != sc.name) continue;
    struct Acc {
      std::vector<double> errors, means, seconds, rough_seconds;
      std::vector<int> within, measured;
      int all_within = 0, failed = 0;
    };
    std::vector<Acc> acc(variants.size());
    for (Acc& a : acc) {
      a.within.assign(items.size(), 0);
      a.measured.assign(items.size(), 0);
    }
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
      for (std::size_t vi = 0; vi < variants.size(); ++vi) {
        Acc& a = acc[vi];
        const double c0 = thread_cpu_seconds();
        const scan::ScanFit fit = variants[vi].fitter->fit(v.scan);
        a.seconds.push_back(thread_cpu_seconds() - c0);
        a.rough_seconds.push_back(fit.stage_seconds[2]);
        if (!fit.ok) ++a.failed;
        double sum = 0;
        for (Eigen::Index i = 0; i < v.truth.rows(); ++i) {
          const double e = (fit.in_scan.row(i) - v.truth.row(i)).norm();
          a.errors.push_back(e);
          sum += e;
        }
        a.means.push_back(sum / static_cast<double>(v.truth.rows()));
        const auto got = tape.measure(fit.body);
        bool all = true;
        for (std::size_t j = 0; j < items.size(); ++j) {
          const auto& ta = truth_items[static_cast<std::size_t>(k)].results[j];
          const auto& b = got.results[j];
          const double lim = measure::iso_limit_mm(items[j].iso_class);
          if (ta.status != measure::ItemStatus::Ok || lim <= 0) continue;
          ++a.measured[j];
          const bool ok = b.status == measure::ItemStatus::Ok && std::abs(ta.value - b.value) <= lim;
          a.within[j] += ok;
          all = all && ok;
        }
        a.all_within += all;
        if (!dump.empty()) {
          const std::string stem = dump + "/" + sc.name + "-" + std::to_string(k) + "-v" + std::to_string(vi);
          TriMesh m = t.mesh;
          m.V = fit.in_scan;
          io::write_mesh(m, stem + "-fit.obj");
          m.V = v.truth;
          io::write_mesh(m, stem + "-truth.obj");
          TriMesh sm = v.scan;
          io::write_mesh(sm, stem + "-scan.ply");
        }
        std::fprintf(stderr, "%s %d %s: mean %.2f mm, alignment %.1f mm, %s %s, %.1f s (rough %.1f s)\n", sc.name, k,
                     variants[vi].name.c_str(), a.means.back(), fit.alignment_distance, fit.ok ? "ok" : "FAILED",
                     fit.failure.c_str(), a.seconds.back(), fit.stage_seconds[2]);
      }
    }
    for (std::size_t vi = 0; vi < variants.size(); ++vi) {
      const Acc& a = acc[vi];
      double worst = 1;
      std::string worst_id;
      int ok95 = 0, with_iso = 0;
      for (std::size_t j = 0; j < items.size(); ++j) {
        if (a.measured[j] == 0) continue;
        ++with_iso;
        const double share = a.within[j] / static_cast<double>(a.measured[j]);
        ok95 += share >= 0.95;
        if (share < worst) {
          worst = share;
          worst_id = items[j].id;
        }
      }
      double mean = 0;
      for (double m : a.means) mean += m;
      mean /= std::max<std::size_t>(1, a.means.size());
      std::printf("| %s | %s | %d | %d | %.2f | %.2f | %.0f%% | %d of %d | %s (%.0f%%) | %.2f | %.2f |\n", sc.name,
                  variants[vi].name.c_str(), count, a.failed, mean, quantile(a.errors, 0.95),
                  100.0 * a.all_within / count, ok95, with_iso, worst_id.c_str(), 100 * worst,
                  quantile(a.seconds, 0.5), quantile(a.rough_seconds, 0.5));
      std::fflush(stdout);
      item_rows.push_back({std::string(sc.name) + (variants.size() > 1 ? " " + variants[vi].name : ""), a.within,
                           a.measured});
    }
  }
  if (items_table && !item_rows.empty()) {
    // Per item: the share of scans within its ISO 20685 limit of the truth's value.
    std::printf("\n| item | ISO limit (mm) |");
    for (const Row& r : item_rows) std::printf(" %s |", r.label.c_str());
    std::printf("\n|---|---|");
    for (std::size_t c = 0; c < item_rows.size(); ++c) std::printf("---|");
    std::printf("\n");
    for (std::size_t j = 0; j < items.size(); ++j) {
      std::printf("| %s | %.0f |", items[j].id.c_str(), measure::iso_limit_mm(items[j].iso_class));
      for (const Row& r : item_rows)
        if (r.measured[j] == 0) std::printf(" - |");
        else std::printf(" %.0f%% |", 100.0 * r.within[j] / r.measured[j]);
      std::printf("\n");
    }
  }
  return 0;
}
