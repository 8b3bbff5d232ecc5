#include "io/target_format.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.h"
#include "io/mesh_io.h"
#include "io/text_scan.h"

namespace mnk::io {

MorphTarget parse_target(std::string_view bytes, std::string_view name, int64_t vertex_limit) {
  auto fail = [&](std::size_t line, const std::string& what) {
    throw ParseError(std::string(name) + ":" + std::to_string(line) + ": " + what);
  };
  std::vector<int32_t> index;
  std::vector<double> d;
  LineReader lines(bytes);
  std::string_view line;
  while (lines.next(line)) {
    std::string_view rest = line;
    const std::string_view first = next_token(rest);
    if (first.empty() || first.front() == '#') continue;
    int64_t i = 0;
    if (!parse_int64(first, i) || i < 0 || i >= vertex_limit)
      fail(lines.line_number(), "'" + std::string(first) + "' is not a vertex index in [0, " +
                                    std::to_string(vertex_limit) + ")");
    double xyz[3];
    for (double& c : xyz) {
      const std::string_view t = next_token(rest);
      if (!parse_double(t, c) || !std::isfinite(c))
        fail(lines.line_number(), "expected three finite offsets after the index");
    }
    if (!next_token(rest).empty()) fail(lines.line_number(), "more than three offsets");
    index.push_back(static_cast<int32_t>(i));
    d.insert(d.end(), xyz, xyz + 3);
  }
  // Files list indices in increasing order, but do not rely on it.
  std::vector<std::size_t> order(index.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return index[a] < index[b]; });
  MorphTarget t;
  t.index.resize(index.size());
  t.delta.resize(static_cast<Eigen::Index>(index.size()), 3);
  for (std::size_t k = 0; k < order.size(); ++k) {
    t.index[k] = index[order[k]];
    for (int c = 0; c < 3; ++c) t.delta(static_cast<Eigen::Index>(k), c) = d[order[k] * 3 + c];
    if (k > 0 && t.index[k] == t.index[k - 1])
      throw ParseError(std::string(name) + ": vertex " + std::to_string(t.index[k]) + " appears twice");
  }
  return t;
}

MorphTarget read_target(const std::string& path, int64_t vertex_limit) {
  return parse_target(read_file_bytes(path), path, vertex_limit);
}

}  // namespace mnk::io
