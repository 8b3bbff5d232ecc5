// Local shape modifiers: signed sliders over pairs of MakeHuman targets (decr/incr, down/up,
// ...). A slider s in [-1, 1] adds the `lower` targets with weight -s when s < 0 and the
// `upper` targets with weight s when s > 0. Left/right pairs are tied into one symmetric
// slider (both sides listed), so fitted bodies stay mirror-symmetric.
#pragma once

#include <string>
#include <vector>

namespace mnk::makehuman {

struct LocalModifier {
  std::string name;                // e.g. "measure-waist-circ", "upperleg-scale-vert"
  std::vector<std::string> lower;  // target names under targets/ without ".target"
  std::vector<std::string> upper;
};

// The modifiers manikin fits ANSUR II items with: 16 measure-* sliders, plus torso, hip,
// stomach, buttocks, neck, head, chin, breast and the symmetric arm/leg/foot scales (the
// set and why each is there: local_modifiers.cpp).
const std::vector<LocalModifier>& fitting_modifiers();

// Every target name the modifiers use (each once).
std::vector<std::string> modifier_target_names(const std::vector<LocalModifier>& modifiers);

}  // namespace mnk::makehuman
