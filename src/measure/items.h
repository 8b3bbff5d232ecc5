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
  // A straightened chain of segments: the sum of `segments` alone (e.g. span: fingertip to
  // fingertip over the wrist, elbow and shoulder joint centres of arms held straight).
  Chain,
  // Height above the seat of a seated body whose trunk is upright and thighs horizontal, taken
  // on the standing body: points[0].y - points[1].y (the hip joint centre) plus the seat depth,
  // the flesh between the hip joint centre and the seat: points[1].z minus the least z of the
  // vertices in `region` (the back of the thigh just below the buttock, which rests on the seat
  // when the thigh is horizontal); plus `segments`.
  SeatedHeight,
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

// A straight segment added to (sign +1) or taken from (-1) an item's value: |b - a|, or only
// its component along `axis` (0..2; -1: the whole 3-D length). This is how a posture the tape
// does not pose the mesh into is realised: a limb segment hangs, reaches or folds about its
// joint centres with its length kept (e.g. wrist height = shoulder joint height - upper arm -
// forearm).
struct Segment {
  int sign = 1;
  PointRef a, b;
  int axis = -1;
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
  // Through the anchor, normal along points[2] - points[1] (a limb's long axis: the tape
  // perpendicular to it); a search moves the plane along that normal.
  NormalAlong,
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
  // Added to the value of a Height, Distance, Breadth, SurfacePath or SeatedHeight item; the
  // whole value of a Chain.
  std::vector<Segment> segments;
  // Girth: the hull of every loop of the plane, not just the one nearest the anchor (a tape
  // around the shoulders and both upper arms).
  bool hull_all = false;
  // Breadth: with points[0] given, the extent from that point's coordinate to the region's
  // largest (extent_side +1) or smallest (-1) coordinate instead of max - min.
  int extent_side = 0;
  // Girth, Breadth: only these body parts (names of the tape's PartLabels, e.g. "torso",
  // "thigh_l") count: a girth is the hull of the plane's crossings of their faces (a face whose
  // corners are all in them), a breadth the extent of their vertices. So the chest girth never
  // includes an arm and a thigh girth never the other thigh, however the body's parts touch.
  // A tape without part labels ignores this and applies the loop rules above instead.
  std::vector<std::string> parts;
  // Height: measured from the seat plane of the item's seated mesh posture instead of the floor
  // (sitting height, eye height sitting, ...); PoseFailed on a mesh without a seat.
  bool from_seat = false;
  // Height: with +1 (-1), the highest (lowest) vertex of `region` (of `parts`, when given) in
  // place of points[0]: the top of the knee, the underside of the thigh; with points[0] given,
  // the vertical distance from that point to the extreme vertex instead.
  int extreme = 0;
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
  // The protocol (docs/measurements.md): the posture the item is defined in (a posture name of
  // the posture table: "standing", "seated", ...; "" = the body as given), the instrument
  // ("anthropometer", "tape", "caliper", ...; "" = none), other ids of the same measurement
  // (the thesis' ids), the ANSUR II column's scale to the item's unit (weightkg 0.1), and the
  // evidence grade of ansur-protocol.md (P, P1, S, N; "" when not an ANSUR II item).
  std::string posture;
  std::string instrument;
  std::vector<std::string> aliases;
  double ansur_scale = 1.0;
  std::string grade;
};

// The 29 items of anthropometry.md, in its order (gender first, waist circumference last).
const std::vector<ItemDef>& standard_items();

// The protocol table (protocol_items.cpp): the 93 measured columns of ANSUR II in the column
// order of ../shared/data/ansur2/COLUMNS.txt, each with the id of its column, its posture and
// instrument, then the thesis' tape-only items (armscye circumference, chest girth at scye,
// spine-to-shoulder, spine-to-elbow). Uses the landmarks of body::protocol_landmarks.
const std::vector<ItemDef>& protocol_items();

// The mesh posture (a posture of src/pose/postures.txt) an item of protocol posture `posture`
// (ItemDef::posture) is measured on; "" = the body as given (the thesis table's items, and
// every item of a tape without a poser is then refused). The mapping's one home
// (protocol_items.cpp). NotFoundError for a protocol posture it does not list.
std::string mesh_posture(const std::string& posture);

}  // namespace mnk::measure
