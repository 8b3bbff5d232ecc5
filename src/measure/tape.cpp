#include "measure/tape.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <Eigen/Dense>

#include "core/error.h"
#include "measure/golden_section.h"
#include "measure/hull.h"
#include "measure/slice.h"
#include "measure/surface_path.h"
#include "measure/volume.h"
#include "mesh/topology.h"

namespace mnk::measure {

const char* item_status_name(ItemStatus s) {
  switch (s) {
    case ItemStatus::Ok:
      return "ok";
    case ItemStatus::NotMeasured:
      return "not measured";
    case ItemStatus::OpenMesh:
      return "open mesh";
    case ItemStatus::PlaneMisses:
      return "plane misses the body";
    case ItemStatus::SeveralLoops:
      return "several loops";
    case ItemStatus::LoopOpen:
      return "loop not closed";
    case ItemStatus::DegenerateLandmark:
      return "degenerate landmark";
    case ItemStatus::PathNotFound:
      return "no surface path";
    case ItemStatus::EmptyRegion:
      return "empty region";
    case ItemStatus::InvalidBody:
      return "invalid body";
    case ItemStatus::LoopOutsideRegion:
      return "loop outside its region";
    case ItemStatus::PoseFailed:
      return "posture not posed";
  }
  return "unknown";
}

namespace {

// Landmark indices of a PointRef, resolved once.
using Ref = std::vector<int>;

struct ResolvedItem {
  std::vector<Ref> points;
  Ref lo[3], hi[3];  // region bounds (empty: unbounded)
  Ref range_lo, range_hi;
  Ref loop_lo[3], loop_hi[3];  // girth loop region bounds
  std::vector<std::pair<Ref, Ref>> excluded;
  std::vector<std::pair<Ref, Ref>> segments;  // a, b of each Definition::segments entry
  std::vector<int> surface_landmarks;  // every surface landmark the item depends on
  uint32_t part_mask = 0;              // bits of the parts the item takes (0: all)
};

// How far (mm, in the slicing plane) the chosen loop may be from the anchor, and how much
// closer than any other loop it must be.
constexpr double kMaxAnchorDistance = 60.0;
constexpr double kLoopSeparation = 2.0;
constexpr double kDegenerateArea = 1e-9;  // mm^2
constexpr double kBucket = 10.0;          // mm, height buckets of the horizontal-slice index
constexpr double kMaxBuckets = 4096;
// Vertices this close (mm) to an extreme share it in a derivative: the derivative of a minimum
// over tied vertices (a mirror pair at the floor or at the back) is their mean motion, which is
// the exact derivative along every left/right symmetric change.
constexpr double kTie = 1e-6;

// Adds value / |vertices| along axis to each of `vertices` (the extreme they share).
void add_mean(const std::vector<int32_t>& vertices, int axis, double value, VertexGradient& out) {
  for (int32_t v : vertices) out.add_axis(v, axis, value / static_cast<double>(vertices.size()));
}

ItemResult fail(ItemStatus s, std::string msg) {
  ItemResult r;
  r.status = s;
  r.message = std::move(msg);
  return r;
}

ItemResult ok(double v) {
  ItemResult r;
  r.status = ItemStatus::Ok;
  r.value = v;
  return r;
}

}  // namespace

struct detail::TapeImpl {
  // Shared, not copied, by with_density (a model's tapes differ only in density), and
  // immutable.
  std::shared_ptr<const Topology> topology;
  const Topology& topo() const { return *topology; }
  LandmarkSet landmarks;
  std::vector<ItemDef> items;
  DensityModel density;
  bool closed;
  std::vector<ResolvedItem> resolved;
  std::vector<std::vector<int32_t>> landmark_faces;  // neighbourhood of each surface landmark
  PartLabels parts;
  std::vector<uint32_t> vertex_bit;  // 1 << part of each vertex (0: none), when labelled
  std::vector<uint32_t> face_bits;   // per face: the parts all its corners share (AND of bits)
  std::shared_ptr<const MeshPoser> poser;
  std::vector<std::string> mesh_postures;  // the distinct mesh postures the items need
  std::vector<int> item_posture;           // per item: index into mesh_postures, -1 = as given
  std::vector<std::string> item_posture_name;  // per item: its mesh posture ("" = as given)

  TapeImpl(const MatrixX3i& F, Eigen::Index nv, LandmarkSet lm, std::vector<ItemDef> it, DensityModel d,
           PartLabels pl, std::shared_ptr<const MeshPoser> ps)
      : topology(std::make_shared<const Topology>(F, nv)), landmarks(std::move(lm)), items(std::move(it)), density(d), parts(std::move(pl)),
        poser(std::move(ps)) {
    closed = topo().boundary_edge_count() == 0;
    if (!parts.names.empty() || !parts.vertex_part.empty()) {
      if (parts.names.size() > 32) throw InvalidInputError("at most 32 body parts");
      if (static_cast<Eigen::Index>(parts.vertex_part.size()) != nv)
        throw InvalidInputError("part labels for " + std::to_string(parts.vertex_part.size()) + " vertices, the topology has " +
                                std::to_string(nv));
      vertex_bit.resize(parts.vertex_part.size());
      for (std::size_t v = 0; v < parts.vertex_part.size(); ++v) {
        const int p = parts.vertex_part[v];
        if (p >= static_cast<int>(parts.names.size())) throw InvalidInputError("part label out of range");
        vertex_bit[v] = p < 0 ? 0u : 1u << p;
      }
      face_bits.resize(static_cast<std::size_t>(F.rows()));
      for (Eigen::Index f = 0; f < F.rows(); ++f)
        face_bits[static_cast<std::size_t>(f)] = vertex_bit[F(f, 0)] & vertex_bit[F(f, 1)] & vertex_bit[F(f, 2)];
    }
    for (const auto& l : landmarks.all()) {
      for (const auto& [v, w] : l.weights)
        if (v >= nv)
          throw TopologyError("landmark " + l.id + " uses vertex " + std::to_string(v) + " of " + std::to_string(nv));
      if (l.face >= F.rows())
        throw TopologyError("landmark " + l.id + " lies on face " + std::to_string(l.face) + " of " +
                            std::to_string(F.rows()));
      landmark_faces.push_back(l.face >= 0 ? face_neighbourhood(topo(), l.face) : std::vector<int32_t>{});
    }
    for (const auto& item : items) resolved.push_back(resolve(item));
    for (const auto& item : items) {
      // Volume and weight are the body's, not a posture's: skinning changes a mesh's volume by
      // artefacts of the blend (docs/skeleton.md), a person's stays.
      const bool posed = !item.posture.empty() && item.def.kind != Kind::Volume && item.def.kind != Kind::Weight &&
                         item.def.kind != Kind::Conditioning;
      std::string name = posed ? mesh_posture(item.posture) : "";
      int at = -1;
      if (!name.empty()) {
        const auto f = std::find(mesh_postures.begin(), mesh_postures.end(), name);
        at = static_cast<int>(f - mesh_postures.begin());
        if (f == mesh_postures.end()) {
          if (poser) poser->check_posture(name);
          mesh_postures.push_back(name);
        }
      }
      if (item.def.from_seat && item.def.kind != Kind::Height)
        throw InvalidInputError("item " + item.id + ": only a height is taken from the seat");
      item_posture.push_back(at);
      item_posture_name.push_back(std::move(name));
    }
  }

  Ref ref(const PointRef& p, const std::string& item, ResolvedItem& r) const {
    if (p.landmarks.empty()) throw InvalidInputError("item " + item + ": an empty point reference");
    Ref out;
    for (const auto& id : p.landmarks) {
      const int i = landmarks.find(id);
      if (i < 0) throw NotFoundError("item " + item + " names landmark '" + id + "', which the landmark set lacks");
      out.push_back(i);
      if (landmarks[i].face >= 0) r.surface_landmarks.push_back(i);
    }
    return out;
  }

  ResolvedItem resolve(const ItemDef& item) const {
    ResolvedItem r;
    const Definition& d = item.def;
    for (const auto& p : d.points) r.points.push_back(ref(p, item.id, r));
    for (int a = 0; a < 3; ++a) {
      if (!d.region.lo[a].point.landmarks.empty()) r.lo[a] = ref(d.region.lo[a].point, item.id, r);
      if (!d.region.hi[a].point.landmarks.empty()) r.hi[a] = ref(d.region.hi[a].point, item.id, r);
      if (!d.loop_region.lo[a].point.landmarks.empty()) r.loop_lo[a] = ref(d.loop_region.lo[a].point, item.id, r);
      if (!d.loop_region.hi[a].point.landmarks.empty()) r.loop_hi[a] = ref(d.loop_region.hi[a].point, item.id, r);
    }
    if (!d.parts.empty() && (d.kind == Kind::Girth || d.kind == Kind::Breadth || d.kind == Kind::Height) &&
        !vertex_bit.empty()) {
      for (const auto& name : d.parts) {
        const auto at = std::find(parts.names.begin(), parts.names.end(), name);
        if (at == parts.names.end())
          throw NotFoundError("item " + item.id + " names body part '" + name + "', which the part labels lack");
        r.part_mask |= 1u << (at - parts.names.begin());
      }
    }
    // With part labels the parts keep other limbs out; the excluded segments (and the landmarks
    // they need) are the fallback of a tape without labels.
    if (!r.part_mask)
      for (const auto& [s0, s1] : d.excluded_segments) r.excluded.emplace_back(ref(s0, item.id, r), ref(s1, item.id, r));
    for (const auto& sg : d.segments) {
      if ((sg.sign != 1 && sg.sign != -1) || sg.axis < -1 || sg.axis > 2)
        throw InvalidInputError("item " + item.id + ": a segment needs sign +-1 and axis -1, 0, 1 or 2");
      r.segments.emplace_back(ref(sg.a, item.id, r), ref(sg.b, item.id, r));
    }
    if (!d.range_lo.point.landmarks.empty()) r.range_lo = ref(d.range_lo.point, item.id, r);
    if (!d.range_hi.point.landmarks.empty()) r.range_hi = ref(d.range_hi.point, item.id, r);
    auto need = [&](std::size_t n, const char* what) {
      if (r.points.size() < n)
        throw InvalidInputError("item " + item.id + ": " + what + " needs " + std::to_string(n) + " points");
    };
    switch (d.kind) {
      case Kind::Height:
        if (d.extreme == 0) need(1, "a height");
        break;
      case Kind::Distance:
        need(2, "a distance");
        break;
      case Kind::Girth:
        need(d.plane == PlaneKind::Horizontal ? 1 : d.plane == PlaneKind::ThroughPoints ? 4 : 3, "a girth");
        if (d.search != Search::None &&
            (d.plane == PlaneKind::ThroughPoints || d.plane == PlaneKind::ThroughTwoContainingAxis ||
             r.range_lo.empty() || r.range_hi.empty()))
          throw InvalidInputError("item " + item.id +
                                  ": a search needs a horizontal or normal-along plane and a range");
        if (d.search == Search::HighestSeparate && d.plane != PlaneKind::Horizontal)
          throw InvalidInputError("item " + item.id + ": highest_separate needs a horizontal plane");
        break;
      case Kind::SeatedHeight:
        need(2, "a seated height");
        break;
      case Kind::Chain:
        if (d.segments.empty()) throw InvalidInputError("item " + item.id + ": a chain needs segments");
        break;
      case Kind::SurfacePath:
        need(2, "a surface path");
        for (const auto& p : r.points)
          if (p.size() != 1 || landmarks[p[0]].face < 0)
            throw InvalidInputError("item " + item.id + ": surface path waypoints must be single surface landmarks");
        break;
      case Kind::Reach:
        need(4, "a reach");
        break;
      default:
        break;
    }
    std::sort(r.surface_landmarks.begin(), r.surface_landmarks.end());
    r.surface_landmarks.erase(std::unique(r.surface_landmarks.begin(), r.surface_landmarks.end()),
                              r.surface_landmarks.end());
    return r;
  }
};

namespace {

// Everything one measure() call computes once and shares between items.
struct Body {
  const MatrixX3d& V;
  const detail::TapeImpl& t;
  MatrixX3d L;  // landmark positions
  double floor = 0;
  double seat = NAN;  // the seat plane of a seated mesh posture
  std::vector<int32_t> seat_vertices;  // the vertices at it (its derivative)
  std::vector<std::vector<int32_t>> buckets;  // horizontal-slice index, built on first use
  double bucket_y0 = 0, bucket_h = kBucket;
  SliceScratch scratch;
  // Section paths between two landmarks, by (from, to): items share segments (the arm's
  // cervicale -> acromion -> back of the elbow -> wrist), and each is searched once per body.
  std::map<std::pair<int, int>, PathResult> paths;

  Body(const MatrixX3d& V_, const detail::TapeImpl& t_, double seat_ = NAN, std::vector<int32_t> seat_vertices_ = {})
      : V(V_), t(t_), seat(seat_), seat_vertices(std::move(seat_vertices_)) {
    L.resize(static_cast<Eigen::Index>(t.landmarks.size()), 3);
    for (std::size_t i = 0; i < t.landmarks.size(); ++i) L.row(i) = landmark_position(t.landmarks[i], V).transpose();
    floor = V.col(1).minCoeff();
  }

  // Adds g to the derivative of every vertex of the point r (the mean of its landmarks).
  void add_point(const Ref& r, const Eigen::Vector3d& g, VertexGradient& out) const {
    const double share = 1.0 / static_cast<double>(r.size());
    for (int i : r)
      for (const auto& [v, w] : t.landmarks[i].weights) out.add(v, share * w * g);
  }

  Eigen::Vector3d at(const Ref& r) const {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int i : r) p += L.row(i).transpose();
    return p / static_cast<double>(r.size());
  }

  const std::vector<int32_t>& faces_at_height(double y) {
    const auto& F = t.topo().faces();
    if (buckets.empty()) {
      // kBucket mm buckets, at most kMaxBuckets of them (a body with a stray far vertex must
      // not allocate without bound).
      bucket_y0 = floor;
      const double range = V.col(1).maxCoeff() - floor;
      const auto n = static_cast<std::size_t>(std::min(kMaxBuckets, std::floor(range / kBucket) + 1));
      bucket_h = std::max(kBucket, range / static_cast<double>(n) * (1 + 1e-12));
      buckets.resize(n);
      for (Eigen::Index f = 0; f < F.rows(); ++f) {
        double lo = INFINITY, hi = -INFINITY;
        for (int k = 0; k < 3; ++k) lo = std::min(lo, V(F(f, k), 1)), hi = std::max(hi, V(F(f, k), 1));
        const auto b0 = std::min(n - 1, static_cast<std::size_t>((lo - bucket_y0) / bucket_h));
        const auto b1 = std::min(n - 1, static_cast<std::size_t>((hi - bucket_y0) / bucket_h));
        for (std::size_t b = b0; b <= b1; ++b) buckets[b].push_back(static_cast<int32_t>(f));
      }
    }
    static const std::vector<int32_t> none{-1};
    if (y < bucket_y0) return none;
    const auto b = static_cast<std::size_t>((y - bucket_y0) / bucket_h);
    // An empty bucket (a gap between parts of the body) means no face crosses y.
    return b < buckets.size() && !buckets[b].empty() ? buckets[b] : none;
  }

  Eigen::Vector3d normal_near(int landmark) const {
    const auto& F = t.topo().faces();
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int32_t f : t.landmark_faces[landmark]) {
      const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
      n += (b - a).cross(c - a);
    }
    return n.normalized();
  }
};

// Bounds of a region on this body: lo/hi per axis (infinite when unbounded).
// The centroid `c` of `pts` and the eigen-decomposition of their scatter matrix: the
// least-squares plane's normal is the first eigenvector (for the girth and its gradient alike).
Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> scatter_eigen(const std::vector<Eigen::Vector3d>& pts,
                                                             Eigen::Vector3d& c) {
  c.setZero();
  for (const auto& q : pts) c += q;
  c /= static_cast<double>(pts.size());
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (const auto& q : pts) M += (q - c) * (q - c).transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(M);
}

void region_bounds(const Body& b, const Region& reg, const Ref* lo_ref, const Ref* hi_ref, double lo[3], double hi[3]) {
  for (int a = 0; a < 3; ++a) {
    lo[a] = lo_ref[a].empty() ? -INFINITY : b.at(lo_ref[a])[a] + reg.lo[a].offset;
    hi[a] = hi_ref[a].empty() ? INFINITY : b.at(hi_ref[a])[a] + reg.hi[a].offset;
  }
}

struct GirthSpec {
  double lo[3], hi[3];  // loop region
  int clip_side;
  bool hull_all = false;
  uint32_t part_mask = 0;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> excluded;  // on this body
  std::vector<std::string> excluded_names;
};

// A girth's derivative at a fixed plane: in the vertices (d), the plane's unit normal (gn) and
// its offset (gc); girth() carries gn and gc on to the landmarks that set the plane.
struct PlaneGradient {
  VertexGradient d;
  Eigen::Vector3d gn = Eigen::Vector3d::Zero();
  double gc = 0;
};

// The hull of points on crossed edges: d(perimeter)/d(point) carried to the edges and the plane.
void crossings_gradient(const Body& b, const Plane& p, const std::vector<Eigen::Vector3d>& gpts,
                        const std::vector<std::array<int32_t, 2>>& edges, PlaneGradient& out) {
  for (std::size_t i = 0; i < gpts.size(); ++i)
    if (!gpts[i].isZero())
      crossing_gradient(b.V, p.n, p.c, edges[i][0], edges[i][1], gpts[i], out.d, out.gn, out.gc);
}

// The girth of the chosen parts only: the hull of the plane's crossings of their faces.
ItemResult part_girth(Body& b, const Plane& p, const std::vector<int32_t>& cand, const GirthSpec& g,
                      PlaneGradient* grad) {
  const auto& F = b.t.topo().faces();
  const Eigen::Vector3d u = p.u(), w = p.w();
  std::vector<Eigen::Vector2d> pts;
  std::vector<std::array<int32_t, 2>> edges;
  auto visit = [&](Eigen::Index f) {
    if (!(b.t.face_bits[static_cast<std::size_t>(f)] & g.part_mask)) return;
    int k[2];
    if (crossed_edges(b.V, F, p, f, k) != 2) return;
    for (int e : k) {
      const Eigen::Vector3d x = edge_crossing(b.V, p, F(f, e), F(f, (e + 1) % 3));
      pts.emplace_back(u.dot(x), w.dot(x));
      if (grad) edges.push_back({F(f, e), F(f, (e + 1) % 3)});
    }
  };
  if (cand.empty())
    for (Eigen::Index f = 0; f < F.rows(); ++f) visit(f);
  else
    for (int32_t f : cand) visit(f);
  if (pts.size() < 3) return fail(ItemStatus::PlaneMisses, "the plane does not cut the item's body parts");
  if (grad) {
    const std::vector<Eigen::Vector2d> g2 = hull_perimeter_gradient(pts);
    std::vector<Eigen::Vector3d> g3(g2.size());
    for (std::size_t i = 0; i < g2.size(); ++i) g3[i] = g2[i].x() * u + g2[i].y() * w;
    crossings_gradient(b, p, g3, edges, *grad);
  }
  return ok(convex_hull_perimeter(std::move(pts)));
}

ItemResult slice_girth(Body& b, const Plane& p, const Eigen::Vector3d& anchor, bool horizontal, const GirthSpec& g,
                       PlaneGradient* grad = nullptr) {
  static const std::vector<int32_t> all;
  const std::vector<int32_t>& cand = horizontal ? b.faces_at_height(p.c) : all;
  if (!cand.empty() && cand[0] < 0)
    return fail(ItemStatus::PlaneMisses, "no face of the body crosses the plane's height");
  if (g.part_mask) return part_girth(b, p, cand, g, grad);
  const auto loops = slice_loops(b.V, b.t.topo(), p, cand, b.scratch);
  if (loops.empty()) return fail(ItemStatus::PlaneMisses, "the plane does not cut the body");
  if (g.hull_all) {
    // Every closed loop inside the region, one hull round all of them.
    SliceLoop merged;
    for (const auto& l : loops) {
      bool inside = l.closed;
      for (const auto& q : l.points)
        for (int a = 0; a < 3 && inside; ++a) inside = q[a] >= g.lo[a] && q[a] <= g.hi[a];
      if (inside) {
        merged.points.insert(merged.points.end(), l.points.begin(), l.points.end());
        merged.edges.insert(merged.edges.end(), l.edges.begin(), l.edges.end());
      }
    }
    if (merged.points.empty()) return fail(ItemStatus::PlaneMisses, "no closed slice loop lies inside the region");
    if (grad) crossings_gradient(b, p, hull_perimeter_gradient(merged, p, 0), merged.edges, *grad);
    return ok(hull_perimeter(merged, p, 0));
  }
  std::size_t best = 0;
  std::vector<double> d(loops.size());
  for (std::size_t i = 0; i < loops.size(); ++i) {
    d[i] = planar_distance(loops[i], p, anchor);
    if (d[i] < d[best]) best = i;
  }
  if (d[best] > kMaxAnchorDistance)
    return fail(ItemStatus::PlaneMisses,
                "the nearest slice loop is " + std::to_string(d[best]) + " mm from the anchor");
  for (std::size_t i = 0; i < loops.size(); ++i)
    if (i != best && d[i] <= d[best] + kLoopSeparation)
      return fail(ItemStatus::SeveralLoops, std::to_string(loops.size()) + " slice loops, two of them within " +
                                                std::to_string(kLoopSeparation) + " mm of the anchor");
  if (!loops[best].closed) return fail(ItemStatus::LoopOpen, "the slice loop runs into the mesh boundary");
  for (const auto& q : loops[best].points)
    for (int a = 0; a < 3; ++a)
      if (q[a] < g.lo[a] || q[a] > g.hi[a])
        return fail(ItemStatus::LoopOutsideRegion, std::string("the slice loop reaches ") + "xyz"[a] + " = " +
                                                       std::to_string(q[a]) + " mm, outside its region [" +
                                                       std::to_string(g.lo[a]) + ", " + std::to_string(g.hi[a]) +
                                                       "]: parts of the body merged");
  for (std::size_t i = 0; i < g.excluded.size(); ++i) {
    const auto& [s0, s1] = g.excluded[i];
    const double d0 = p.distance(s0), d1 = p.distance(s1);
    if ((d0 >= 0) == (d1 >= 0)) continue;
    const Eigen::Vector3d x = s0 + (d0 / (d0 - d1)) * (s1 - s0);
    if (planar_distance(loops[best], p, x) == 0.0)
      return fail(ItemStatus::LoopOutsideRegion,
                  "the segment " + g.excluded_names[i] + " passes through the slice loop: parts of the body merged");
  }
  const double len = hull_perimeter(loops[best], p, g.clip_side);
  if (!(len > 0))
    return fail(ItemStatus::PlaneMisses, "the slice loop lies entirely on the other side of the mid-sagittal plane");
  if (grad) crossings_gradient(b, p, hull_perimeter_gradient(loops[best], p, g.clip_side), loops[best].edges, *grad);
  return ok(len);
}

// How a girth's plane follows its landmarks, for the derivative: the derivative in the plane's
// unit normal (gN, with the offset's share already in it) carried to the points that set the
// normal (docs/adjustment.md, "Analytic gradients").
void carry_normal(const Body& b, const Definition& d, const ResolvedItem& r, const std::vector<Eigen::Vector3d>& pts,
                  const Eigen::Vector3d& n, const Eigen::Vector3d& gN, VertexGradient& out) {
  auto to_m = [&](const Eigen::Vector3d& m) {  // n = +-m / |m|
    const double sigma = n.dot(m) >= 0 ? 1.0 : -1.0;
    return Eigen::Vector3d(sigma * (gN - n * n.dot(gN)) / m.norm());
  };
  auto add = [&](std::size_t i, const Eigen::Vector3d& g) { b.add_point(r.points[i + 1], g, out); };
  if (d.plane == PlaneKind::NormalAlong) {
    const Eigen::Vector3d gm = to_m(pts[1] - pts[0]);
    add(1, gm), add(0, -gm);
  } else if (d.plane == PlaneKind::ThroughTwoContainingAxis) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(static_cast<int>(d.axis));
    const Eigen::Vector3d gd = e.cross(to_m((pts[1] - pts[0]).cross(e)));
    add(1, gd), add(0, -gd);
  } else if (pts.size() == 3) {
    const Eigen::Vector3d d1 = pts[1] - pts[0], d2 = pts[2] - pts[0];
    const Eigen::Vector3d gm = to_m(d1.cross(d2));
    add(1, d2.cross(gm)), add(2, gm.cross(d1)), add(0, -(d2.cross(gm) + gm.cross(d1)));
  } else {
    // n: the scatter matrix's least eigenvector; dn = sum_k e_k (e_k^T dM n) / (l_0 - l_k).
    Eigen::Vector3d c;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es = scatter_eigen(pts, c);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector3d q = pts[i] - c;
      Eigen::Vector3d g = Eigen::Vector3d::Zero();
      for (int k = 1; k < 3; ++k) {
        const Eigen::Vector3d ek = es.eigenvectors().col(k);
        const double alpha = gN.dot(ek) / (es.eigenvalues()[0] - es.eigenvalues()[k]);
        g += alpha * (ek * q.dot(n) + n * ek.dot(q));
      }
      add(i, g);
    }
  }
}

ItemResult girth(Body& b, const ItemDef& item, const ResolvedItem& r, ItemGradient* grad) {
  const Definition& d = item.def;
  const Eigen::Vector3d anchor = b.at(r.points[0]);
  GirthSpec gs;
  region_bounds(b, d.loop_region, r.loop_lo, r.loop_hi, gs.lo, gs.hi);
  gs.clip_side = d.clip_side;
  gs.hull_all = d.hull_all;
  gs.part_mask = r.part_mask;
  for (std::size_t i = 0; i < r.excluded.size(); ++i) {
    gs.excluded.emplace_back(b.at(r.excluded[i].first), b.at(r.excluded[i].second));
    gs.excluded_names.push_back(b.t.landmarks[r.excluded[i].first[0]].id + " - " +
                                b.t.landmarks[r.excluded[i].second[0]].id);
  }
  Plane p;
  std::vector<Eigen::Vector3d> plane_pts;  // the points that set a non-horizontal plane
  if (d.plane == PlaneKind::Horizontal) {
    p.n = Eigen::Vector3d::UnitY();
    p.c = anchor.y() + (d.search == Search::None ? d.plane_offset : 0.0);
  } else {
    std::vector<Eigen::Vector3d> pts;
    for (std::size_t i = 1; i < r.points.size(); ++i) pts.push_back(b.at(r.points[i]));
    plane_pts = pts;
    Eigen::Vector3d n;
    double scale = 0;
    for (const auto& q : pts) scale = std::max(scale, (q - pts[0]).norm());
    if (d.plane == PlaneKind::NormalAlong) {
      n = (pts[1] - pts[0]) * scale;
      pts = {anchor};
    } else if (d.plane == PlaneKind::ThroughTwoContainingAxis) {
      n = (pts[1] - pts[0]).cross(Eigen::Vector3d::Unit(static_cast<int>(d.axis)));
    } else if (pts.size() == 3) {
      n = (pts[1] - pts[0]).cross(pts[2] - pts[0]);
    } else {  // least-squares plane of 4 or more points
      Eigen::Vector3d c;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es = scatter_eigen(pts, c);
      n = es.eigenvectors().col(0) * scale * scale;
      if (es.eigenvalues()[1] < 1e-12 * scale * scale) n.setZero();  // collinear points
    }
    if (scale < 1e-6 || n.norm() < 1e-9 * scale * scale)
      return fail(ItemStatus::DegenerateLandmark, "the plane points of " + item.id + " are coincident or collinear");
    p.n = n.normalized();
    if (d.plane != PlaneKind::NormalAlong && (p.n.y() < 0 || (p.n.y() == 0 && p.n.z() < 0)))
      p.n = -p.n;  // deterministic orientation
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& q : pts) c += q;
    p.c = p.n.dot(c / static_cast<double>(pts.size())) + d.plane_offset;
  }
  const bool horizontal = d.plane == PlaneKind::Horizontal;
  // The derivative at the final plane q, whose offset is n . (the mean of `offset_points`) plus
  // a constant (none: the offset is a searched optimum, which the derivative holds fixed).
  auto differentiate = [&](const Plane& q, const Eigen::Vector3d& q_anchor, const std::vector<const Ref*>& offset_points,
                           ItemResult res) {
    if (!grad || res.status != ItemStatus::Ok) return res;
    PlaneGradient pg;
    slice_girth(b, q, q_anchor, horizontal, gs, &pg);
    Eigen::Vector3d gN = pg.gn;
    for (const Ref* ref : offset_points) {
      const double share = pg.gc / static_cast<double>(offset_points.size());
      b.add_point(*ref, share * q.n, pg.d);
      gN += share * b.at(*ref);
    }
    if (!horizontal) carry_normal(b, d, r, plane_pts, q.n, gN, pg.d);
    grad->d = std::move(pg.d);
    grad->available = true;
    return res;
  };
  if (d.search == Search::None) {
    std::vector<const Ref*> offset_points;
    if (horizontal || d.plane == PlaneKind::NormalAlong) offset_points = {&r.points[0]};
    else
      for (std::size_t i = 1; i < r.points.size(); ++i) offset_points.push_back(&r.points[i]);
    return differentiate(p, anchor, offset_points, slice_girth(b, p, anchor, horizontal, gs));
  }

  // The range along the plane's normal: y for a horizontal plane, n . x for a limb axis.
  const double lo = p.n.dot(b.at(r.range_lo)) + d.range_lo.offset, hi = p.n.dot(b.at(r.range_hi)) + d.range_hi.offset;
  if (!(hi > lo)) return fail(ItemStatus::DegenerateLandmark, "the search range of " + item.id + " is empty");
  if (d.search == Search::HighestSeparate) {
    // Bisection for the highest plane whose loop is Ok (assumed Ok below it, merged above it),
    // then the girth plane_offset from there.
    auto at_height = [&](double y) {
      Plane q = p;
      q.c = y;
      return slice_girth(b, q, anchor, true, gs);
    };
    const ItemResult bottom = at_height(lo);
    if (bottom.status != ItemStatus::Ok) return bottom;
    double ok_y = lo, bad_y = hi;
    if (at_height(hi).status == ItemStatus::Ok) {
      ok_y = hi;
    } else {
      for (int it = 0; it < 24; ++it) {
        const double m = 0.5 * (ok_y + bad_y);
        (at_height(m).status == ItemStatus::Ok ? ok_y : bad_y) = m;
      }
    }
    Plane q = p;
    q.c = ok_y + d.plane_offset;
    const ItemResult res = at_height(q.c);
    if (!grad || res.status != ItemStatus::Ok) return res;
    if (ok_y == hi) return differentiate(q, anchor, {&r.range_hi}, res);
    // The level where the loops merge is a vertex's height (the armpit's saddle): the one
    // vertex between the last Ok and the first merged plane. None or several: no derivative.
    // A mirror pair of armpits ties: their mean motion (kTie).
    std::vector<int32_t> events;
    for (Eigen::Index v = 0; v < b.V.rows(); ++v)
      if (b.V(v, 1) >= ok_y - kTie && b.V(v, 1) <= bad_y + kTie) events.push_back(static_cast<int32_t>(v));
    if (events.empty()) {
      grad->why = "no vertex sets the level where its loops merge";
      return res;
    }
    PlaneGradient pg;
    slice_girth(b, q, anchor, true, gs, &pg);
    add_mean(events, 1, pg.gc, pg.d);
    grad->d = std::move(pg.d);
    grad->available = true;
    return res;
  }
  // Max or min over horizontal planes in [lo, hi]: a scan, then golden-section refinement.
  const double sign = d.search == Search::Max ? 1.0 : -1.0;
  auto moved_anchor = [&](double y) { return Eigen::Vector3d(anchor + (y - p.n.dot(anchor)) * p.n); };
  auto eval = [&](double y, ItemResult& out) {
    Plane q = p;
    q.c = y;
    // The anchor moves with the plane, so the loop followed is the limb's at every level.
    out = slice_girth(b, q, moved_anchor(y), horizontal, gs);
    return out.status == ItemStatus::Ok ? sign * out.value : -INFINITY;
  };
  constexpr int kScan = 17;
  double best_y = lo, best = -INFINITY;
  ItemResult best_r, tmp, first_fail;
  for (int i = 0; i < kScan; ++i) {
    const double y = lo + (hi - lo) * i / (kScan - 1);
    const double v = eval(y, tmp);
    if (v > best) best = v, best_y = y, best_r = tmp;
    if (tmp.status != ItemStatus::Ok && first_fail.message.empty()) first_fail = tmp;
  }
  if (!std::isfinite(best)) return first_fail;
  const double step = (hi - lo) / (kScan - 1);
  const double last_bracket =
      refine_golden_section(eval, std::max(lo, best_y - step), std::min(hi, best_y + step), 12, -1.0, best_y, best, best_r);
  // An optimum inside the range does not move with the range (its derivative in the level is
  // zero); one at an end of the range (within the refinement's last bracket) moves with it.
  Plane q = p;
  q.c = best_y;
  std::vector<const Ref*> bound;
  if (best_y - lo <= 0.01 * step) bound = {&r.range_lo};
  if (hi - best_y <= 0.01 * step) bound = {&r.range_hi};
  if (!grad || best_r.status != ItemStatus::Ok || !bound.empty())
    return differentiate(q, moved_anchor(best_y), bound, best_r);
  // Inside the range the girth is stationary in the level (the envelope theorem), unless the
  // optimum is a kink: the level where the plane passes a vertex of one of the hull's edges,
  // which then carries the level. The refinement's last bracket says how near it must be.
  PlaneGradient pg;
  slice_girth(b, q, moved_anchor(best_y), horizontal, gs, &pg);
  constexpr double kStationary = 0.005;  // mm of girth per mm of level
  if (std::abs(pg.gc) > kStationary) {
    const double bracket = std::max(last_bracket, 1e-9);
    int32_t kink = -1;
    double nearest = INFINITY;
    for (int32_t v : pg.d.vertices()) {
      const double off = std::abs(q.n.dot(b.V.row(v).transpose()) - best_y);
      if (off < nearest) nearest = off, kink = v;
    }
    if (!(nearest <= bracket)) {
      grad->why = "its optimum is not stationary in the level and no vertex sets it";
      return best_r;
    }
    pg.d.add(kink, pg.gc * q.n);
    pg.gn += pg.gc * b.V.row(kink).transpose();
  }
  if (!horizontal) carry_normal(b, d, r, plane_pts, q.n, pg.gn, pg.d);
  grad->d = std::move(pg.d);
  grad->available = true;
  return best_r;
}

// The extent of the region's vertices along axis: lo_out, hi_out, and (when asked for) the
// vertices that set them (those within kTie of the extreme).
ItemResult breadth_like(Body& b, const ItemDef& item, const ResolvedItem& r, int axis, double& lo_out, double& hi_out,
                        std::vector<int32_t>* lo_vertices = nullptr, std::vector<int32_t>* hi_vertices = nullptr) {
  double lo[3], hi[3];
  region_bounds(b, item.def.region, r.lo, r.hi, lo, hi);
  double mn = INFINITY, mx = -INFINITY;
  auto inside = [&](Eigen::Index v) {
    if (r.part_mask && !(b.t.vertex_bit[static_cast<std::size_t>(v)] & r.part_mask)) return false;
    const double x = b.V(v, 0), y = b.V(v, 1), z = b.V(v, 2);
    return !(x < lo[0] || x > hi[0] || y < lo[1] || y > hi[1] || z < lo[2] || z > hi[2]);
  };
  for (Eigen::Index v = 0; v < b.V.rows(); ++v) {
    if (!inside(v)) continue;
    mn = std::min(mn, b.V(v, axis));
    mx = std::max(mx, b.V(v, axis));
  }
  if (!(mx >= mn)) return fail(ItemStatus::EmptyRegion, "no vertex lies in the region of " + item.id);
  lo_out = mn;
  hi_out = mx;
  if (lo_vertices || hi_vertices)
    for (Eigen::Index v = 0; v < b.V.rows(); ++v) {
      if (!inside(v)) continue;
      if (lo_vertices && b.V(v, axis) <= mn + kTie) lo_vertices->push_back(static_cast<int32_t>(v));
      if (hi_vertices && b.V(v, axis) >= mx - kTie) hi_vertices->push_back(static_cast<int32_t>(v));
    }
  return ok(mx - mn);
}

// The derivative of one recorded section path (PathResult::crossings): the polyline from a
// through the crossings to the point q of the last segment nearest b, plus |b - q|; the
// crossings carried to their edges and to the plane, and the plane kept through a and b as they
// move (any such motion: the path is the shortest in the pencil of planes through them, so a
// turn about the chord changes its length only to second order).
void path_gradient(const Body& b, int ia, int ib, const PathResult& pr, VertexGradient& out) {
  const Eigen::Vector3d a = b.L.row(ia).transpose(), e = b.L.row(ib).transpose();
  std::vector<Eigen::Vector3d> P{a};
  for (const auto& x : pr.crossings) P.push_back(edge_crossing(b.V, pr.plane, x[0], x[1]));
  const std::size_t m = P.size() - 1;  // P[m]: the far end of the last segment
  std::vector<Eigen::Vector3d> gP(P.size(), Eigen::Vector3d::Zero());
  Eigen::Vector3d ge = Eigen::Vector3d::Zero();
  auto unit = [](const Eigen::Vector3d& v) {
    const double len = v.norm();
    return Eigen::Vector3d(len > 0 ? Eigen::Vector3d(v / len) : Eigen::Vector3d::Zero());
  };
  for (std::size_t i = 0; i + 2 <= m; ++i) {
    const Eigen::Vector3d u = unit(P[i + 1] - P[i]);
    gP[i + 1] += u, gP[i] -= u;
  }
  if (m >= 1) {
    // The last segment, P[m-1] -> P[m]: t |s| + |e - q|, q = P[m-1] + t s, t = the clamped
    // projection of e (at an inner t the distance is stationary in t).
    const Eigen::Vector3d s = P[m] - P[m - 1];
    const double s2 = s.squaredNorm();
    const double t = s2 > 0 ? std::clamp((e - P[m - 1]).dot(s) / s2, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d q = P[m - 1] + t * s, r = unit(e - q), sh = unit(s);
    if (t > 0 && t < 1) {
      const Eigen::Vector3d w = ((e - P[m - 1]) - sh * sh.dot(e - P[m - 1])) / std::sqrt(s2);
      ge += sh, gP[m - 1] -= sh + w, gP[m] += w;
    } else if (t >= 1) {
      gP[m] += sh, gP[m - 1] -= sh;
    }
    ge += r, gP[m - 1] -= (1 - t) * r, gP[m] -= t * r;
  }
  Eigen::Vector3d gn = Eigen::Vector3d::Zero();
  double gc = 0;
  for (std::size_t i = 1; i <= m; ++i) {
    const auto& x = pr.crossings[i - 1];
    crossing_gradient(b.V, pr.plane.n, pr.plane.c, x[0], x[1], gP[i], out, gn, gc);
  }
  const Eigen::Vector3d ch = e - a, nn = pr.plane.n;
  const double kappa = ch.squaredNorm() > 0 ? (gn.dot(ch) + gc * a.dot(ch)) / ch.squaredNorm() : 0.0;
  b.add_point({ia}, gP[0] + (kappa + gc) * nn, out);
  b.add_point({ib}, ge - kappa * nn, out);
}

ItemResult surface_path(Body& b, const ItemDef& item, const ResolvedItem& r, ItemGradient* grad) {
  const std::size_t n = r.points.size();
  const std::size_t segments = item.def.closed ? n : n - 1;
  double total = 0;
  for (std::size_t s = 0; s < segments; ++s) {
    const int ia = r.points[s][0], ib = r.points[(s + 1) % n][0];
    const SurfaceAnchor a{b.L.row(ia).transpose(), b.t.landmark_faces[ia]};
    const SurfaceAnchor c{b.L.row(ib).transpose(), b.t.landmark_faces[ib]};
    auto cached = b.paths.find({ia, ib});
    if (cached == b.paths.end())
      cached = b.paths.emplace(std::make_pair(ia, ib),
                               shortest_plane_path(b.V, b.t.topo(), a, c, (b.normal_near(ia) + b.normal_near(ib)).normalized(),
                                                   grad != nullptr)).first;
    const PathResult& pr = cached->second;
    if (!pr.ok) {
      const bool boundary = pr.why.find("boundary") != std::string::npos;
      return fail(boundary ? ItemStatus::LoopOpen : ItemStatus::PathNotFound,
                  b.t.landmarks[ia].id + " -> " + b.t.landmarks[ib].id + ": " + pr.why);
    }
    total += pr.length;
    if (grad && !pr.stationary && grad->why.empty())
      grad->why = b.t.landmarks[ia].id + " -> " + b.t.landmarks[ib].id +
                  ": the shortest section sits on a jump of the length in the plane's angle";
    if (grad) path_gradient(b, ia, ib, pr, grad->d);
  }
  if (grad) grad->available = true, grad->approximate = !grad->why.empty();
  return ok(total);
}

// The signed segments of an item on this body (Definition::segments).
double segment_sum(const Body& b, const Definition& d, const ResolvedItem& r) {
  double sum = 0;
  for (std::size_t i = 0; i < d.segments.size(); ++i) {
    const Eigen::Vector3d v = b.at(r.segments[i].second) - b.at(r.segments[i].first);
    sum += d.segments[i].sign * (d.segments[i].axis < 0 ? v.norm() : std::abs(v[d.segments[i].axis]));
  }
  return sum;
}

void segment_gradient(const Body& b, const Definition& d, const ResolvedItem& r, VertexGradient& out) {
  for (std::size_t i = 0; i < d.segments.size(); ++i) {
    const Eigen::Vector3d v = b.at(r.segments[i].second) - b.at(r.segments[i].first);
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const int axis = d.segments[i].axis;
    if (axis < 0) {
      if (v.norm() > 0) g = v.normalized();
    } else {
      g[axis] = v[axis] > 0 ? 1.0 : v[axis] < 0 ? -1.0 : 0.0;
    }
    g *= d.segments[i].sign;
    b.add_point(r.segments[i].second, g, out);
    b.add_point(r.segments[i].first, -g, out);
  }
}

ItemResult plus_segments(ItemResult res, const Body& b, const Definition& d, const ResolvedItem& r,
                         ItemGradient* grad) {
  if (res.status == ItemStatus::Ok && !d.segments.empty()) {
    res.value += segment_sum(b, d, r);
    if (grad && grad->available) segment_gradient(b, d, r, grad->d);
  }
  return res;
}

ItemResult evaluate_kind(Body& b, const ItemDef& item, const ResolvedItem& r, ItemGradient* grad);

// grad: nullptr, or where the item's derivative goes (ItemGradient::available says whether).
ItemResult evaluate(Body& b, const ItemDef& item, const ResolvedItem& r, ItemGradient* grad = nullptr) {
  ItemResult res = evaluate_kind(b, item, r, grad);
  switch (item.def.kind) {
    case Kind::Height:
    case Kind::Distance:
    case Kind::Breadth:
    case Kind::SurfacePath:
    case Kind::SeatedHeight:
      res = plus_segments(std::move(res), b, item.def, r, grad);
      break;
    default:
      break;
  }
  if (res.status == ItemStatus::Ok && !(res.value >= 0))
    return fail(ItemStatus::DegenerateLandmark, item.id + " comes out negative (" + std::to_string(res.value) +
                                                    ") on this body: its landmarks are out of order");
  return res;
}

ItemResult evaluate_kind(Body& b, const ItemDef& item, const ResolvedItem& r, ItemGradient* grad) {
  const auto& F = b.t.topo().faces();
  // The derivative of the kinds that are a few points and vertices (the others fill it in).
  VertexGradient* g = nullptr;
  if (grad && item.def.kind != Kind::Conditioning && item.def.kind != Kind::Girth &&
      item.def.kind != Kind::SurfacePath) {
    grad->available = true;
    g = &grad->d;
  }
  const Eigen::Vector3d ey = Eigen::Vector3d::UnitY(), ez = Eigen::Vector3d::UnitZ();
  for (int l : r.surface_landmarks) {
    const int32_t f = b.t.landmarks[l].face;
    const Eigen::Vector3d p0 = b.V.row(F(f, 0)), p1 = b.V.row(F(f, 1)), p2 = b.V.row(F(f, 2));
    if (0.5 * (p1 - p0).cross(p2 - p0).norm() < kDegenerateArea)
      return fail(ItemStatus::DegenerateLandmark, "landmark " + b.t.landmarks[l].id + " lies on face " +
                                                      std::to_string(f) + ", which has zero area on this body");
  }
  const Definition& d = item.def;
  switch (d.kind) {
    case Kind::Conditioning:
      return fail(ItemStatus::NotMeasured, item.id + " is a conditioning variable, not a body dimension");
    case Kind::Height: {
      double y;
      if (d.extreme != 0) {
        double lo, hi;
        std::vector<int32_t> vlo, vhi;
        ItemResult res = breadth_like(b, item, r, 1, lo, hi, g ? &vlo : nullptr, g ? &vhi : nullptr);
        if (res.status != ItemStatus::Ok) return res;
        y = d.extreme > 0 ? hi : lo;
        // With a point: the vertical distance from it to the extreme vertex (acromion down to
        // the bottom of the flexed elbow).
        if (!r.points.empty()) {
          if (g) {
            const double s = b.at(r.points[0]).y() >= y ? 1.0 : -1.0;
            b.add_point(r.points[0], s * ey, *g);
            add_mean(d.extreme > 0 ? vhi : vlo, 1, -s, *g);
          }
          return ok(std::abs(b.at(r.points[0]).y() - y));
        }
        if (g) add_mean(d.extreme > 0 ? vhi : vlo, 1, 1.0, *g);
      } else {
        y = b.at(r.points[0]).y();
        if (g) b.add_point(r.points[0], ey, *g);
      }
      if (!d.from_seat) {
        if (g) {
          std::vector<int32_t> lowest;
          for (Eigen::Index v = 0; v < b.V.rows(); ++v)
            if (b.V(v, 1) <= b.floor + kTie) lowest.push_back(static_cast<int32_t>(v));
          add_mean(lowest, 1, -1.0, *g);
        }
        return ok(y - b.floor);
      }
      if (std::isnan(b.seat))
        return fail(ItemStatus::PoseFailed, item.id + " is taken from the seat, and its posture '" + item.posture +
                                                "' has no seat on this body");
      if (g) {
        if (b.seat_vertices.empty()) {
          grad->available = false, grad->why = "taken from a seat whose vertices the poser did not give";
        } else {
          add_mean(b.seat_vertices, 1, -1.0, *g);
        }
      }
      return ok(y - b.seat);
    }
    case Kind::Distance: {
      Eigen::Vector3d v = b.at(r.points[1]) - b.at(r.points[0]);
      if (d.projection == Projection::Horizontal) v.y() = 0;
      if (d.projection == Projection::Vertical) v = Eigen::Vector3d(0, v.y(), 0);
      if (g && v.norm() > 0) b.add_point(r.points[1], v.normalized(), *g), b.add_point(r.points[0], -v.normalized(), *g);
      return ok(v.norm());
    }
    case Kind::Breadth: {
      double lo, hi;
      std::vector<int32_t> vlo, vhi;
      const int axis = static_cast<int>(d.axis);
      ItemResult res = breadth_like(b, item, r, axis, lo, hi, g ? &vlo : nullptr, g ? &vhi : nullptr);
      if (res.status != ItemStatus::Ok) return res;
      const bool from_point = d.extent_side != 0 && !r.points.empty();
      if (g) {
        if (!from_point || d.extent_side > 0) add_mean(vhi, axis, 1.0, *g);
        if (!from_point || d.extent_side < 0) add_mean(vlo, axis, -1.0, *g);
        if (from_point) b.add_point(r.points[0], Eigen::Vector3d::Unit(axis) * (d.extent_side > 0 ? -1.0 : 1.0), *g);
      }
      if (!from_point) return res;
      const double from = b.at(r.points[0])[axis];
      return ok(d.extent_side > 0 ? hi - from : from - lo);
    }
    case Kind::Chain:
      if (g) segment_gradient(b, d, r, *g);
      return ok(segment_sum(b, d, r));
    case Kind::SeatedHeight: {
      double lo, hi;
      std::vector<int32_t> vlo;
      ItemResult seat = breadth_like(b, item, r, 2, lo, hi, g ? &vlo : nullptr);
      if (seat.status != ItemStatus::Ok) return seat;
      const Eigen::Vector3d p = b.at(r.points[0]), hip = b.at(r.points[1]);
      if (g) {
        b.add_point(r.points[0], ey, *g);
        b.add_point(r.points[1], ez - ey, *g);
        add_mean(vlo, 2, -1.0, *g);
      }
      return ok(p.y() - hip.y() + (hip.z() - lo));
    }
    case Kind::Girth:
      return girth(b, item, r, grad);
    case Kind::SurfacePath:
      return surface_path(b, item, r, grad);
    case Kind::Volume:
    case Kind::Weight: {
      if (!b.t.closed)
        return fail(ItemStatus::OpenMesh, "the mesh has " + std::to_string(b.t.topo().boundary_edge_count()) +
                                              " boundary edges: it encloses no volume");
      const double litres = enclosed_volume(b.V, F) * 1e-6;
      if (g) {
        // d(6 vol)/da = b x c for each face (a, b, c), relative to the centroid like the value.
        const double s = 1e-6 / 6.0 * (d.kind == Kind::Volume ? 1.0 : b.t.density.kg_per_litre);
        const Eigen::RowVector3d o = b.V.colwise().mean();
        // Summed per vertex here, in face order as compress() would sum the three terms per
        // face (the same values), instead of three terms per face in the gradient: the terms
        // of a whole mesh made the gradient pass grow and fault ~80,000-entry vectors each time.
        std::vector<Eigen::Vector3d> sum(static_cast<std::size_t>(b.V.rows()), Eigen::Vector3d::Zero());
        std::vector<char> used(sum.size(), 0);
        for (Eigen::Index f = 0; f < F.rows(); ++f) {
          const Eigen::Vector3d p0 = (b.V.row(F(f, 0)) - o).transpose(), p1 = (b.V.row(F(f, 1)) - o).transpose(),
                                p2 = (b.V.row(F(f, 2)) - o).transpose();
          sum[static_cast<std::size_t>(F(f, 0))] += s * p1.cross(p2);
          sum[static_cast<std::size_t>(F(f, 1))] += s * p2.cross(p0);
          sum[static_cast<std::size_t>(F(f, 2))] += s * p0.cross(p1);
          used[static_cast<std::size_t>(F(f, 0))] = used[static_cast<std::size_t>(F(f, 1))] =
              used[static_cast<std::size_t>(F(f, 2))] = 1;
        }
        g->reserve(g->size() + sum.size());
        for (std::size_t v = 0; v < sum.size(); ++v)
          if (used[v]) g->add(static_cast<int32_t>(v), sum[v]);
      }
      return ok(d.kind == Kind::Volume ? litres : litres * b.t.density.kg_per_litre);
    }
    case Kind::Reach: {
      // Standing body, arm straightened forward: the shoulder joint centre's horizontal depth in
      // front of the back wall (the most posterior point of the region), plus the straightened
      // arm: shoulder -> elbow -> wrist joint centres -> thumb tip.
      double lo, hi;
      std::vector<int32_t> vlo;
      ItemResult wall = breadth_like(b, item, r, 2, lo, hi, g ? &vlo : nullptr);
      if (wall.status != ItemStatus::Ok) return wall;
      const Eigen::Vector3d s = b.at(r.points[0]), e = b.at(r.points[1]), w = b.at(r.points[2]),
                            tip = b.at(r.points[3]);
      if (g) {
        auto unit = [](const Eigen::Vector3d& v) { return v.norm() > 0 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::Zero(); };
        const Eigen::Vector3d u1 = unit(e - s), u2 = unit(w - e), u3 = unit(tip - w);
        b.add_point(r.points[0], ez - u1, *g);
        b.add_point(r.points[1], u1 - u2, *g);
        b.add_point(r.points[2], u2 - u3, *g);
        b.add_point(r.points[3], u3, *g);
        add_mean(vlo, 2, -1.0, *g);
      }
      return ok((s.z() - lo) + (e - s).norm() + (w - e).norm() + (tip - w).norm());
    }
  }
  return fail(ItemStatus::NotMeasured, "unknown kind");
}

const DensityModel& checked(const DensityModel& density) {
  if (!(density.kg_per_litre > 0) || !std::isfinite(density.kg_per_litre))
    throw InvalidInputError("density must be a positive number of kg per litre");
  return density;
}

}  // namespace

Tape::Tape(const MatrixX3i& F, Eigen::Index n_vertices, LandmarkSet landmarks, std::vector<ItemDef> items,
           DensityModel density, PartLabels parts, std::shared_ptr<const MeshPoser> poser)
    : impl_(std::make_unique<detail::TapeImpl>(F, n_vertices, std::move(landmarks), std::move(items),
                                               checked(density), std::move(parts), std::move(poser))) {}

Tape::Tape(std::unique_ptr<detail::TapeImpl> impl) : impl_(std::move(impl)) {}

Tape Tape::with_density(DensityModel density) const {
  auto impl = std::make_unique<detail::TapeImpl>(*impl_);
  impl->density = checked(density);
  return Tape(std::move(impl));
}

Tape::~Tape() = default;
Tape::Tape(Tape&&) noexcept = default;
Tape& Tape::operator=(Tape&&) noexcept = default;

const std::vector<ItemDef>& Tape::items() const {
  return impl_->items;
}
const LandmarkSet& Tape::landmarks() const {
  return impl_->landmarks;
}
const std::vector<std::string>& Tape::item_mesh_postures() const {
  return impl_->item_posture_name;
}

int Tape::find_item(std::string_view id) const {
  for (std::size_t i = 0; i < impl_->items.size(); ++i)
    if (impl_->items[i].id == id) return static_cast<int>(i);
  for (std::size_t i = 0; i < impl_->items.size(); ++i)
    for (const auto& a : impl_->items[i].aliases)
      if (a == id) return static_cast<int>(i);
  return -1;
}

MeasureResult Tape::measure(const MatrixX3d& V) const {
  std::vector<int> all(impl_->items.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return measure(V, all);
}

namespace {

// measure() and measure_with_gradients(): gradients, when given, has one entry per item.
MeasureResult measure_items(const detail::TapeImpl& t, const MatrixX3d& V, const std::vector<int>& items,
                            std::vector<ItemGradient>* gradients) {
  for (int i : items)
    if (i < 0 || static_cast<std::size_t>(i) >= t.items.size())
      throw InvalidInputError("item index " + std::to_string(i) + " is outside [0, " +
                              std::to_string(t.items.size()) + ")");
  MeasureResult out;
  out.items = items;
  out.results.resize(items.size());
  std::string bad;
  if (V.rows() != t.topo().vertex_count())
    bad = "the body has " + std::to_string(V.rows()) + " vertices, the topology " +
          std::to_string(t.topo().vertex_count());
  else if (!V.allFinite())
    bad = "the body has non-finite coordinates";
  if (!bad.empty()) {
    for (auto& r : out.results) r = fail(ItemStatus::InvalidBody, bad);
    return out;
  }
  // Each mesh posture the chosen items need, posed once.
  std::vector<int> slot(t.mesh_postures.size(), -1);
  std::vector<std::string> names;
  for (int i : items) {
    const int p = t.item_posture[static_cast<std::size_t>(i)];
    if (p >= 0 && slot[static_cast<std::size_t>(p)] < 0) {
      slot[static_cast<std::size_t>(p)] = static_cast<int>(names.size());
      names.push_back(t.mesh_postures[static_cast<std::size_t>(p)]);
    }
  }
  std::vector<PosedMesh> posed;
  std::string pose_error;
  if (!names.empty()) {
    if (!t.poser) {
      pose_error = "this tape has no poser";
    } else {
      try {
        posed = t.poser->pose(V, names, gradients != nullptr);
        if (posed.size() != names.size()) throw InternalError("the poser returned the wrong number of meshes");
        for (const auto& m : posed)
          if (m.V.rows() != V.rows() || m.V.cols() != 3 || !m.V.allFinite())
            throw InternalError("the poser returned a malformed or non-finite mesh");
      } catch (const Error& e) {
        pose_error = e.what();
        posed.clear();
      }
    }
  }
  std::vector<Body> bodies;
  bodies.reserve(posed.size() + 1);
  bodies.emplace_back(V, t);
  for (const auto& m : posed) bodies.emplace_back(m.V, t, m.seat_height, m.seat_vertices);
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto i = static_cast<std::size_t>(items[k]);
    const int p = t.item_posture[i];
    if (p >= 0 && !pose_error.empty()) {
      out.results[k] = fail(ItemStatus::PoseFailed, "cannot pose the body '" + t.mesh_postures[static_cast<std::size_t>(p)] +
                                                        "' for " + t.items[i].id + ": " + pose_error);
      continue;
    }
    const std::size_t b = p < 0 ? 0 : static_cast<std::size_t>(slot[static_cast<std::size_t>(p)]) + 1;
    // A posed item's derivative is taken on the posed body, then carried back to the rest body
    // through the posing (mesh_poser.h PoseGradient).
    const PoseGradient* pose_gradient = b == 0 ? nullptr : posed[b - 1].gradient.get();
    ItemGradient* g = gradients && (b == 0 || pose_gradient) ? &(*gradients)[k] : nullptr;
    out.results[k] = evaluate(bodies[b], t.items[i], t.resolved[i], g);
    if (gradients && b > 0 && !pose_gradient)
      (*gradients)[k].why = "measured on the body posed into '" + t.mesh_postures[static_cast<std::size_t>(p)] +
                            "', whose poser gives no derivative";
    if (g && g->available && pose_gradient) pose_gradient->pull_back(g->d);
  }
  return out;
}


}  // namespace

MeasureResult Tape::measure(const MatrixX3d& V, const std::vector<int>& items) const {
  return measure_items(*impl_, V, items, nullptr);
}

MeasureResult Tape::measure_with_gradients(const MatrixX3d& V, const std::vector<int>& items,
                                           std::vector<ItemGradient>& gradients) const {
  gradients.assign(items.size(), ItemGradient{});
  MeasureResult out = measure_items(*impl_, V, items, &gradients);
  for (std::size_t k = 0; k < items.size(); ++k) {
    ItemGradient& g = gradients[k];
    if (out.results[k].status != ItemStatus::Ok) {
      g = ItemGradient{};
      g.why = out.results[k].message.empty() ? item_status_name(out.results[k].status) : out.results[k].message;
    } else if (!g.available) {
      if (g.why.empty()) g.why = "no analytic derivative for this kind";
      g.d = VertexGradient{};
    } else {
      g.d.compress();
    }
  }
  return out;
}

MatrixX3d Tape::landmark_positions(const MatrixX3d& V) const {
  if (V.rows() != impl_->topo().vertex_count())
    throw TopologyError("the body has " + std::to_string(V.rows()) + " vertices, the topology " +
                        std::to_string(impl_->topo().vertex_count()));
  MatrixX3d L(static_cast<Eigen::Index>(impl_->landmarks.size()), 3);
  for (std::size_t i = 0; i < impl_->landmarks.size(); ++i)
    L.row(i) = landmark_position(impl_->landmarks[i], V).transpose();
  return L;
}

}  // namespace mnk::measure
