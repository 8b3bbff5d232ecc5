#include "spectrum/proportionality.h"

#include <cmath>

#include <memory>

#include "iic/blend.h"
#include "iic/decode.h"
#include "iic/encode.h"
#include "iic/iic_topology.h"
#include "spectrum/spectrum.h"

namespace mnk::test {

std::vector<MatrixX3d> vertex_blend_inbetweens(const TriMesh& a, const TriMesh& b, const std::vector<double>& ts) {
  std::vector<MatrixX3d> out;
  for (double t : ts) out.push_back((1 - t) * a.V + t * b.V);
  return out;
}

std::vector<MatrixX3d> iic_inbetweens(const TriMesh& a, const TriMesh& b, const std::vector<double>& ts) {
  const Topology topology(a.F, a.V.rows());
  const iic::Coordinates xa = iic::encode(topology, a.V), xb = iic::encode(topology, b.V);
  iic::Decoder decoder(std::make_shared<const iic::IicTopology>(a.F, a.V.rows()));
  std::vector<MatrixX3d> out;
  for (double t : ts) out.push_back(decoder.decode(iic::blend({&xa, &xb}, {1 - t, t})));
  return out;
}

ProportionalityError proportionality(spectrum::Kind kind, const TriMesh& a, const TriMesh& b, int k,
                                     const std::vector<double>& ts, const std::vector<MatrixX3d>& inbetweens) {
  spectrum::SpectrumOptions o;
  o.kind = kind;
  o.k = k;
  spectrum::SpectrumBatch batch(a.F, a.V.rows(), o);
  const Eigen::VectorXd la = batch.compute(a.V).descriptor, lb = batch.compute(b.V).descriptor;
  ProportionalityError r;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const double t = ts[i];
    const Eigen::VectorXd lt = batch.compute(inbetweens[i]).descriptor;
    r.per_t.push_back((lt - ((1 - t) * la + t * lb)).norm() / lt.norm());
  }
  const double n = static_cast<double>(r.per_t.size());
  for (double x : r.per_t) r.mean += x / n;
  for (double x : r.per_t) r.sd += (x - r.mean) * (x - r.mean) / std::max(1.0, n - 1);
  r.sd = std::sqrt(r.sd);
  return r;
}

ProportionalityError vertex_blend_proportionality(spectrum::Kind kind, const TriMesh& a, const TriMesh& b, int k,
                                                  const std::vector<double>& ts) {
  return proportionality(kind, a, b, k, ts, vertex_blend_inbetweens(a, b, ts));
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
