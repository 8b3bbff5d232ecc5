// Fitting the template to a scan of any topology (thesis ch. 3; docs/scan-fitting.md):
//   1. the scan's units (mm or m) detected, normals estimated (scan_cloud.h);
//   2. initial alignment into the body frame: from landmarks, or automatic (alignment.h);
//   3. the shape space prior: a whole body of the scan's size and build fitted with the
//      rigid motion (shape_prior.h), optional;
//   4. rough registration with the embedded deformation graph (deformation_graph.h), optional;
//   5. fine registration, a non-rigid ICP with normal compatibility and outlier rejection
//      (fine_registration.h);
//   6. the result in template topology, in the body frame and in the scan's frame, with the
//      per-vertex distance to the scan and the share of the template without scan support.
// A scan that does not fit a standing human (far residuals, most of the template without
// support) is a failure with a reason, never a silent body.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "body/template.h"
#include "mesh/tri_mesh.h"
#include "scan/alignment.h"
#include "scan/deformation_graph.h"
#include "scan/fine_registration.h"
#include "scan/scan_cloud.h"
#include "scan/shape_prior.h"

namespace mnk::scan {

struct ScanFitOptions {
  std::optional<Units> units;            // forced; detected when empty
  bool shape_prior = true;               // stage 3
  int prior_samples = 300;               // MakeHuman compositions of the shape space
  // 120 rather than 80 (2026-12-18, bench/scan_fit_eval, 10 scans per scenario): items within
  // ISO for every scan 33 -> 45 of 96 (clean), 23 -> 34 (noisy), 21 -> 23 (holes), 28 -> 40
  // (proxy), for 0.4 s more CPU per scan; 160 and 200 gained nothing more. The C API's
  // MNK_SCAN_FITTER_OPTIONS_INIT repeats it (a test holds the two equal).
  int prior_components = 120;
  uint64_t prior_seed = 0x5ca9;
  bool rough = false;                    // stage 4 (needs the tetgen program, graph.tetgen)
  GraphOptions graph;                    // the embedded deformation graph, built once
  PriorFitOptions prior;
  RoughOptions rough_fit;
  FineOptions fine;
  // Failure limits: the fit is refused when the median distance of the supported vertices to
  // the scan exceeds max_median_mm or more than max_unsupported of the template has no scan
  // support.
  double max_median_mm = 6.0;
  double max_unsupported = 0.35;
  int threads = 2;                       // reader threads when loading the MakeHuman targets
  // stage, done, total; return false to cancel (CancelledError).
  std::function<bool(const char* stage, int done, int total)> progress;
};

struct ScanLandmark {
  int landmark = -1;         // index into the template's landmarks
  Eigen::Vector3d position;  // on the scan, file units
};

struct ScanFit {
  MatrixX3d body;                  // template topology, body frame (mm, Y up, floor y = 0, faces +Z)
  MatrixX3d in_scan;               // the same body in the scan's frame, mm
  Rigid scan_to_body;              // scan frame (mm) -> body frame
  Units units = Units::Millimetres;
  bool units_detected = true;
  std::vector<double> distance;    // #V: distance of each vertex to the nearest scan point, mm
  std::vector<uint8_t> supported;  // #V: 1 when the vertex had an accepted scan pair at the end
  double mean_distance = 0, median_distance = 0, p95_distance = 0;  // over supported vertices
  double unsupported_share = 0;
  double alignment_distance = 0;   // trimmed mean distance after the initial alignment, mm
  double seconds = 0;
  double stage_seconds[4] = {0, 0, 0, 0};  // align, prior, rough, fine
  bool ok = false;
  std::string failure;             // why not ok
  Eigen::VectorXd prior_z;         // shape space coefficients (empty without the prior)
};

class ScanFitter {
 public:
  // Loads the template (and, with the prior, the MakeHuman targets of the shape space) from
  // shared_dir; with `rough`, builds the deformation graph (NotFoundError when the tetgen
  // program is absent). Throws what loading throws.
  ScanFitter(const std::string& shared_dir, ScanFitOptions options);
  // Uses an existing template and shape space (tests, the evaluation); with `rough`, an
  // existing graph or, when it is null, a new one.
  ScanFitter(body::Template t, std::shared_ptr<const ShapeSpace> space, ScanFitOptions options,
             std::shared_ptr<const DeformationGraph> graph = nullptr);
  ~ScanFitter();

  // Thread-safe. InvalidInputError/RangeError for a scan that cannot be a body (too few
  // points, units), CancelledError when progress said stop. A fit that fails its limits is
  // returned with ok = false and the reason.
  ScanFit fit(const TriMesh& scan, const std::vector<ScanLandmark>& landmarks = {}) const;

  const body::Template& template_body() const { return template_; }
  const ScanFitOptions& options() const { return options_; }
  const ShapeSpace* shape_space() const { return space_.get(); }
  std::shared_ptr<const ShapeSpace> shared_shape_space() const { return space_; }
  std::shared_ptr<const DeformationGraph> graph() const { return graph_; }

 private:
  body::Template template_;
  std::shared_ptr<const ShapeSpace> space_;
  std::shared_ptr<const DeformationGraph> graph_;
  ScanFitOptions options_;
};

}  // namespace mnk::scan
