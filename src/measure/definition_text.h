// Text forms of the tape's inputs, so that a model file carries its own measurement
// definitions and landmarks (self-contained) and a reader rebuilds the same Tape from them.
//
// Items: one block per item,
//   [id]
//   key=value        (name, unit, ansur_column, iso_class, how, kind, points, projection, axis,
//                     region, plane, plane_offset, search, range, closed,
//                     loop_region, excluded_segments, clip_side; and, written only when not at
//                     their default so that older text is unchanged: segments, hull_all, parts,
//                     extent_side, posture, instrument, aliases, ansur_scale, grade)
// where a point is landmark ids joined by '+', a bound is '-' (none) or point@offset, a region
// is six bounds (lo x y z, hi x y z), a range two bounds, an excluded segment point>point, a
// segment +point>point or -point>point with an optional :x, :y or :z. Landmarks: one line each,
//   id|face|b0 b1 b2|v:w v:w ...|rule
// (face -1 and no barycentric coordinates for a virtual point). Numbers use the shortest form
// that reads back exactly, so format(parse(text)) == text.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "measure/items.h"
#include "measure/landmarks.h"

namespace mnk::measure {

std::string format_items(const std::vector<ItemDef>& items);
// ParseError naming the line on anything malformed or an unknown key/enum value.
std::vector<ItemDef> parse_items(std::string_view text, std::string_view name);

std::string format_landmark_set(const LandmarkSet& set);
LandmarkSet parse_landmark_set(std::string_view text, std::string_view name);

}  // namespace mnk::measure
