// C API of meshes and mesh files (include/manikin/mesh.h).
#include <algorithm>
#include <cmath>
#include <memory>
#include <cstring>

#include "capi/guard.h"
#include "capi/handles.h"
#include "io/mesh_io.h"
#include "manikin/mesh.h"
#include "mesh/validate.h"

using mnk::capi::guard;
using mnk::capi::require;

namespace {

mnk::io::Format to_format(int f) {
  if (f < MNK_FORMAT_AUTO || f > MNK_FORMAT_OFF)
    throw mnk::InvalidInputError("format " + std::to_string(f) + " is not an mnk_mesh_format");
  return static_cast<mnk::io::Format>(f);
}

mnk::io::Encoding to_encoding(int e) {
  if (e < MNK_ENCODING_DEFAULT || e > MNK_ENCODING_BINARY_BE)
    throw mnk::InvalidInputError("encoding " + std::to_string(e) + " is not an mnk_encoding");
  return static_cast<mnk::io::Encoding>(e);
}

}  // namespace

extern "C" {

MNK_CAPI_DEFINE_INIT(mnk_read_options, MNK_READ_OPTIONS, opts)

MNK_CAPI_DEFINE_INIT(mnk_write_options, MNK_WRITE_OPTIONS, opts)

MNK_CAPI_DEFINE_INIT(mnk_mesh_report, MNK_MESH_REPORT, report)

int mnk_mesh_new(mnk_mesh** out, const double* vertices, size_t n_vertices, const int32_t* faces,
                 size_t n_faces) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    if (n_vertices > 0) require(vertices, "vertices");
    if (n_faces > 0) require(faces, "faces");
    if (n_vertices > static_cast<size_t>(INT32_MAX) || n_faces > static_cast<size_t>(INT32_MAX))
      throw mnk::InvalidInputError("more than 2^31 - 1 vertices or faces");
    auto h = std::make_unique<mnk_mesh>();
    h->mesh.V = Eigen::Map<const mnk::MatrixX3d>(vertices, static_cast<Eigen::Index>(n_vertices), 3);
    h->mesh.F = Eigen::Map<const mnk::MatrixX3i>(faces, static_cast<Eigen::Index>(n_faces), 3);
    mnk::check_indices_and_finite(h->mesh);
    *out = h.release();
  });
}

int mnk_mesh_read(mnk_mesh** out, const char* path, const mnk_read_options* opts) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(path, "path");
    mnk::io::ReadOptions ro;
    if (opts) {
      mnk::capi::check_struct_version(opts->version, MNK_READ_OPTIONS_VERSION, "mnk_read_options");
      ro.format = to_format(opts->format);
      if (opts->group) ro.group = opts->group;
    }
    auto h = std::make_unique<mnk_mesh>();
    h->mesh = mnk::io::read_mesh(path, ro, &h->warnings);
    *out = h.release();
  });
}

int mnk_mesh_write(const mnk_mesh* mesh, const char* path, const mnk_write_options* opts) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    require(path, "path");
    mnk::io::WriteOptions wo;
    if (opts) {
      mnk::capi::check_struct_version(opts->version, MNK_WRITE_OPTIONS_VERSION, "mnk_write_options");
      wo.format = to_format(opts->format);
      wo.encoding = to_encoding(opts->encoding);
    }
    mnk::io::write_mesh(mesh->mesh, path, wo);
  });
}

int mnk_mesh_copy(mnk_mesh** out, const mnk_mesh* mesh) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(mesh, "mesh");
    *out = new mnk_mesh(*mesh);
  });
}

void mnk_mesh_free(mnk_mesh* mesh) { delete mesh; }

size_t mnk_mesh_vertex_count(const mnk_mesh* mesh) { return mesh ? mesh->mesh.vertex_count() : 0; }
size_t mnk_mesh_face_count(const mnk_mesh* mesh) { return mesh ? mesh->mesh.face_count() : 0; }

int mnk_mesh_vertices(const mnk_mesh* mesh, double* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    mnk::capi::copy_out(__func__, mesh->mesh.V.data(), mesh->mesh.vertex_count() * 3, buffer, capacity, needed);
  });
}

int mnk_mesh_faces(const mnk_mesh* mesh, int32_t* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    mnk::capi::copy_out(__func__, mesh->mesh.F.data(), mesh->mesh.face_count() * 3, buffer, capacity, needed);
  });
}

int mnk_mesh_face_labels(const mnk_mesh* mesh, int32_t* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    const auto& m = mesh->mesh;
    if (m.face_labels.empty()) {
      // An unlabelled mesh reports -1 for every face.
      if (needed) *needed = m.face_count();
      if (m.face_count() == 0) return;
      if (!buffer || capacity < m.face_count())
        throw mnk::Error(MNK_EBUFS, "buffer holds " + std::to_string(buffer ? capacity : 0) +
                                        " elements, " + std::to_string(m.face_count()) + " needed");
      std::fill(buffer, buffer + m.face_count(), -1);
      return;
    }
    mnk::capi::copy_out(__func__, m.face_labels.data(), m.face_labels.size(), buffer, capacity, needed);
  });
}

size_t mnk_mesh_label_count(const mnk_mesh* mesh) { return mesh ? mesh->mesh.label_names.size() : 0; }

int mnk_mesh_label_name(const mnk_mesh* mesh, size_t index, char* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    const auto& names = mesh->mesh.label_names;
    if (index >= names.size())
      throw mnk::InvalidInputError("label index " + std::to_string(index) + " is not below the label count " +
                                   std::to_string(names.size()));
    const std::string& s = names[index];
    mnk::capi::copy_out(__func__, s.c_str(), s.size() + 1, buffer, capacity, needed);
  });
}

size_t mnk_mesh_warning_count(const mnk_mesh* mesh) { return mesh ? mesh->warnings.size() : 0; }

int mnk_mesh_warning(const mnk_mesh* mesh, size_t index, char* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    const auto& warnings = mesh->warnings;
    if (index >= warnings.size())
      throw mnk::InvalidInputError("warning index " + std::to_string(index) + " is not below the warning count " +
                                   std::to_string(warnings.size()));
    const std::string& s = warnings[index];
    mnk::capi::copy_out(__func__, s.c_str(), s.size() + 1, buffer, capacity, needed);
  });
}

int mnk_mesh_validate(const mnk_mesh* mesh, mnk_mesh_report* report) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    require(report, "report");
    mnk::capi::check_struct_version(report->version, MNK_MESH_REPORT_VERSION, "mnk_mesh_report");
    const mnk::MeshReport r = mnk::validate_mesh(mesh->mesh);
    report->vertex_count = r.vertex_count;
    report->face_count = r.face_count;
    report->edge_count = r.edge_count;
    report->boundary_edge_count = r.boundary_edge_count;
    report->boundary_loop_count = r.boundary_loop_count;
    report->nonmanifold_edge_count = r.nonmanifold_edge_count;
    report->nonmanifold_vertex_count = r.nonmanifold_vertex_count;
    report->inconsistent_edge_count = r.inconsistent_edge_count;
    report->degenerate_face_count = r.degenerate_face_count;
    report->nonfinite_vertex_count = r.nonfinite_vertex_count;
    report->isolated_vertex_count = r.isolated_vertex_count;
    report->component_count = r.component_count;
    report->euler_characteristic = r.euler_characteristic;
    report->genus = r.genus;
    report->is_manifold = r.is_manifold;
    report->is_oriented = r.is_oriented;
    report->is_watertight = r.is_watertight;
    for (int k = 0; k < 3; ++k) {
      report->bbox_min[k] = r.bbox_min[k];
      report->bbox_max[k] = r.bbox_max[k];
    }
  });
}

}  // extern "C"
