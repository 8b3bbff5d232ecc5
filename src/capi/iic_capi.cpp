// C API of isometry-invariant intrinsic coordinates (include/manikin/iic.h).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "capi/guard.h"
#include "capi/handles.h"
#include "capi/iic_handles.h"
#include "iic/geometry.h"
#include "manikin/iic.h"

using mnk::capi::guard;
using mnk::capi::require;

namespace {

using mnk::iic::Coordinates;

void check_storage(int storage) {
  if (storage != MNK_IIC_FLOAT64 && storage != MNK_IIC_FLOAT32)
    throw mnk::InvalidInputError("storage " + std::to_string(storage) + " is not an mnk_iic_storage");
}

// A new handle holding x in the requested storage.
mnk_iic_coords* make_coords(std::shared_ptr<const mnk::iic::IicTopology> topo, Coordinates x, int storage) {
  auto h = std::make_unique<mnk_iic_coords>();
  h->topo = std::move(topo);
  h->storage = storage;
  if (storage == MNK_IIC_FLOAT32) h->f = x.cast<float>();
  else h->d = std::move(x);
  return h.release();
}

Coordinates as_double(const mnk_iic_coords& c) {
  return c.storage == MNK_IIC_FLOAT32 ? Coordinates(c.f.cast<double>()) : c.d;
}

void check_same_topology(const mnk::iic::IicTopology& a, const mnk::iic::IicTopology& b, const char* what) {
  if (&a == &b) return;
  if (a.topology().vertex_count() != b.topology().vertex_count() || a.topology().faces() != b.topology().faces())
    throw mnk::TopologyError(std::string(what) + " belongs to a different topology");
}

mnk::MatrixX3d map_vertices(const mnk::iic::IicTopology& t, const double* vertices, size_t n_vertices) {
  require(vertices, "vertices");
  if (n_vertices != static_cast<size_t>(t.topology().vertex_count()))
    throw mnk::InvalidInputError("got " + std::to_string(n_vertices) + " vertices, the topology has " +
                                 std::to_string(t.topology().vertex_count()));
  return Eigen::Map<const mnk::MatrixX3d>(vertices, static_cast<Eigen::Index>(n_vertices), 3);
}

Eigen::Matrix3d frame_from(const double m[9]) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m);
}

mnk::iic::DecodeOptions to_options(const mnk_iic_decode_options* o) {
  mnk::iic::DecodeOptions d;
  if (!o) return d;
  mnk::capi::check_struct_version(o->version, MNK_IIC_DECODE_OPTIONS_VERSION, "mnk_iic_decode_options");
  auto bad = [](const std::string& what) { throw mnk::InvalidInputError("mnk_iic_decode_options: " + what); };
  if (o->orthonormalization < MNK_IIC_ORTHO_QR || o->orthonormalization > MNK_IIC_ORTHO_SVD)
    bad("orthonormalization " + std::to_string(o->orthonormalization) + " is unknown");
  if (o->frame_solver != MNK_IIC_SOLVER_GAUGED && o->frame_solver != MNK_IIC_SOLVER_DIRECT)
    bad("frame_solver " + std::to_string(o->frame_solver) + " is unknown");
  if (!(o->cg_tolerance >= 1e-14 && o->cg_tolerance <= 1e-2)) bad("cg_tolerance must be in [1e-14, 1e-2]");
  if (o->cg_max_iterations < 1 || o->cg_max_iterations > 100000) bad("cg_max_iterations must be in [1, 100000]");
  if (o->gauge_steps < 0 || o->gauge_steps > 20) bad("gauge_steps must be in [0, 20]");
  if (o->refine_max_iterations < 0) bad("refine_max_iterations must be >= 0");
  if (!(o->refine_epsilon > 0) || !std::isfinite(o->refine_epsilon)) bad("refine_epsilon must be > 0");
  if (!(o->refine_weight > 0) || !std::isfinite(o->refine_weight)) bad("refine_weight must be > 0");
  d.orthonormalization = static_cast<mnk::iic::Orthonormalization>(o->orthonormalization);
  d.solver = static_cast<mnk::iic::FrameSolver>(o->frame_solver);
  d.gauged.tolerance = o->cg_tolerance;
  d.gauged.max_iterations = o->cg_max_iterations;
  d.gauged.gauge_steps = o->gauge_steps;
  d.direct_fallback = o->direct_fallback != 0;
  d.refine_max_iterations = o->refine_max_iterations;
  d.refine_epsilon = o->refine_epsilon;
  d.refine_weight = o->refine_weight;
  return d;
}

mnk::iic::Handles to_handles(const mnk_iic_handles* h) {
  mnk::iic::Handles out;
  if (!h) return out;
  mnk::capi::check_struct_version(h->version, MNK_IIC_HANDLES_VERSION, "mnk_iic_handles");
  if (h->n_frames) require(h->frames, "handles->frames");
  if (h->n_positions) require(h->positions, "handles->positions");
  for (size_t k = 0; k < h->n_frames; ++k) {
    const mnk_iic_frame_handle& f = h->frames[k];
    out.frames.push_back({f.face, frame_from(f.frame), f.hard != 0, f.weight});
  }
  for (size_t k = 0; k < h->n_positions; ++k) {
    const mnk_iic_position_handle& p = h->positions[k];
    out.positions.push_back({p.vertex, Eigen::Vector3d(p.position[0], p.position[1], p.position[2]), p.hard != 0,
                             p.weight});
  }
  return out;
}

}  // namespace

extern "C" {

int mnk_iic_topology_new(mnk_iic_topology** out, const mnk_mesh* mesh) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(mesh, "mesh");
    auto h = std::make_unique<mnk_iic_topology>();
    h->topo = std::make_shared<const mnk::iic::IicTopology>(mesh->mesh.F, mesh->mesh.V.rows());
    *out = h.release();
  });
}

void mnk_iic_topology_free(mnk_iic_topology* topology) { delete topology; }

size_t mnk_iic_topology_vertex_count(const mnk_iic_topology* t) {
  return t ? static_cast<size_t>(t->topo->topology().vertex_count()) : 0;
}
size_t mnk_iic_topology_face_count(const mnk_iic_topology* t) {
  return t ? static_cast<size_t>(t->topo->topology().face_count()) : 0;
}
size_t mnk_iic_topology_edge_count(const mnk_iic_topology* t) {
  return t ? static_cast<size_t>(t->topo->topology().edge_count()) : 0;
}

int mnk_iic_topology_edges(const mnk_iic_topology* t, int32_t* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(t, "topology");
    const auto& E = t->topo->topology().edges();
    mnk::capi::copy_out(__func__, E.data(), static_cast<size_t>(E.size()), buffer, capacity, needed);
  });
}

int mnk_iic_topology_edge_faces(const mnk_iic_topology* t, int32_t* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(t, "topology");
    const auto& EF = t->topo->topology().edge_faces();
    mnk::capi::copy_out(__func__, EF.data(), static_cast<size_t>(EF.size()), buffer, capacity, needed);
  });
}

int mnk_iic_face_frame(double out[9], const mnk_iic_topology* t, const double* vertices, size_t n_vertices,
                       int32_t face) {
  return guard(__func__, [&] {
    require(out, "out");
    require(t, "topology");
    const mnk::MatrixX3d V = map_vertices(*t->topo, vertices, n_vertices);
    if (face < 0 || face >= t->topo->topology().face_count())
      throw mnk::InvalidInputError("face " + std::to_string(face) + " is out of range");
    const Eigen::Matrix3d F = mnk::iic::face_frame(V, t->topo->topology().faces(), face);
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> dst(out);
    dst = F;
  });
}

int mnk_iic_encode(mnk_iic_coords** out, const mnk_iic_topology* t, const double* vertices, size_t n_vertices,
                   int storage) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(t, "topology");
    check_storage(storage);
    const mnk::MatrixX3d V = map_vertices(*t->topo, vertices, n_vertices);
    *out = make_coords(t->topo, mnk::iic::encode(t->topo->topology(), V), storage);
  });
}

int mnk_iic_coords_new(mnk_iic_coords** out, const mnk_iic_topology* t, const double* values, size_t n_edges,
                       int storage) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(t, "topology");
    require(values, "values");
    check_storage(storage);
    Coordinates x = Eigen::Map<const mnk::MatrixX3d>(values, static_cast<Eigen::Index>(n_edges), 3);
    mnk::iic::check_coordinates(t->topo->topology(), x);
    for (Eigen::Index e = 0; e < x.rows(); ++e) {
      x(e, 1) = mnk::iic::wrap_pi(x(e, 1));
      x(e, 2) = mnk::iic::wrap_2pi(x(e, 2));
    }
    *out = make_coords(t->topo, std::move(x), storage);
  });
}

void mnk_iic_coords_free(mnk_iic_coords* coords) { delete coords; }

size_t mnk_iic_coords_edge_count(const mnk_iic_coords* c) {
  if (!c) return 0;
  return static_cast<size_t>(c->storage == MNK_IIC_FLOAT32 ? c->f.rows() : c->d.rows());
}

int mnk_iic_coords_storage(const mnk_iic_coords* c) { return c ? c->storage : -1; }

int mnk_iic_coords_values(const mnk_iic_coords* c, double* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(c, "coords");
    if (c->storage == MNK_IIC_FLOAT64) {
      mnk::capi::copy_out(__func__, c->d.data(), static_cast<size_t>(c->d.size()), buffer, capacity, needed);
    } else {
      const Coordinates d = as_double(*c);
      mnk::capi::copy_out(__func__, d.data(), static_cast<size_t>(d.size()), buffer, capacity, needed);
    }
  });
}

int mnk_iic_blend(mnk_iic_coords** out, const mnk_iic_coords* const* sets, const double* weights, size_t n,
                  int storage) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    check_storage(storage);
    if (n == 0) throw mnk::InvalidInputError("blend needs at least one coordinate set");
    require(sets, "sets");
    require(weights, "weights");
    for (size_t k = 0; k < n; ++k) {
      require(sets[k], ("sets[" + std::to_string(k) + "]").c_str());
      check_same_topology(*sets[0]->topo, *sets[k]->topo, ("sets[" + std::to_string(k) + "]").c_str());
    }
    const std::vector<double> w(weights, weights + n);
    // Blend straight from each set's own storage (no copies of float sets).
    bool all_float = true, all_double = true;
    for (size_t k = 0; k < n; ++k) {
      all_float = all_float && sets[k]->storage == MNK_IIC_FLOAT32;
      all_double = all_double && sets[k]->storage == MNK_IIC_FLOAT64;
    }
    Coordinates x;
    if (all_double) {
      std::vector<const Coordinates*> p;
      for (size_t k = 0; k < n; ++k) p.push_back(&sets[k]->d);
      x = mnk::iic::blend(p, w);
    } else if (all_float) {
      std::vector<const mnk::iic::CoordinatesF*> p;
      for (size_t k = 0; k < n; ++k) p.push_back(&sets[k]->f);
      x = mnk::iic::blend_f32(p, w);
    } else {
      std::vector<Coordinates> copies;
      copies.reserve(n);
      std::vector<const Coordinates*> p;
      for (size_t k = 0; k < n; ++k) {
        copies.push_back(as_double(*sets[k]));
        p.push_back(&copies.back());
      }
      x = mnk::iic::blend(p, w);
    }
    *out = make_coords(sets[0]->topo, std::move(x), storage);
  });
}

MNK_CAPI_DEFINE_INIT(mnk_iic_decode_options, MNK_IIC_DECODE_OPTIONS, opts)

MNK_CAPI_DEFINE_INIT(mnk_iic_handles, MNK_IIC_HANDLES, handles)

MNK_CAPI_DEFINE_INIT(mnk_iic_decode_report, MNK_IIC_DECODE_REPORT, report)

int mnk_iic_decoder_new(mnk_iic_decoder** out, const mnk_iic_topology* t) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(t, "topology");
    *out = new mnk_iic_decoder(t->topo);
  });
}

void mnk_iic_decoder_free(mnk_iic_decoder* decoder) { delete decoder; }

int mnk_iic_decode(mnk_iic_decoder* decoder, const mnk_iic_coords* coords, const mnk_iic_decode_options* opts,
                   const mnk_iic_handles* handles, double* vertices, size_t capacity, size_t* needed,
                   mnk_iic_decode_report* report) {
  return guard(__func__, [&] {
    require(decoder, "decoder");
    require(coords, "coords");
    if (report)
      mnk::capi::check_struct_version(report->version, MNK_IIC_DECODE_REPORT_VERSION, "mnk_iic_decode_report");
    check_same_topology(decoder->dec.topology(), *coords->topo, "coords");
    const size_t n = static_cast<size_t>(decoder->dec.topology().topology().vertex_count()) * 3;
    if (needed) *needed = n;
    if (!vertices || capacity < n)
      throw mnk::Error(MNK_EBUFS, "buffer holds " + std::to_string(vertices ? capacity : 0) + " doubles, " +
                                      std::to_string(n) + " needed");
    const mnk::iic::DecodeOptions o = to_options(opts);
    const mnk::iic::Handles h = to_handles(handles);
    mnk::iic::DecodeReport r;
    const mnk::MatrixX3d V = coords->storage == MNK_IIC_FLOAT32
                                 ? decoder->dec.decode(as_double(*coords), o, h, &r)
                                 : decoder->dec.decode(coords->d, o, h, &r);
    std::copy(V.data(), V.data() + n, vertices);
    if (report) {
      report->cg_iterations = r.frames.iterations;
      report->gauge_steps = r.frames.gauge_steps;
      report->cg_relative_residual = r.frames.relative_residual;
      report->used_direct = r.used_direct ? 1 : 0;
      report->refine_iterations = r.refine_iterations;
      report->length_error = r.length_error;
      report->flat_triangles = static_cast<size_t>(r.flat_triangles);
    }
  });
}

}  // extern "C"
