// Linear proportionality of a spectrum (thesis Fig. 5.3-5.4): along an interpolation C_t of two
// bodies A and B, the error |Lambda(C_t) - ((1 - t) Lambda_A + t Lambda_B)| / |Lambda(C_t)|.
//
// Two interpolations: IIC (thesis ch. 4, as in the thesis: blend the intrinsic coordinates of A
// and B, decode) and, for comparison, the LINEAR VERTEX BLEND (1 - t) V_A + t V_B. The bodies
// are composed by adding MakeHuman targets to the base mesh.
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

// The in-betweens C_t, #V by 3 each, for every t.
std::vector<MatrixX3d> vertex_blend_inbetweens(const TriMesh& a, const TriMesh& b, const std::vector<double>& ts);
std::vector<MatrixX3d> iic_inbetweens(const TriMesh& a, const TriMesh& b, const std::vector<double>& ts);

// Error statistics of `kind` over given in-betweens (one per t).
ProportionalityError proportionality(spectrum::Kind kind, const TriMesh& a, const TriMesh& b, int k,
                                     const std::vector<double>& ts, const std::vector<MatrixX3d>& inbetweens);

ProportionalityError vertex_blend_proportionality(spectrum::Kind kind, const TriMesh& a, const TriMesh& b, int k,
                                                  const std::vector<double>& ts);

// Three pairs of distinct adult bodies (targets and weights for makehuman_body_with).
using TargetList = std::vector<std::pair<std::string, double>>;
std::vector<std::pair<TargetList, TargetList>> proportionality_pairs();

}  // namespace mnk::test
