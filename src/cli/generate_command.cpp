// manikin generate --gender female|male [--ITEM VALUE ...] [-o BODY] [--json] [--model PATH]
//                  [--completion gaussian|local] [--blend iic|linear] [--extrapolate FRACTION] [--no-refine]
// manikin generate --batch PEOPLE.csv --out-dir DIR [--format stl|ply|obj|off] [...]
// manikin generate --list [--model PATH]
// Every size item of the model is a flag with dashes (--hip-circumference 1010).
#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "cli_common.h"
#include "generate_support.h"
#include "manikin/manikin.h"

namespace cli {

int generate_batch(mnk_model* model, const mnk_synth_request& base, const std::string& csv, const std::string& dir,
                   const std::string& ext);

namespace {

const char* const kUsageText =
    "manikin generate --gender female|male [--ITEM VALUE ...] [-o BODY] [--json] [--model PATH] "
    "[--completion gaussian|local] [--blend iic|linear] [--extrapolate FRACTION] [--no-refine] | "
    "manikin generate --batch PEOPLE.csv --out-dir DIR [--format stl|ply|obj|off] [...] | manikin generate --list";

int list_items(const mnk_model* model) {
  std::printf("%-30s %-6s %21s %21s\n", "item (flag: dashes)", "unit", "female range", "male range");
  for (size_t k = 0; k < mnk_model_item_count(model); ++k) {
    mnk_model_item_info info = MNK_MODEL_ITEM_INFO_INIT;
    mnk_model_item_describe(model, k, &info);
    double lo[2] = {0, 0}, hi[2] = {0, 0};
    for (int g = 0; g < 2; ++g) mnk_model_item_range(model, g, info.id, &lo[g], &hi[g]);
    std::printf("%-30s %-6s %10.1f..%-9.1f %10.1f..%-9.1f\n", info.id, info.unit, lo[0], hi[0], lo[1], hi[1]);
  }
  return kOk;
}

int generate_one(mnk_model* model, const std::string& path, mnk_synth_request req, const std::string& output,
                 bool json) {
  mnk_synth* synth = nullptr;
  mnk_body* body = nullptr;
  mnk_mesh* mesh = nullptr;
  int result = kOk;
  if (mnk_synth_new(&synth, model) != MNK_OK || mnk_synth_generate(&body, synth, &req) != MNK_OK)
    result = report_failure("cannot generate the body");
  else if (!output.empty() && (mnk_body_mesh(&mesh, body) != MNK_OK || mnk_mesh_write(mesh, output.c_str(), nullptr) != MNK_OK))
    result = report_failure("cannot write " + output);
  else if (json)
    print_item_json(body, path, output);
  else
    print_item_table(body, path, output);
  mnk_mesh_free(mesh);
  mnk_body_free(body);
  mnk_synth_free(synth);
  return result;
}

}  // namespace

int generate_command(const Args& args) {
  std::string model_option, output, batch, out_dir, format, gender_text;
  bool json = false, list = false;
  mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
  std::vector<std::pair<std::string, std::string>> item_flags;  // flag (without --), value text
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& v) {
      if (++i == args.size()) return false;
      v = args[i];
      return true;
    };
    std::string v;
    if (a == "--help") {
      std::printf("usage: %s\n\nMakes a body from body sizes with a shape model (default: the built-in model; see\n"
                  "'manikin build'). Every size item of the model is a flag with dashes, e.g. --stature 1640\n"
                  "--hip-circumference 1010 (mm, kg, years); 'manikin generate --list' lists them with their\n"
                  "ranges. Items not given are completed from the population. The body is written in the\n"
                  "format of BODY's extension (mm, Y up), and the requested, target and achieved value of\n"
                  "every item is printed (--json for machines). --batch reads a CSV with a 'gender' column\n"
                  "and item columns (an empty cell leaves the item out) and writes DIR/<row>.<format> per\n"
                  "row plus DIR/summary.csv of the achieved values.\n", kUsageText);
      return kOk;
    } else if (a == "--model") {
      if (!value(model_option)) return usage_error("generate", "--model needs a file", kUsageText);
    } else if (a == "-o" || a == "--output") {
      if (!value(output)) return usage_error("generate", "-o needs a file", kUsageText);
    } else if (a == "--gender") {
      if (!value(gender_text)) return usage_error("generate", "--gender needs female or male", kUsageText);
      if ((req.gender = parse_gender(gender_text)) < 0)
        return usage_error("generate", "--gender must be female or male, not '" + gender_text + "'", kUsageText);
    } else if (a == "--json") {
      json = true;
    } else if (a == "--list") {
      list = true;
    } else if (a == "--no-refine") {
      req.refine_iterations = 0;
    } else if (a == "--completion") {
      if (!value(v)) return usage_error("generate", "--completion needs gaussian or local", kUsageText);
      if (v == "gaussian") req.completion = MNK_COMPLETION_GAUSSIAN;
      else if (v == "local") req.completion = MNK_COMPLETION_LOCAL_AVERAGE;
      else return usage_error("generate", "--completion must be gaussian or local, not '" + v + "'", kUsageText);
    } else if (a == "--blend") {
      if (!value(v)) return usage_error("generate", "--blend needs iic or linear", kUsageText);
      if (v == "iic") req.blend = MNK_BLEND_IIC;
      else if (v == "linear") req.blend = MNK_BLEND_LINEAR;
      else return usage_error("generate", "--blend must be iic or linear, not '" + v + "'", kUsageText);
    } else if (a == "--extrapolate") {
      if (!value(v) || !parse_double(v, req.extrapolation))
        return usage_error("generate", "--extrapolate needs a fraction of the population range", kUsageText);
    } else if (a == "--batch") {
      if (!value(batch)) return usage_error("generate", "--batch needs a CSV file", kUsageText);
    } else if (a == "--out-dir") {
      if (!value(out_dir)) return usage_error("generate", "--out-dir needs a folder", kUsageText);
    } else if (a == "--format") {
      if (!value(format) || (format != "stl" && format != "ply" && format != "obj" && format != "off"))
        return usage_error("generate", "--format must be stl, ply, obj or off", kUsageText);
    } else if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      // A size item; checked against the model's items once it is open.
      if (!value(v)) return usage_error("generate", a + " needs a value", kUsageText);
      item_flags.emplace_back(a.substr(2), v);
    } else {
      return usage_error("generate", "unexpected argument '" + a + "'", kUsageText);
    }
  }
  const bool batch_mode = !batch.empty() || !out_dir.empty();
  if (!list) {
    if (batch_mode) {
      if (batch.empty() || out_dir.empty()) return usage_error("generate", "--batch and --out-dir go together", kUsageText);
      if (!gender_text.empty() || !item_flags.empty() || !output.empty() || json)
        return usage_error("generate", "--batch takes gender and items from the CSV: no --gender, item flags, -o or --json",
                           kUsageText);
    } else {
      if (!format.empty()) return usage_error("generate", "--format applies to --batch; -o BODY's extension sets it", kUsageText);
      if (gender_text.empty()) return usage_error("generate", "needs --gender female or male", kUsageText);
    }
  }

  const std::string path = model_path(model_option);
  mnk_model* model = open_shape_model(path);
  if (!model) return kFailure;
  int result = kOk;
  const std::vector<std::string> ids = size_items(model);
  std::vector<std::string> names;  // keeps the ids of req.items alive
  std::vector<mnk_synth_item> items;
  for (const auto& [flag, text] : item_flags) {
    const std::string id = dashes_to_underscores(flag);
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) {
      result = usage_error("generate", "unknown option or size item '--" + flag +
                                           "' ('manikin generate --list' lists the model's items)", kUsageText);
      break;
    }
    double x = 0;
    if (!parse_double(text, x)) {
      result = usage_error("generate", "--" + flag + " needs a number, not '" + text + "'", kUsageText);
      break;
    }
    names.push_back(id);
    items.push_back({nullptr, x});
  }
  for (std::size_t k = 0; k < items.size(); ++k) items[k].id = names[k].c_str();
  req.items = items.data();
  req.item_count = items.size();

  if (result != kOk) {
  } else if (list) {
    result = list_items(model);
  } else if (batch_mode) {
    result = generate_batch(model, req, batch, out_dir, format.empty() ? "stl" : format);
  } else {
    result = generate_one(model, path, req, output, json);
  }
  mnk_model_free(model);
  return result;
}

}  // namespace cli
