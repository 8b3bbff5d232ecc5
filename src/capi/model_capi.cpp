// C API of model files (include/manikin/model.h).
#include <algorithm>
#include <cstring>
#include <memory>

#include "capi/guard.h"
#include "capi/model_handles.h"
#include "io/atomic_file.h"
#include "manikin/model.h"
#include "model/model_build.h"
#include "model/model_sections.h"
#include "model/model_store.h"
#include "model/model_writer.h"
#include "population/population_file.h"

using mnk::capi::guard;
using mnk::capi::require;

namespace {

mnk::model::OpenOptions to_open_options(const mnk_model_options* opts) {
  mnk::model::OpenOptions o;
  if (!opts) return o;
  mnk::capi::check_struct_version(opts->version, MNK_MODEL_OPTIONS_VERSION, "mnk_model_options");
  if (opts->verify != MNK_MODEL_VERIFY_ON_OPEN && opts->verify != MNK_MODEL_VERIFY_ON_ACCESS)
    throw mnk::InvalidInputError("mnk_model_options.verify is " + std::to_string(opts->verify) +
                                 ", not an mnk_model_verify_mode");
  if (opts->load < MNK_MODEL_LOAD_AUTO || opts->load > MNK_MODEL_LOAD_READ)
    throw mnk::InvalidInputError("mnk_model_options.load is " + std::to_string(opts->load) + ", not an mnk_model_load_mode");
  o.verify = static_cast<mnk::model::Verify>(opts->verify);
  o.backing = static_cast<mnk::model::Backing>(opts->load);
  return o;
}

// The section whose presence says that a file holds a shape model.
constexpr const char* kShapeSection = "model.size_items";

void copy_string(const std::string& s, char* buffer, std::size_t capacity, std::size_t* needed) {
  mnk::capi::copy_out("mnk_model", s.c_str(), s.size() + 1, buffer, capacity, needed);
}

// The size item at `index`; InvalidInputError past the end.
std::size_t size_item_at(const mnk::model::ShapeModel& m, std::size_t index) {
  if (index >= m.size_items.size())
    throw mnk::InvalidInputError("item index " + std::to_string(index) + " is not below the size item count " +
                                 std::to_string(m.size_items.size()));
  return index;
}

const mnk::measure::ItemDef& item_def(const mnk::model::ShapeModel& m, const std::string& id) {
  for (const auto& def : m.items)
    if (def.id == id) return def;
  throw mnk::InternalError("size item '" + id + "' is not in the model's item table");
}

// The C options over model::BuildOptions (tests/capi/build_options_defaults_test.cpp checks that
// MNK_MODEL_BUILD_OPTIONS_INIT gives BuildOptions' defaults).
mnk::model::BuildOptions to_build_options(const mnk_model_build_options& o) {
  auto as_int = [](uint32_t v, const char* field) {
    if (v > 1000000u)
      throw mnk::InvalidInputError(std::string("mnk_model_build_options.") + field + " is " + std::to_string(v) +
                                   ", far beyond any sensible value");
    return static_cast<int>(v);
  };
  mnk::model::BuildOptions b;
  b.spectrum_k = as_int(o.spectrum_k, "spectrum_k");
  b.neighbors = as_int(o.neighbors, "neighbors");
  b.dimension = as_int(o.dimension, "dimension");
  b.max_samples_per_gender = as_int(o.max_samples_per_gender, "max_samples_per_gender");
  b.threads = as_int(o.threads, "threads");
  return b;
}

}  // namespace

extern "C" {

MNK_CAPI_DEFINE_INIT(mnk_model_options, MNK_MODEL_OPTIONS, opts)

MNK_CAPI_DEFINE_INIT(mnk_model_section_info, MNK_MODEL_SECTION_INFO, info)

int mnk_model_open(mnk_model** out, const char* path, const mnk_model_options* opts) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(path, "path");
    auto h = std::make_unique<mnk_model>(mnk::model::ModelFile::open(path, to_open_options(opts)));
    if (h->file.find(mnk::model::kProvenanceSection) >= 0)
      h->provenance = mnk::model::read_key_values(h->file, mnk::model::kProvenanceSection);
    if (h->file.find(kShapeSection) >= 0) h->shape = mnk::model::load_shape_model(h->file);
    *out = h.release();
  });
}

void mnk_model_free(mnk_model* model) { delete model; }

int mnk_model_format_version(const mnk_model* model, uint32_t* major, uint32_t* minor) {
  return guard(__func__, [&] {
    require(model, "model");
    if (major) *major = model->file.major_version();
    if (minor) *minor = model->file.minor_version();
  });
}

void mnk_model_format_supported(uint32_t* major, uint32_t* minor) {
  if (major) *major = mnk::model::kFormatMajor;
  if (minor) *minor = mnk::model::kFormatMinor;
}

int mnk_model_verify(const mnk_model* model) {
  return guard(__func__, [&] { require(model, "model")->file.verify_all(); });
}

size_t mnk_model_section_count(const mnk_model* model) { return model ? model->file.sections().size() : 0; }

namespace {
const mnk::model::SectionInfo& section_at(const mnk_model* model, size_t index) {
  const auto& s = require(model, "model")->file.sections();
  if (index >= s.size())
    throw mnk::InvalidInputError("section index " + std::to_string(index) + " is not below the section count " +
                                 std::to_string(s.size()));
  return s[index];
}
}  // namespace

int mnk_model_section_name(const mnk_model* model, size_t index, char* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] { copy_string(section_at(model, index).name, buffer, capacity, needed); });
}

int mnk_model_section_describe(const mnk_model* model, size_t index, mnk_model_section_info* info) {
  return guard(__func__, [&] {
    const mnk::model::SectionInfo& s = section_at(model, index);
    require(info, "info");
    mnk::capi::check_struct_version(info->version, MNK_MODEL_SECTION_INFO_VERSION, "mnk_model_section_info");
    info->type = s.dtype;
    info->rank = s.rank;
    info->flags = s.flags;
    for (int k = 0; k < 4; ++k) info->dims[k] = s.dims[k];
    info->offset = s.offset;
    info->size = s.size;
  });
}

const char* mnk_model_type_name(uint32_t type) {
  const char* name = type <= UINT16_MAX ? mnk::model::dtype_static_name(static_cast<std::uint16_t>(type)) : nullptr;
  return name ? name : "unknown";
}

size_t mnk_model_provenance_count(const mnk_model* model) { return model ? model->provenance.size() : 0; }

int mnk_model_provenance_key(const mnk_model* model, size_t index, char* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    const auto& p = require(model, "model")->provenance;
    if (index >= p.size())
      throw mnk::InvalidInputError("provenance index " + std::to_string(index) + " is not below the count " +
                                   std::to_string(p.size()));
    copy_string(p[index].first, buffer, capacity, needed);
  });
}

int mnk_model_provenance_value(const mnk_model* model, const char* key, char* buffer, size_t capacity,
                               size_t* needed) {
  return guard(__func__, [&] {
    const auto& p = require(model, "model")->provenance;
    require(key, "key");
    const auto it = std::lower_bound(p.begin(), p.end(), std::string(key),
                                     [](const auto& kv, const std::string& k) { return kv.first < k; });
    if (it == p.end() || it->first != key)
      throw mnk::NotFoundError(std::string("the model's provenance has no key '") + key + "'");
    copy_string(it->second, buffer, capacity, needed);
  });
}

// ---- The shape model ----

int mnk_model_has_shape(const mnk_model* model) { return model && model->shape ? 1 : 0; }

size_t mnk_model_item_count(const mnk_model* model) {
  return model && model->shape ? model->shape->size_items.size() : 0;
}

int mnk_model_item_id(const mnk_model* model, size_t index, char* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    const auto& m = mnk::capi::shape_of(model);
    copy_string(m.size_items[size_item_at(m, index)], buffer, capacity, needed);
  });
}

MNK_CAPI_DEFINE_INIT(mnk_model_item_info, MNK_MODEL_ITEM_INFO, info)

int mnk_model_item_describe(const mnk_model* model, size_t index, mnk_model_item_info* info) {
  return guard(__func__, [&] {
    const auto& m = mnk::capi::shape_of(model);
    const std::size_t k = size_item_at(m, index);
    require(info, "info");
    mnk::capi::check_struct_version(info->version, MNK_MODEL_ITEM_INFO_VERSION, "mnk_model_item_info");
    const mnk::measure::ItemDef& def = item_def(m, m.size_items[k]);
    info->id = m.size_items[k].c_str();
    info->name = def.name.c_str();
    info->unit = def.unit.c_str();
    info->iso_limit_mm = mnk::measure::iso_limit_mm(def.iso_class);
  });
}

int mnk_model_item_range(const mnk_model* model, int gender, const char* id, double* min, double* max) {
  return guard(__func__, [&] {
    const auto& m = mnk::capi::shape_of(model);
    const mnk::model::GenderModel& gm = m.gender(mnk::capi::to_gender(gender));
    require(id, "id");
    const int k = m.size_index(id);
    if (k < 0) throw mnk::NotFoundError(std::string("the model has no size item '") + id + "'");
    if (min) *min = gm.size_min[k];
    if (max) *max = gm.size_max[k];
  });
}

int mnk_model_sample_count(const mnk_model* model, int gender, size_t* out) {
  return guard(__func__, [&] {
    const auto& m = mnk::capi::shape_of(model);
    const mnk::model::Gender g = mnk::capi::to_gender(gender);
    *require(out, "out") = m.gender(g).samples.size();
  });
}

// ---- Building a shape model ----

MNK_CAPI_DEFINE_INIT(mnk_model_build_options, MNK_MODEL_BUILD_OPTIONS, opts)

int mnk_model_build(const char* population_path, const char* shared_dir, const char* output_path,
                    const mnk_model_build_options* opts) {
  return guard(__func__, [&] {
    require(population_path, "population_path");
    require(shared_dir, "shared_dir");
    require(output_path, "output_path");
    const mnk_model_build_options o = mnk::capi::options_or_defaults(opts, MNK_MODEL_BUILD_OPTIONS_VERSION,
                                                             "mnk_model_build_options", mnk_model_build_options MNK_MODEL_BUILD_OPTIONS_INIT);
    mnk::model::BuildOptions b = to_build_options(o);
    b.shared_dir = shared_dir;  // its fingerprint goes into the provenance
    mnk::model::check_build_options(b);
    mnk::io::check_can_create(output_path);  // before the build's minutes, not after
    mnk::model::BuildProgress progress;
    if (o.progress)
      progress = [&](const std::string& stage, std::size_t done, std::size_t total) {
        return o.progress(stage.c_str(), done, total, o.payload) == 0;
      };
    const auto population = mnk::population::read_population(population_path);
    const mnk::body::Template tmpl = mnk::body::load_template(shared_dir);
    const mnk::model::ShapeModel model = mnk::model::build_shape_model(population, tmpl, b, progress);
    mnk::model::ModelWriter writer;
    mnk::model::store_shape_model(model, writer);
    writer.write(output_path);
  });
}

}  // extern "C"
