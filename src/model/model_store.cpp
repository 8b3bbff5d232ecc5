#include "model/model_store.h"

#include <map>

#include "core/error.h"
#include "io/text_scan.h"
#include "measure/definition_text.h"
#include "model/model_sections.h"

namespace mnk::model {

namespace {

std::string g_(Gender g, const char* what) { return std::string(gender_name(g)) + "." + what; }

[[noreturn]] void bad(const ModelFile& f, const std::string& section, const std::string& what) {
  throw CorruptError("model file '" + f.name() + "': section '" + section + "' " + what);
}

// The section in place, its shape checked: assigning it to a matrix copies (and, for a
// column-major one, transposes) in one pass, with no row-major temporary.
template <class T>
RowMajorMap<T> load_matrix(const ModelFile& f, const std::string& name, Eigen::Index rows, Eigen::Index cols) {
  const auto m = matrix_view<T>(f, name);
  if ((rows >= 0 && m.rows() != rows) || (cols >= 0 && m.cols() != cols))
    bad(f, name, "is [" + std::to_string(m.rows()) + ", " + std::to_string(m.cols()) + "], expected [" +
                     (rows >= 0 ? std::to_string(rows) : std::string("*")) + ", " +
                     (cols >= 0 ? std::to_string(cols) : std::string("*")) + "]");
  return m;
}

// The same section used in place: the matrix keeps the file's bytes (ModelFile::retain_bytes)
// alive, so it stays valid after the ModelFile is gone. The payloads start at multiples of 64
// bytes of a buffer aligned to at least 64, so the values are aligned for their type.
template <class M>
SharedMatrix<M> shared_matrix(const ModelFile& f, const std::string& name, Eigen::Index rows, Eigen::Index cols) {
  static_assert(M::IsRowMajor, "sections are stored row-major");
  const auto m = load_matrix<typename M::Scalar>(f, name, rows, cols);
  return SharedMatrix<M>::view(m.data(), m.rows(), m.cols(), f.retain_bytes());
}

template <class T>
std::vector<T> load_vector(const ModelFile& f, const std::string& name, std::size_t n) {
  const ArrayView<T> v = array_view<T>(f, name);
  if (v.dims.size() != 1 || (n != static_cast<std::size_t>(-1) && v.size() != n))
    bad(f, name, "has " + std::to_string(v.size()) + " values, expected " + std::to_string(n));
  return std::vector<T>(v.data, v.data + v.size());
}

double number(const std::map<std::string, std::string>& kv, const ModelFile& f, const std::string& section,
              const std::string& key) {
  auto it = kv.find(key);
  double v = 0;
  if (it == kv.end() || !io::parse_double(it->second, v)) bad(f, section, "lacks a numeric '" + key + "'");
  return v;
}

}  // namespace

void store_shape_model(const ShapeModel& m, ModelWriter& w) {
  add_matrix(w, "template.faces", m.faces);
  add_text(w, "template.landmarks", measure::format_landmark_set(m.landmarks));
  add_text(w, "measure.items", measure::format_items(m.items));
  std::string sizes;
  for (const auto& id : m.size_items) sizes += id + "\n";
  add_text(w, "model.size_items", sizes);
  add_array<double>(w, "samples.mean", m.samples.mean.data(), {static_cast<std::uint64_t>(m.samples.mean.size())});
  // Exact as built, so store -> load -> store is byte-identical (a q16 re-quantization of
  // decoded values would not be).
  // float16: the basis was rounded to it at build (sample_basis.h), so this is exact.
  add_float16(w, "samples.basis", m.samples.basis.matrix().data(),
              {static_cast<std::uint64_t>(m.samples.basis.rows()), static_cast<std::uint64_t>(m.samples.basis.cols())});
  add_matrix(w, "samples.coefficients", m.samples.coefficients.matrix());
  add_array<std::int64_t>(w, "samples.subject_ids", m.subject_ids.data(), {m.subject_ids.size()});
  std::map<std::string, std::string> meta{{"female.density_kg_per_litre", io::format_double(m.genders[0].density.kg_per_litre)},
                                          {"male.density_kg_per_litre", io::format_double(m.genders[1].density.kg_per_litre)},
                                          {"samples.max_error_mm", io::format_double(m.samples.max_error_mm)},
                                          {"samples.rms_error_mm", io::format_double(m.samples.rms_error_mm)}};
  for (const GenderModel& gm : m.genders) {
    const Gender g = gm.gender;
    add_array<std::int32_t>(w, g_(g, "samples"), gm.samples.data(), {gm.samples.size()});
    add_matrix(w, g_(g, "sizes"), gm.sizes);
    RowMatrix range(2, gm.size_min.size());
    range.row(0) = gm.size_min.transpose();
    range.row(1) = gm.size_max.transpose();
    add_matrix(w, g_(g, "size_range"), range);
    const manifold::ShapeManifold::State ms = gm.manifold.state();
    add_matrix(w, g_(g, "manifold.parameters"), ms.S);
    add_matrix(w, g_(g, "manifold.neighbors"), ms.neighbors);
    add_matrix(w, g_(g, "manifold.G"), ms.G);
    add_array<double>(w, g_(g, "manifold.condition"), ms.P_condition.data(), {ms.P_condition.size()});
    add_array<double>(w, g_(g, "manifold.eigenvalues"), ms.eigenvalues.data(), {static_cast<std::uint64_t>(ms.eigenvalues.size())});
    add_matrix(w, g_(g, "refine.LJt"), gm.refine.LJt);
    add_matrix(w, g_(g, "refine.JLJt"), gm.refine.JLJt);
    const reparam::PiecewiseRbf::State rs = gm.map.state();
    add_matrix(w, g_(g, "rbf.W"), rs.W);
    add_matrix(w, g_(g, "rbf.Z"), rs.problem.Z);
    Eigen::Matrix<double, 2, Eigen::Dynamic, Eigen::RowMajor> st(2, rs.problem.standardizer.mean.size());
    st.row(0) = rs.problem.standardizer.mean;
    st.row(1) = rs.problem.standardizer.sd;
    add_matrix(w, g_(g, "rbf.standardizer"), st);
    const std::string p = gender_name(g);
    meta[p + ".centering"] = std::to_string(static_cast<int>(ms.centering));
    meta[p + ".rbf.kernel"] = std::to_string(static_cast<int>(rs.kernel));
    meta[p + ".rbf.sigma"] = io::format_double(rs.sigma);
    meta[p + ".rbf.max_condition"] = io::format_double(rs.max_condition);
    meta[p + ".rbf.mean_loocv"] = io::format_double(rs.mean_loocv);
  }
  add_key_values(w, "model.meta", meta);
  std::map<std::string, std::string> prov(m.provenance.begin(), m.provenance.end());
  add_key_values(w, kProvenanceSection, prov);
}

std::shared_ptr<const ShapeModel> load_shape_model(const ModelFile& f) {
  auto m = std::make_shared<ShapeModel>();
  m->faces = load_matrix<std::int32_t>(f, "template.faces", -1, 3);
  m->items = measure::parse_items(read_text(f, "measure.items"), f.name() + ": measure.items");
  m->landmarks = measure::parse_landmark_set(read_text(f, "template.landmarks"), f.name() + ": template.landmarks");
  {
    std::string_view text = read_text(f, "model.size_items");
    io::LineReader lines(text);
    std::string_view line;
    while (lines.next(line))
      if (!line.empty()) m->size_items.emplace_back(line);
  }
  const auto p = static_cast<Eigen::Index>(m->size_items.size());
  const auto kv_list = read_key_values(f, "model.meta");
  const std::map<std::string, std::string> meta(kv_list.begin(), kv_list.end());
  for (int g = 0; g < 2; ++g)
    m->genders[g].density.kg_per_litre =
        number(meta, f, "model.meta", std::string(gender_name(static_cast<Gender>(g))) + ".density_kg_per_litre");

  {
    const ArrayView<double> mean = array_view<double>(f, "samples.mean");
    if (mean.dims.size() != 1) bad(f, "samples.mean", "is not a vector");
    m->samples.mean = Eigen::Map<const Eigen::VectorXd>(mean.data, static_cast<Eigen::Index>(mean.size()));
  }
  const Eigen::Index dim = m->samples.mean.size();
  if (dim % 3 != 0 || dim / 3 <= m->faces.maxCoeff()) bad(f, "samples.mean", "does not match template.faces");
  {
    const auto& s = f.section("samples.basis");
    if (s.rank != 2 || s.dims[1] != static_cast<std::uint64_t>(dim)) bad(f, "samples.basis", "does not match samples.mean");
    if (s.type() == DType::F16) {
      // Decoded on first use (model/lazy_float_matrix.h), from the file's bytes, which the
      // matrix keeps until then; payload() verifies the checksum now, as for every section.
      const auto* halves = reinterpret_cast<const std::uint16_t*>(f.payload("samples.basis").data());
      m->samples.basis = LazyFloatMatrix::from_float16(halves, static_cast<Eigen::Index>(s.dims[0]), dim, f.retain_bytes());
    } else {
      m->samples.basis = LazyFloatMatrix(read_float_matrix(f, "samples.basis"));
    }
  }
  {
    const auto c = load_matrix<float>(f, "samples.coefficients", -1, m->samples.rank());
    m->samples.coefficients = LazyFloatMatrix::copy_of(c.data(), c.rows(), c.cols());
  }
  m->subject_ids = load_vector<std::int64_t>(f, "samples.subject_ids", static_cast<std::size_t>(m->samples.sample_count()));
  m->samples.max_error_mm = number(meta, f, "model.meta", "samples.max_error_mm");
  m->samples.rms_error_mm = number(meta, f, "model.meta", "samples.rms_error_mm");

  for (int gi = 0; gi < 2; ++gi) {
    GenderModel& gm = m->genders[gi];
    const Gender g = static_cast<Gender>(gi);
    gm.gender = g;
    gm.samples = load_vector<std::int32_t>(f, g_(g, "samples"), static_cast<std::size_t>(-1));
    for (auto s : gm.samples)
      if (s < 0 || s >= m->samples.sample_count()) bad(f, g_(g, "samples"), "names a sample that does not exist");
    const auto n = static_cast<Eigen::Index>(gm.samples.size());
    gm.sizes = shared_matrix<RowMatrix>(f, g_(g, "sizes"), n, p);
    gm.refine.LJt = load_matrix<double>(f, g_(g, "refine.LJt"), m->samples.rank(), p - 1);
    gm.refine.JLJt = load_matrix<double>(f, g_(g, "refine.JLJt"), p - 1, p - 1);
    const std::string pre = gender_name(g);
    try {
      manifold::ShapeManifold::State ms;
      // The large matrices stay in the file's bytes (SharedMatrix): copying them touched
      // ~2,000 fresh 4 KiB pages of heap, most of what opening a model cost (issue 20).
      ms.S = shared_matrix<RowMatrix>(f, g_(g, "manifold.parameters"), n, -1);
      ms.neighbors = shared_matrix<IndexMatrix>(f, g_(g, "manifold.neighbors"), n, -1);
      ms.G = shared_matrix<RowMatrix>(f, g_(g, "manifold.G"), ms.neighbors.cols(), -1);
      ms.P_condition = load_vector<double>(f, g_(g, "manifold.condition"), static_cast<std::size_t>(n));
      const auto ev = load_vector<double>(f, g_(g, "manifold.eigenvalues"), static_cast<std::size_t>(ms.S.cols()));
      ms.eigenvalues = Eigen::Map<const Eigen::VectorXd>(ev.data(), static_cast<Eigen::Index>(ev.size()));
      ms.centering = static_cast<manifold::Centering>(static_cast<int>(number(meta, f, "model.meta", pre + ".centering")));
      gm.manifold = manifold::ShapeManifold::from_state(std::move(ms));

      reparam::PiecewiseRbf::State rs;
      rs.problem.Z = shared_matrix<RowMatrix>(f, g_(g, "rbf.Z"), n, p);
      rs.problem.S = gm.manifold.parameters();
      rs.problem.neighbors = gm.manifold.neighbors();
      const auto st = load_matrix<double>(f, g_(g, "rbf.standardizer"), 2, p);
      rs.problem.standardizer.mean = st.row(0);
      rs.problem.standardizer.sd = st.row(1);
      rs.W = shared_matrix<RowMatrix>(f, g_(g, "rbf.W"), gm.manifold.neighbors_per_space(), -1);
      const int kernel = static_cast<int>(number(meta, f, "model.meta", pre + ".rbf.kernel"));
      if (kernel < 0 || kernel >= reparam::kKernelCount) bad(f, "model.meta", "names an unknown RBF kernel");
      rs.kernel = static_cast<reparam::RbfKernel>(kernel);
      rs.sigma = number(meta, f, "model.meta", pre + ".rbf.sigma");
      rs.max_condition = number(meta, f, "model.meta", pre + ".rbf.max_condition");
      rs.mean_loocv = number(meta, f, "model.meta", pre + ".rbf.mean_loocv");
      gm.map = reparam::PiecewiseRbf::from_state(std::move(rs));
    } catch (const InvalidInputError& e) {
      bad(f, pre + ".*", std::string("does not describe a consistent model: ") + e.what());
    }
    const RowMatrix range = load_matrix<double>(f, g_(g, "size_range"), 2, p);
    gm.size_min = range.row(0).transpose();
    gm.size_max = range.row(1).transpose();
    if (!range.allFinite() || (gm.size_min.array() > gm.size_max.array()).any())
      bad(f, g_(g, "size_range"), "is not a range (min <= max, finite)");
    gm.completion = std::make_unique<synth::GaussianCompletion>(gm.sizes);
  }
  const auto prov = read_key_values(f, kProvenanceSection);
  m->provenance.assign(prov.begin(), prov.end());
  // One tape's precomputation serves both genders (their tapes differ only in density).
  m->genders[0].tape = std::make_shared<measure::Tape>(m->faces, m->samples.vertex_count(), m->landmarks, m->items,
                                                       m->genders[0].density);
  for (std::size_t g = 1; g < m->genders.size(); ++g)
    m->genders[g].tape = std::make_shared<measure::Tape>(m->genders[0].tape->with_density(m->genders[g].density));
  return m;
}

}  // namespace mnk::model
