// A few distinct, plausible MakeHuman bodies for tests and benchmarks: the base body plus a
// simple additive mix of young-adult macrodetails targets (ethnic x gender and
// universal gender x muscle x weight), with hat weights as ../shared/docs/makehuman-targets.md
// describes. Not the full macro composition (src/makehuman does that); just shape variety on
// the body topology.
#pragma once

#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::test {

// Macro values in [0, 1]; ethnic shares sum to 1.
struct MakehumanMacro {
  double gender = 0.5;  // 0 female, 1 male
  double muscle = 0.5;
  double weight = 0.5;
  double african = 1.0 / 3.0, asian = 1.0 / 3.0, caucasian = 1.0 / 3.0;
};

// The base body: group "body" of base.obj (13,380 vertices, triangulated quads). Read once.
const TriMesh& makehuman_base_body();

// Vertex positions (#V by 3, decimetres) of the base body composed with `macro`.
MatrixX3d makehuman_body(const MakehumanMacro& macro);

// k distinct bodies with macro values spread deterministically over the plausible range; the
// same k always gives the same bodies. All share makehuman_base_body().F.
std::vector<MatrixX3d> makehuman_bodies(int k);

}  // namespace mnk::test
