// C API of volume meshes (include/manikin/tetra.h).
#include <cctype>
#include <memory>
#include <string>

#include "capi/guard.h"
#include "capi/handles.h"
#include "manikin/tetra.h"
#include "tetra/tetgen_files.h"
#include "tetra/tetrahedralize.h"

using mnk::capi::guard;
using mnk::capi::require;

struct mnk_tetmesh {
  mnk::tetra::TetMesh mesh;
};

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
  return true;
}

}  // namespace

static_assert(MNK_TETRA_MIN_QUALITY == mnk::tetra::kMinQuality, "one home for the bound");
static_assert(MNK_TETRA_DEFAULT_QUALITY == mnk::tetra::kDefaultQuality, "one home for the default");

extern "C" {

MNK_CAPI_DEFINE_INIT(mnk_tetra_options, MNK_TETRA_OPTIONS, opts)

int mnk_tetrahedralize(mnk_tetmesh** out, const mnk_mesh* surface, const mnk_tetra_options* opts) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(surface, "surface");
    const mnk_tetra_options o = opts ? *opts : mnk_tetra_options MNK_TETRA_OPTIONS_INIT;
    mnk::capi::check_struct_version(o.version, MNK_TETRA_OPTIONS_VERSION, "mnk_tetra_options");
    mnk::tetra::TetgenOptions options;
    options.quality = o.quality;
    options.max_volume = o.max_volume;
    options.keep_surface = o.keep_surface != 0;
    options.timeout_seconds = o.timeout_seconds;
    if (o.program) options.program = o.program;
    auto h = std::make_unique<mnk_tetmesh>();
    h->mesh = mnk::tetra::tetrahedralize(surface->mesh, options);
    *out = h.release();
  });
}

void mnk_tetmesh_free(mnk_tetmesh* mesh) { delete mesh; }

size_t mnk_tetmesh_vertex_count(const mnk_tetmesh* mesh) { return mesh ? mesh->mesh.vertex_count() : 0; }
size_t mnk_tetmesh_tet_count(const mnk_tetmesh* mesh) { return mesh ? mesh->mesh.tet_count() : 0; }
size_t mnk_tetmesh_boundary_face_count(const mnk_tetmesh* mesh) {
  return mesh ? static_cast<size_t>(mesh->mesh.boundary.rows()) : 0;
}

int mnk_tetmesh_vertices(const mnk_tetmesh* mesh, double* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    mnk::capi::copy_out(__func__, mesh->mesh.V.data(), static_cast<size_t>(mesh->mesh.V.size()), buffer,
                        capacity, needed);
  });
}

int mnk_tetmesh_tets(const mnk_tetmesh* mesh, int32_t* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    mnk::capi::copy_out(__func__, mesh->mesh.T.data(), static_cast<size_t>(mesh->mesh.T.size()), buffer,
                        capacity, needed);
  });
}

int mnk_tetmesh_boundary_faces(const mnk_tetmesh* mesh, int32_t* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    mnk::capi::copy_out(__func__, mesh->mesh.boundary.data(), static_cast<size_t>(mesh->mesh.boundary.size()),
                        buffer, capacity, needed);
  });
}

double mnk_tetmesh_volume(const mnk_tetmesh* mesh) { return mesh ? mnk::tetra::total_volume(mesh->mesh) : 0.0; }

int mnk_tetmesh_write(const mnk_tetmesh* mesh, const char* path) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    const std::string p = require(path, "path");
    if (ends_with(p, ".vtk")) {
      mnk::tetra::write_vtk(mesh->mesh, p);
    } else if (ends_with(p, ".node")) {
      mnk::tetra::write_tetgen(mesh->mesh, p.substr(0, p.size() - 5));
    } else {
      throw mnk::FormatError("'" + p + "': volume meshes are written as .vtk or .node (+ .ele, .face)");
    }
  });
}

}  // extern "C"
