// Linear proportionality of a spectrum (thesis Fig. 5.3-5.4): along an interpolation C_t of two
// bodies A and B, the error |Lambda(C_t) - ((1 - t) Lambda_A + t Lambda_B)| / |Lambda(C_t)|.
//
// STAND-IN: the thesis interpolates with IIC (ch. 4). Until src/iic lands, the in-betweens are
// LINEAR VERTEX BLENDS (1 - t) V_A + t V_B of bodies composed by adding MakeHuman targets to the
// base mesh, so the numbers are not the thesis' experiment.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mesh/tri_mesh.h"
#include "spectrum/operators.h"

namespace mnk::test {

struct ProportionalityError {
  double mean = 0, sd = 0;  // over the interior t values
  std::vector<double> per_t;
};

ProportionalityError vertex_blend_proportionality(spectrum::Kind kind, const TriMesh& a, const TriMesh& b, int k,
                                                  const std::vector<double>& ts);

// Three pairs of distinct adult bodies (targets and weights for makehuman_body_with).
using TargetList = std::vector<std::pair<std::string, double>>;
std::vector<std::pair<TargetList, TargetList>> proportionality_pairs();

}  // namespace mnk::test
