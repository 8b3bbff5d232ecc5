#include "eval/pca_baseline.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "body/template.h"
#include "core/error.h"
#include "eval/body_measure.h"
#include "population/population_file.h"

namespace mnk::eval {

std::vector<TrainingBody> load_training_bodies(const std::string& population_path, const body::Template& tmpl,
                                               const io::AnsurTable& table, std::size_t max_bodies) {
  const auto file = population::read_population(population_path, true);
  if (static_cast<Eigen::Index>(file.header.vertex_count) != tmpl.mesh.V.rows())
    throw InvalidInputError(population_path + " has bodies of " + std::to_string(file.header.vertex_count) +
                            " vertices, the template " + std::to_string(tmpl.mesh.V.rows()));
  std::vector<const population::PopulationRecord*> train;
  for (const auto& r : file.records)
    if (r.split == io::Split::Train) train.push_back(&r);
  const std::size_t n = train.size();
  const std::size_t m = max_bodies == 0 || max_bodies > n ? n : max_bodies;
  std::vector<TrainingBody> out;
  out.reserve(m);
  for (std::size_t i = 0; i < m; ++i) {
    const auto& r = *train[i * n / m];
    MatrixX3d V_dm(static_cast<Eigen::Index>(file.header.vertex_count), 3);
    for (Eigen::Index k = 0; k < V_dm.size(); ++k) V_dm.data()[k] = r.vertices[static_cast<std::size_t>(k)];
    out.push_back({make_subject(table, table.subject(r.subject_id)), body::to_body_frame(V_dm, tmpl)});
  }
  return out;
}

MatrixX3d ShapeModel::decode(const Eigen::VectorXd& coefficients) const {
  const Eigen::VectorXd x = mean + basis * coefficients;
  return Eigen::Map<const MatrixX3d>(x.data(), x.size() / 3, 3);
}

ShapeModel fit_shape_model(const std::vector<TrainingBody>& bodies, int rank) {
  if (bodies.size() < 2) throw InvalidInputError("a shape model needs at least 2 bodies, has " + std::to_string(bodies.size()));
  const Eigen::Index n = static_cast<Eigen::Index>(bodies.size()), d = bodies[0].V.size();
  ShapeModel m;
  m.mean = Eigen::VectorXd::Zero(d);
  for (const auto& b : bodies) {
    if (b.V.size() != d) throw InvalidInputError("training bodies differ in vertex count");
    m.mean += Eigen::Map<const Eigen::VectorXd>(b.V.data(), d);
  }
  m.mean /= static_cast<double>(n);
  // Centred data in float: the Gram product is the cost, and mm deviations need no more.
  Eigen::MatrixXf Xc(n, d);
  for (Eigen::Index i = 0; i < n; ++i)
    Xc.row(i) = (Eigen::Map<const Eigen::VectorXd>(bodies[static_cast<std::size_t>(i)].V.data(), d) - m.mean)
                    .transpose()
                    .cast<float>();
  Eigen::MatrixXf Gf(n, n);
  Gf.setZero();
  Gf.selfadjointView<Eigen::Lower>().rankUpdate(Xc);
  const Eigen::MatrixXd G = Gf.cast<double>().selfadjointView<Eigen::Lower>();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(G);  // ascending eigenvalues
  const Eigen::Index r = std::min<Eigen::Index>(std::max(rank, 1), n - 1);
  m.basis.resize(d, r);
  m.scores.resize(n, r);
  double kept = 0;
  for (Eigen::Index j = 0; j < r; ++j) {
    const Eigen::Index c = n - 1 - j;
    const double lambda = std::max(eig.eigenvalues()[c], 0.0), sigma = std::sqrt(lambda);
    const Eigen::VectorXd u = eig.eigenvectors().col(c);
    m.scores.col(j) = sigma * u;
    m.basis.col(j) = (Xc.transpose() * u.cast<float>()).cast<double>() / (sigma > 0 ? sigma : 1.0);
    kept += lambda;
  }
  const double total = eig.eigenvalues().cwiseMax(0.0).sum();
  m.explained = total > 0 ? kept / total : 1.0;
  return m;
}

PcaBaseline::PcaBaseline(const std::vector<TrainingBody>& bodies, std::shared_ptr<const measure::Tape> female_tape,
                         std::shared_ptr<const measure::Tape> male_tape, PcaOptions options)
    : model_(fit_shape_model(bodies, options.rank)), tape_{std::move(female_tape), std::move(male_tape)},
      options_(options) {
  if (!tape_[0] || !tape_[1]) throw InvalidInputError("the PCA baseline needs a tape for each gender");
  people_.reserve(bodies.size());
  for (const auto& b : bodies) people_.push_back(b.person);
}

std::string PcaBaseline::description() const {
  const auto men = static_cast<std::size_t>(std::count_if(people_.begin(), people_.end(), [](const Subject& s) { return s.male; }));
  char buf[360];
  std::snprintf(buf, sizeof buf,
                "PCA of %zu train bodies (%zu women, %zu men), %d components (%.2f%% of the vertex variance), ridge regression "
                "(lambda %.3g on standardised inputs) from [male, given items] to the coefficients; body measured "
                "with the tape",
                people_.size(), people_.size() - men, men, static_cast<int>(model_.basis.cols()), 100.0 * model_.explained, options_.ridge_lambda);
  return buf;
}

const AffineMap& PcaBaseline::fit(const std::vector<int>& sorted_given) {
  if (const auto it = cache_.find(sorted_given); it != cache_.end()) return it->second;
  const Eigen::Index n = static_cast<Eigen::Index>(people_.size());
  Eigen::MatrixXd X(n, static_cast<Eigen::Index>(sorted_given.size()) + 1);
  for (Eigen::Index r = 0; r < n; ++r) {
    const auto& p = people_[static_cast<std::size_t>(r)];
    X(r, 0) = p.male ? 1.0 : 0.0;
    for (std::size_t c = 0; c < sorted_given.size(); ++c)
      X(r, static_cast<Eigen::Index>(c) + 1) = p.truth[sorted_given[c]];
  }
  return cache_.emplace(sorted_given, fit_ridge(X, model_.scores, options_.ridge_lambda)).first->second;
}

Prediction PcaBaseline::predict(bool male, const std::vector<int>& given_items, const Eigen::VectorXd& given_values) {
  const auto order = check_given(given_items, given_values);
  std::vector<int> sorted(order.size());
  Eigen::VectorXd x(static_cast<Eigen::Index>(order.size()) + 1);
  x[0] = male ? 1.0 : 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted[k] = given_items[order[k]];
    x[static_cast<Eigen::Index>(k) + 1] = given_values[static_cast<Eigen::Index>(order[k])];
  }
  const AffineMap& map = fit(sorted);  // training, outside the timed part
  const auto t0 = std::chrono::steady_clock::now();
  const MatrixX3d V = model_.decode(map.apply(x));
  Prediction p;
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  p.values = measure_standard_items(*tape_[male], V);
  return p;
}

}  // namespace mnk::eval
