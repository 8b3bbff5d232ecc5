#include "tetra/tetrahedralize.h"

#include <cmath>

#include "core/error.h"
#include "core/run_program.h"
#include "core/temp_dir.h"
#include "io/mesh_io.h"
#include "io/text_scan.h"
#include "mesh/validate.h"
#include "tetra/tetgen_files.h"

namespace mnk::tetra {

void check_options(const TetgenOptions& o) {
  if (!(o.quality == 0 || (std::isfinite(o.quality) && o.quality >= kMinQuality)))
    throw InvalidInputError("quality (max radius-edge ratio) must be 0 (off) or >= " +
                            io::format_double(kMinQuality) + ", got " + io::format_double(o.quality));
  if (!(std::isfinite(o.max_volume) && o.max_volume >= 0))
    throw InvalidInputError("max volume must be >= 0 (0: unbounded), got " + io::format_double(o.max_volume));
  if (!(std::isfinite(o.timeout_seconds) && o.timeout_seconds > 0))
    throw InvalidInputError("timeout must be > 0 seconds, got " + io::format_double(o.timeout_seconds));
  if (o.program.empty()) throw InvalidInputError("the tetgen program name is empty");
}

std::string tetgen_switches(const TetgenOptions& o) {
  // p: the input is a piecewise linear complex; z: number from 0; Q: quiet (errors still print).
  std::string s = "-pzQ";
  if (o.quality > 0) s += "q" + io::format_double(o.quality);
  if (o.max_volume > 0) s += "a" + io::format_double(o.max_volume);
  if (o.keep_surface) s += "Y";
  return s;
}

namespace {

void require_watertight(const TriMesh& surface) {
  check_indices_and_finite(surface);
  const MeshReport r = validate_mesh(surface);
  if (!r.is_watertight)
    throw MeshError("the surface is not watertight (" + std::to_string(r.boundary_edge_count) +
                    " boundary edges, " + std::to_string(r.nonmanifold_edge_count) + " non-manifold edges, " +
                    std::to_string(r.inconsistent_edge_count) + " inconsistently oriented edges, " +
                    std::to_string(r.degenerate_face_count) + " degenerate faces): TetGen needs a closed surface");
}

// TetGen 1.5 aborts on a bad surface without saying why (its buffered report is lost with the
// abort), so a failed run is followed by its self-intersection check (-d), which ends normally.
// Returns what that check found ("Found 24 pairs of faces are intersecting; Facet #6 intersects
// facet #7 ..."), or an empty string when it found nothing.
std::string diagnose_intersections(const TetgenOptions& options, const std::string& input, const TempDir& dir) {
  RunOptions run;
  run.timeout_seconds = options.timeout_seconds;
  run.output_path = dir.file("diagnosis.log");
  if (!run_program(options.program, {"-dz", input}, run).ok()) return {};
  const std::string log = io::read_file_bytes(run.output_path);
  auto line_with = [&log](const std::string& needle) {
    const auto at = log.find(needle);
    if (at == std::string::npos) return std::string();
    const auto begin = log.rfind('\n', at) == std::string::npos ? 0 : log.rfind('\n', at) + 1;
    const auto end = log.find('\n', at);
    std::string line = log.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    line.erase(0, line.find_first_not_of(" !"));
    const auto colon = line.find(" at triangles:");
    if (colon != std::string::npos) line.erase(colon);
    return line;
  };
  const std::string found = line_with("pairs of faces are intersecting");
  if (found.empty()) return {};
  const std::string first = line_with("intersects facet");
  return found + (first.empty() ? "" : " (first: " + first + ")");
}

}  // namespace

TetMesh tetrahedralize(const TriMesh& surface, const TetgenOptions& options) {
  check_options(options);
  require_watertight(surface);
  if (find_program(options.program).empty())
    throw NotFoundError("the TetGen program '" + options.program +
                        "' was not found (install Debian's tetgen package: apt-get install tetgen)");
  TempDir dir("tetgen");
  const std::string input = dir.file("surface.smesh");
  io::write_file_bytes(input, format_smesh(surface));
  RunOptions run;
  run.timeout_seconds = options.timeout_seconds;
  run.output_path = dir.file("tetgen.log");
  const RunResult result = run_program(options.program, {tetgen_switches(options), input}, run);
  if (result.timed_out)
    throw Error(MNK_ERROR, "tetgen did not finish within " + io::format_double(options.timeout_seconds) +
                               " s (a smaller quality bound or max volume makes more tets)");
  if (!result.ok()) {
    const std::string how = result.signal ? "was ended by signal " + std::to_string(result.signal)
                                          : "exited with status " + std::to_string(result.exit_code);
    const std::string intersections = diagnose_intersections(options, input, dir);
    if (!intersections.empty())
      throw MeshError("the surface intersects itself; tetgen " + how + " and its check (-d) says: " + intersections);
    const std::string said = tail_lines(run.output_path, 3);
    throw MeshError("tetgen " + how + (said.empty() ? std::string() : ": " + said));
  }
  return read_tetgen(dir.file("surface.1"));
}

}  // namespace mnk::tetra
