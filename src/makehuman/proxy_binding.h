// A MakeHuman proxy mesh bound to the hm08 body through its .proxy file (format and formula:
// ../shared/data/makehuman-proxies/SOURCE.txt): every proxy vertex is a barycentric
// combination of three body vertices plus an offset scaled by the body's size,
//   p_i = wa B[a] + wb B[b] + wc B[c] + (s_x dx, s_y dy, s_z dz),
//   s_k = |B[u_k][k] - B[v_k][k]| / den_k       (the x_scale, y_scale, z_scale lines),
// so the proxy follows any body B in hm08 order. Only the geometry keywords are read; the rest
// (uuid, name, tags, material, ...) are skipped.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::makehuman {

struct ProxyBinding {
  struct Ref {
    std::array<int32_t, 3> v{};   // body vertices (a single-index line repeats a with weight 1)
    std::array<double, 3> w{};
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // decimetres, before scaling
  };
  std::vector<Ref> refs;          // one per proxy .obj vertex, in .obj order
  std::array<int32_t, 3> scale_u{}, scale_v{};  // x, y, z
  std::array<double, 3> scale_den{1, 1, 1};
  bool has_scale[3] = {false, false, false};
  TriMesh mesh;                   // the proxy .obj (faces kept; its rest positions unused)
};

// Parses .proxy text. ParseError ("name:LINE: ...") on a malformed line; InvalidInputError
// when an index is outside [0, body_vertices).
ProxyBinding parse_proxy(std::string_view text, std::string_view name, int32_t body_vertices);

// Reads <dir>/<stem>.proxy and <dir>/<stem>.obj; TopologyError when their vertex counts differ.
ProxyBinding load_proxy(const std::string& dir, const std::string& stem, int32_t body_vertices);

// The proxy's vertices on body B (#body vertices by 3, in the units of the .proxy offsets:
// hm08 decimetres). RangeError when B has too few rows.
MatrixX3d deform_proxy(const ProxyBinding& proxy, const MatrixX3d& B);

}  // namespace mnk::makehuman
