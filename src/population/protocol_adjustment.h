// The population's second stage (issue 15): a fitted MakeHuman body, which the target space
// leaves short of its person on many items, adjusted (src/adjust) onto every ANSUR II value of
// its person that the protocol tape measures (body/protocol_tape.h: each item in its ANSUR II
// posture), the tape-only items left free. The adjustment space is the template's smooth
// displacement basis; the tape's weight uses the person's gender's density.
//
// Thread-safety: immutable after construction; adjust() may run on several threads at once.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "adjust/adjuster.h"
#include "io/ansur_table.h"
#include "mesh/tri_mesh.h"

namespace mnk::body {
struct Template;
}

namespace mnk::population {

// The defaults are the measured choice (docs/population.md, "The protocol adjustment"): 93
// near-hard targets need a richer space and more steps than a typical request (400
// eigenfunctions, ~600 modes; 25 steps; an energy bound 10x the adjuster's default, since a fitted
// body may be far from its person).
struct ProtocolAdjustmentOptions {
  ProtocolAdjustmentOptions() {
    basis.eigenfunctions = 400;
    adjuster.max_energy = 1e6;
  }
  // Targets within this fraction of their ISO 20685 limit (adjust::AdjustRequest's knob).
  double tolerance_fraction = 0.25;
  int max_iterations = 25;
  // 0: every item a hard target (within tolerance_fraction of its ISO limit); > 0: soft targets
  // of this weight (adjust::ItemRequest::weight), a least-squares compromise between them.
  double target_weight = 0;
  bool check_intersections = true;
  adjust::BasisOptions basis;
  adjust::AdjusterOptions adjuster;
};

struct ProtocolAdjusted {
  MatrixX3d V_dm;                      // the adjusted body, decimetres (MakeHuman frame)
  adjust::AdjustResult result;         // body frame, every protocol item's report
};

class ProtocolAdjustment {
 public:
  // Loads the template, rig and mirror map from shared_dir and builds the basis and the two
  // adjusters (female and male density): a few seconds, once per build.
  ProtocolAdjustment(const std::string& shared_dir, const ProtocolAdjustmentOptions& options = {});
  ~ProtocolAdjustment();

  // The ANSUR II items the adjustment targets (ids of measure::protocol_items()).
  const std::vector<std::string>& item_ids() const { return ids_; }
  // The person's values of item_ids(), in the items' units, from the ANSUR II row.
  std::vector<double> targets(const io::AnsurTable& table, const io::AnsurSubject& s) const;

  // V_dm: a body in template topology, decimetres. Errors: those of adjust::Adjuster::adjust.
  // A request the space cannot meet is not an error: result.reached is false and says why. An
  // item the tape cannot take on V_dm is left free (its report: mode Free).
  ProtocolAdjusted adjust(const MatrixX3d& V_dm, bool male, const std::vector<double>& targets) const;

  // A body in decimetres (MakeHuman frame) in the tapes' body frame (mm).
  MatrixX3d to_body_frame(const MatrixX3d& V_dm) const;

  const adjust::Adjuster& female_adjuster() const { return *female_; }
  const adjust::Adjuster& male_adjuster() const { return *male_; }

 private:
  ProtocolAdjustmentOptions options_;
  std::shared_ptr<const body::Template> template_;
  std::unique_ptr<const adjust::Adjuster> female_, male_;
  std::vector<std::string> ids_;
  std::vector<std::string> columns_;
  std::vector<double> scales_;
};

}  // namespace mnk::population
