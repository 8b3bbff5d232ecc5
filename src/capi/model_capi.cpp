// C API of model files (include/manikin/model.h).
#include <algorithm>
#include <cstring>
#include <memory>

#include "capi/guard.h"
#include "capi/model_handles.h"
#include "manikin/model.h"
#include "model/model_sections.h"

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

void copy_string(const std::string& s, char* buffer, std::size_t capacity, std::size_t* needed) {
  mnk::capi::copy_out("mnk_model", s.c_str(), s.size() + 1, buffer, capacity, needed);
}

}  // namespace

extern "C" {

int mnk_model_options_init(mnk_model_options* opts, uint32_t version) {
  return guard(__func__, [&] {
    require(opts, "opts");
    mnk::capi::check_struct_version(version, MNK_MODEL_OPTIONS_VERSION, "mnk_model_options");
    *opts = mnk_model_options MNK_MODEL_OPTIONS_INIT;
    opts->version = version;
  });
}

int mnk_model_section_info_init(mnk_model_section_info* info, uint32_t version) {
  return guard(__func__, [&] {
    require(info, "info");
    mnk::capi::check_struct_version(version, MNK_MODEL_SECTION_INFO_VERSION, "mnk_model_section_info");
    *info = mnk_model_section_info MNK_MODEL_SECTION_INFO_INIT;
    info->version = version;
  });
}

int mnk_model_open(mnk_model** out, const char* path, const mnk_model_options* opts) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(path, "path");
    auto h = std::make_unique<mnk_model>(mnk::model::ModelFile::open(path, to_open_options(opts)));
    if (h->file.find(mnk::model::kProvenanceSection) >= 0)
      h->provenance = mnk::model::read_key_values(h->file, mnk::model::kProvenanceSection);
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

}  // extern "C"
