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
  struct Slider {
    const char* group;
    const char* name;
    const char* lo = "decr";
    const char* hi = "incr";
  };
  const Slider sliders[] = {
      // Trunk breadth/depth and shape: chest, waist, hip girths, shoulder breadth, trunk length.
      {"torso", "torso-scale-depth"},
      {"torso", "torso-scale-horiz"},
      {"torso", "torso-vshape"},
      {"hip", "hip-scale-depth"},
      {"hip", "hip-scale-horiz"},
      {"stomach", "stomach-pregnant"},
      {"buttocks", "buttocks-volume"},
      {"breast", "breast-volume-vert", "down", "up"},
      // Head breadth, length and height, face length, neck base.
      {"head", "head-scale-depth"},
      {"head", "head-scale-horiz"},
      {"head", "head-scale-vert"},
      {"chin", "chin-height"},
      {"neck", "neck-scale-horiz"},
  };
  for (const Slider& s : sliders) m.push_back(pair(s.group, s.name, s.lo, s.hi));
  // Foot length, arm breadth (bideltoid), leg length split.
  for (const char* part : {"foot-scale-depth", "upperarm-shoulder-muscle", "lowerleg-scale-vert"})
    m.push_back(both_sides("armslegs", part));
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
