#include "skeleton/body_parts.h"

#include <array>
#include <string>

#include "core/error.h"

namespace mnk::skeleton {
namespace {

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool ends_with(std::string_view s, std::string_view p) {
  return s.size() >= p.size() && s.substr(s.size() - p.size()) == p;
}

}  // namespace

std::string_view body_part_name(BodyPart part) {
  static constexpr std::array<std::string_view, kBodyPartCount> names = {
      "head",    "neck",    "torso",     "shoulder_l", "shoulder_r", "upper_arm_l", "upper_arm_r",
      "forearm_l", "forearm_r", "hand_l", "hand_r",     "thigh_l",    "thigh_r",     "shank_l",
      "shank_r", "foot_l",  "foot_r"};
  return names.at(static_cast<std::size_t>(part));
}

BodyPart bone_part(std::string_view name) {
  struct Limb {
    std::string_view prefix;
    BodyPart left;
  };
  static constexpr Limb limbs[] = {
      {"clavicle", BodyPart::ShoulderL}, {"shoulder", BodyPart::ShoulderL}, {"upperarm", BodyPart::UpperArmL},
      {"lowerarm", BodyPart::ForearmL},  {"wrist", BodyPart::HandL},        {"metacarpal", BodyPart::HandL},
      {"finger", BodyPart::HandL},       {"upperleg", BodyPart::ThighL},    {"lowerleg", BodyPart::ShankL},
      {"foot", BodyPart::FootL},         {"toe", BodyPart::FootL}};
  for (const Limb& l : limbs) {
    if (!starts_with(name, l.prefix)) continue;
    if (ends_with(name, ".L")) return l.left;
    if (ends_with(name, ".R")) return static_cast<BodyPart>(static_cast<int>(l.left) + 1);
    throw InvalidInputError("bone '" + std::string(name) + "' is a limb bone without a .L/.R side");
  }
  if (starts_with(name, "neck")) return BodyPart::Neck;
  if (name == "root" || starts_with(name, "spine") || starts_with(name, "pelvis") || starts_with(name, "breast"))
    return BodyPart::Torso;
  return BodyPart::Head;
}

double BodyPartMap::part_weight(const SkinWeights& w, std::size_t v, BodyPart part) const {
  double s = 0;
  for (const Influence* i = w.begin(v); i != w.end(v); ++i)
    if (bone_part[i->bone] == part) s += i->weight;
  return s;
}

BodyPartMap body_parts(const Rig& rig, const SkinWeights& weights) {
  BodyPartMap m;
  for (const auto& b : rig.bones) m.bone_part.push_back(bone_part(b.name));
  m.vertex_part.resize(weights.vertex_count());
  for (std::size_t v = 0; v < weights.vertex_count(); ++v) {
    std::array<double, kBodyPartCount> sum{};
    for (const Influence* i = weights.begin(v); i != weights.end(v); ++i)
      sum[static_cast<std::size_t>(m.bone_part[i->bone])] += i->weight;
    std::size_t best = 0;
    for (std::size_t p = 1; p < sum.size(); ++p)
      if (sum[p] > sum[best]) best = p;
    m.vertex_part[v] = static_cast<BodyPart>(best);
  }
  return m;
}

}  // namespace mnk::skeleton
