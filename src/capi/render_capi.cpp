// C API of the rasterizer (include/manikin/render.h).
#include <vector>

#include "capi/guard.h"
#include "capi/handles.h"
#include "manikin/render.h"
#include "render/raster.h"

using mnk::capi::guard;
using mnk::capi::require;

extern "C" {

MNK_CAPI_DEFINE_INIT(mnk_render_options, MNK_RENDER_OPTIONS, opts)

int mnk_render_png(const mnk_mesh* mesh, const char* path, const mnk_render_options* opts) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    require(path, "path");
    mnk::render::RenderOptions ro;
    std::vector<Eigen::Vector3d> dots;
    if (opts) {
      mnk::capi::check_struct_version(opts->version, MNK_RENDER_OPTIONS_VERSION, "mnk_render_options");
      if (opts->view != MNK_VIEW_FRONT && opts->view != MNK_VIEW_SIDE)
        throw mnk::InvalidInputError("view " + std::to_string(opts->view) + " is not an mnk_view");
      ro.view = static_cast<mnk::render::View>(opts->view);
      ro.height = opts->height;
      if (opts->n_points > 0) require(opts->points, "opts->points");
      for (size_t i = 0; i < opts->n_points; ++i)
        dots.emplace_back(opts->points[3 * i], opts->points[3 * i + 1], opts->points[3 * i + 2]);
    }
    mnk::render::write_png(mnk::render::render(mesh->mesh.V, mesh->mesh.F, dots, ro), path);
  });
}

}  // extern "C"
