// manikin model-info FILE [--lazy] [--read]: format version, sections and provenance of a model
// file, after verifying it.
#include <cinttypes>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_common.h"
#include "manikin/manikin.h"

namespace cli {

namespace {

std::string fetch(int (*get)(const mnk_model*, size_t, char*, size_t, size_t*), const mnk_model* m, size_t i) {
  size_t needed = 0;
  get(m, i, nullptr, 0, &needed);
  std::vector<char> buf(needed ? needed : 1);
  if (get(m, i, buf.data(), buf.size(), nullptr) != MNK_OK) return "?";
  return buf.data();
}

std::string value_of(const mnk_model* m, const std::string& key) {
  size_t needed = 0;
  mnk_model_provenance_value(m, key.c_str(), nullptr, 0, &needed);
  std::vector<char> buf(needed ? needed : 1);
  if (mnk_model_provenance_value(m, key.c_str(), buf.data(), buf.size(), nullptr) != MNK_OK) return "?";
  return buf.data();
}

}  // namespace

int print_model_info(const std::string& path, const mnk_model_options& o) {
  mnk_model* m = nullptr;
  if (mnk_model_open(&m, path.c_str(), &o) != MNK_OK) return report_failure("cannot open " + path);
  uint32_t major = 0, minor = 0;
  mnk_model_format_version(m, &major, &minor);
  const int verified = mnk_model_verify(m);
  std::printf("file        %s\nformat      %u.%u\nchecksums   %s\n", path.c_str(), major, minor,
              verified == MNK_OK ? "ok" : mnk_error_last()->message);
  if (mnk_model_has_shape(m))
    std::printf("holds       a shape model: %zu size items, bodies with 'manikin generate --model %s'\n",
                mnk_model_item_count(m), path.c_str());
  else
    std::printf("holds       no shape model (sections only)\n");
  const size_t n = mnk_model_section_count(m);
  std::printf("sections    %zu\n", n);
  for (size_t i = 0; i < n; ++i) {
    mnk_model_section_info info = MNK_MODEL_SECTION_INFO_INIT;
    mnk_model_section_describe(m, i, &info);
    std::string shape = "[";
    for (uint32_t k = 0; k < info.rank && k < 4; ++k) shape += (k ? ", " : "") + std::to_string(info.dims[k]);
    shape += "]";
    std::printf("  %-40s %-9s %-18s %12" PRIu64 " bytes\n", fetch(mnk_model_section_name, m, i).c_str(),
                mnk_model_type_name(info.type), shape.c_str(), info.size);
  }
  const size_t np = mnk_model_provenance_count(m);
  if (np) std::printf("provenance\n");
  for (size_t i = 0; i < np; ++i) {
    const std::string key = fetch(mnk_model_provenance_key, m, i);
    std::printf("  %s = %s\n", key.c_str(), value_of(m, key).c_str());
  }
  mnk_model_free(m);
  return verified == MNK_OK ? kOk : kFailure;
}

int model_info_command(const Args& args) {
  std::string path;
  mnk_model_options o = MNK_MODEL_OPTIONS_INIT;
  CLI::App app = command_app("model-info", "Verifies a model file and prints its format version, sections and provenance.");
  app.add_option("file", path, "the model file (.mnk)")->required();
  app.add_flag_callback("--lazy", [&] { o.verify = MNK_MODEL_VERIFY_ON_ACCESS; },
                        "open without hashing the sections (structure only), then verify them one by one");
  app.add_flag_callback("--read", [&] { o.load = MNK_MODEL_LOAD_READ; }, "read the file into memory instead of mapping it");
  if (const auto exit = parse_options(app, args)) return *exit;
  return print_model_info(path, o);
}

}  // namespace cli
