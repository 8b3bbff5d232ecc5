// Measurement-driven body adjustment: given a body in template topology and target values for
// any subset of the tape's items, the smallest smooth deformation (in the thin-plate energy of
// a DeformationBasis) after which the tape reads every target within its tolerance, while the
// items not named stay where they were ("keep"), move freely ("free"), or are pulled toward a
// value with a weight (a soft target).
//
// Method (docs/adjustment.md): Gauss-Newton on the constrained problem
//   min_c  c^T W c + sum_soft ((m_i(c) - t_i) w_i / tol_i)^2   s.t.  m_i(c) = t_i  (targets, keeps)
// in the basis coefficients c, each step solving the linearized problem from the input body
// (so the result is the minimum-energy change, not an accumulation of steps) in its m by m dual
// form, with a backtracking line search that measures values only (gradients are taken at the
// accepted point). The Jacobian dm/dc comes from the measurer's analytic gradients on the body
// at hand where it has them (ItemMeasurer::vertex_gradients); the other rows are finite
// differences through the measurer, taken once at the reference body when the Adjuster is made
// (one measurement per mode) and corrected by Broyden's rank-one update after every step. A
// step whose line search fails becomes a damped (Levenberg-Marquardt) increment from the
// current body, which turns towards the merit's steepest descent as the damping grows.
// The change is bounded (max_energy); targets the bounded space cannot reach, or that pull
// against each other, end as a report (which items, how far, with which items they conflict),
// never as a silent miss. A body the change makes cross itself is refused.
//
// Thread-safety: an Adjuster is immutable after construction; adjust() may run on several
// threads at once.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "adjust/deformation_basis.h"
#include "adjust/item_measurer.h"

namespace mnk::adjust {

enum class ItemMode {
  Keep = 0,    // stays at its value on the input body (within its tolerance)
  Free = 1,    // may change
  Target = 2,  // onto `value` (within its tolerance when weight is 0, else a soft pull)
};

struct ItemRequest {
  std::string id;
  ItemMode mode = ItemMode::Target;
  double value = std::numeric_limits<double>::quiet_NaN();  // Target: in the item's unit
  double weight = 0;  // Target: 0 = must be reached; > 0 = soft, residual costs (weight r / tol)^2
  double tolerance = 0;  // in the item's unit; 0 = tolerance_fraction (keep_tolerance_fraction for
                         // Keep) x the item's ISO limit
};

// Bounds of the knobs (checked by adjust()).
constexpr double kMinToleranceFraction = 0.01, kMaxToleranceFraction = 2.0;
constexpr int kMaxIterations = 50;

struct AdjustRequest {
  std::vector<ItemRequest> items;      // each id at most once
  ItemMode unnamed = ItemMode::Keep;   // the items `items` does not name (Keep or Free)
  // Default tolerance: this fraction of the item's ISO 20685 limit (of 1 kg for weight, which
  // has none). [kMinToleranceFraction, kMaxToleranceFraction].
  double tolerance_fraction = 0.25;
  // Kept items count as unchanged within this fraction of their ISO limit (1: what a measurer
  // can tell apart); the solve still aims at their exact values. Same bounds.
  double keep_tolerance_fraction = 1.0;
  int max_iterations = 10;             // Gauss-Newton steps, [1, kMaxIterations]
  bool check_intersections = true;     // refuse a result that crosses itself where the input did not
  // With check_intersections: a result that crosses itself where the input did not is first
  // repaired locally (crossing_repair.h: the change made uniform in space around the crossing),
  // then measured and reported as usual; only crossings the repair cannot remove refuse it. For
  // many targets at once (a population build), where the solve often folds a thin feature.
  bool repair_intersections = false;
  // A Target or Keep item the tape cannot take on the input body is an error (MeshError) unless
  // this is set: it is then left free, and its report says why (many targets at once, where one
  // unmeasurable item must not cost the rest).
  bool free_unmeasurable = false;
  // Take the Jacobian by finite differences on this body (one measurement of the active items
  // per mode, ~0.5 s) instead of starting from the reference's: for bodies far from the
  // reference when accuracy matters more than time (a population build).
  bool refresh_jacobian = false;
};

struct ItemReport {
  std::string id;
  ItemMode mode = ItemMode::Free;
  double weight = 0;
  double target = 0;     // Target: the value asked for; Keep: the value before; Free: NaN
  double before = 0;     // on the input body (NaN when the tape could not take it)
  double after = 0;      // on the result
  double tolerance = 0;  // Target / Keep
  bool reached = true;   // |after - target| <= tolerance (always true for Free and soft targets)
  std::string note;      // why not reached, the conflicting items, or why the tape failed
};

struct AdjustResult {
  MatrixX3d V;                     // #V by 3, the adjusted body (floor at y = 0 when the input's was)
  std::vector<ItemReport> items;   // every item of the measurer, in its order
  bool reached = false;            // every Target (weight 0) and Keep item within its tolerance
  int iterations = 0;
  int jacobian_refreshes = 0;      // times the Jacobian was taken afresh on the body at hand by
                                   // finite differences (of the items without analytic gradients)
  int differenced_items = 0;       // active items without an analytic gradient on the input body
  int trials = 0;                  // line-search trials (bodies measured to decide a step)
  int trials_refused_early = 0;    // of them, refused before the tape had taken every item
  double energy = 0;               // c^T W c of the change
  bool energy_bounded = false;     // the change hit max_energy (the targets need more)
  double max_displacement = 0;     // mm, largest vertex move
  double rms_displacement = 0;     // mm
  int intersections_introduced = 0;  // after the repair, when asked for
  double repair_radius = 0;          // mm (crossing_repair.h): the radius that repaired the
                                     // crossings the solve made; 0 when it made none
  double repair_share = 1;           // share of the repaired change kept (< 1: a partial change)
  std::vector<std::string> problems;  // one line per unreached item or refused result, in words
};

struct AdjusterOptions {
  // Largest allowed energy of a change: a bound on how far the space may bend a body before the
  // request is declared infeasible. In mm^2 of first-mode amplitude (the thin-plate weight of the
  // smoothest mode is 1). See docs/adjustment.md for how it was chosen.
  double max_energy = 1.0e5;
  double fd_step = 1.0;  // mm (RMS displacement of one mode) for the finite-difference Jacobian
  // Take the Jacobian from the measurer's analytic gradients (ItemMeasurer::vertex_gradients)
  // on every body the solve reaches, differencing only the items that have none; false: the
  // finite-difference Jacobian at the reference, corrected by Broyden updates, for every item.
  bool analytic_gradients = true;
};

class Adjuster {
 public:
  // reference: the body at which the Jacobian is taken (usually the template); its faces are the
  // topology every adjusted body has. Throws TopologyError when the sizes of measurer, basis and
  // reference differ, MeshError when the tape cannot take a measurable item on the reference.
  Adjuster(std::shared_ptr<const ItemMeasurer> measurer, std::shared_ptr<const DeformationBasis> basis,
           const TriMesh& reference, AdjusterOptions options = {});

  // V #V by 3 (template topology, mm, body frame). Errors: TopologyError for a wrong vertex
  // count, InvalidInputError for non-finite coordinates, an unknown (NotFoundError) or repeated
  // item, a non-finite target, a negative weight or tolerance, a target for an item that is not
  // measured on a body (gender, age), or a knob outside its bounds; MeshError when the tape cannot
  // take a Target or Keep item on the input body. An unreachable request is not an error: the
  // result says reached = false and why (problems, per-item notes).
  AdjustResult adjust(const MatrixX3d& V, const AdjustRequest& request) const;

  const ItemMeasurer& measurer() const { return *measurer_; }
  const DeformationBasis& basis() const { return *basis_; }
  const MatrixX3i& faces() const { return faces_; }
  // dm/dc at the reference: #items by #modes (rows of unmeasurable items are zero).
  const Eigen::MatrixXd& reference_jacobian() const { return jacobian_; }
  // dm/dc of `items` on body V by forward differences (rows in the order of `items`; a row is
  // zero along a mode whose step the tape cannot take). m0: the items' values on V.
  Eigen::MatrixXd jacobian_at(const MatrixX3d& V, const std::vector<int>& items,
                              const std::vector<ItemValue>& m0) const;
  // The values of `items` on V and, for each item with an analytic gradient there, its row of
  // dm/dc in J (analytic[k] = 1; other rows are left as they are). False when the measurer has
  // no gradients (or analytic_gradients is off): then nothing is written.
  bool gradient_rows(const MatrixX3d& V, const std::vector<int>& items, std::vector<ItemValue>& values,
                     Eigen::MatrixXd& J, std::vector<char>& analytic) const;

 private:
  std::shared_ptr<const ItemMeasurer> measurer_;
  std::shared_ptr<const DeformationBasis> basis_;
  AdjusterOptions options_;
  MatrixX3i faces_;
  Eigen::MatrixXd jacobian_;
};

const char* item_mode_name(ItemMode m);

}  // namespace mnk::adjust
