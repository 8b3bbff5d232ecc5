// Why a boundary family's coverage on the test people differs from the level (the figures of
// docs/families.md): per gender and key item set, the squared Mahalanobis distances d^2 of the
// model's sample people, of every train-split person and of the test people under the model's
// size Gaussian, beside the chi-square law the chi-square radius assumes, and the noise of the
// test split itself (random re-splits of the gender's train and test people).
// usage: build/bench/family_coverage_diagnosis [MODEL.mnk] [RESPLITS]   (defaults: models/default.mnk, 200)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/splitmix64.h"
#include "eval/subjects.h"
#include "families/boundary.h"
#include "family_coverage_inputs.h"
#include "families/distributions.h"
#include "io/ansur_table.h"
#include "measure/items.h"
#include "model/model_file.h"
#include "model/model_store.h"

using namespace mnk;

namespace {

// The people's values of some standard items; rows with a missing value left out (*kept: the
// indices of the people kept).
Eigen::MatrixXd key_values(const std::vector<eval::Subject>& people, const std::vector<int>& items,
                           std::vector<std::size_t>* kept = nullptr) {
  Eigen::MatrixXd X(static_cast<Eigen::Index>(people.size()), static_cast<Eigen::Index>(items.size()));
  Eigen::Index rows = 0;
  for (std::size_t i = 0; i < people.size(); ++i) {
    bool finite = true;
    for (std::size_t k = 0; k < items.size(); ++k) {
      X(rows, static_cast<Eigen::Index>(k)) = people[i].truth[items[k]];
      finite = finite && std::isfinite(people[i].truth[items[k]]);
    }
    if (finite && kept) kept->push_back(i);
    rows += finite;
  }
  X.conservativeResize(rows, X.cols());
  return X;
}

std::vector<double> distances(const families::Gaussian& g, const Eigen::MatrixXd& X) {
  std::vector<double> d(static_cast<std::size_t>(X.rows()));
  for (Eigen::Index r = 0; r < X.rows(); ++r) d[static_cast<std::size_t>(r)] = families::mahalanobis_squared(g, X.row(r).transpose());
  return d;
}

double share_at_most(const std::vector<double>& d, double c2) {
  return static_cast<double>(std::count_if(d.begin(), d.end(), [&](double v) { return v <= c2; })) /
         static_cast<double>(d.size());
}

double mean_of(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }

families::Gaussian fit(const Eigen::MatrixXd& X) {
  const Eigen::VectorXd m = X.colwise().mean().transpose();
  const Eigen::MatrixXd c = X.rowwise() - m.transpose();
  return {m, c.transpose() * c / static_cast<double>(X.rows() - 1)};
}

// tr(A^-1 B) / k: 1 when B's spread is A's.
double spread(const families::Gaussian& a, const families::Gaussian& b) {
  return a.cov.ldlt().solve(b.cov).trace() / static_cast<double>(a.cov.rows());
}

// The model build takes `want` people spread evenly over the id order of the population's
// train people of a gender (list[j * have / want]); the population left out the people it
// could not fit. From the model's ids (sorted) and every train person's (sorted), the largest
// `have` consistent with that spread says how many were left out, and where in the id order
// (the gaps between chosen ids that hold more train people than the spread allows). Prints the
// share of heavy people (weight more than 1.5 sd above the mean) in those gaps and elsewhere.
void left_out_people(const std::vector<eval::Subject>& train_by_id, const std::vector<int64_t>& chosen, int weight_item) {
  const std::size_t all = train_by_id.size(), want = chosen.size();
  std::unordered_map<int64_t, std::size_t> at;
  for (std::size_t i = 0; i < all; ++i) at[train_by_id[i].id] = i;
  double mean = 0, var = 0;
  for (const auto& p : train_by_id) mean += p.truth[weight_item] / static_cast<double>(all);
  for (const auto& p : train_by_id) var += (p.truth[weight_item] - mean) * (p.truth[weight_item] - mean) / static_cast<double>(all - 1);
  for (std::size_t have = all; have >= want; --have) {
    std::vector<long> excess(want + 1);
    long total = 0;
    bool ok = true;
    for (std::size_t j = 0; j <= want && ok; ++j) {
      const long first = j == 0 ? 0 : static_cast<long>(at[chosen[j - 1]]) + 1;
      const long end = j == want ? static_cast<long>(all) : static_cast<long>(at[chosen[j]]);
      const long pop_first = j == 0 ? 0 : static_cast<long>((j - 1) * have / want) + 1;
      const long pop_end = j == want ? static_cast<long>(have) : static_cast<long>(j * have / want);
      excess[j] = (end - first) - (pop_end - pop_first);
      ok = excess[j] >= 0;
      total += excess[j];
    }
    if (!ok || total != static_cast<long>(all - have)) continue;
    int heavy[2] = {0, 0}, n[2] = {0, 0}, gaps = 0;
    for (std::size_t j = 0; j <= want; ++j) {
      const std::size_t first = j == 0 ? 0 : at[chosen[j - 1]] + 1, end = j == want ? all : at[chosen[j]];
      for (std::size_t i = first; i < end; ++i) {
        heavy[excess[j] > 0] += (train_by_id[i].truth[weight_item] - mean) / std::sqrt(var) > 1.5;
        ++n[excess[j] > 0];
      }
      gaps += excess[j] > 0;
    }
    std::printf("left out of the population (from the model's id spread): %ld of %zu train people; the %d id gaps that "
                "hold them: %d/%d heavy (weight > mean + 1.5 sd), the other gaps %d/%d\n",
                total, all, gaps, heavy[1], n[1], heavy[0], n[0]);
    return;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string model_path = argc > 1 ? argv[1] : MANIKIN_SOURCE_DIR "/models/default.mnk";
  const int resplits = argc > 2 ? std::atoi(argv[2]) : 200;
  const auto [shape, table, split] = bench::read_coverage_inputs(model_path);
  using bench::standard_index;
  const auto& key_sets = bench::coverage_key_sets();
  const double levels[3] = {0.90, 0.95, 0.99};
  for (const model::Gender g : {model::Gender::Female, model::Gender::Male}) {
    const auto genders = g == model::Gender::Female ? eval::Genders::Female : eval::Genders::Male;
    const auto test = eval::split_subjects(table, split, io::Split::Test, 0, genders);
    const auto train = eval::split_subjects(table, split, io::Split::Train, 0, genders);
    const auto& gm = shape->gender(g);
    const families::Gaussian model_gauss{gm.completion->mean(), gm.completion->covariance()};
    std::unordered_set<int64_t> in_model;
    for (int32_t i : gm.samples) in_model.insert(shape->subject_ids[static_cast<std::size_t>(i)]);
    {
      std::vector<eval::Subject> by_id = train;
      std::sort(by_id.begin(), by_id.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
      std::vector<int64_t> chosen(in_model.begin(), in_model.end());
      std::sort(chosen.begin(), chosen.end());
      std::printf("\n# %s\n", model::gender_name(g));
      left_out_people(by_id, chosen, standard_index("weight"));
    }
    for (const auto& keys : key_sets) {
      std::vector<int> mi, ti;
      for (const auto& id : keys) {
        mi.push_back(shape->size_index(id));
        ti.push_back(standard_index(id));
      }
      const int k = static_cast<int>(keys.size());
      const families::Gaussian key = families::marginal(model_gauss, mi);
      Eigen::MatrixXd S(gm.sizes.rows(), k);
      for (int j = 0; j < k; ++j) S.col(j) = gm.sizes.col(mi[static_cast<std::size_t>(j)]);
      std::vector<std::size_t> train_kept;
      const Eigen::MatrixXd Xtr = key_values(train, ti, &train_kept), Xte = key_values(test, ti);
      const families::Gaussian train_gauss = fit(Xtr), test_gauss = fit(Xte);
      const auto ds = distances(key, S), dtr = distances(key, Xtr), dte = distances(key, Xte);
      const Eigen::VectorXd shift = test_gauss.mean - key.mean;
      const double t2 = static_cast<double>(Xte.rows()) * shift.dot(key.cov.ldlt().solve(shift));
      std::printf("\n## %s:", model::gender_name(g));
      for (const auto& s : keys) std::printf(" %s", s.c_str());
      std::printf(" (model people %lld, train %lld, test %lld)\n", static_cast<long long>(S.rows()),
                  static_cast<long long>(Xtr.rows()), static_cast<long long>(Xte.rows()));
      std::printf("mean d^2 under the model's Gaussian (chi-square: %d): model people %.3f, train %.3f, test %.3f\n", k,
                  mean_of(ds), mean_of(dtr), mean_of(dte));
      std::printf("spread tr(S_model^-1 S)/k: train %.3f, test %.3f; test against train %.3f; test mean shift "
                  "T^2 = %.2f (p = %.3f)\n",
                  spread(key, train_gauss), spread(key, test_gauss), spread(train_gauss, test_gauss), t2,
                  1 - families::chi_square_cdf(k, t2));
      // Which train people the model holds, by their d^2 band under the train split's Gaussian.
      const auto dtt = distances(train_gauss, Xtr);
      const double edges[] = {0, 0.5, 0.9, 0.95, 0.99, 0.999, 1.0};
      std::printf("train people in the model by chi-square band of d^2 (train Gaussian):");
      for (int b = 0; b + 1 < 7; ++b) {
        const double lo = edges[b] > 0 ? families::chi_square_quantile(k, edges[b]) : -1;
        const double hi = edges[b + 1] < 1 ? families::chi_square_quantile(k, edges[b + 1]) : HUGE_VAL;
        int n = 0, m = 0;
        for (std::size_t i = 0; i < dtt.size(); ++i)
          if (dtt[i] > lo && dtt[i] <= hi) {
            ++n;
            m += in_model.count(train[train_kept[i]].id) ? 1 : 0;
          }
        std::printf(" %g-%g: %d/%d", edges[b], edges[b + 1], m, n);
      }
      std::printf("\n");
      // Is the model's subset of the train people narrower than a random subset of its size?
      if (resplits > 0 && S.rows() < Xtr.rows()) {
        std::vector<Eigen::Index> order(static_cast<std::size_t>(Xtr.rows()));
        SplitMix64 rng(2);
        std::vector<double> ratios;
        for (int r = 0; r < resplits; ++r) {
          std::iota(order.begin(), order.end(), Eigen::Index{0});
          for (std::size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[static_cast<std::size_t>(rng.below(i + 1))]);
          Eigen::MatrixXd sub(S.rows(), k);
          for (Eigen::Index i = 0; i < S.rows(); ++i) sub.row(i) = Xtr.row(order[static_cast<std::size_t>(i)]);
          ratios.push_back(spread(train_gauss, fit(sub)));
        }
        const double m = mean_of(ratios), real = spread(train_gauss, key);
        double v = 0;
        for (double x : ratios) v += (x - m) * (x - m);
        const double below = static_cast<double>(std::count_if(ratios.begin(), ratios.end(), [&](double x) { return x <= real; }));
        std::printf("sd of the model's people / sd of all train people:");
        for (int j = 0; j < k; ++j)
          std::printf(" %s %.3f (mean %+.2f sd)", keys[static_cast<std::size_t>(j)].c_str(), std::sqrt(key.cov(j, j) / train_gauss.cov(j, j)),
                      (key.mean[j] - train_gauss.mean[j]) / std::sqrt(train_gauss.cov(j, j)));
        std::printf("\n");
        std::printf("spread of the model's people against all train %.3f; random subsets of %lld train people: %.3f +- %.3f "
                    "(%.1f%% of them at most the model's)\n",
                    real, static_cast<long long>(S.rows()), m, std::sqrt(v / static_cast<double>(ratios.size() - 1)),
                    100 * below / static_cast<double>(ratios.size()));
      }
      std::printf("| level | chi-square c^2 | calibrated c^2, model people | calibrated c^2, all train | "
                  "chi-square ellipsoid holds: model people | train | test | test SE |\n|---|---|---|---|---|---|---|---|\n");
      for (double a : levels) {
        const double c2 = families::chi_square_quantile(k, a);
        const double cm = families::calibrated_radius(S, a), ct = families::calibrated_radius(Xtr, a);
        std::printf("| %.0f%% | %.3f | %.3f | %.3f | %.2f%% | %.2f%% | %.2f%% | %.2f |\n", 100 * a, c2, cm * cm, ct * ct,
                    100 * share_at_most(ds, c2), 100 * share_at_most(dtr, c2), 100 * share_at_most(dte, c2),
                    100 * std::sqrt(a * (1 - a) / static_cast<double>(Xte.rows())));
      }
      // The test split's own noise: the gender's train and test people pooled and split at random
      // into as many "test" people as the real split has; the family of the rest (calibrated on
      // them) measured on those. The real split's deviation is placed among the random ones.
      if (resplits > 0) {
        Eigen::MatrixXd pool(Xtr.rows() + Xte.rows(), k);
        pool << Xtr, Xte;
        std::vector<int> all(static_cast<std::size_t>(k));
        std::iota(all.begin(), all.end(), 0);
        std::vector<Eigen::Index> order(static_cast<std::size_t>(pool.rows()));
        SplitMix64 rng(1);
        std::printf("random re-splits (%d): deviation of the all-train calibrated family on the held-out people,", resplits);
        for (double a : levels) {
          std::vector<double> dev;
          for (int r = 0; r < resplits; ++r) {
            std::iota(order.begin(), order.end(), Eigen::Index{0});
            for (std::size_t i = order.size() - 1; i > 0; --i)
              std::swap(order[i], order[static_cast<std::size_t>(rng.below(i + 1))]);
            Eigen::MatrixXd held(Xte.rows(), k), rest(Xtr.rows(), k);
            for (Eigen::Index i = 0; i < pool.rows(); ++i)
              (i < Xte.rows() ? held.row(i) : rest.row(i - Xte.rows())) = pool.row(order[static_cast<std::size_t>(i)]);
            dev.push_back(families::coverage(families::boundary_family_of_people(rest, all, a, false), held) - a);
          }
          const double real = families::coverage(families::boundary_family_of_people(Xtr, all, a, false), Xte) - a;
          double m = mean_of(dev), v = 0;
          for (double x : dev) v += (x - m) * (x - m);
          const double sd = std::sqrt(v / static_cast<double>(dev.size() - 1));
          const double below = static_cast<double>(std::count_if(dev.begin(), dev.end(), [&](double x) { return x <= real; }));
          const double outside = static_cast<double>(std::count_if(dev.begin(), dev.end(), [](double x) { return std::abs(x) > 0.02; }));
          std::printf(" %.0f%%: sd %.2f points, real split %+.2f (at the %.0fth percentile), %.0f%% of splits outside +-2",
                      100 * a, 100 * sd, 100 * real, 100 * below / static_cast<double>(dev.size()),
                      100 * outside / static_cast<double>(dev.size()));
        }
        std::printf("\n");
      }
    }
  }
  return 0;
}
