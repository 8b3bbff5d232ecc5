// A MakeHuman body from macro variables and local sliders:
//   V = base + sum_t w_t(macro) delta_t + sum_j |s_j| delta_{j, sign(s_j)}
// with the hat-function products of macro_weights.h and the signed local sliders of
// local_modifiers.h. Immutable after construction; compose() may run on many threads.
#pragma once

#include <string>
#include <vector>

#include "makehuman/local_modifiers.h"
#include "makehuman/macro_weights.h"
#include "makehuman/target_library.h"

namespace mnk::makehuman {

struct BodyParams {
  MacroParams macro;
  std::vector<double> local;  // one slider in [-1, 1] per modifier of the model
};

struct BodyModelOptions {
  double min_age_years = 11.0;  // macro targets of younger categories (babies) are not loaded
  int threads = 2;              // reader threads at load time
  // Vertices composed: the body (13,380), or up to all of base.obj (19,158) to include the
  // helper geometry (joint cubes) the targets move as well.
  int64_t vertex_count = kBodyVertexCount;
};

class BodyModel {
 public:
  // `makehuman_dir` is ../shared/data/makehuman-hm08. Loads every macro target for ages
  // >= options.min_age_years and every target of `modifiers`.
  BodyModel(const std::string& makehuman_dir, std::vector<LocalModifier> modifiers,
            const BodyModelOptions& options = {});

  const TriMesh& neutral() const { return library_.body(); }
  const std::vector<LocalModifier>& modifiers() const { return modifiers_; }
  std::size_t local_count() const { return modifiers_.size(); }
  const TargetLibrary& library() const { return library_; }
  // The index of a modifier by name; NotFoundError when the model has none of that name.
  std::size_t modifier_index(const std::string& name) const;

  // Writes the body into V (#options.vertex_count by 3, resized; the body's 13,380 first). RangeError on a slider out of range or
  // a local vector of the wrong length; NotFoundError when the macro values need a target
  // that was not loaded (an age below min_age_years).
  void compose(const BodyParams& p, MatrixX3d& V) const;
  MatrixX3d compose(const BodyParams& p) const;

 private:
  struct Resolved {
    std::vector<int> lower, upper;  // target ids
  };
  TargetLibrary library_;
  std::vector<LocalModifier> modifiers_;
  std::vector<Resolved> resolved_;
};

}  // namespace mnk::makehuman
