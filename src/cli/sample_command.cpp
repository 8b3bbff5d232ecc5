// manikin sample --gender female --n 1000 --seed 1 --out-dir DIR [--given ITEM=VALUE ...]
//                [--targets MARGINALS.csv] [--threads N] [--format obj|stl|ply|off|glb|gltf] [--sizes-only]
//                [--timing] [--shared DIR]
// Draws people from the model's population (its size Gaussian), optionally reweighted to other
// marginals and conditioned on given items, and makes their bodies on all cores. Writes
// DIR/people.csv (the drawn sizes), DIR/<person>.<format> and DIR/summary.csv (achieved items);
// --timing splits each worker thread's time into CPU, waiting for a core and blocked.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "body_batch.h"
#include "cli_common.h"
#include "shared_dir.h"
#include "generate_support.h"
#include "manikin/manikin.h"
#include "report_file.h"

namespace cli {

namespace {

// "id,mean,sd" rows (a header line starting with "id" or "item" is skipped).
bool read_targets(const std::string& path, std::vector<std::string>& ids, std::vector<mnk_marginal_target>& out) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "manikin sample: cannot read %s\n", path.c_str());
    return false;
  }
  std::string line;
  std::vector<std::pair<double, double>> values;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::stringstream ss(line);
    std::string id, mean, sd;
    std::getline(ss, id, ',');
    std::getline(ss, mean, ',');
    std::getline(ss, sd, ',');
    double m = 0, s = 0;
    if (n == 1 && (id == "id" || id == "item")) continue;
    if (!parse_double(mean, m) || !parse_double(sd, s)) {
      std::fprintf(stderr, "manikin sample: %s:%d: expected 'id,mean,sd'\n", path.c_str(), n);
      return false;
    }
    ids.push_back(dashes_to_underscores(id));
    values.emplace_back(m, s);
  }
  for (std::size_t i = 0; i < ids.size(); ++i) out.push_back({ids[i].c_str(), values[i].first, values[i].second});
  return true;
}

struct Moments {
  std::vector<double> mean, sd;
  std::vector<std::vector<double>> corr;
};

Moments moments(const std::vector<double>& X, std::size_t n, std::size_t p) {
  Moments m{std::vector<double>(p, 0), std::vector<double>(p, 0), std::vector<std::vector<double>>(p, std::vector<double>(p, 0))};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < p; ++k) m.mean[k] += X[i * p + k] / static_cast<double>(n);
  std::vector<std::vector<double>> c(p, std::vector<double>(p, 0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t a = 0; a < p; ++a)
      for (std::size_t b = 0; b <= a; ++b) c[a][b] += (X[i * p + a] - m.mean[a]) * (X[i * p + b] - m.mean[b]);
  for (std::size_t a = 0; a < p; ++a) m.sd[a] = std::sqrt(c[a][a] / static_cast<double>(n - 1));
  for (std::size_t a = 0; a < p; ++a)
    for (std::size_t b = 0; b <= a; ++b)
      m.corr[a][b] = m.corr[b][a] = c[a][b] / static_cast<double>(n - 1) / (m.sd[a] * m.sd[b]);
  return m;
}

}  // namespace

int sample_command(const Args& args) {
  std::string gender_text, targets_path;
  std::vector<std::string> given_text;
  std::size_t n = 10;
  uint64_t seed = 1;
  bool sizes_only = false, no_range = false, timing = false;
  std::string shared;
  BatchOptions batch;
  CLI::App app = command_app("sample", "Draws people from the model's population (its body-size Gaussian: new people, not copies of "
               "the model's sample people) and makes their bodies in parallel.");
  app.add_option("--gender", gender_text, "female or male")->required();
  app.add_option("--n", n, "how many people (default 10)");
  app.add_option("--seed", seed, "the same seed gives the same people (default 1)");
  add_batch_options(app, batch, "where people.csv, summary.csv and the bodies go");
  app.add_option("--given", given_text, "condition on ITEM=VALUE (repeatable)");
  app.add_option("--targets", targets_path, "reweight to the marginals of a CSV: id,mean,sd per line");
  add_shared_dir_option(app, shared);
  app.add_flag("--sizes-only", sizes_only, "only draw the people (people.csv); make no bodies");
  app.add_flag("--timing", timing, "print where each thread's time went (CPU, waiting for a core, blocked)");
  app.add_flag("--no-range", no_range, "keep people outside the synthesizer's item ranges (they will fail)");
  if (const auto exit = parse_options(app, args)) return *exit;
  const int gender = parse_gender(gender_text);
  if (gender < 0) return usage_error("sample", "--gender must be female or male");
  if (n < 1) return usage_error("sample", "--n must be at least 1");

  std::vector<std::string> given_ids;
  std::vector<mnk_synth_item> given;
  for (const std::string& g : given_text) {
    const auto eq = g.find('=');
    double v = 0;
    if (eq == std::string::npos || !parse_double(g.substr(eq + 1), v))
      return usage_error("sample", "--given needs ITEM=VALUE, got '" + g + "'");
    given_ids.push_back(dashes_to_underscores(g.substr(0, eq)));
    given.push_back({nullptr, v});
  }
  for (std::size_t i = 0; i < given.size(); ++i) given[i].id = given_ids[i].c_str();
  std::vector<std::string> target_ids;
  std::vector<mnk_marginal_target> targets;
  if (!targets_path.empty() && !read_targets(targets_path, target_ids, targets)) return kFailure;

  mnk_model* model = open_shape_model(model_path(batch.model));
  if (!model) return kFailure;
  const std::vector<std::string> ids = size_items(model);
  const std::size_t p = ids.size();
  mnk_sample_options so = MNK_SAMPLE_OPTIONS_INIT;
  so.gender = gender;
  so.count = n;
  so.seed = seed;
  so.given = given.data();
  so.given_count = given.size();
  so.targets = targets.data();
  so.target_count = targets.size();
  so.within_range = no_range ? 0 : 1;
  so.extrapolation = batch.extrapolation;
  std::vector<double> X(n * p);
  std::size_t rejected = 0;
  if (mnk_sample_sizes(model, &so, X.data(), X.size(), nullptr, &rejected) != MNK_OK) {
    mnk_model_free(model);
    return report_failure("cannot draw people");
  }
  std::error_code ec;
  std::filesystem::create_directories(batch.out_dir, ec);
  if (ec) {
    mnk_model_free(model);
    std::fprintf(stderr, "manikin sample: cannot make %s: %s\n", batch.out_dir.c_str(), ec.message().c_str());
    return kFailure;
  }
  const auto dir = std::filesystem::path(batch.out_dir);
  {
    std::ostringstream people;
    people << "person,gender";
    for (const auto& id : ids) people << "," << id;
    people << "\n";
    for (std::size_t i = 0; i < n; ++i) {
      people << i + 1 << "," << gender_string(gender);
      for (std::size_t k = 0; k < p; ++k) people << "," << csv_number(X[i * p + k]);
      people << "\n";
    }
    if (!write_report((dir / "people.csv").string(), people.str())) {
      mnk_model_free(model);
      return kFailure;
    }
  }
  // How well the draw follows the population (or the targets): the largest differences.
  std::vector<double> mu(p), cov(p * p);
  mnk_model_size_gaussian(model, gender, mu.data(), p, cov.data(), p * p, nullptr);
  const Moments m = n > 2 ? moments(X, n, p) : Moments{};
  if (n > 2 && targets.empty() && given.empty()) {
    double dmean = 0, dsd = 0, dcorr = 0;
    for (std::size_t a = 0; a < p; ++a) {
      const double sd = std::sqrt(cov[a * p + a]);
      dmean = std::max(dmean, std::abs(m.mean[a] - mu[a]) / std::abs(mu[a]));
      dsd = std::max(dsd, std::abs(m.sd[a] - sd) / sd);
      for (std::size_t b = 0; b < a; ++b)
        dcorr = std::max(dcorr, std::abs(m.corr[a][b] - cov[a * p + b] / (sd * std::sqrt(cov[b * p + b]))));
    }
    std::printf("%zu people drawn (%zu redrawn outside the item ranges); against the population: means within "
                "%.2f%%, sds within %.2f%%, correlations within %.3f\n",
                n, rejected, 100 * dmean, 100 * dsd, dcorr);
  } else if (n > 2) {
    for (const auto& t : targets)
      for (std::size_t a = 0; a < p; ++a)
        if (ids[a] == t.id)
          std::printf("%s: sample mean %.2f (target %.2f), sd %.2f (target %.2f)\n", t.id, m.mean[a], t.mean, m.sd[a], t.sd);
    std::printf("%zu people drawn (%zu redrawn outside the item ranges)\n", n, rejected);
  }
  if (sizes_only) {
    mnk_model_free(model);
    std::printf("wrote %s\n", (dir / "people.csv").string().c_str());
    return kOk;
  }
  std::vector<BodyJob> jobs(n);
  for (std::size_t i = 0; i < n; ++i) {
    jobs[i].gender = gender;
    jobs[i].ids = ids;
    jobs[i].values.assign(X.begin() + static_cast<std::ptrdiff_t>(i * p), X.begin() + static_cast<std::ptrdiff_t>((i + 1) * p));
    jobs[i].file = (dir / (std::to_string(i + 1) + "." + batch.format)).string();
    jobs[i].extrapolation = batch.extrapolation;
  }
  const auto start = std::chrono::steady_clock::now();
  BodyWriter writer(shared_dir(shared));
  if (!writer.prepare("." + batch.format)) {
    mnk_model_free(model);
    return kFailure;
  }
  std::vector<ThreadTiming> times;
  const std::vector<BodyOutcome> bodies = make_bodies(model, jobs, batch.threads, false, "sample", writer, nullptr, nullptr, &times);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream summary;
  summary << "person,file";
  for (std::size_t k = 1; k < p; ++k) summary << "," << ids[k];
  summary << ",error\n";
  std::size_t failed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const BodyOutcome& b = bodies[i];
    summary << i + 1 << "," << (b.error.empty() ? jobs[i].file : "");
    for (std::size_t k = 1; k < p; ++k) summary << "," << (b.error.empty() ? csv_number(b.achieved[k]) : "");
    std::string e = b.error;
    for (char& ch : e)
      if (ch == '"' || ch == '\n') ch = '\'';
    summary << (e.empty() ? "," : ",\"" + e + "\"") << "\n";
    failed += !b.error.empty();
  }
  mnk_model_free(model);
  if (!write_report((dir / "summary.csv").string(), summary.str())) return kFailure;
  std::printf("%zu of %zu bodies written to %s in %.1f s (%.2f bodies/s); achieved items in %s\n", n - failed, n,
              batch.out_dir.c_str(), seconds, static_cast<double>(n) / seconds, (dir / "summary.csv").string().c_str());
  if (timing) print_thread_timing(times, n);
  return failed ? kFailure : kOk;
}

}  // namespace cli
