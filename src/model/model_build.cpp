#include "model/model_build.h"

#include "model/input_digest.h"
#include "model/refinement_prior.h"
#include "model/xxhash64.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "io/text_scan.h"
#include "reparam/kernel_sweep.h"
#include "spectrum/spectrum.h"

namespace mnk::model {

namespace {

// Runs body(i) for i in [0, n) on `threads` threads, in an order that does not change any
// result (every i writes only its own output). Rethrows the first exception.
template <class Body>
void parallel_for(std::size_t n, int threads, const BuildProgress& progress, const std::string& stage, Body body) {
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex mutex;
  // One item; the first exception is kept and stops every thread.
  auto run = [&](std::size_t i) {
    try {
      body(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
    ++done;
  };
  auto worker = [&] {
    for (std::size_t i = next++; i < n && !stop; i = next++) run(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  // The calling thread works too, and reports progress between its own items.
  for (std::size_t i = next++; i < n && !stop; i = next++) {
    run(i);
    if (progress && !progress(stage, done, n)) stop = true;
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (stop) throw CancelledError("model build cancelled during " + stage);
  if (progress) progress(stage, n, n);
}

struct Sample {
  const population::PopulationRecord* record;
  MatrixX3d V;               // body frame, mm
  Eigen::VectorXd sizes;     // per size item
  std::string failure;       // why the tape could not take an item (the body is then left out)
  int failed_item = -1;
};

}  // namespace

std::string build_options_text(const BuildOptions& o) {
  std::ostringstream s;
  s << "spectrum_k=" << o.spectrum_k << " neighbors=" << o.neighbors << " dimension=" << o.dimension
    << " explained_variance=" << io::format_double(o.explained_variance)
    << " basis_tolerance_mm=" << io::format_double(o.basis_tolerance_mm)
    << " max_samples_per_gender=" << o.max_samples_per_gender << " sigma=" << io::format_double(o.sigma_min)
    << ".." << io::format_double(o.sigma_max) << "/" << o.sigma_per_decade
    << " density=" << io::format_double(o.density_female) << "/" << io::format_double(o.density_male);
  return s.str();
}

namespace {

void check_options(const BuildOptions& o) {
  if (o.spectrum_k < 2) throw InvalidInputError("spectrum_k must be >= 2");
  if (o.neighbors < 4) throw InvalidInputError("neighbors must be >= 4");
  if (o.dimension < 0 || (o.dimension > 0 && o.dimension > o.neighbors - 2))
    throw InvalidInputError("dimension must be 0 (estimate) or in [1, neighbors - 2]");
  if (o.threads < 1 || o.threads > 64) throw InvalidInputError("threads must be in [1, 64]");
  if (o.max_samples_per_gender < 0) throw InvalidInputError("max_samples_per_gender must be >= 0");
  for (double d : {o.density_female, o.density_male})
    if (!(d >= 0.5 && d <= 2.0)) throw RangeError("body density " + io::format_double(d) + " kg/L is outside [0.5, 2]");
}

}  // namespace

void check_build_options(const BuildOptions& options) { check_options(options); }

ShapeModel build_shape_model(const population::PopulationFile& population, const body::Template& tmpl,
                             const BuildOptions& options, const BuildProgress& progress) {
  check_options(options);
  const auto& header = population.header;
  const Eigen::Index nv = tmpl.mesh.V.rows();
  if (static_cast<Eigen::Index>(header.vertex_count) != nv)
    throw TopologyError("the population's bodies have " + std::to_string(header.vertex_count) +
                        " vertices, the template " + std::to_string(nv));
  if (header.faces.size() != static_cast<std::size_t>(tmpl.mesh.F.size()) ||
      !std::equal(header.faces.begin(), header.faces.end(), tmpl.mesh.F.data()))
    throw TopologyError("the population's triangles differ from the template's");

  ShapeModel model;
  model.faces = tmpl.mesh.F;
  model.landmarks = tmpl.landmarks;
  model.items = measure::standard_items();
  for (int g = 0; g < 2; ++g) {
    GenderModel& gm = model.genders[g];
    gm.density.kg_per_litre = g == 1 ? options.density_male : options.density_female;
    gm.tape = std::make_shared<measure::Tape>(model.faces, nv, model.landmarks, model.items, gm.density);
  }
  std::vector<int> measured;  // tape item indices of the measured size items
  model.size_items.push_back("age");
  for (std::size_t i = 0; i < model.items.size(); ++i)
    if (model.items[i].def.kind != measure::Kind::Conditioning) {
      model.size_items.push_back(model.items[i].id);
      measured.push_back(static_cast<int>(i));
    }

  // Train subjects of each gender, by subject id; optionally the first N.
  std::array<std::vector<const population::PopulationRecord*>, 2> chosen;
  for (const auto& r : population.records)
    if (r.split == io::Split::Train) chosen[r.male ? 1 : 0].push_back(&r);
  for (auto& list : chosen) {
    std::sort(list.begin(), list.end(), [](auto* a, auto* b) { return a->subject_id < b->subject_id; });
    if (options.max_samples_per_gender > 0 && list.size() > static_cast<std::size_t>(options.max_samples_per_gender)) {
      // Spread evenly over the id order rather than the first N (ids follow the survey's sites).
      const std::size_t want = static_cast<std::size_t>(options.max_samples_per_gender), have = list.size();
      std::vector<const population::PopulationRecord*> spread(want);
      for (std::size_t j = 0; j < want; ++j) spread[j] = list[j * have / want];
      list = std::move(spread);
    }
    if (list.size() < static_cast<std::size_t>(options.neighbors) + 2)
      throw InvalidInputError("a gender has " + std::to_string(list.size()) + " train bodies; the model needs at least " +
                              std::to_string(options.neighbors + 2) + " (neighbors + 2)");
  }

  // Every body in the body frame, and its body sizes measured with the tape.
  std::vector<Sample> samples;
  for (int g = 0; g < 2; ++g)
    for (auto* r : chosen[g]) samples.push_back({r, MatrixX3d(), Eigen::VectorXd(), std::string(), -1});
  const auto n_sizes = static_cast<Eigen::Index>(model.size_items.size());
  parallel_for(samples.size(), options.threads, progress, "measure", [&](std::size_t i) {
    Sample& s = samples[i];
    if (s.record->vertices.size() != static_cast<std::size_t>(3 * nv))
      throw CorruptError("population record of subject " + std::to_string(s.record->subject_id) +
                         " has the wrong vertex count");
    const Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>> Vf(s.record->vertices.data(), nv, 3);
    s.V = body::to_body_frame(Vf.cast<double>(), tmpl);
    const measure::MeasureResult m = model.genders[s.record->male ? 1 : 0].tape->measure(s.V, measured);
    s.sizes.resize(n_sizes);
    s.sizes[0] = s.record->age_years;
    for (std::size_t k = 0; k < measured.size(); ++k) {
      const auto& res = m.results[k];
      if (res.status != measure::ItemStatus::Ok && s.failure.empty()) {
        s.failure = res.message;
        s.failed_item = measured[k];
      }
      s.sizes[static_cast<Eigen::Index>(k) + 1] = res.value;
    }
  });

  // A body the tape cannot measure completely has no body sizes to learn from: leave it out,
  // and say how many and why in the provenance.
  std::map<std::string, int> failures;
  {
    std::vector<Sample> kept;
    std::array<std::vector<const population::PopulationRecord*>, 2> kept_chosen;
    for (auto& s : samples) {
      if (!s.failure.empty()) {
        ++failures[model.items[s.failed_item].id];
        continue;
      }
      kept_chosen[s.record->male ? 1 : 0].push_back(s.record);
      kept.push_back(std::move(s));
    }
    samples = std::move(kept);
    chosen = std::move(kept_chosen);
    for (const auto& list : chosen)
      if (list.size() < static_cast<std::size_t>(options.neighbors) + 2)
        throw MeshError("too few bodies left after leaving out those the tape cannot measure (" +
                        std::to_string(list.size()) + ")");
  }
  for (const auto& [item, count] : failures)
    model.provenance.emplace_back("left_out." + item, std::to_string(count) + " bodies the tape could not measure");

  // The sample code over both genders.
  RowMatrixXf flat(static_cast<Eigen::Index>(samples.size()), 3 * nv);
  for (std::size_t i = 0; i < samples.size(); ++i)
    flat.row(static_cast<Eigen::Index>(i)) = Eigen::Map<const Eigen::RowVectorXd>(samples[i].V.data(), 3 * nv).cast<float>();
  char digest_hex[17];
  {
    std::string ids;
    for (const auto& smp : samples) ids.append(reinterpret_cast<const char*>(&smp.record->subject_id), sizeof(int64_t));
    const std::uint64_t h = xxh64(flat.data(), static_cast<std::size_t>(flat.size()) * sizeof(float), xxh64(ids.data(), ids.size()));
    std::snprintf(digest_hex, sizeof digest_hex, "%016llx", static_cast<unsigned long long>(h));
  }
  const std::string population_digest = digest_hex;
  if (progress && !progress("sample code", 0, 1)) throw CancelledError("model build cancelled");
  model.samples = build_sample_basis(flat, {options.basis_tolerance_mm, 400});
  flat.resize(0, 0);
  for (const auto& s : samples) model.subject_ids.push_back(s.record->subject_id);

  // MDS descriptors of every body.
  spectrum::SpectrumOptions so;
  so.kind = spectrum::Kind::MDS;
  so.k = options.spectrum_k;
  // The tolerance the committed default model was built with (builder revision 2); the
  // library's default of 1e-5 gives the same values to ~1e-12 but not the same bits.
  so.tol = 1e-9;
  RowMatrix descriptors(static_cast<Eigen::Index>(samples.size()), options.spectrum_k);
  std::vector<std::unique_ptr<spectrum::SpectrumBatch>> batches(static_cast<std::size_t>(options.threads));
  std::mutex batch_mutex;
  std::map<std::thread::id, spectrum::SpectrumBatch*> batch_of;
  parallel_for(samples.size(), options.threads, progress, "spectra", [&](std::size_t i) {
    spectrum::SpectrumBatch* batch = nullptr;
    {
      std::lock_guard<std::mutex> lock(batch_mutex);
      auto it = batch_of.find(std::this_thread::get_id());
      if (it == batch_of.end()) {
        auto& slot = batches[batch_of.size()];
        slot = std::make_unique<spectrum::SpectrumBatch>(model.faces, nv, so, false);
        it = batch_of.emplace(std::this_thread::get_id(), slot.get()).first;
      }
      batch = it->second;
    }
    descriptors.row(static_cast<Eigen::Index>(i)) = batch->compute(samples[i].V).descriptor.transpose();
  });

  // Per gender: manifold, RBF map, completion statistics.
  std::size_t offset = 0;
  for (int g = 0; g < 2; ++g) {
    GenderModel& gm = model.genders[g];
    gm.gender = static_cast<Gender>(g);
    const auto n = static_cast<Eigen::Index>(chosen[g].size());
    // Survey column of each size item (-1: age, or no survey value: the tape's is used).
    std::vector<int> survey(model.size_items.size(), -1);
    for (std::size_t k = 0; k < model.size_items.size(); ++k) {
      const auto it = std::find(header.items.begin(), header.items.end(), model.size_items[k]);
      if (it != header.items.end()) survey[k] = static_cast<int>(it - header.items.begin());
    }
    auto survey_value = [&](const population::PopulationRecord& r, std::size_t k) {
      if (model.size_items[k] == "age") return r.age_years;
      const int c = survey[k];
      return c >= 0 && static_cast<std::size_t>(c) < r.targets.size() ? r.targets[static_cast<std::size_t>(c)] : std::nan("");
    };
    // The samples' body sizes are their people's survey values (what a request gives), the
    // tape's value where the survey has none: completion, the local space and the RBF map all
    // work on people's values, so a request is compared with people, not with the tape's
    // reading of their fitted bodies (which differs by the fit's error and, for a few items,
    // by a different definition; docs/population.md). The tape's values enter the ranges.
    RowMatrix sizes(n, n_sizes);
    RowMatrix tape_sizes(n, n_sizes);
    for (Eigen::Index j = 0; j < n; ++j) {
      const Sample& smp = samples[offset + static_cast<std::size_t>(j)];
      gm.samples.push_back(static_cast<int32_t>(offset + static_cast<std::size_t>(j)));
      tape_sizes.row(j) = smp.sizes.transpose();
      for (std::size_t k = 0; k < model.size_items.size(); ++k) {
        const double v = survey_value(*smp.record, k);
        sizes(j, static_cast<Eigen::Index>(k)) = std::isfinite(v) ? v : smp.sizes[static_cast<Eigen::Index>(k)];
      }
    }
    gm.sizes = std::move(sizes);
    // The accepted range of a size item: the sample bodies' tape values and every train
    // person's survey value of this gender.
    gm.size_min = tape_sizes.colwise().minCoeff().cwiseMin(gm.sizes.colwise().minCoeff()).transpose();
    gm.size_max = tape_sizes.colwise().maxCoeff().cwiseMax(gm.sizes.colwise().maxCoeff()).transpose();
    for (const auto& r : population.records) {
      if (r.split != io::Split::Train || r.male != (g == 1)) continue;
      for (std::size_t k = 0; k < model.size_items.size(); ++k) {
        const double v = survey_value(r, k);
        if (!std::isfinite(v)) continue;
        gm.size_min[static_cast<Eigen::Index>(k)] = std::min(gm.size_min[static_cast<Eigen::Index>(k)], v);
        gm.size_max[static_cast<Eigen::Index>(k)] = std::max(gm.size_max[static_cast<Eigen::Index>(k)], v);
      }
    }
    if (progress && !progress(std::string("manifold ") + gender_name(gm.gender), 0, 1))
      throw CancelledError("model build cancelled");
    manifold::ManifoldOptions mo;
    mo.k = options.neighbors;
    mo.m = options.dimension;
    mo.explained_variance = options.explained_variance;
    mo.centering = manifold::Centering::Sample;
    mo.precompute_F = false;
    gm.manifold = manifold::ShapeManifold::learn(descriptors.middleRows(static_cast<Eigen::Index>(offset), n), mo);

    if (progress && !progress(std::string("rbf ") + gender_name(gm.gender), 0, 1))
      throw CancelledError("model build cancelled");
    reparam::RbfProblem problem = reparam::RbfProblem::make(gm.sizes, gm.manifold.parameters(), gm.manifold.neighbors());
    reparam::SweepOptions sw;
    sw.sigma_min = options.sigma_min;
    sw.sigma_max = options.sigma_max;
    sw.per_decade = options.sigma_per_decade;
    const reparam::SweepResult sweep = reparam::sweep_kernels(problem, sw);
    const reparam::SweepRow& best = sweep.rows[static_cast<std::size_t>(sweep.best)];
    gm.map = reparam::PiecewiseRbf::fit(std::move(problem), best.kernel, best.sigma);
    gm.completion = std::make_unique<synth::GaussianCompletion>(gm.sizes);
    if (progress && !progress(std::string("refinement prior ") + gender_name(gm.gender), 0, 1))
      throw CancelledError("model build cancelled");
    gm.refine = compute_refinement_prior(model.samples, gm.samples, *gm.tape, measured, options.threads);

    const std::string p = std::string(gender_name(gm.gender)) + ".";
    model.provenance.emplace_back(p + "samples", std::to_string(n));
    model.provenance.emplace_back(p + "manifold_dimension", std::to_string(gm.manifold.dimension()));
    model.provenance.emplace_back(p + "rbf_kernel", reparam::kernel_name(best.kernel));
    model.provenance.emplace_back(p + "rbf_sigma", io::format_double(best.sigma));
    model.provenance.emplace_back(p + "rbf_mean_loocv", io::format_double(best.mean_loocv));
    offset += static_cast<std::size_t>(n);
  }
  model.provenance.emplace_back("build.options", build_options_text(options));
  model.provenance.emplace_back("build.revision", std::to_string(kBuilderRevision));
  model.provenance.emplace_back("inputs.population_xxh64", population_digest);
  if (!options.shared_dir.empty()) model.provenance.emplace_back("inputs.shared_digest", shared_inputs_digest(options.shared_dir));
  model.provenance.emplace_back("samples.basis_rank", std::to_string(model.samples.rank()));
  model.provenance.emplace_back("samples.basis_max_error_mm", io::format_double(model.samples.max_error_mm));
  model.provenance.emplace_back("population.description", header.description);
  std::sort(model.provenance.begin(), model.provenance.end());
  return model;
}

const char* gender_name(Gender g) { return g == Gender::Male ? "male" : "female"; }

int ShapeModel::size_index(const std::string& id) const {
  for (std::size_t i = 0; i < size_items.size(); ++i)
    if (size_items[i] == id) return static_cast<int>(i);
  return -1;
}

}  // namespace mnk::model
