// How well a deformation space serves the adjustment (docs/adjustment.md): for each ANSUR II
// item alone onto the ANSUR II female mean +2 sd and -2 sd, from the template, every other item
// kept (those sharing a surface-path segment with it left free: they are sums of the same
// segments), it prints whether the target was reached, how far the kept items moved (in their
// ISO limits), the energy and the largest vertex move, the Gauss-Newton steps and the time.
// The space is chosen on the command line:
//
//   build/bench/adjust_space_eval [EIGENFUNCTIONS=120] [ORDER=2] [SYMMETRIC=1] [MAX_ENERGY=4e5] [CONTACT_RADIUS=6]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "adjust/adjuster.h"
#include "body/template.h"
#include "io/ansur_table.h"
#include "mesh/self_intersection.h"
#include "population/ansur_items.h"

namespace {

using namespace mnk;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  adjust::BasisOptions bo;
  adjust::AdjusterOptions ao;
  if (argc > 1) bo.eigenfunctions = std::atoi(argv[1]);
  if (argc > 2) bo.energy_order = std::atoi(argv[2]);
  if (argc > 3) bo.symmetric = std::atoi(argv[3]) != 0;
  if (argc > 4) ao.max_energy = std::atof(argv[4]);
  if (argc > 5) bo.contact_radius = std::atof(argv[5]);
  if (argc > 6) ao.analytic_gradients = std::atoi(argv[6]) != 0;
  const std::string shared = std::getenv("MANIKIN_SHARED_DIR") ? std::getenv("MANIKIN_SHARED_DIR")
                                                                 : MANIKIN_DEFAULT_SHARED_DIR;
  const body::Template t = body::load_template(shared);
  auto t0 = Clock::now();
  auto tape = std::make_shared<const measure::Tape>(t.mesh.F, t.mesh.V.rows(), t.landmarks);
  auto measurer = std::make_shared<const adjust::TapeMeasurer>(tape, t.mesh.V.rows());
  auto basis = std::make_shared<const adjust::DeformationBasis>(t.mesh, t.mirror, bo);
  const double basis_ms = ms_since(t0);
  t0 = Clock::now();
  const adjust::Adjuster adjuster(measurer, basis, t.mesh, ao);
  const double jacobian_ms = ms_since(t0);
  std::printf("space: %d eigenfunctions, order %d, %s, %ld modes, %zu glued contact pairs, max_energy %g, %s Jacobian; basis %.0f ms, Jacobian %.0f ms\n",
              bo.eigenfunctions, bo.energy_order, bo.symmetric ? "symmetric" : "asymmetric",
              static_cast<long>(basis->mode_count()), basis->glued_pairs(), ao.max_energy,
              ao.analytic_gradients ? "analytic" : "finite-difference", basis_ms, jacobian_ms);

  {
    // Where the time of one adjustment goes, on the template (the machine is shared: wall times).
    std::vector<int> all;
    for (std::size_t i = 0; i < measurer->items().size(); ++i)
      if (measurer->items()[i].measurable) all.push_back(static_cast<int>(i));
    t0 = Clock::now();
    for (int r = 0; r < 5; ++r) measurer->measure(t.mesh.V, all);
    const double tape_ms = ms_since(t0) / 5;
    t0 = Clock::now();
    for (int r = 0; r < 5; ++r) self_intersections(t.mesh.V, t.mesh.F);
    const double cross_ms = ms_since(t0) / 5;
    t0 = Clock::now();
    for (int r = 0; r < 5; ++r) basis->displacement(Eigen::VectorXd::Ones(basis->mode_count()));
    const double disp_ms = ms_since(t0) / 5;
    std::printf("one measurement of the %zu items %.1f ms, crossing check %.1f ms, displacement %.1f ms\n", all.size(),
                tape_ms, cross_ms, disp_ms);
  }
  // Female mean and sd per ANSUR II item.
  const io::AnsurTable table = io::read_ansur(shared + "/data/ansur2");
  const auto& ansur = population::ansur_items();
  std::vector<double> sum(ansur.size()), sum2(ansur.size());
  double n = 0;
  for (const auto& s : table.subjects) {
    if (s.male) continue;
    const auto v = population::ansur_item_values(table, s);
    for (std::size_t k = 0; k < ansur.size(); ++k) sum[k] += v[k], sum2[k] += v[k] * v[k];
    n += 1;
  }
  // The arm's surface-path items are sums of three segments (cervicale-acromion, acromion-
  // olecranon, olecranon-wrist): an item shares a segment with another when both contain it.
  const std::map<std::string, std::set<int>> segments = {
      {"spine_to_shoulder", {0}},         {"spine_to_elbow", {0, 1}},          {"arm_length_spine_wrist", {0, 1, 2}},
      {"arm_length_shoulder_wrist", {1, 2}}, {"arm_length_shoulder_elbow", {1}}};
  auto shares = [&](const std::string& a, const std::string& b) {
    if (!segments.count(a) || !segments.count(b)) return false;
    for (int s : segments.at(a))
      if (segments.at(b).count(s)) return true;
    return false;
  };
  const auto& items = measurer->items();
  int reached = 0, cases = 0, kept_ok = 0, kept_total = 0;
  double worst_kept = 0, total_ms = 0;
  std::vector<double> energies, moves;
  std::printf("%-28s %5s %8s %8s %8s %6s %9s %8s %8s %4s %6s\n", "item", "sd", "before", "target", "after",
              "reach", "worst-kept", "energy", "max-move", "it", "ms");
  for (std::size_t k = 0; k < ansur.size(); ++k) {
    const double mean = sum[k] / n, sd = std::sqrt(sum2[k] / n - mean * mean);
    for (double z : {2.0, -2.0}) {
      adjust::AdjustRequest req;
      adjust::ItemRequest r;
      r.id = ansur[k].id;
      r.value = mean + z * sd;
      req.items.push_back(r);
      for (const auto& info : items)
        if (info.id != r.id && shares(info.id, r.id)) req.items.push_back({info.id, adjust::ItemMode::Free, NAN, 0, 0});
      t0 = Clock::now();
      const adjust::AdjustResult res = adjuster.adjust(t.mesh.V, req);
      const double ms = ms_since(t0);
      total_ms += ms;
      const auto& ir = res.items[static_cast<std::size_t>(measurer->find(r.id))];
      const bool hit = res.reached;  // the target and every kept item within tolerance, no crossing
      // The worst kept item, in its ISO limit (what the test asserts: <= 1).
      double worst = 0;
      std::string worst_id;
      for (std::size_t i = 0; i < items.size(); ++i) {
        const auto& o = res.items[i];
        if (o.mode != adjust::ItemMode::Keep) continue;
        const double limit = items[i].iso_limit > 0 ? items[i].iso_limit : 1.0;
        const double d = std::abs(o.after - o.before) / limit;
        ++kept_total;
        kept_ok += d <= 1.0;
        if (d > worst) worst = d, worst_id = o.id;
      }
      worst_kept = std::max(worst_kept, worst);
      reached += hit;
      ++cases;
      energies.push_back(res.energy);
      moves.push_back(res.max_displacement);
      std::printf("%-28s %+5.0f %8.1f %8.1f %8.1f %6s %9.2f %8.3g %8.1f %4d %6.0f %s%s\n", r.id.c_str(), z, ir.before,
                  r.value, ir.after, hit ? "yes" : "NO", worst, res.energy, res.max_displacement, res.iterations, ms,
                  res.intersections_introduced ? "CROSSES " : "", worst > 1 ? worst_id.c_str() : "");
      for (const auto& p : res.problems)
        if (p.find("cross") != std::string::npos) std::printf("    %s\n", p.c_str());
    }
  }
  std::sort(energies.begin(), energies.end());
  std::sort(moves.begin(), moves.end());
  std::printf("reached %d of %d; kept items within their ISO limit %d of %d (worst %.2f limits); "
              "energy median %.3g max %.3g; max move median %.1f max %.1f mm; mean time %.0f ms\n",
              reached, cases, kept_ok, kept_total, worst_kept, energies[energies.size() / 2], energies.back(),
              moves[moves.size() / 2], moves.back(), total_ms / cases);
  return 0;
}
