#include "adjust/adjuster.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>

#include "adjust/crossing_repair.h"
#include "core/error.h"
#include "io/text_scan.h"
#include "mesh/self_intersection.h"

namespace mnk::adjust {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A hard constraint's variance in the dual system, as a fraction of its tolerance: small enough
// that the linearized step lands within ~1e-4 of the tolerance, large enough to keep the system
// solvable when two constraints coincide (then their common value is a compromise, reported).
constexpr double kHardSigma = 1e-2;
// Two items whose gradients in the space correlate this much move as one: a miss on one of them
// names the other as the likely conflict.
constexpr double kConflictCorrelation = 0.9;
constexpr int kLineSearchHalvings = 4;
constexpr int kMaxRefreshes = 2;
// When a step fails its line search and no row can be refreshed (the rows are analytic, but a
// path's is exact only for its route held, a breadth's only for its extreme vertex held), the
// step becomes a damped increment from the current body (Levenberg-Marquardt, mu x tolerance^2
// on the dual diagonal) with these factors in turn: shorter, and nearer the merit's steepest
// descent, which the rows get right where the full step crosses a kink; a step that succeeds
// goes back to the undamped least-energy step.
constexpr double kFirstDamping = 0.1, kDampingGrowth = 10.0;
constexpr int kMaxDampingLevels = 4;
// A line-search trial is measured a few items at a time, each call one posture's items (their
// posing shared), those with the largest merit terms when last measured first: the first
// kProbeItems of them, then the others. It is refused as soon as the terms measured reach the
// merit to beat (each item's term is non-negative, so the whole tape would refuse it too), and
// a trial that is not refused has every item measured once, as one call would. Most trials of
// a stalled solve are refused by one or two items that jump (docs/population-adjustment.md), so
// a refusal costs a few items and one or two postures instead of the whole tape.
constexpr int kProbeItems = 8;

std::string fmt(double v) { return io::format_double(std::round(v * 100) / 100); }

// One item taking part in the solve.
struct Active {
  int item;        // measurer index
  bool hard;       // Target with weight 0, or Keep
  double target;
  double scale;    // tolerance (hard) or tolerance / weight (soft): the residual's unit
  double tolerance;
};

}  // namespace

const char* item_mode_name(ItemMode m) {
  switch (m) {
    case ItemMode::Keep:
      return "keep";
    case ItemMode::Free:
      return "free";
    case ItemMode::Target:
      return "target";
  }
  return "?";
}

Adjuster::Adjuster(std::shared_ptr<const ItemMeasurer> measurer, std::shared_ptr<const DeformationBasis> basis,
                   const TriMesh& reference, AdjusterOptions options)
    : measurer_(std::move(measurer)), basis_(std::move(basis)), options_(options), faces_(reference.F) {
  const Eigen::Index nv = reference.V.rows();
  if (measurer_->vertex_count() != nv || basis_->vertex_count() != nv)
    throw TopologyError("the measurer has " + std::to_string(measurer_->vertex_count()) + " vertices, the basis " +
                        std::to_string(basis_->vertex_count()) + ", the reference body " + std::to_string(nv));
  if (!(options_.max_energy > 0) || !(options_.fd_step > 0))
    throw InvalidInputError("max_energy and fd_step must be positive");
  const auto& items = measurer_->items();
  std::vector<int> measured;
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].measurable) measured.push_back(static_cast<int>(i));
  const auto m0 = measurer_->measure(reference.V, measured);
  for (std::size_t k = 0; k < measured.size(); ++k)
    if (!std::isfinite(m0[k].value))
      throw MeshError("the tape cannot take " + items[static_cast<std::size_t>(measured[k])].id +
                      " on the reference body: " + m0[k].why);
  // Analytic rows where the measurer has them, finite differences for the others.
  Eigen::MatrixXd Jm = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(measured.size()), basis_->mode_count());
  std::vector<char> analytic(measured.size(), 0);
  std::vector<ItemValue> values;
  gradient_rows(reference.V, measured, values, Jm, analytic);
  std::vector<int> rest;
  std::vector<ItemValue> rest_m0;
  for (std::size_t k = 0; k < measured.size(); ++k)
    if (!analytic[k]) rest.push_back(measured[k]), rest_m0.push_back(m0[k]);
  if (!rest.empty()) {
    const Eigen::MatrixXd Jr = jacobian_at(reference.V, rest, rest_m0);
    for (std::size_t k = 0, q = 0; k < measured.size(); ++k)
      if (!analytic[k]) Jm.row(static_cast<Eigen::Index>(k)) = Jr.row(static_cast<Eigen::Index>(q++));
  }
  jacobian_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(items.size()), basis_->mode_count());
  for (std::size_t k = 0; k < measured.size(); ++k) jacobian_.row(measured[k]) = Jm.row(static_cast<Eigen::Index>(k));
}

bool Adjuster::gradient_rows(const MatrixX3d& V, const std::vector<int>& items, std::vector<ItemValue>& values,
                             Eigen::MatrixXd& J, std::vector<char>& analytic) const {
  analytic.assign(items.size(), 0);
  std::vector<measure::ItemGradient> g;
  if (!options_.analytic_gradients || !measurer_->vertex_gradients(V, items, values, g)) return false;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (!g[k].available || !std::isfinite(values[k].value)) continue;
    J.row(static_cast<Eigen::Index>(k)) = basis_->project(g[k].d).transpose();
    analytic[k] = 1;
  }
  return true;
}

Eigen::MatrixXd Adjuster::jacobian_at(const MatrixX3d& V0, const std::vector<int>& items,
                                      const std::vector<ItemValue>& m0) const {
  // Forward differences, one measurement per mode: mode j moves one axis by one function.
  const Eigen::Index n = basis_->mode_count();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(items.size()), n);
  MatrixX3d V = V0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const int a = basis_->axis(j);
    const auto f = basis_->functions(a).col(j - basis_->first_mode(a));
    V.col(a) += options_.fd_step * f;
    const auto m1 = measurer_->measure(V, items);
    V.col(a) = V0.col(a);
    for (std::size_t k = 0; k < items.size(); ++k)
      // An item the step loses keeps a zero derivative along this mode (Broyden corrects it).
      if (std::isfinite(m1[k].value) && std::isfinite(m0[k].value))
        J(static_cast<Eigen::Index>(k), j) = (m1[k].value - m0[k].value) / options_.fd_step;
  }
  return J;
}

AdjustResult Adjuster::adjust(const MatrixX3d& V0, const AdjustRequest& request) const {
  const auto& items = measurer_->items();
  const Eigen::Index nv = basis_->vertex_count();
  if (V0.rows() != nv)
    throw TopologyError("the body has " + std::to_string(V0.rows()) + " vertices, the template topology " +
                        std::to_string(nv));
  if (!V0.allFinite()) throw InvalidInputError("the body has non-finite coordinates");
  if (!(request.tolerance_fraction >= kMinToleranceFraction && request.tolerance_fraction <= kMaxToleranceFraction))
    throw InvalidInputError("tolerance_fraction must be in [" + io::format_double(kMinToleranceFraction) + ", " +
                            io::format_double(kMaxToleranceFraction) + "]");
  if (!(request.keep_tolerance_fraction >= kMinToleranceFraction &&
        request.keep_tolerance_fraction <= kMaxToleranceFraction))
    throw InvalidInputError("keep_tolerance_fraction must be in [" + io::format_double(kMinToleranceFraction) + ", " +
                            io::format_double(kMaxToleranceFraction) + "]");
  if (request.max_iterations < 1 || request.max_iterations > kMaxIterations)
    throw InvalidInputError("max_iterations must be in [1, " + std::to_string(kMaxIterations) + "]");
  if (request.unnamed == ItemMode::Target)
    throw InvalidInputError("items not named can only be kept or left free, not targeted");

  // Every item's mode, from the request (checked) or the default for unnamed ones.
  std::vector<ItemMode> mode(items.size(), request.unnamed);
  std::vector<const ItemRequest*> asked(items.size(), nullptr);
  for (const auto& r : request.items) {
    const int i = measurer_->find(r.id);
    if (i < 0) throw NotFoundError("unknown item '" + r.id + "' (manikin measure --list shows the items)");
    if (asked[static_cast<std::size_t>(i)]) throw InvalidInputError("item '" + r.id + "' is named twice");
    if (r.mode == ItemMode::Target && !std::isfinite(r.value))
      throw InvalidInputError("item '" + r.id + "' has a non-finite target");
    if (!(r.weight >= 0) || !std::isfinite(r.weight))
      throw InvalidInputError("item '" + r.id + "' has a negative or non-finite weight");
    if (!(r.tolerance >= 0) || !std::isfinite(r.tolerance))
      throw InvalidInputError("item '" + r.id + "' has a negative or non-finite tolerance");
    if (!items[static_cast<std::size_t>(i)].measurable && r.mode != ItemMode::Free)
      throw InvalidInputError("item '" + r.id + "' is not measured on a body (a model input): it cannot be " +
                              item_mode_name(r.mode) + (r.mode == ItemMode::Keep ? "ed" : "ed"));
    asked[static_cast<std::size_t>(i)] = &r;
    mode[static_cast<std::size_t>(i)] = r.mode;
  }
  std::vector<int> measured;
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].measurable) measured.push_back(static_cast<int>(i));
  else mode[i] = ItemMode::Free;

  AdjustResult out;
  // The input body's values, with their analytic gradients in the same pass when there are.
  std::vector<ItemValue> before;
  Eigen::MatrixXd J_before = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(measured.size()), basis_->mode_count());
  std::vector<char> exact_before;
  const bool analytic = gradient_rows(V0, measured, before, J_before, exact_before);
  if (!analytic) before = measurer_->measure(V0, measured);
  std::vector<int> measured_index(items.size(), -1);  // item -> its position in `measured`
  for (std::size_t k = 0; k < measured.size(); ++k) measured_index[static_cast<std::size_t>(measured[k])] = static_cast<int>(k);
  std::vector<double> before_value(items.size(), kNaN);
  std::vector<std::string> unmeasurable_note(items.size());  // free_unmeasurable: why an item was freed
  std::vector<Active> active;
  for (std::size_t k = 0; k < measured.size(); ++k) {
    const auto i = static_cast<std::size_t>(measured[k]);
    before_value[i] = before[k].value;
    if (mode[i] == ItemMode::Free) continue;
    if (!std::isfinite(before[k].value)) {
      if (!request.free_unmeasurable)
        throw MeshError("the tape cannot take " + items[i].id + " on the input body (" + before[k].why +
                        "): it can only be left free");
      mode[i] = ItemMode::Free;
      unmeasurable_note[i] = "the tape cannot take it on the input body (" + before[k].why + "): left free";
      continue;
    }
    const ItemRequest* r = asked[i];
    const double limit = items[i].iso_limit > 0 ? items[i].iso_limit : 1.0;
    const double fraction = mode[i] == ItemMode::Keep ? request.keep_tolerance_fraction : request.tolerance_fraction;
    const double tol = r && r->tolerance > 0 ? r->tolerance : fraction * limit;
    Active a;
    a.item = measured[k];
    a.tolerance = tol;
    a.hard = mode[i] == ItemMode::Keep || r->weight == 0;
    a.target = mode[i] == ItemMode::Keep ? before[k].value : r->value;
    a.scale = a.hard ? tol : tol / r->weight;
    active.push_back(a);
  }

  const auto na = static_cast<Eigen::Index>(active.size());
  const Eigen::Index n = basis_->mode_count();
  const Eigen::VectorXd Winv = basis_->weights().cwiseInverse();
  Eigen::MatrixXd J(na, n);
  std::vector<int> active_items;
  Eigen::VectorXd target(na), sigma2(na), scale(na);
  for (Eigen::Index a = 0; a < na; ++a) active_items.push_back(active[static_cast<std::size_t>(a)].item);
  if (request.refresh_jacobian && na > 0) {
    std::vector<ItemValue> m0;
    for (int i : active_items) m0.push_back({before_value[static_cast<std::size_t>(i)], ""});
    J = jacobian_at(V0, active_items, m0);
  }
  for (Eigen::Index a = 0; a < na; ++a) {
    const Active& ac = active[static_cast<std::size_t>(a)];
    if (!request.refresh_jacobian) J.row(a) = jacobian_.row(ac.item);
    target[a] = ac.target;
    scale[a] = ac.scale;
    sigma2[a] = ac.hard ? std::pow(kHardSigma * ac.tolerance, 2) : ac.scale * ac.scale;
  }
  // exact[a]: row a of J is the analytic derivative on the current body (else it is the
  // reference's finite differences, or a refresh's, corrected by Broyden's updates).
  std::vector<char> exact(static_cast<std::size_t>(na), 0);
  for (Eigen::Index a = 0; a < na && analytic; ++a) {
    const auto k = static_cast<std::size_t>(measured_index[static_cast<std::size_t>(active_items[static_cast<std::size_t>(a)])]);
    if (exact_before[k]) J.row(a) = J_before.row(static_cast<Eigen::Index>(k)), exact[static_cast<std::size_t>(a)] = 1;
  }
  for (char e : exact) out.differenced_items += e ? 0 : 1;
  // The active items' values on V; with analytic gradients also their rows (Jt, exact_t).
  auto measure_active = [&](const MatrixX3d& V, Eigen::VectorXd& m, Eigen::MatrixXd* Jt, std::vector<char>* exact_t) {
    std::vector<ItemValue> r;
    if (Jt) gradient_rows(V, active_items, r, *Jt, *exact_t);
    else r = measurer_->measure(V, active_items);
    m.resize(na);
    for (Eigen::Index a = 0; a < na; ++a) m[a] = r[static_cast<std::size_t>(a)].value;
    return m.allFinite();
  };
  auto merit = [&](const Eigen::VectorXd& m) { return ((m - target).cwiseQuotient(scale)).squaredNorm(); };
  // Each active item's merit term when it was last measured: which items a trial probes first.
  Eigen::VectorXd last_terms = Eigen::VectorXd::Zero(na);
  auto note_terms = [&](const Eigen::VectorXd& m) {
    if (m.allFinite()) last_terms = (m - target).cwiseQuotient(scale).cwiseAbs2();
  };
  // The active items' values on the trial body Vt into m (kProbeItems); false when refused
  // before every item was measured: one of them cannot be taken, or their terms reach f0.
  auto measure_trial = [&](const MatrixX3d& Vt, double f0, Eigen::VectorXd& m) {
    m.setConstant(na, kNaN);
    std::vector<Eigen::Index> order(static_cast<std::size_t>(na));
    for (Eigen::Index a = 0; a < na; ++a) order[static_cast<std::size_t>(a)] = a;
    std::stable_sort(order.begin(), order.end(),
                     [&](Eigen::Index x, Eigen::Index y) { return last_terms[x] > last_terms[y]; });
    std::vector<char> taken(order.size(), 0);  // per entry of order
    double partial = 0;
    // The margin keeps the decision the full sum's whatever the order of the additions.
    const double bar = f0 * (1 + 1e-12);
    for (std::size_t first = 0; first < order.size(); ++first) {
      if (taken[first]) continue;
      const std::size_t tier_end = first < static_cast<std::size_t>(kProbeItems) ? std::min<std::size_t>(kProbeItems, order.size()) : order.size();
      const std::string& posture = items[static_cast<std::size_t>(active_items[static_cast<std::size_t>(order[first])])].posture;
      std::vector<int> group;
      std::vector<Eigen::Index> at;
      for (std::size_t k = first; k < tier_end; ++k) {
        const int i = active_items[static_cast<std::size_t>(order[k])];
        if (taken[k] || items[static_cast<std::size_t>(i)].posture != posture) continue;
        taken[k] = 1;
        group.push_back(i);
        at.push_back(order[k]);
      }
      const std::vector<ItemValue> r = measurer_->measure(Vt, group);
      for (std::size_t k = 0; k < at.size(); ++k) {
        if (!std::isfinite(r[k].value)) return false;
        m[at[k]] = r[k].value;
        last_terms[at[k]] = std::pow((r[k].value - target[at[k]]) / scale[at[k]], 2);
        partial += last_terms[at[k]];
      }
      if (partial >= bar) return false;
    }
    return true;
  };
  // The body of coefficients c + t step from D(c) and D(step): the displacement is linear in the
  // coefficients, so a line search forms D(step) once instead of D(c + t step) per trial.
  auto body_at = [&](const MatrixX3d& Dc, double t, const MatrixX3d& Dstep) {
    MatrixX3d V = V0 + Dc + t * Dstep;
    V.col(1).array() += V0.col(1).minCoeff() - V.col(1).minCoeff();
    return V;
  };
  auto done = [&](const Eigen::VectorXd& m) {
    for (Eigen::Index a = 0; a < na; ++a)
      if (active[static_cast<std::size_t>(a)].hard && std::abs(m[a] - target[a]) > active[static_cast<std::size_t>(a)].tolerance)
        return false;
    return true;
  };

  Eigen::VectorXd c = Eigen::VectorXd::Zero(n), m(na);
  for (Eigen::Index a = 0; a < na; ++a) m[a] = before_value[static_cast<std::size_t>(active[static_cast<std::size_t>(a)].item)];
  note_terms(m);
  MatrixX3d V = V0;
  MatrixX3d Dc = MatrixX3d::Zero(nv, 3);  // D(c)
  Eigen::MatrixXd G;  // J W^-1 J^T of the last step
  int refreshes = 0;
  Eigen::VectorXd energy_share;  // per active item, when the bound was hit
  bool soft = false;
  for (const Active& ac : active) soft = soft || !ac.hard;
  double last_gain = 1.0;  // relative merit decrease of the last step
  double damping = 0;      // mu of the current step (0: the exact linearized constraints)
  int damping_level = 0;
  for (int it = 0; it < request.max_iterations && na > 0; ++it) {
    // Hard constraints within tolerance; soft ones pulled until a step gains little.
    if (done(m) && (!soft || (it > 0 && last_gain < 1e-3))) break;
    // The linearized problem from the input body: c' = W^-1 J^T y, (J W^-1 J^T + S) y = t - m + J c.
    const Eigen::MatrixXd JW = J * Winv.asDiagonal();
    G = JW * J.transpose();
    const Eigen::VectorXd rhs = target - m + J * c;
    auto solve = [&](double mu, const Eigen::VectorXd& b) {
      Eigen::MatrixXd A = G;
      A.diagonal() += sigma2 + mu * scale.cwiseProduct(scale);
      return Eigen::VectorXd(A.ldlt().solve(b));
    };
    // Undamped, the step goes to the least-energy change from the input body that meets the
    // linearized targets. Damped, it is an increment from the current body towards the targets
    // alone, (G + S + mu T^2) y = t - m, c' = c + W^-1 J^T y: as mu grows it turns towards the
    // merit's steepest descent and shortens, so that a small enough step lowers the merit
    // wherever the rows are right (damping the whole least-energy solve instead would pull the
    // step back towards the input body, where the merit is higher).
    Eigen::VectorXd y = damping > 0 ? solve(damping, target - m) : solve(0, rhs);
    Eigen::VectorXd c_new = damping > 0 ? Eigen::VectorXd(c + JW.transpose() * y) : Eigen::VectorXd(JW.transpose() * y);
    // Bound the change: when the exact step needs more energy than allowed, soften every
    // constraint alike (mu x its tolerance^2) until the step fits, so that the misses are the
    // tolerance-weighted least-squares compromise rather than a cut-off that breaks the kept items.
    if (basis_->energy(c_new) > options_.max_energy) {
      out.energy_bounded = true;
      // Where the energy goes: item a's own part of the step, W^-1 J_a^T y_a, has energy
      // y_a^2 G_aa; the shares of their sum name the items that ask for the most.
      energy_share = y.cwiseProduct(y).cwiseProduct(G.diagonal());
      energy_share /= std::max(energy_share.sum(), 1e-300);
      double lo = 0, hi = 1e-6;
      while (basis_->energy(JW.transpose() * solve(hi, rhs)) > options_.max_energy && hi < 1e12) lo = hi, hi *= 10;
      for (int b = 0; b < 40; ++b) {
        const double mid = std::sqrt(std::max(lo, 1e-12) * hi);
        (basis_->energy(JW.transpose() * solve(mid, rhs)) > options_.max_energy ? lo : hi) = mid;
      }
      y = solve(hi, rhs);
      c_new = JW.transpose() * y;
    }
    // Backtracking: take the longest of 1, 1/2, 1/4, ... that the tape can measure and that
    // lowers the merit.
    const double f0 = merit(m);
    Eigen::VectorXd step = c_new - c, m_try;
    const MatrixX3d Dstep = basis_->displacement(step);
    double t = 1.0;
    bool accepted = false;
    MatrixX3d V_try;
    Eigen::MatrixXd J_try;
    std::vector<char> exact_try;
    for (int h = 0; h <= kLineSearchHalvings; ++h, t *= 0.5) {
      V_try = body_at(Dc, t, Dstep);
      ++out.trials;
      // Values only: a trial the merit refuses needs no gradients (a stalled solve tries up to
      // 25 of them before it stops).
      if (!measure_trial(V_try, f0, m_try)) {
        ++out.trials_refused_early;
        continue;
      }
      if (merit(m_try) < f0) {
        accepted = true;
        break;
      }
    }
    if (accepted && analytic) {
      J_try = J;
      // The same values as the trial's (one tape, one body); a body whose gradient pass cannot
      // take an item is a refused trial like any other.
      accepted = measure_active(V_try, m_try, &J_try, &exact_try) && merit(m_try) < f0;
    }
    if (!accepted) {
      // The Jacobian carried over from the reference (and Broyden's updates) no longer
      // describes this body: take it afresh here, once per kMaxRefreshes, and try again. With
      // analytic gradients only the differenced rows can be stale.
      const bool stale = std::find(exact.begin(), exact.end(), 0) != exact.end();
      if (refreshes >= kMaxRefreshes || !stale) {
        if (damping_level == kMaxDampingLevels) break;
        ++damping_level;
        damping = damping > 0 ? damping * kDampingGrowth : kFirstDamping;
        --it;
        continue;
      }
      ++refreshes;
      std::vector<int> rest;
      std::vector<ItemValue> m0;
      for (Eigen::Index a = 0; a < na; ++a)
        if (!exact[static_cast<std::size_t>(a)]) rest.push_back(active_items[static_cast<std::size_t>(a)]), m0.push_back({m[a], ""});
      const Eigen::MatrixXd Jr = jacobian_at(V, rest, m0);
      for (Eigen::Index a = 0, q = 0; a < na; ++a)
        if (!exact[static_cast<std::size_t>(a)]) J.row(a) = Jr.row(q++);
      --it;
      continue;
    }
    last_gain = (f0 - merit(m_try)) / std::max(f0, 1e-300);
    if (damping > 0) damping = damping_level = 0;  // back to the exact constraints once a step succeeds
    const Eigen::VectorXd dc = t * step;
    // Broyden's update: the Jacobian along the step becomes what the tape just saw; the rows
    // with an analytic gradient on the new body take it instead.
    J += ((m_try - m) - J * dc) * dc.transpose() / dc.squaredNorm();
    if (analytic) {
      for (Eigen::Index a = 0; a < na; ++a)
        if (exact_try[static_cast<std::size_t>(a)]) J.row(a) = J_try.row(a);
      exact = exact_try;
    }
    c += dc;
    // D(c + t step) = D(c) + t D(step), as the trial body was formed: one 13,380 x 600 product
    // per step fewer (equal to D(c) up to rounding).
    Dc += t * Dstep;
    m = m_try;
    V = std::move(V_try);
    out.iterations = it + 1;
  }
  out.jacobian_refreshes = refreshes;
  // The crossings the change introduced (the input's own taken only when the result has any),
  // repaired when asked for: once here, and the report below tells them.
  std::vector<std::pair<int32_t, int32_t>> introduced;
  if (request.check_intersections) {
    const auto after_pairs = self_intersections(V, faces_);
    if (!after_pairs.empty()) {
      const auto input_pairs = self_intersections(V0, faces_);
      introduced = introduced_intersections(input_pairs, after_pairs);
      if (!introduced.empty() && request.repair_intersections) {
        CrossingRepair repair = repair_introduced_crossings(V0, V, faces_, input_pairs, introduced);
        out.repair_radius = repair.radius;
        out.repair_share = repair.share;
        V = std::move(repair.V);
        introduced.clear();  // the repair leaves none (a share of the change when it must)
        measure_active(V, m, nullptr, nullptr);
      }
    }
  }

  out.V = std::move(V);
  out.energy = basis_->energy(c);
  const MatrixX3d D = out.V - V0;
  out.max_displacement = D.rowwise().norm().maxCoeff();
  out.rms_displacement = std::sqrt(D.squaredNorm() / static_cast<double>(nv));

  // The report: every item measured on the result (the active ones were, by the last step).
  std::vector<ItemValue> after(measured.size());
  {
    std::vector<int> rest, rest_k;
    for (std::size_t k = 0; k < measured.size(); ++k)
      if (mode[static_cast<std::size_t>(measured[k])] == ItemMode::Free) rest.push_back(measured[k]), rest_k.push_back(static_cast<int>(k));
    for (Eigen::Index a = 0; a < na; ++a)
      after[static_cast<std::size_t>(measured_index[static_cast<std::size_t>(active_items[static_cast<std::size_t>(a)])])].value = m[a];
    const auto r = rest.empty() ? std::vector<ItemValue>{} : measurer_->measure(out.V, rest);
    for (std::size_t q = 0; q < rest.size(); ++q) after[static_cast<std::size_t>(rest_k[q])] = r[q];
  }
  out.items.resize(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    ItemReport& r = out.items[i];
    r.id = items[i].id;
    r.mode = mode[i];
    r.target = kNaN;
    r.before = before_value[i];
    r.after = kNaN;
    r.tolerance = 0;
  }
  for (std::size_t k = 0; k < measured.size(); ++k) {
    ItemReport& r = out.items[static_cast<std::size_t>(measured[k])];
    r.after = after[k].value;
    if (!std::isfinite(r.after)) r.note = "the tape cannot take it on the result: " + after[k].why;
    const auto& freed = unmeasurable_note[static_cast<std::size_t>(measured[k])];
    if (!freed.empty()) r.note = freed;
  }
  out.reached = true;
  std::vector<std::pair<double, std::string>> kept_misses;  // (miss in tolerances, "id +miss")
  for (Eigen::Index a = 0; a < na; ++a) {
    const Active& ac = active[static_cast<std::size_t>(a)];
    ItemReport& r = out.items[static_cast<std::size_t>(ac.item)];
    r.target = ac.target;
    r.tolerance = ac.tolerance;
    r.weight = ac.hard ? 0 : ac.tolerance / ac.scale;
    if (!ac.hard) continue;
    const double miss = r.after - r.target;
    r.reached = std::isfinite(miss) && std::abs(miss) <= ac.tolerance;
    if (r.reached) continue;
    out.reached = false;
    std::string note = std::string(ac.item >= 0 && r.mode == ItemMode::Keep ? "kept at " : "asked for ") +
                       fmt(r.target) + " " + items[static_cast<std::size_t>(ac.item)].unit + ", got " +
                       fmt(r.after) + " (" + (miss > 0 ? "+" : "") + fmt(miss) + ", tolerance " + fmt(ac.tolerance) + ")";
    // The items whose gradients in the space move with this one's: the likely conflicts.
    std::vector<std::string> with;
    if (G.rows() == na)
      for (Eigen::Index b = 0; b < na; ++b) {
        if (b == a || !(G(a, a) > 0 && G(b, b) > 0)) continue;
        if (std::abs(G(a, b)) / std::sqrt(G(a, a) * G(b, b)) >= kConflictCorrelation)
          with.push_back(items[static_cast<std::size_t>(active[static_cast<std::size_t>(b)].item)].id);
      }
    if (!with.empty()) {
      note += "; moves with";
      for (const auto& w : with) note += " " + w;
    }
    r.note = note;
    if (r.mode == ItemMode::Target) {
      out.problems.push_back(r.id + ": " + note);
    } else {
      kept_misses.emplace_back(std::abs(miss) / ac.tolerance, r.id + " " + (miss > 0 ? "+" : "") + fmt(miss));
    }
  }
  if (!kept_misses.empty()) {
    std::sort(kept_misses.rbegin(), kept_misses.rend());
    std::string line = std::to_string(kept_misses.size()) + " kept item" + (kept_misses.size() > 1 ? "s" : "") +
                       " moved beyond tolerance, the most:";
    for (std::size_t q = 0; q < std::min<std::size_t>(3, kept_misses.size()); ++q) line += " " + kept_misses[q].second;
    out.problems.push_back(line);
  }
  if (!out.reached && out.energy_bounded && energy_share.size() == na) {
    // The items that need most of the energy the bound refused: the conflict's parties.
    std::vector<std::pair<double, Eigen::Index>> shares;
    for (Eigen::Index b = 0; b < na; ++b) shares.emplace_back(energy_share[b], b);
    std::sort(shares.rbegin(), shares.rend());
    std::string line = "the change needs more than its bound (max_energy " + fmt(options_.max_energy) +
                       "), most of it for";
    for (std::size_t q = 0; q < std::min<std::size_t>(3, shares.size()); ++q)
      if (shares[q].first >= 0.05)
        line += " " + items[static_cast<std::size_t>(active[static_cast<std::size_t>(shares[q].second)].item)].id +
                " (" + std::to_string(static_cast<int>(std::lround(100 * shares[q].first))) + "%)";
    out.problems.push_back(line);
  }
  if (request.check_intersections) {
    out.intersections_introduced = static_cast<int>(introduced.size());
    if (!introduced.empty()) {
      out.reached = false;
      out.problems.push_back("the change makes the body cross itself (" + std::to_string(introduced.size()) +
                             " pairs of triangles, e.g. faces " + std::to_string(introduced[0].first) + " and " +
                             std::to_string(introduced[0].second) + ")");
    }
  }
  return out;
}

}  // namespace mnk::adjust
