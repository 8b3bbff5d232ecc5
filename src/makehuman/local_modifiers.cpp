#include "makehuman/local_modifiers.h"

#include <set>

namespace mnk::makehuman {
namespace {

LocalModifier pair(const std::string& group, const std::string& name, const char* lo = "decr",
                   const char* hi = "incr") {
  return {name, {group + "/" + name + "-" + lo}, {group + "/" + name + "-" + hi}};
}

// A symmetric slider over "l-<part>" and "r-<part>".
LocalModifier both_sides(const std::string& group, const std::string& part, const char* lo = "decr",
                         const char* hi = "incr") {
  return {part,
          {group + "/l-" + part + "-" + lo, group + "/r-" + part + "-" + lo},
          {group + "/l-" + part + "-" + hi, group + "/r-" + part + "-" + hi}};
}

std::vector<LocalModifier> make_fitting_modifiers() {
  std::vector<LocalModifier> m;
  // The measure-* sliders were made by MakeHuman's artists to change one tape measure each.
  // Left out: upperarm, wrist, calf and knee circumferences, which no fitted item constrains
  // (free sliders would only follow Jacobian noise).
  for (const char* item : {"neck-circ", "neck-height", "upperarm-length", "lowerarm-length",
                           "frontchest-dist", "bust-circ", "underbust-circ", "waist-circ",
                           "napetowaist-dist", "waisttohip-dist", "shoulder-dist", "hips-circ",
                           "upperleg-height", "thigh-circ", "lowerleg-height", "ankle-circ"})
    m.push_back(pair("measure", std::string("measure-") + item));
  // Trunk breadth/depth and shape: chest, waist, hip girths, shoulder breadth, trunk length.
  m.push_back(pair("torso", "torso-scale-depth"));
  m.push_back(pair("torso", "torso-scale-horiz"));
  m.push_back(pair("torso", "torso-vshape"));
  m.push_back(pair("hip", "hip-scale-depth"));
  m.push_back(pair("hip", "hip-scale-horiz"));
  m.push_back(pair("stomach", "stomach-pregnant"));
  m.push_back(pair("buttocks", "buttocks-volume"));
  m.push_back(pair("breast", "breast-volume-vert", "down", "up"));
  // Head breadth, length and height, face length, neck base.
  m.push_back(pair("head", "head-scale-depth"));
  m.push_back(pair("head", "head-scale-horiz"));
  m.push_back(pair("head", "head-scale-vert"));
  m.push_back(pair("chin", "chin-height"));
  m.push_back(pair("neck", "neck-scale-horiz"));
  // Foot length, arm breadth (bideltoid), leg length split.
  m.push_back(both_sides("armslegs", "foot-scale-depth"));
  m.push_back(both_sides("armslegs", "upperarm-shoulder-muscle"));
  m.push_back(both_sides("armslegs", "lowerleg-scale-vert"));
  return m;
}

}  // namespace

const std::vector<LocalModifier>& fitting_modifiers() {
  static const std::vector<LocalModifier> modifiers = make_fitting_modifiers();
  return modifiers;
}

std::vector<std::string> modifier_target_names(const std::vector<LocalModifier>& modifiers) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const auto& mod : modifiers)
    for (const auto* side : {&mod.lower, &mod.upper})
      for (const auto& t : *side)
        if (seen.insert(t).second) names.push_back(t);
  return names;
}

}  // namespace mnk::makehuman
