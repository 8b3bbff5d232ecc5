// Small constructors of item definitions shared by the item tables (items_table.cpp,
// protocol_items.cpp): a table row reads as what it measures.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "measure/items.h"

namespace mnk::measure::item_builders {

inline PointRef P(std::string a) {
  return PointRef{{std::move(a)}};
}
inline Bound B(std::string a, double offset = 0) {
  return Bound{P(std::move(a)), offset};
}

// A region built axis by axis, so that a row reads as its bounds, e.g. the hips:
// Box().y(B("crotch"), B("trochanterion_l", 40)).x(B("trochanterion_r", -60), B("trochanterion_l", 60)).
// A side given as {} stays open; an axis not named is unbounded.
struct Box : Region {
  Box x(Bound from, Bound to) const { return along(0, std::move(from), std::move(to)); }
  Box y(Bound from, Bound to) const { return along(1, std::move(from), std::move(to)); }
  Box z(Bound from, Bound to) const { return along(2, std::move(from), std::move(to)); }

 private:
  Box along(int axis, Bound lo_bound, Bound hi_bound) const {
    Box b = *this;
    b.lo[axis] = std::move(lo_bound);
    b.hi[axis] = std::move(hi_bound);
    return b;
  }
};

// The extent along `axis` of the vertices inside `region`.
inline Definition breadth(Axis axis, Region region) {
  Definition d;
  d.kind = Kind::Breadth;
  d.axis = axis;
  d.region = std::move(region);
  return d;
}

inline Definition height(std::string p) {
  Definition d;
  d.kind = Kind::Height;
  d.points = {P(std::move(p))};
  return d;
}

inline Definition distance(std::string a, std::string b, Projection proj = Projection::None) {
  Definition d;
  d.kind = Kind::Distance;
  d.points = {P(std::move(a)), P(std::move(b))};
  d.projection = proj;
  return d;
}

inline Definition path(std::vector<std::string> waypoints, bool closed = false) {
  Definition d;
  d.kind = Kind::SurfacePath;
  for (auto& w : waypoints) d.points.push_back(P(std::move(w)));
  d.closed = closed;
  return d;
}

inline Definition horizontal_girth(std::string anchor, double offset = 0) {
  Definition d;
  d.kind = Kind::Girth;
  d.points = {P(std::move(anchor))};
  d.plane = PlaneKind::Horizontal;
  d.plane_offset = offset;
  return d;
}

inline Definition searched_girth(std::string anchor, Search s, Bound lo, Bound hi) {
  Definition d = horizontal_girth(std::move(anchor));
  d.search = s;
  d.range_lo = std::move(lo);
  d.range_hi = std::move(hi);
  return d;
}

// The girth's loop must not swallow an arm: neither arm's chain of joint centres (shoulder,
// elbow, wrist) nor its hand (wrist to finger tip) may pass through it.
inline Definition without_arms(Definition d) {
  for (const char* s : {"l", "r"}) {
    const std::string j = std::string("joint_") + s + "_";
    d.excluded_segments.emplace_back(P(j + "shoulder"), P(j + "elbow"));
    d.excluded_segments.emplace_back(P(j + "elbow"), P(j + "hand"));
    d.excluded_segments.emplace_back(P(j + "hand"), P(std::string("dactylion_") + s));
  }
  return d;
}

inline Definition left_half(Definition d) {
  d.clip_side = 1;
  return d;
}

inline Definition kind_only(Kind k) {
  Definition d;
  d.kind = k;
  return d;
}

}  // namespace mnk::measure::item_builders
