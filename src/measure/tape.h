// The virtual tape measure. Construction does the per-topology work once (adjacency, landmark
// resolution, item definitions checked against the landmarks); measure() evaluates a body
// given only its vertex positions, so that thousands of bodies of one topology are cheap.
//
// Thread-safety: a Tape is immutable after construction; any number of threads may call
// measure() on one Tape at once.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "measure/density.h"
#include "measure/gradient.h"
#include "measure/items.h"
#include "measure/landmarks.h"
#include "measure/mesh_poser.h"
#include "mesh/tri_mesh.h"

namespace mnk::measure {

namespace detail {
struct TapeImpl;  // per-topology precomputation (tape.cpp)
}

// Per-item outcome. Values are pinned (they appear in the C API as MNK_ITEM_*).
enum class ItemStatus {
  Ok = 0,
  NotMeasured = 1,         // conditioning variable (gender, age): no value on a mesh
  OpenMesh = 2,            // volume or weight of a mesh with boundary edges
  PlaneMisses = 3,         // the slicing plane does not cut the body near the anchor
  SeveralLoops = 4,        // two or more slice loops are equally close to the anchor
  LoopOpen = 5,            // the slice or path runs into the mesh boundary
  DegenerateLandmark = 6,  // a landmark lies on a zero-area face, or a plane is undefined
  PathNotFound = 7,        // no surface path joins two waypoints
  EmptyRegion = 8,         // a breadth region holds no vertex
  InvalidBody = 9,         // V has the wrong size or non-finite coordinates
  LoopOutsideRegion = 10,  // the girth's loop leaves its region (parts of the body merged)
  PoseFailed = 11,         // the item's posture could not be posed on this body (or no poser)
};

const char* item_status_name(ItemStatus s);

struct ItemResult {
  double value = std::numeric_limits<double>::quiet_NaN();  // in the item's unit; NaN unless Ok
  ItemStatus status = ItemStatus::NotMeasured;
  std::string message;  // empty when Ok; otherwise what went wrong and where
};

// An item's derivative with respect to the vertices of the body it was measured on
// (measure_with_gradients). available is false where the tape has no analytic derivative for
// the item on this body (why says which): conditioning items, items it could not take, and a
// highest-separate girth whose level no single vertex sets. Callers difference those.
struct ItemGradient {
  bool available = false;
  // The value has no derivative here, and d is that of the value with the tape's discrete
  // choice held (a section path whose shortest plane sits on a jump of its length: the length
  // of the route found, in its plane). Good enough for a Gauss-Newton step, which measures
  // again; `why` says which choice.
  bool approximate = false;
  VertexGradient d;  // compressed (sorted by vertex, repeated vertices summed)
  std::string why;   // why none, or why approximate
};

struct MeasureResult {
  std::vector<int> items;             // indices into Tape::items()
  std::vector<ItemResult> results;    // one per entry of `items`
};

// The body part of each vertex of the topology (from a rig's skin weights), for the items
// that take only some parts (Definition::parts).
struct PartLabels {
  std::vector<std::string> names;   // at most 32 part names
  std::vector<int8_t> vertex_part;  // #V entries: an index into names, or -1 for none
};

class Tape {
 public:
  // F: #F by 3 faces of the template topology (consistently oriented, edge-manifold; it may be
  // open), n_vertices: #V. landmarks: points on that topology. items: definitions; every
  // landmark they name must be in `landmarks` (NotFoundError otherwise). density: weight model.
  // parts: per-vertex part labels; empty (the default) makes every item's `parts` inert;
  // given, every part an item names must be in it (NotFoundError otherwise).
  // poser: poses the body into each item's mesh posture (mesh_posture(item.posture)); every
  // posture an item needs must be known to it (NotFoundError otherwise). Without a poser the
  // items that need one are PoseFailed; items of posture "" are taken on the body as given.
  Tape(const MatrixX3i& F, Eigen::Index n_vertices, LandmarkSet landmarks,
       std::vector<ItemDef> items = standard_items(), DensityModel density = {}, PartLabels parts = {},
       std::shared_ptr<const MeshPoser> poser = nullptr);
  ~Tape();
  Tape(Tape&&) noexcept;
  Tape& operator=(Tape&&) noexcept;

  // The same tape with another weight model: copies the per-topology precomputation instead of
  // redoing it (a model file's two genders share one template).
  Tape with_density(DensityModel density) const;

  const std::vector<ItemDef>& items() const;
  const LandmarkSet& landmarks() const;
  // Index of the item with id (or else alias) `id`, or -1.
  int find_item(std::string_view id) const;

  // The mesh posture each item is measured on ("" = the body as given), index as items().
  const std::vector<std::string>& item_mesh_postures() const;

  // V: #V by 3 vertex positions in mm, Y up (the template frame, src/body/template.h), in the
  // rest pose. Every item, or the chosen item indices; each is measured on V posed into its mesh
  // posture (each posture posed once per call), volume and weight on V itself. Never throws for a bad body: a wrong-sized V makes
  // every result InvalidBody. Throws InvalidInputError for an item index out of range.
  MeasureResult measure(const MatrixX3d& V) const;
  MeasureResult measure(const MatrixX3d& V, const std::vector<int>& items) const;
  // The same values, and each item's derivative in the vertices of V (one ItemGradient per
  // entry of items). Exact for every kind except where the value is taken at a searched
  // optimum (max/min girths, the shortest section plane of a surface path), whose search
  // parameter it holds fixed (its derivative there is zero: envelope theorem); docs/adjustment.md.
  // About the cost of one measure().
  MeasureResult measure_with_gradients(const MatrixX3d& V, const std::vector<int>& items,
                                       std::vector<ItemGradient>& gradients) const;

  // Positions of all landmarks on body V (#landmarks by 3).
  MatrixX3d landmark_positions(const MatrixX3d& V) const;

 private:
  explicit Tape(std::unique_ptr<detail::TapeImpl> impl);
  std::unique_ptr<detail::TapeImpl> impl_;
};

}  // namespace mnk::measure
