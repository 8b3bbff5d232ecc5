#include "spectrum/proportionality.h"

#include <cmath>

#include "spectrum/spectrum.h"

namespace mnk::test {

ProportionalityError vertex_blend_proportionality(spectrum::Kind kind, const TriMesh& a, const TriMesh& b, int k,
                                                  const std::vector<double>& ts) {
  spectrum::SpectrumOptions o;
  o.kind = kind;
  o.k = k;
  spectrum::SpectrumBatch batch(a.F, a.V.rows(), o);
  const Eigen::VectorXd la = batch.compute(a.V).descriptor, lb = batch.compute(b.V).descriptor;
  ProportionalityError r;
  for (double t : ts) {
    const Eigen::VectorXd lt = batch.compute((1 - t) * a.V + t * b.V).descriptor;
    r.per_t.push_back((lt - ((1 - t) * la + t * lb)).norm() / lt.norm());
  }
  const double n = static_cast<double>(r.per_t.size());
  for (double x : r.per_t) r.mean += x / n;
  for (double x : r.per_t) r.sd += (x - r.mean) * (x - r.mean) / std::max(1.0, n - 1);
  r.sd = std::sqrt(r.sd);
  return r;
}

std::vector<std::pair<TargetList, TargetList>> proportionality_pairs() {
  const std::string mac = "macrodetails/universal-";
  return {
      {{{mac + "female-young-averagemuscle-averageweight.target", 1.0}},
       {{mac + "male-young-maxmuscle-maxweight.target", 1.0}}},
      {{{mac + "female-young-minmuscle-minweight.target", 1.0}},
       {{mac + "female-young-averagemuscle-maxweight.target", 1.0}}},
      {{{mac + "male-young-averagemuscle-minweight.target", 1.0}, {"torso/torso-scale-horiz-incr.target", 0.5}},
       {{mac + "male-old-maxmuscle-averageweight.target", 1.0}}},
  };
}

}  // namespace mnk::test
