// The measurement items as data: what each item is (id, name, unit, ANSUR II column, ISO 20685
// class) and how the tape takes it (a Definition over landmarks, of one of a few kinds).
// The standard table of the 29 items lives in items_table.cpp.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mnk::measure {

enum class Kind {
  Conditioning,  // gender, age: inputs of the model, not measured on a mesh
  Height,        // height of a point above the floor (the body's lowest vertex)
  Distance,      // straight distance between two points, optionally projected (see Projection)
  Breadth,       // extent along an axis of the vertices inside a region
  Girth,         // convex-hull perimeter of the plane slice loop nearest an anchor point
  SurfacePath,   // length along the surface through waypoints (optionally closed)
  Volume,        // enclosed volume (divergence theorem); value in litres
  Weight,        // volume x density model (see density.h); value in kg
  Reach,         // thumb-tip reach derived on the standing body (see tape.cpp)
};

enum class Axis { X = 0, Y = 1, Z = 2 };

enum class Projection {
  None,        // 3-D distance
  Horizontal,  // distance of the projections onto the floor plane (drop Y)
  Vertical,    // |dy|
};

// A point named in a definition: the mean of one or more landmarks ("a" or "a+b" in text).
struct PointRef {
  std::vector<std::string> landmarks;
};

// A bound of a region or a search range: coordinate `axis` of `point` plus `offset` mm.
struct Bound {
  PointRef point;  // empty: unbounded
  double offset = 0;
};

// An axis-aligned region: lo[a] <= x[a] <= hi[a] for each axis with a bound.
struct Region {
  Bound lo[3], hi[3];
};

enum class PlaneKind {
  Horizontal,    // y = anchor.y (+ search)
  ThroughPoints, // through points[0], points[1], points[2]
  ThroughTwoContainingAxis,  // through points[0], points[1] and containing direction `axis`
};

enum class Search {
  None,
  Max,              // the largest girth over horizontal planes in the range
  Min,              // the smallest
  HighestSeparate,  // the girth plane_offset below the highest plane in the range whose loop is
                    // Ok (inside its region): e.g. the armpit level, where the arm separates
};

struct Definition {
  Kind kind = Kind::Conditioning;
  std::vector<PointRef> points;  // Height: [p]; Distance: [a, b]; Girth: [anchor, plane points..];
                                 // SurfacePath: waypoints; Reach: [thumb tip, wall-region anchor]
  Projection projection = Projection::None;
  Axis axis = Axis::X;           // Breadth: measured axis; Girth ThroughTwo...: contained axis
  Region region;                 // Breadth: the region; Reach: the back-wall region
  PlaneKind plane = PlaneKind::Horizontal;
  double plane_offset = 0;       // Girth: shift of the plane along its normal (mm)
  Search search = Search::None;  // Girth: search over the range below (horizontal planes)
  Bound range_lo, range_hi;      // Girth search range in y
  bool closed = false;           // SurfacePath: return to the first waypoint
  // Girth: the chosen loop must lie inside this region, else LoopOutsideRegion (an arm or a
  // hand merged with the torso makes one loop that reaches beyond, e.g., the acromions).
  Region loop_region;
  // Girth: segments between two points (e.g. the arm's joint centres) that must not pass
  // through the chosen loop, else LoopOutsideRegion: the loop has swallowed that limb.
  std::vector<std::pair<PointRef, PointRef>> excluded_segments;
  // Girth: +1 keeps the part of the loop with x >= 0, -1 the part with x <= 0, closing it along
  // the mid-sagittal plane (two touching thighs slice as one loop; a tape goes between them).
  int clip_side = 0;
};

enum class IsoClass {
  None, Height, SmallGirth, Breadth, SegmentLength, Depth, LargeGirth, Foot, Head, Hand
};

// The ISO 20685-1 maximum allowable error of a class, in mm (0 for None).
double iso_limit_mm(IsoClass c);
const char* iso_class_name(IsoClass c);

struct ItemDef {
  std::string id;            // e.g. "hip_circumference" (anthropometry.md)
  std::string name;          // "hip circumference, maximum"
  std::string unit;          // "mm", "kg", "years", "-"
  std::string ansur_column;  // "buttockcircumference", "derived: ...", "" when none
  IsoClass iso_class = IsoClass::None;
  Definition def;
  std::string how;           // one line: how the tape takes it
};

// The 29 items of anthropometry.md, in its order (gender first, waist circumference last).
const std::vector<ItemDef>& standard_items();

}  // namespace mnk::measure
