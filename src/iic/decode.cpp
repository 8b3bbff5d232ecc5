#include "iic/decode.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "core/cpu_clock.h"
#include "core/error.h"
#include "iic/vertex_solve.h"

namespace mnk::iic {
namespace {

constexpr std::size_t kCachedPatterns = 4;

std::size_t at(Eigen::Index i) { return static_cast<std::size_t>(i); }

void check_rotation(const Eigen::Matrix3d& R, const std::string& what) {
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() <= 0)
    throw InvalidInputError(what + " is not a rotation matrix (orthonormal columns a, b, n, det +1)");
}

// Sorted pattern plus targets in the pattern's order, from handles with fields (hard, weight),
// an index (Index) and a target (Target).
template <class Handle, class Index, class TargetOf, class Target>
Pattern make_pattern(const std::vector<Handle>& handles, Eigen::Index limit, const char* what, Index index_of,
                     TargetOf target_of, std::vector<Target>& hard_t, std::vector<Target>& soft_t) {
  std::map<int32_t, const Handle*> hard, soft;
  for (const Handle& h : handles) {
    const int32_t idx = index_of(h);
    if (idx < 0 || idx >= limit)
      throw InvalidInputError(std::string(what) + " handle index " + std::to_string(idx) + " is outside [0, " +
                              std::to_string(limit) + ")");
    if (hard.count(idx) || soft.count(idx))
      throw InvalidInputError(std::string(what) + " " + std::to_string(idx) + " has more than one handle");
    if (!h.hard && !(h.weight > 0 && std::isfinite(h.weight)))
      throw InvalidInputError(std::string("soft ") + what + " handle weight must be finite and > 0, got " +
                              std::to_string(h.weight));
    (h.hard ? hard : soft)[idx] = &h;
  }
  Pattern p;
  for (const auto& [i, h] : hard) p.hard.push_back(i);
  for (const auto& [i, h] : soft) {
    p.soft.push_back(i);
    p.soft_weights.push_back(h->weight);
  }
  hard_t.clear();
  soft_t.clear();
  for (const auto& [i, h] : hard) hard_t.push_back(target_of(*h));
  for (const auto& [i, h] : soft) soft_t.push_back(target_of(*h));
  return p;
}

}  // namespace

struct Decoder::Cache {
  FrameScratch frame_scratch;
  // Per-decode arrays of a few MB each, kept so that repeated decodes neither allocate nor
  // touch fresh pages.
  std::vector<std::array<Eigen::Vector3d, 3>> local;
  std::vector<Eigen::Matrix3d> T, X;
  std::vector<std::unique_ptr<FaceSystem>> faces;
  std::vector<std::unique_ptr<VertexSystem>> vertices;
  DirectFrameSolver direct;

  template <class S, class Make>
  static const S& find(std::vector<std::unique_ptr<S>>& list, const Pattern& p, Make make) {
    for (auto& s : list)
      if (s->pattern() == p) return *s;
    if (list.size() >= kCachedPatterns) list.erase(list.begin());
    list.push_back(make());
    return *list.back();
  }
};

Decoder::Decoder(std::shared_ptr<const IicTopology> topology)
    : topo_(std::move(topology)), cache_(std::make_unique<Cache>()) {
  if (!topo_) throw InvalidInputError("decoder needs a topology");
}
Decoder::~Decoder() = default;

void check_coordinates(const Topology& topology, const Coordinates& x) {
  if (x.rows() != topology.edge_count())
    throw InvalidInputError("IIC coordinates have " + std::to_string(x.rows()) + " edges, the topology " +
                            std::to_string(topology.edge_count()));
  for (Eigen::Index e = 0; e < x.rows(); ++e) {
    if (!x.row(e).allFinite())
      throw InvalidInputError("IIC coordinates of edge " + std::to_string(e) + " are not finite");
    if (!(x(e, 0) > 0))
      throw InvalidInputError("IIC length of edge " + std::to_string(e) + " is " + std::to_string(x(e, 0)) +
                              "; lengths must be > 0");
  }
}

double length_error(const Topology& topology, const Coordinates& x, const MatrixX3d& V) {
  const MatrixX2i& E = topology.edges();
  double s = 0;
  for (Eigen::Index e = 0; e < E.rows(); ++e)
    s += std::abs(x(e, 0) - (V.row(E(e, 0)) - V.row(E(e, 1))).norm()) / x(e, 0);
  return E.rows() ? s / static_cast<double>(E.rows()) : 0.0;
}

Handles anchors_from(const MatrixX3d& V, const MatrixX3i& F, int32_t face, int32_t vertex) {
  if (face < 0 || face >= F.rows() || vertex < 0 || vertex >= V.rows())
    throw InvalidInputError("anchor face or vertex out of range");
  Handles h;
  h.frames.push_back({face, face_frame(V, F, face), true, 1.0});
  h.positions.push_back({vertex, V.row(vertex).transpose(), true, 1.0});
  return h;
}

MatrixX3d Decoder::decode(const Coordinates& x, const DecodeOptions& opt, const Handles& handles,
                          DecodeReport* report) {
  const IicTopology& topo = *topo_;
  const Topology& top = topo.topology();
  check_coordinates(top, x);
  if (opt.refine_max_iterations < 0) throw InvalidInputError("refine_max_iterations must be >= 0");
  if (opt.refine_max_iterations > 0 && !(opt.refine_epsilon > 0 && opt.refine_weight > 0))
    throw InvalidInputError("refine_epsilon and refine_weight must be > 0");
  DecodeReport rep;

  // Constraint patterns and targets (defaults fix the gauge at face 0 / vertex 0).
  FrameTargets ft;
  Pattern fp = IicTopology::default_pattern();
  ft.hard = {Eigen::Matrix3d::Identity()};
  if (!handles.frames.empty()) {
    for (const FrameHandle& h : handles.frames) check_rotation(h.frame, "frame handle of face " + std::to_string(h.face));
    fp = make_pattern(
        handles.frames, top.face_count(), "face", [](const FrameHandle& h) { return h.face; },
        [](const FrameHandle& h) { return h.frame; }, ft.hard, ft.soft);
  }
  PositionTargets pt;
  Pattern vp = IicTopology::default_pattern();
  pt.hard = {Eigen::Vector3d::Zero()};
  if (!handles.positions.empty()) {
    for (const PositionHandle& h : handles.positions)
      if (!h.position.allFinite())
        throw InvalidInputError("position handle of vertex " + std::to_string(h.vertex) + " is not finite");
    vp = make_pattern(
        handles.positions, top.vertex_count(), "vertex", [](const PositionHandle& h) { return h.vertex; },
        [](const PositionHandle& h) { return h.position; }, pt.hard, pt.soft);
  }
  auto face_system = [&](const Pattern& p) -> const FaceSystem& {
    if (p == topo.default_faces().pattern()) return topo.default_faces();
    if (p == topo.default_refine_faces().pattern()) return topo.default_refine_faces();
    return Cache::find(cache_->faces, p, [&] { return std::make_unique<FaceSystem>(top, topo.dual(), p); });
  };
  const FaceSystem& fsys = face_system(fp);
  const VertexSystem& vsys =
      vp == topo.default_vertices().pattern()
          ? topo.default_vertices()
          : Cache::find(cache_->vertices, vp, [&] { return std::make_unique<VertexSystem>(top, vp); });

  CpuLap lap;
  // Triangles from their lengths, and the relative rotations T_e of eq. 4.4.
  const MatrixX3i& FE = top.face_edges();
  std::vector<std::array<Eigen::Vector3d, 3>>& local = cache_->local;
  local.resize(at(top.face_count()));
  for (Eigen::Index f = 0; f < top.face_count(); ++f) {
    bool flat = false;
    local[at(f)] = local_edge_vectors(Eigen::Vector3d(x(FE(f, 0), 0), x(FE(f, 1), 0), x(FE(f, 2), 0)), &flat);
    rep.flat_triangles += flat ? 1 : 0;
  }
  const std::vector<DualEdge>& dual = topo.dual();
  std::vector<Eigen::Matrix3d>& T = cache_->T;
  T.resize(dual.size());
  for (std::size_t d = 0; d < dual.size(); ++d) {
    const Eigen::Vector3d& r_edge = local[at(dual[d].R)][static_cast<std::size_t>(dual[d].kR)];
    const double len = r_edge.norm();
    const Eigen::Vector3d e_loc = len > 0 ? Eigen::Vector3d(-r_edge / len) : Eigen::Vector3d::UnitX();
    T[d] = relative_rotation(e_loc, x(dual[d].edge, 1), x(dual[d].edge, 2));
  }

  auto solve_frames = [&](const FaceSystem& sys, const FrameTargets& targets, FrameSolveStats* st,
                          std::vector<Eigen::Matrix3d>& X) {
    if (opt.solver == FrameSolver::Gauged) {
      FrameSolveStats local_st;
      solve_frames_gauged(topo, sys, T, targets, opt.gauged, cache_->frame_scratch, X, &local_st);
      if (st) *st = local_st;
      if (local_st.converged) return;
      if (!opt.direct_fallback)
        throw ConvergenceError("IIC frame solve: CG stopped at relative residual " +
                               std::to_string(local_st.relative_residual) + " after " +
                               std::to_string(local_st.iterations) + " iterations");
    } else if (opt.solver != FrameSolver::Direct) {
      throw InvalidInputError("unknown frame solver");
    }
    rep.used_direct = true;
    X = cache_->direct.solve(topo, sys, T, targets);
  };
  auto orthonormalize_all = [&](std::vector<Eigen::Matrix3d>& X) {
    for (auto& M : X) M = orthonormalize(M, opt.orthonormalization);
  };

  std::vector<Eigen::Matrix3d>& X = cache_->X;
  lap(rep.cpu.rotations);
  solve_frames(fsys, ft, &rep.frames, X);
  lap(rep.cpu.frames);
  orthonormalize_all(X);
  for (std::size_t h = 0; h < fp.hard.size(); ++h) X[at(fp.hard[h])] = ft.hard[h];
  lap(rep.cpu.orthonormalization);
  MatrixX3d V = solve_vertices(top, vsys, X, local, pt);
  lap(rep.cpu.vertices);
  double e = length_error(top, x, V);
  lap(rep.cpu.length_error);

  if (opt.refine_max_iterations > 0) {
    Pattern rp = fp;
    rp.uniform = opt.refine_weight;
    const FaceSystem& rsys = face_system(rp);
    std::vector<Eigen::Matrix3d> current(at(top.face_count()));
    FrameTargets rt = ft;
    rt.uniform = &current;
    rt.gauge = &current;
    for (int it = 0; it < opt.refine_max_iterations && e > opt.refine_epsilon; ++it) {
      for (Eigen::Index f = 0; f < top.face_count(); ++f) {
        try {
          current[at(f)] = face_frame(V, top.faces(), f);
        } catch (const MeshError&) {
          current[at(f)] = X[at(f)];  // a collapsed face keeps its previous frame
        }
      }
      std::vector<Eigen::Matrix3d> Xr;
      solve_frames(rsys, rt, nullptr, Xr);
      orthonormalize_all(Xr);
      for (std::size_t h = 0; h < fp.hard.size(); ++h) Xr[at(fp.hard[h])] = ft.hard[h];
      MatrixX3d Vr = solve_vertices(top, vsys, Xr, local, pt);
      const double er = length_error(top, x, Vr);
      ++rep.refine_iterations;
      const bool stalled = std::abs(er - e) <= opt.refine_epsilon;
      if (er <= e) {  // keep the better shape; the heuristic is not guaranteed to descend
        V = std::move(Vr);
        X = std::move(Xr);
      }
      e = std::min(e, er);
      if (stalled) break;
    }
    lap(rep.cpu.refinement);
  }
  rep.length_error = e;
  if (report) *report = rep;
  return V;
}

}  // namespace mnk::iic
