#include "skeleton/joint_regressor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

#include "core/error.h"
#include "skeleton/nnls.h"
#include "io/text_scan.h"

namespace mnk::skeleton {

RegressorTable parse_regressor_table(std::string_view text, std::string_view name) {
  RegressorTable table;
  std::map<std::string, std::size_t, std::less<>> index;
  io::LineReader lines(text);
  std::string_view line;
  while (lines.next(line)) {
    std::string_view rest = line;
    const std::string_view joint = io::next_token(rest);
    if (joint.empty() || joint.front() == '#') continue;
    const std::string_view vertex = io::next_token(rest), weight = io::next_token(rest);
    int64_t v = 0;
    double w = 0;
    const auto fail = [&](const std::string& what) {
      throw ParseError(std::string(name) + ":" + std::to_string(lines.line_number()) + ": " + what);
    };
    if (!io::parse_int64(vertex, v) || v < 0 || v > INT32_MAX) fail("expected 'joint vertex weight', vertex is not an index");
    if (!io::parse_double(weight, w) || !std::isfinite(w)) fail("expected 'joint vertex weight', weight is not a number");
    if (!io::next_token(rest).empty()) fail("more than three fields");
    auto it = index.find(joint);
    if (it == index.end()) {
      it = index.emplace(std::string(joint), table.joints.size()).first;
      table.joints.emplace_back(std::string(joint), JointTerms{});
    }
    table.joints[it->second].second.emplace_back(static_cast<int32_t>(v), w);
  }
  return table;
}

std::string format_regressor_table(const RegressorTable& table, std::string_view header_comment) {
  std::string out(header_comment);
  char buf[64];
  for (const auto& [joint, terms] : table.joints)
    for (const auto& [v, w] : terms) {
      std::snprintf(buf, sizeof buf, " %d %.7f\n", v, w);
      out += joint;
      out += buf;
    }
  return out;
}

int canonical_joint(const Rig& rig, int joint) {
  const auto& list = rig.joints.at(static_cast<std::size_t>(joint)).vertices;
  for (int j = 0; j < joint; ++j)
    if (rig.joints[j].vertices == list) return j;
  return joint;
}

bool needs_regression(const Rig& rig, int joint, int64_t body_vertices) {
  for (int32_t v : rig.joints.at(static_cast<std::size_t>(joint)).vertices)
    if (v >= body_vertices) return true;
  return false;
}

JointRegressor::JointRegressor(const Rig& rig, const RegressorTable& table, int64_t body_vertices)
    : vertex_count_(body_vertices) {
  std::map<std::string, const JointTerms*, std::less<>> by_name;
  for (const auto& [name, terms] : table.joints) {
    const int j = rig.find_joint(name);
    if (j < 0) throw InvalidInputError("joint regressor: joint '" + name + "' is not in the skeleton");
    if (canonical_joint(rig, j) != j || !needs_regression(rig, j, body_vertices))
      throw InvalidInputError("joint regressor: joint '" + name + "' is not one the table should hold");
    by_name.emplace(name, &terms);
  }
  std::vector<Eigen::Triplet<double>> triplets;
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    const int jj = static_cast<int>(j);
    JointTerms terms;
    if (!needs_regression(rig, jj, body_vertices)) {
      const auto& list = rig.joints[j].vertices;
      for (int32_t v : list) terms.emplace_back(v, 1.0 / static_cast<double>(list.size()));
    } else {
      const std::string& key = rig.joints[static_cast<std::size_t>(canonical_joint(rig, jj))].name;
      const auto it = by_name.find(key);
      if (it == by_name.end())
        throw InvalidInputError("joint regressor: no weights for joint '" + key + "' (defined on helper vertices)");
      terms = *it->second;
      double sum = 0;
      for (const auto& [v, w] : terms) {
        if (v < 0 || v >= body_vertices)
          throw InvalidInputError("joint regressor: joint '" + key + "' uses vertex " + std::to_string(v) +
                                  ", outside the body [0, " + std::to_string(body_vertices) + ")");
        if (!(w >= 0)) throw InvalidInputError("joint regressor: joint '" + key + "' has a negative weight");
        sum += w;
      }
      if (!(std::abs(sum - 1.0) <= 1e-4))
        throw InvalidInputError("joint regressor: the weights of joint '" + key + "' sum to " +
                                io::format_double(sum) + ", not 1");
      for (auto& t : terms) t.second /= sum;
    }
    for (const auto& [v, w] : terms) triplets.emplace_back(jj, v, w);
    terms_.push_back(std::move(terms));
  }
  matrix_.resize(static_cast<Eigen::Index>(terms_.size()), body_vertices);
  matrix_.setFromTriplets(triplets.begin(), triplets.end());
}

MatrixX3d JointRegressor::joints(const MatrixX3d& V) const {
  if (V.rows() != vertex_count_)
    throw InvalidInputError("joint regressor: the body has " + std::to_string(V.rows()) + " vertices, expected " +
                            std::to_string(vertex_count_) + " (template topology)");
  return matrix_ * V;
}

MatrixX3d rig_joints(const Rig& rig, const MatrixX3d& V_full) {
  MatrixX3d J(static_cast<Eigen::Index>(rig.joints.size()), 3);
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    Eigen::RowVector3d s = Eigen::RowVector3d::Zero();
    for (int32_t v : rig.joints[j].vertices) {
      if (v >= V_full.rows())
        throw InvalidInputError("rig_joints: joint '" + rig.joints[j].name + "' uses vertex " + std::to_string(v) +
                                " of a " + std::to_string(V_full.rows()) + "-vertex mesh");
      s += V_full.row(v);
    }
    J.row(static_cast<Eigen::Index>(j)) = s / static_cast<double>(rig.joints[j].vertices.size());
  }
  return J;
}

namespace {
// The 26 directions from the centre of a 3x3x3 grid to its other cells.
Eigen::RowVector3d direction(int b) {
  const int cell = b < 13 ? b : b + 1;  // skip the centre (13)
  return Eigen::RowVector3d(cell % 3 - 1, (cell / 3) % 3 - 1, cell / 9 - 1);
}
}  // namespace

RegressorTable learn_regressor(const Rig& rig, const MatrixX3d& rest, const std::vector<MatrixX3d>& samples,
                               int64_t body_vertices, const RegressorLearning& options) {
  if (samples.empty()) throw InvalidInputError("learn_regressor: no samples");
  if (options.per_direction < 1) throw InvalidInputError("learn_regressor: per_direction must be >= 1");
  const MatrixX3d rest_joints = rig_joints(rig, rest);
  std::vector<MatrixX3d> sample_joints;
  for (const auto& S : samples) {
    if (S.rows() != rest.rows()) throw InvalidInputError("learn_regressor: samples differ in vertex count");
    sample_joints.push_back(rig_joints(rig, S));
  }
  RegressorTable table;
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    const int jj = static_cast<int>(j);
    if (!needs_regression(rig, jj, body_vertices) || canonical_joint(rig, jj) != jj) continue;
    // Support: around the joint in every direction (the nearest vertices alone lie on one side
    // of a joint deep in the trunk, whose convex hull then misses it): each body vertex falls
    // in the bin of the closest of 26 directions seen from the rest joint, and each bin gives
    // its `per_direction` nearest vertices.
    const Eigen::RowVector3d c = rest_joints.row(jj);
    std::vector<std::vector<std::pair<double, int32_t>>> bins(26);
    for (int32_t v = 0; v < body_vertices; ++v) {
      const Eigen::RowVector3d d = rest.row(v) - c;
      const double r = d.norm();
      int best = 0;
      double best_dot = -2;
      for (int b = 0; b < 26; ++b) {
        const Eigen::RowVector3d dir = direction(b);
        const double dot = d.dot(dir) / (r * dir.norm() + 1e-300);
        if (dot > best_dot) best_dot = dot, best = b;
      }
      bins[best].emplace_back(r, v);
    }
    std::vector<int32_t> order;
    for (auto& bin : bins) {
      const std::size_t m = std::min<std::size_t>(bin.size(), static_cast<std::size_t>(options.per_direction));
      std::partial_sort(bin.begin(), bin.begin() + static_cast<std::ptrdiff_t>(m), bin.end());
      for (std::size_t k = 0; k < m; ++k) order.push_back(bin[k].second);
    }
    const auto K = static_cast<Eigen::Index>(order.size());
    // H = sum_n A_n' A_n with A_n = [x_i - joint]_i (3 by K): with sum w = 1 this is the
    // squared error of the combination, and it makes the result translation-free.
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(K, K);
    Eigen::MatrixXd A(3, K);
    for (std::size_t n = 0; n < samples.size(); ++n) {
      for (Eigen::Index k = 0; k < K; ++k)
        A.col(k) = (samples[n].row(order[k]) - sample_joints[n].row(jj)).transpose();
      H.noalias() += A.transpose() * A;
    }
    for (Eigen::Index k = 0; k < K; ++k) A.col(k) = (rest.row(order[k]) - c).transpose();
    H.noalias() += options.rest_weight * static_cast<double>(samples.size()) * (A.transpose() * A);
    const double scale = H.trace() / static_cast<double>(K);
    H.diagonal().array() += options.ridge * scale;
    // sum w = 1 as a stiff penalty mu/2 (1'w - 1)^2; the result is rescaled to sum 1 exactly.
    const double mu = 1e4 * scale;
    H.array() += mu;
    const Eigen::VectorXd rhs = Eigen::VectorXd::Constant(K, mu);
    const Eigen::VectorXd w = nnls_gram(H, rhs);
    JointTerms terms;
    double kept = 0;
    for (Eigen::Index k = 0; k < K; ++k)
      if (w[k] >= options.drop_below) kept += w[k];
    for (Eigen::Index k = 0; k < K; ++k)
      if (w[k] >= options.drop_below) terms.emplace_back(order[k], w[k] / kept);
    std::sort(terms.begin(), terms.end());
    table.joints.emplace_back(rig.joints[j].name, std::move(terms));
  }
  return table;
}

}  // namespace mnk::skeleton
