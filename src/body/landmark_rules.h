// The rules that place the template's surface landmarks (src/body/landmarks.csv). Each one is
// "the body vertex that is extreme in some direction (or nearest some height) among the
// vertices of a region", the region built from base.obj's joint centres and earlier landmarks;
// a midline landmark is searched among the vertices hm08.mirror maps to themselves, and a right
// landmark is the mirror image of its left twin. The result is a vertex, stored as a corner of
// the lowest-numbered face that has it (barycentric 1, 0, 0 up to corner order).
//
// `manikin_landmark_tool --write` regenerates landmarks.csv from these rules; the body tests
// check that the committed file equals what the rules give, so the table holds no hand-picked
// numbers.
#pragma once

#include <string>

#include "body/template.h"

namespace mnk::body {

// Surface landmarks of the template geometry (load_template_geometry), left, midline and right.
measure::LandmarkSet place_landmarks(const Template& geometry);

// The landmarks.csv text for `set` (with the file's explanatory header).
std::string landmarks_csv_text(const measure::LandmarkSet& set);

}  // namespace mnk::body
