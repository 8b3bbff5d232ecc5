// Left/right mirroring of item definitions for the symmetry checks (symmetry_test.cpp,
// protocol_items_test.cpp): the landmark and joint names of one side become the other side's.
#pragma once

#include <string>

#include "measure/items.h"

namespace mnk::test {

// "x_l" <-> "x_r" and "joint_l_x" <-> "joint_r_x"; any other id is returned unchanged.
inline std::string swap_side(const std::string& id) {
  if (id.size() > 2 && id.substr(id.size() - 2) == "_l") return id.substr(0, id.size() - 2) + "_r";
  if (id.size() > 2 && id.substr(id.size() - 2) == "_r") return id.substr(0, id.size() - 2) + "_l";
  for (const char* j : {"joint_l_", "joint_r_"})
    if (id.rfind(j, 0) == 0) return std::string(j[6] == 'l' ? "joint_r_" : "joint_l_") + id.substr(8);
  return id;
}

// Mirrors the landmarks of p in place; true when any of them has a side.
inline bool mirror(measure::PointRef& p) {
  bool changed = false;
  for (auto& id : p.landmarks) {
    const std::string s = swap_side(id);
    changed |= s != id;
    id = s;
  }
  return changed;
}

}  // namespace mnk::test
