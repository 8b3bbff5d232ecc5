// Held-out validation of the protocol tape's definitions (issue 14 item 4): for N train people
// of ANSUR II, the MakeHuman target space is fitted (src/fit) to every ANSUR II item except one
// held-out group of related items, the held-out items are measured on the fitted body, and per
// item the bias and mean absolute error against the people's ANSUR II values are reported
// beside the ISO 20685-1 limit and beside an ordinary least-squares prediction of the same
// items from the same fitted items (trained on the other train people of the gender). A
// definition that measures what ANSUR II measures has a held-out bias within the limit.
//
// usage: tape_validation_eval [N [THREADS [OUT.md [in-fit]]]]   (default 200 people, 2 threads)
// The table is rewritten to OUT.md (default tape-validation.md) after every 10 people, so a
// run cut short leaves the table of the people done. With `in-fit`, each person is fitted once
// to all items (no group left out) and the table is each item's residual in that fit: a fast
// check (about a tenth of the time) of the definitions the target space cannot reach.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "body/protocol_tape.h"
#include "body/template.h"
#include "core/error.h"
#include "eval/linear_fit.h"
#include "fit/body_fitter.h"
#include "io/ansur_table.h"
#include "io/atomic_file.h"
#include "makehuman/body_model.h"
#include "measure/tape.h"
#include "population/density.h"
#include "population/population_builder.h"
#include "support/test_data.h"

using namespace mnk;

namespace {

// The held-out groups: related items, so that no held-out item is fitted through a twin.
const std::vector<std::pair<std::string, std::vector<std::string>>> kGroups = {
    {"trunk heights",
     {"stature", "cervicaleheight", "acromialheight", "suprasternaleheight", "chestheight", "axillaheight",
      "tenthribheight", "waistheightomphalion", "iliocristaleheight"}},
    {"leg heights",
     {"crotchheight", "buttockheight", "trochanterionheight", "kneeheightmidpatella", "tibialheight",
      "lateralfemoralepicondyleheight", "lateralmalleolusheight"}},
    {"seated",
     {"sittingheight", "eyeheightsitting", "kneeheightsitting", "poplitealheight", "buttockkneelength",
      "buttockpopliteallength", "elbowrestheight", "thighclearance", "hipbreadthsitting",
      "abdominalextensiondepthsitting", "overheadfingertipreachsitting", "functionalleglength",
      "forearmforearmbreadth"}},
    {"trunk girths",
     {"chestcircumference", "waistcircumference", "buttockcircumference", "shouldercircumference",
      "verticaltrunkcircumferenceusa", "weightkg"}},
    {"trunk breadths and depths",
     {"biacromialbreadth", "bideltoidbreadth", "bicristalbreadth", "chestbreadth", "chestdepth", "waistbreadth",
      "waistdepth", "hipbreadth", "buttockdepth"}},
    {"trunk surface lengths",
     {"crotchlengthomphalion", "crotchlengthposterioromphalion", "waistbacklength", "waistfrontlengthsitting",
      "interscyei", "interscyeii", "shoulderlength"}},
    {"arm lengths and reaches",
     {"acromionradialelength", "radialestylionlength", "shoulderelbowlength", "forearmhandlength",
      "forearmcenterofgriplength", "sleeveoutseam", "sleevelengthspinewrist", "span", "thumbtipreach",
      "wristheight"}},
    {"limb and neck girths",
     {"bicepscircumferenceflexed", "forearmcircumferenceflexed", "wristcircumference", "thighcircumference",
      "lowerthighcircumference", "calfcircumference", "anklecircumference", "neckcircumference",
      "neckcircumferencebase"}},
    {"head and face",
     {"headbreadth", "headcircumference", "headlength", "bizygomaticbreadth", "mentonsellionlength",
      "tragiontopofhead", "interpupillarybreadth", "earbreadth", "earlength", "earprotrusion", "bitragionchinarc",
      "bitragionsubmandibulararc"}},
    {"hand and foot",
     {"handbreadth", "handcircumference", "handlength", "palmlength", "footlength", "footbreadthhorizontal",
      "balloffootcircumference", "balloffootlength", "heelanklecircumference", "heelbreadth",
      "bimalleolarbreadth"}},
};

// The protocol tape's ANSUR II items as the fitter's measurement function (body in dm).
class ProtocolMeasure {
 public:
  ProtocolMeasure(std::shared_ptr<const body::Template> t, const skeleton::BodyRig& rig, const std::vector<int>& items,
                  double density)
      : template_(std::move(t)), items_(items) {
    measure::DensityModel d;
    d.kg_per_litre = density;
    tape_ = std::make_shared<measure::Tape>(body::protocol_tape(*template_, rig, d));
  }
  Eigen::VectorXd operator()(const MatrixX3d& V_dm) const {
    const auto r = tape_->measure(body::to_body_frame(V_dm, *template_), items_);
    Eigen::VectorXd f(static_cast<Eigen::Index>(items_.size()));
    for (std::size_t k = 0; k < items_.size(); ++k) {
      if (r.results[k].status != measure::ItemStatus::Ok)
        throw SolverError("the tape cannot take " + tape_->items()[static_cast<std::size_t>(items_[k])].id + " (" +
                          measure::item_status_name(r.results[k].status) + "): " + r.results[k].message);
      f[static_cast<Eigen::Index>(k)] = r.results[k].value;
    }
    return f;
  }

 private:
  std::shared_ptr<const body::Template> template_;
  std::shared_ptr<measure::Tape> tape_;
  std::vector<int> items_;
};

struct PersonResult {
  bool done = false;
  bool male = false;
  std::vector<double> truth;     // per item, in the item's unit
  std::vector<double> held_out;  // per item: measured on the body fitted without its group (NaN: failed)
  std::vector<double> ols;       // per item: OLS from the same fitted items
  std::vector<double> in_fit;    // per item: mean residual over the fits that included it
  std::vector<std::string> failures;
};

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n_people = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 200;
  const int threads = argc > 2 ? std::max(1, std::atoi(argv[2])) : 2;
  const std::string out_path = argc > 3 ? argv[3] : "tape-validation.md";
  const bool in_fit_only = argc > 4 && std::string(argv[4]) == "in-fit";
  const std::string shared = test::shared_dir();
  const auto t0 = std::chrono::steady_clock::now();

  auto tmpl = std::make_shared<body::Template>(body::load_template(shared));
  const auto& all = measure::protocol_items();
  std::vector<int> items;  // the ANSUR II items of the protocol table, in table order
  for (std::size_t i = 0; i < all.size(); ++i)
    if (!all[i].ansur_column.empty()) items.push_back(static_cast<int>(i));
  const std::size_t m = items.size();
  std::map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < m; ++k) index[all[static_cast<std::size_t>(items[k])].id] = k;
  std::vector<int> group_of(m, -1);
  for (std::size_t g = 0; g < kGroups.size(); ++g)
    for (const auto& id : kGroups[g].second) {
      if (!index.count(id)) throw std::runtime_error("group item " + id + " is not in the protocol table");
      group_of[index.at(id)] = static_cast<int>(g);
    }
  for (std::size_t k = 0; k < m; ++k)
    if (group_of[k] < 0) throw std::runtime_error("item " + all[static_cast<std::size_t>(items[k])].id + " has no group");

  fit::FitItems fi;
  fi.scale.resize(static_cast<Eigen::Index>(m));
  for (std::size_t k = 0; k < m; ++k) {
    const auto& it = all[static_cast<std::size_t>(items[k])];
    fi.ids.push_back(it.id);
    fi.scale[static_cast<Eigen::Index>(k)] = it.iso_class == measure::IsoClass::None ? 1.0 : measure::iso_limit_mm(it.iso_class);
  }
  fi.stature = index.at("stature");
  fi.weight = index.at("weightkg");
  const std::size_t init_without_stature = index.at("crotchheight");  // the trunk-height group's fit

  const makehuman::BodyModel model(shared + "/data/makehuman-hm08", makehuman::fitting_modifiers());
  const skeleton::BodyRig rig = skeleton::load_body_rig(shared);
  const ProtocolMeasure measure_female(tmpl, rig, items, population::kDefaultDensityFemale);
  const ProtocolMeasure measure_male(tmpl, rig, items, population::kDefaultDensityMale);
  const fit::FitOptions opt = population::default_fit_options();
  const fit::BodyFitter fitter_female(model, measure_female, fi, opt);
  const fit::BodyFitter fitter_male(model, measure_male, fi, opt);

  const auto table = io::read_ansur(shared + "/data/ansur2");
  const auto split = io::read_split(shared + "/data/ansur2/split.csv");
  std::vector<std::size_t> col(m);
  for (std::size_t k = 0; k < m; ++k) col[k] = table.column(all[static_cast<std::size_t>(items[k])].ansur_column);
  auto truth_of = [&](const io::AnsurSubject& s) {
    Eigen::VectorXd y(static_cast<Eigen::Index>(m));
    for (std::size_t k = 0; k < m; ++k)
      y[static_cast<Eigen::Index>(k)] = s.values[col[k]] * all[static_cast<std::size_t>(items[k])].ansur_scale;
    return y;
  };
  // N train people, both genders in the train split's proportion, spread over the file; the
  // other train people train the OLS maps.
  std::vector<const io::AnsurSubject*> train;
  for (const auto& s : table.subjects)
    if (split.at(s.id) == io::Split::Train) train.push_back(&s);
  std::vector<const io::AnsurSubject*> spread[2];
  std::set<int64_t> chosen;
  for (std::size_t k = 0; k < std::min(n_people, train.size()); ++k) {
    const auto* s = train[k * train.size() / std::min(n_people, train.size())];
    spread[s->male].push_back(s);
    chosen.insert(s->id);
  }
  // Women and men interleaved in their proportion, so that a run cut short is still a sample
  // of both (the file lists the men first).
  std::vector<const io::AnsurSubject*> people;
  for (std::size_t nf = 0, nm = 0; nf + nm < spread[0].size() + spread[1].size();) {
    const bool take_f = nm == spread[1].size() ||
                        (nf < spread[0].size() && nf * spread[1].size() <= nm * spread[0].size());
    people.push_back(take_f ? spread[0][nf++] : spread[1][nm++]);
  }

  // OLS per gender and group: the held-out group's items from the fitted items.
  std::map<std::pair<bool, int>, eval::AffineMap> ols;
  for (bool male : {false, true}) {
    std::vector<const io::AnsurSubject*> rows;
    for (const auto* s : train)
      if (s->male == male && !chosen.count(s->id)) rows.push_back(s);
    for (std::size_t g = 0; g < kGroups.size(); ++g) {
      std::vector<std::size_t> in, out;
      for (std::size_t k = 0; k < m; ++k) (group_of[k] == static_cast<int>(g) ? out : in).push_back(k);
      Eigen::MatrixXd X(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(in.size()));
      Eigen::MatrixXd Y(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(out.size()));
      for (std::size_t r = 0; r < rows.size(); ++r) {
        const Eigen::VectorXd y = truth_of(*rows[r]);
        for (std::size_t j = 0; j < in.size(); ++j) X(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) = y[static_cast<Eigen::Index>(in[j])];
        for (std::size_t j = 0; j < out.size(); ++j) Y(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) = y[static_cast<Eigen::Index>(out[j])];
      }
      ols[{male, static_cast<int>(g)}] = eval::fit_ols(X, Y);
    }
  }

  std::vector<PersonResult> results(people.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex write_mutex;

  auto write_table = [&](bool final_table) {
    std::vector<std::vector<double>> err(m), oerr(m), infit(m);
    std::vector<int> fails(m, 0);
    std::map<std::string, int> why;
    std::size_t n_done = 0, n_f = 0;
    for (const auto& r : results) {
      if (!r.done) continue;
      ++n_done;
      n_f += !r.male;
      for (std::size_t k = 0; k < m; ++k) {
        if (std::isnan(r.held_out[k])) {
          ++fails[k];
        } else {
          err[k].push_back(r.held_out[k] - r.truth[k]);
          oerr[k].push_back(r.ols[k] - r.truth[k]);
        }
        if (!std::isnan(r.in_fit[k])) infit[k].push_back(r.in_fit[k]);
      }
      for (const auto& w : r.failures) ++why[w];
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // The table is rewritten as people finish: whole each time (a kill leaves the last one).
    std::ostringstream f;
    auto save = [&] {
      try {
        io::write_file_atomically(out_path, f.str());
      } catch (const Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
      }
    };
    if (in_fit_only) {
      f << "In-fit residuals of the protocol tape: `build/bench/tape_validation_eval " << n_people << " " << threads
        << " OUT in-fit` (" << (final_table ? "complete" : "partial") << ": " << n_done << " train people, " << n_f
        << " women; " << static_cast<int>(secs) << " s wall on a shared machine). Each person fitted once to all "
           "items; residual = measured - ANSUR II. mm (weightkg: kg).\n\n"
        << "| item | posture | ISO limit | n | in-fit bias | in-fit MAE | bias/limit |\n|---|---|---:|---:|---:|---:|---:|\n";
      int within = 0, with_limit = 0, above3 = 0;
      char line[512];
      for (std::size_t k = 0; k < m; ++k) {
        const auto& it = all[static_cast<std::size_t>(items[k])];
        const double lim = it.iso_class == measure::IsoClass::None ? 0.0 : measure::iso_limit_mm(it.iso_class);
        std::vector<double> ab(infit[k].size());
        for (std::size_t j = 0; j < ab.size(); ++j) ab[j] = std::abs(infit[k][j]);
        const double bias = mean_of(infit[k]), ratio = lim > 0 ? std::abs(bias) / lim : NAN;
        if (lim > 0 && !infit[k].empty()) {
          ++with_limit;
          within += ratio <= 1.0;
          above3 += ratio > 3.0;
        }
        std::snprintf(line, sizeof line, "| %s | %s | %g | %zu | %+.1f | %.1f | %s |\n", it.id.c_str(), it.posture.c_str(),
                      lim, infit[k].size(), bias, mean_of(ab),
                      lim > 0 ? (std::to_string(ratio).substr(0, 4)).c_str() : "-");
        f << line;
      }
      f << "\nIn-fit bias within the ISO limit: " << within << " of " << with_limit << "; above 3x: " << above3 << ".\n";
      for (const auto& [w, c] : why) f << "- " << c << " x " << w << "\n";
      save();
      std::printf("%zu people done (%.0f s): in-fit within ISO %d of %d, above 3x %d\n", n_done, secs, within,
                  with_limit, above3);
      std::fflush(stdout);
      return;
    }
    f << "Held-out validation of the protocol tape: `build/bench/tape_validation_eval " << n_people << " " << threads
      << "` (" << (final_table ? "complete" : "partial") << ": " << n_done << " train people, " << n_f
      << " women; " << static_cast<int>(secs) << " s wall on a shared machine).\n\n"
      << "Each person is fitted once per group with that group left out (the MakeHuman target space, "
         "population fit settings); `held-out` = measured on that body - ANSUR II; `OLS` = the least-squares "
         "prediction of the group from the same fitted items (trained on the other train people of the "
         "gender) - ANSUR II; `in-fit` = mean residual of the item in the fits that included it. mm "
         "(weightkg: kg).\n\n"
      << "| item | group | ISO limit | n | held-out bias | held-out MAE | bias/limit | OLS bias | OLS MAE | in-fit bias "
         "| failed |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    int within = 0, with_limit = 0, above3 = 0;
    char line[512];
    for (std::size_t k = 0; k < m; ++k) {
      const auto& it = all[static_cast<std::size_t>(items[k])];
      const double lim = it.iso_class == measure::IsoClass::None ? 0.0 : measure::iso_limit_mm(it.iso_class);
      std::vector<double> ab(err[k].size()), oab(oerr[k].size());
      for (std::size_t j = 0; j < ab.size(); ++j) ab[j] = std::abs(err[k][j]);
      for (std::size_t j = 0; j < oab.size(); ++j) oab[j] = std::abs(oerr[k][j]);
      const double bias = mean_of(err[k]), ratio = lim > 0 ? std::abs(bias) / lim : NAN;
      if (lim > 0 && !err[k].empty()) {
        ++with_limit;
        within += ratio <= 1.0;
        above3 += ratio > 3.0;
      }
      std::snprintf(line, sizeof line, "| %s | %s | %g | %zu | %+.1f | %.1f | %s | %+.1f | %.1f | %+.1f | %d |\n",
                    it.id.c_str(), kGroups[static_cast<std::size_t>(group_of[k])].first.c_str(), lim,
                    err[k].size(), bias, mean_of(ab), lim > 0 ? (std::to_string(ratio).substr(0, 4)).c_str() : "-",
                    mean_of(oerr[k]), mean_of(oab), mean_of(infit[k]), fails[k]);
      f << line;
    }
    f << "\nHeld-out bias within the ISO limit: " << within << " of " << with_limit
      << " items with a limit (weightkg has none); above 3x the limit: " << above3 << ".\n";
    if (!why.empty()) {
      f << "\nFits that failed (the tape could not take an item on a trial body):\n\n";
      for (const auto& [w, c] : why) f << "- " << c << " x " << w << "\n";
    }
    save();
    std::printf("%zu people done (%.0f s): within ISO %d of %d, above 3x %d\n", n_done, secs, within, with_limit,
                above3);
    std::fflush(stdout);
  };

  auto worker = [&] {
    for (std::size_t p = next++; p < people.size(); p = next++) {
      const auto& s = *people[p];
      PersonResult r;
      r.male = s.male;
      const Eigen::VectorXd y = truth_of(s);
      r.truth.assign(y.data(), y.data() + y.size());
      r.held_out.assign(m, NAN);
      r.ols.assign(m, NAN);
      std::vector<std::vector<double>> in_fit(m);
      const auto& fitter = s.male ? fitter_male : fitter_female;
      if (in_fit_only) {
        try {
          const auto fr = fitter.fit({s.male, s.age_years, s.dod_race}, y, fi.scale, fi.stature);
          for (std::size_t k = 0; k < m; ++k)
            in_fit[k].push_back(fr.measured[static_cast<Eigen::Index>(k)] - y[static_cast<Eigen::Index>(k)]);
        } catch (const Error& e) {
          r.failures.push_back(std::string("all items: ") + e.what());
        }
      }
      for (std::size_t g = 0; g < (in_fit_only ? 0 : kGroups.size()); ++g) {
        Eigen::VectorXd scale = fi.scale;
        std::vector<std::size_t> in, out;
        for (std::size_t k = 0; k < m; ++k) {
          if (group_of[k] == static_cast<int>(g)) {
            scale[static_cast<Eigen::Index>(k)] = INFINITY;
            out.push_back(k);
          } else {
            in.push_back(k);
          }
        }
        const std::size_t init = group_of[fi.stature] == static_cast<int>(g) ? init_without_stature : fi.stature;
        try {
          const auto fr = fitter.fit({s.male, s.age_years, s.dod_race}, y, scale, init);
          for (std::size_t k : out) r.held_out[k] = fr.measured[static_cast<Eigen::Index>(k)];
          for (std::size_t k : in) in_fit[k].push_back(fr.measured[static_cast<Eigen::Index>(k)] - y[static_cast<Eigen::Index>(k)]);
        } catch (const Error& e) {
          // The item and status, without the body-specific numbers of the message.
          std::string w = e.what();
          const auto cut = w.find("):");
          r.failures.push_back(kGroups[g].first + ": " + (cut == std::string::npos ? w : w.substr(0, cut + 1)));
        }
        Eigen::VectorXd x(static_cast<Eigen::Index>(in.size()));
        for (std::size_t j = 0; j < in.size(); ++j) x[static_cast<Eigen::Index>(j)] = y[static_cast<Eigen::Index>(in[j])];
        const Eigen::VectorXd o = ols.at({s.male, static_cast<int>(g)}).apply(x);
        for (std::size_t j = 0; j < out.size(); ++j) r.ols[out[j]] = o[static_cast<Eigen::Index>(j)];
      }
      r.in_fit.resize(m);
      for (std::size_t k = 0; k < m; ++k) r.in_fit[k] = mean_of(in_fit[k]);
      r.done = true;
      std::lock_guard<std::mutex> lock(write_mutex);
      results[p] = std::move(r);
      if (++done % 10 == 0) write_table(false);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  write_table(true);
  std::printf("table written to %s\n", out_path.c_str());
  return 0;
}
