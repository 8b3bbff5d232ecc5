#include "makehuman/proxy_binding.h"

#include <cmath>

#include "core/error.h"
#include "io/mesh_io.h"
#include "io/text_scan.h"

namespace mnk::makehuman {

ProxyBinding parse_proxy(std::string_view text, std::string_view name, int32_t body_vertices) {
  ProxyBinding p;
  io::LineReader lines(text);
  std::string_view line;
  bool in_verts = false;
  while (lines.next(line)) {
    auto fail = [&](const std::string& why) {
      throw ParseError(std::string(name) + ":" + std::to_string(lines.line_number()) + ": " + why);
    };
    std::string_view rest = line;
    std::string_view tok[10];
    int n = 0;
    bool more = false;  // tokens beyond the tenth (free text of a keyword line, or an error)
    for (std::string_view t = io::next_token(rest); !t.empty(); t = io::next_token(rest)) {
      if (n == 10) {
        more = true;
        break;
      }
      tok[n++] = t;
    }
    if (n == 0 || tok[0].front() == '#') continue;
    auto index = [&](std::string_view t) {
      int64_t v = 0;
      if (!io::parse_int64(t, v)) fail("'" + std::string(t) + "' is not a vertex index");
      if (v < 0 || v >= body_vertices)
        throw InvalidInputError(std::string(name) + ":" + std::to_string(lines.line_number()) + ": vertex index " +
                                std::to_string(v) + " is outside the body's [0, " + std::to_string(body_vertices) + ")");
      return static_cast<int32_t>(v);
    };
    auto number = [&](std::string_view t) {
      double v = 0;
      if (!io::parse_double(t, v) || !std::isfinite(v)) fail("'" + std::string(t) + "' is not a finite number");
      return v;
    };
    const bool first_is_number = (tok[0].front() >= '0' && tok[0].front() <= '9') || tok[0].front() == '-';
    if (in_verts && first_is_number) {
      if (more) fail("a reference line has more than 9 values");
      ProxyBinding::Ref r;
      if (n == 1) {
        r.v = {index(tok[0]), index(tok[0]), index(tok[0])};
        r.w = {1.0, 0.0, 0.0};
      } else if (n == 9) {
        for (int k = 0; k < 3; ++k) {
          r.v[static_cast<std::size_t>(k)] = index(tok[k]);
          r.w[static_cast<std::size_t>(k)] = number(tok[3 + k]);
          r.offset[k] = number(tok[6 + k]);
        }
      } else {
        fail("a reference line has " + std::to_string(n) + " values, expected 1 or 9");
      }
      p.refs.push_back(r);
      continue;
    }
    in_verts = false;
    if (tok[0] == "verts") {
      in_verts = true;
    } else if (tok[0] == "x_scale" || tok[0] == "y_scale" || tok[0] == "z_scale") {
      if (n != 4) fail(std::string(tok[0]) + " needs two vertex indices and a divisor");
      const int k = tok[0][0] - 'x';
      p.scale_u[static_cast<std::size_t>(k)] = index(tok[1]);
      p.scale_v[static_cast<std::size_t>(k)] = index(tok[2]);
      p.scale_den[static_cast<std::size_t>(k)] = number(tok[3]);
      if (!(p.scale_den[static_cast<std::size_t>(k)] > 0)) fail("scale divisor must be > 0");
      p.has_scale[k] = true;
    }
  }
  if (p.refs.empty()) throw ParseError(std::string(name) + ": no 'verts' reference block");
  return p;
}

ProxyBinding load_proxy(const std::string& dir, const std::string& stem, int32_t body_vertices) {
  const std::string path = dir + "/" + stem + ".proxy";
  ProxyBinding p = parse_proxy(io::read_file_bytes(path), path, body_vertices);
  p.mesh = io::read_mesh(dir + "/" + stem + ".obj");
  if (p.mesh.V.rows() != static_cast<Eigen::Index>(p.refs.size()))
    throw TopologyError(path + ": " + std::to_string(p.refs.size()) + " references for the " +
                        std::to_string(p.mesh.V.rows()) + " vertices of " + stem + ".obj");
  return p;
}

MatrixX3d deform_proxy(const ProxyBinding& proxy, const MatrixX3d& B) {
  int32_t need = 0;
  for (const auto& r : proxy.refs)
    for (int32_t v : r.v) need = std::max(need, v + 1);
  for (int k = 0; k < 3; ++k)
    need = std::max({need, proxy.scale_u[static_cast<std::size_t>(k)] + 1, proxy.scale_v[static_cast<std::size_t>(k)] + 1});
  if (B.rows() < need)
    throw RangeError("the body has " + std::to_string(B.rows()) + " vertices; the proxy needs " + std::to_string(need));
  Eigen::Vector3d s(1, 1, 1);
  for (int k = 0; k < 3; ++k)
    if (proxy.has_scale[k]) {
      const auto kk = static_cast<std::size_t>(k);
      s[k] = std::abs(B(proxy.scale_u[kk], k) - B(proxy.scale_v[kk], k)) / proxy.scale_den[kk];
    }
  MatrixX3d P(static_cast<Eigen::Index>(proxy.refs.size()), 3);
  for (std::size_t i = 0; i < proxy.refs.size(); ++i) {
    const auto& r = proxy.refs[i];
    Eigen::Vector3d p = r.offset.cwiseProduct(s);
    for (int k = 0; k < 3; ++k) p += r.w[static_cast<std::size_t>(k)] * B.row(r.v[static_cast<std::size_t>(k)]).transpose();
    P.row(static_cast<Eigen::Index>(i)) = p.transpose();
  }
  return P;
}

}  // namespace mnk::makehuman
