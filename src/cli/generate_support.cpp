#include "generate_support.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_common.h"

namespace cli {

namespace {

// A number for the table: "-" for NaN.
std::string cell(double v, bool sign = false) {
  if (std::isnan(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, sign ? "%+.1f" : "%.1f", v);
  return buf;
}

}  // namespace

std::string model_path(const std::string& option) {
  if (!option.empty()) return option;
  if (const char* env = std::getenv("MANIKIN_MODEL"); env && *env) return env;
  return MANIKIN_DEFAULT_MODEL;
}

mnk_model* open_shape_model(const std::string& path) {
  if (!std::ifstream(path)) {
    std::fprintf(stderr,
                 "manikin: no model file at %s\n"
                 "  build one:  manikin population --shared DIR --split train -o population.mnkp\n"
                 "              manikin build --population population.mnkp -o %s\n"
                 "  (in the source tree, scripts/build-default-model.sh makes the built-in model)\n"
                 "  or choose one with --model PATH or the MANIKIN_MODEL environment variable\n",
                 path.c_str(), path.c_str());
    return nullptr;
  }
  mnk_model* model = nullptr;
  if (mnk_model_open(&model, path.c_str(), nullptr) != MNK_OK) {
    report_failure("cannot open the model " + path);
    return nullptr;
  }
  if (!mnk_model_has_shape(model)) {
    std::fprintf(stderr, "manikin: %s holds no shape model; build one with 'manikin build'\n", path.c_str());
    mnk_model_free(model);
    return nullptr;
  }
  return model;
}

std::vector<std::string> size_items(const mnk_model* model) {
  std::vector<std::string> ids;
  for (size_t k = 0; k < mnk_model_item_count(model); ++k) {
    size_t needed = 0;
    mnk_model_item_id(model, k, nullptr, 0, &needed);
    std::string id(needed, '\0');
    mnk_model_item_id(model, k, id.data(), id.size(), nullptr);
    id.pop_back();  // the NUL
    ids.push_back(id);
  }
  return ids;
}

std::string dashes_to_underscores(std::string s) {
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
}

int parse_gender(const std::string& s) {
  std::string lower;
  for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "female") return MNK_GENDER_FEMALE;
  if (lower == "male") return MNK_GENDER_MALE;
  return -1;
}

const char* gender_string(int gender) { return gender == MNK_GENDER_MALE ? "male" : "female"; }

void print_item_table(const mnk_body* body, const std::string& model, const std::string& output,
                      const nlohmann::ordered_json& pose) {
  std::printf("%s body from %s%s%s\n", gender_string(mnk_body_gender(body)), model.c_str(),
              output.empty() ? "" : " -> ", output.c_str());
  std::printf("%-30s %10s %10s %10s %10s  %s\n", "item", "requested", "target", "achieved", "deviation", "unit");
  for (size_t k = 0; k < mnk_body_item_count(body); ++k) {
    mnk_body_item_info i = MNK_BODY_ITEM_INFO_INIT;
    mnk_body_item(body, k, &i);
    if (std::string(i.id) == "gender") continue;  // in the heading
    const double requested = i.requested ? i.requested_value : NAN;
    std::printf("%-30s %10s %10s %10s %10s  %s", i.id, cell(requested).c_str(), cell(i.target).c_str(),
                cell(i.achieved).c_str(), cell(i.achieved - i.target, true).c_str(), i.unit);
    if (i.status != MNK_ITEM_OK && i.status != MNK_ITEM_NOT_MEASURED)
      std::printf("  (%s%s%s)", mnk_item_status_string(i.status), i.message[0] ? ": " : "", i.message);
    std::printf("\n");
  }
  if (pose.is_null()) return;
  std::printf("posture %s\n", pose["posture"].get<std::string>().c_str());
  if (!pose.contains("seat")) return;
  const auto& seat = pose["seat"];
  const auto xyz = [](const nlohmann::ordered_json& p) {
    char b[96];
    std::snprintf(b, sizeof b, "%.1f, %.1f, %.1f", p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    return std::string(b);
  };
  const auto deg = [](const nlohmann::ordered_json& v) { return v.is_number() ? v.get<double>() : NAN; };
  std::printf("H-point (hip-joint centre)  %s mm\n", xyz(seat["h_point"]).c_str());
  std::printf("eye point                   %s mm\n", xyz(seat["eye_point"]).c_str());
  std::printf("seat height                 %.1f mm\n", deg(seat["seat_height"]));
  std::printf("thigh angle                 %.2f (left) %.2f (right) deg\n", deg(seat["thigh_angle"]["left"]),
              deg(seat["thigh_angle"]["right"]));
  std::printf("knee angle                  %.2f (left) %.2f (right) deg\n", deg(seat["knee_angle"]["left"]),
              deg(seat["knee_angle"]["right"]));
  std::printf("trunk angle                 %.2f deg\n", deg(seat["trunk_angle"]));
}

void print_item_json(const mnk_body* body, const std::string& model, const std::string& output,
                     const nlohmann::ordered_json& pose) {
  nlohmann::ordered_json items = nlohmann::ordered_json::array();
  for (size_t k = 0; k < mnk_body_item_count(body); ++k) {
    mnk_body_item_info i = MNK_BODY_ITEM_INFO_INIT;
    mnk_body_item(body, k, &i);
    items.push_back({{"id", i.id},
                     {"unit", i.unit},
                     {"requested", i.requested != 0},
                     {"requested_value", json_number(i.requested ? i.requested_value : NAN)},
                     {"target", json_number(i.target)},
                     {"achieved", json_number(i.achieved)},
                     {"deviation", json_number(i.achieved - i.target)},
                     {"status", mnk_item_status_string(i.status)},
                     {"message", i.message}});
  }
  const nlohmann::ordered_json doc = {{"model", model},
                                      {"gender", gender_string(mnk_body_gender(body))},
                                      {"output", output.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(output)},
                                      {"items", std::move(items)}};
  nlohmann::ordered_json out = doc;
  if (!pose.is_null()) out["pose"] = pose;
  print_json(out);
}

}  // namespace cli
