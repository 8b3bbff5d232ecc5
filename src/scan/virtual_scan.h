// Virtual scans of bodies of known truth, for tests and the evaluation (issue 18): a body in
// template topology (the truth) turned into what a scanner delivers, in another topology:
//   - Proxy: a MakeHuman proxy mesh deformed with the body through its .proxy binding
//     (makehuman/proxy_binding.h), faces kept;
//   - Points: points sampled uniformly by area from the body's surface, points only;
// then optionally Gaussian noise, holes where scanners leave them (soles, top of the head,
// crotch, armpits), a random rigid motion (any heading, a tilt up to max_tilt_deg) and metres
// instead of millimetres. The truth in the scan's frame is the body moved by the same motion,
// so errors against it are exact.
#pragma once

#include <cstdint>

#include "body/template.h"
#include "makehuman/proxy_binding.h"
#include "scan/alignment.h"

namespace mnk::scan {

struct VirtualScanOptions {
  const makehuman::ProxyBinding* proxy = nullptr;  // Proxy kind when set, else Points
  int points = 40000;          // Points kind: sample count
  double noise_sd_mm = 0;      // isotropic Gaussian noise on every point
  bool holes = false;
  bool moved = true;           // random rigid motion
  double max_tilt_deg = 20;
  bool metres = false;         // write coordinates in metres
  uint64_t seed = 1;
};

struct VirtualScan {
  TriMesh scan;         // file units (mm or m), the scan's frame
  Rigid motion;         // body frame (mm) -> scan frame (mm)
  MatrixX3d truth;      // the truth body in the scan frame, mm (template topology)
};

// truth_V: the body in the body frame (mm, template topology); t: the template (faces,
// landmarks for the holes, the frame's scale and shift for the proxy binding).
VirtualScan make_virtual_scan(const MatrixX3d& truth_V, const body::Template& t, const VirtualScanOptions& o);

}  // namespace mnk::scan
