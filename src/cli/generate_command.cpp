// manikin generate --gender female|male [--ITEM VALUE ...] [-o BODY] [--json] [--model PATH]
//                  [--completion gaussian|local] [--blend iic|linear] [--extrapolate FRACTION] [--no-refine]
//                  [--posture NAME [--joint BONE=RX,RY,RZ ...] [--thigh-angle DEG] [--knee-angle DEG]
//                  [--trunk-angle DEG] [--h-point X,Y,Z]] [--shared DIR]
// manikin generate --batch PEOPLE.csv --out-dir DIR [--format stl|ply|obj|off|glb|gltf] [...]
// manikin generate --list [--model PATH]
// Every size item of the model is a flag with dashes (--hip-circumference 1010).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "body_output.h"
#include "cli_common.h"
#include "generate_support.h"
#include "manikin/manikin.h"
#include "pose_options.h"
#include "shared_dir.h"

namespace cli {

int generate_batch(mnk_model* model, const mnk_synth_request& base, const std::string& csv, const std::string& dir,
                   const std::string& ext, unsigned threads, bool timing, BodyWriter& writer);

namespace {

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

// The posture and, for seated postures or a placed body, the seat report (pose_options.h).
nlohmann::ordered_json pose_summary(const mnk_posed_body* posed, const std::string& posture, bool placed,
                                    BodyWriter& writer) {
  nlohmann::ordered_json pose = {{"posture", posture}};
  if (!std::isnan(mnk_posed_body_seat_height(posed)) || placed) {
    mnk_seat_report seat = MNK_SEAT_REPORT_INIT;
    const mnk_template* tmpl = writer.tmpl();
    if (!tmpl || mnk_posed_body_seat_report(posed, tmpl, &seat) != MNK_OK) return nullptr;
    pose["seat"] = seat_json(seat);
  }
  return pose;
}

int generate_one(mnk_model* model, const std::string& path, mnk_synth_request req, const std::string& output,
                 bool json, const PoseRequest& pose, BodyWriter& writer) {
  mnk_synth* synth = nullptr;
  mnk_body* body = nullptr;
  mnk_mesh* mesh = nullptr;
  mnk_posed_body* posed = nullptr;
  nlohmann::ordered_json summary;
  int result = kOk;
  const bool posing = !pose.posture.empty();
  if (!output.empty() && !writer.prepare(output)) {
    result = kFailure;
  } else if (mnk_synth_new(&synth, model) != MNK_OK || mnk_synth_generate(&body, synth, &req) != MNK_OK ||
             mnk_body_mesh(&mesh, body) != MNK_OK) {
    result = report_failure("cannot generate the body");
  } else if (posing && (!writer.poser() || !(posed = pose_body(writer.poser(), mesh, pose, "rest")))) {
    result = kFailure;
  } else if (posing && (summary = pose_summary(posed, pose.posture, !pose.h_point_text.empty(), writer)).is_null()) {
    result = report_failure("cannot report the seat");
  } else if (!output.empty() && writer.write(output, mesh, {body, posed, "", ""}) != MNK_OK) {
    result = report_failure("cannot write " + output);
  } else if (json) {
    print_item_json(body, path, output, summary);
  } else {
    print_item_table(body, path, output, summary);
  }
  mnk_posed_body_free(posed);
  mnk_mesh_free(mesh);
  mnk_body_free(body);
  mnk_synth_free(synth);
  return result;
}

}  // namespace

int generate_command(const Args& args) {
  std::string model_option, output, batch, out_dir, format, shared;
  unsigned threads = 0;  // --threads: 0 = all cores
  PoseRequest pose;
  bool json = false, list = false, timing = false;
  mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
  CLI::App app = command_app(
      "generate",
      "Makes a body from body sizes with a shape model (default: the built-in model; see\n"
      "'manikin build'). Every size item of the model is a flag with dashes, e.g. --stature 1640\n"
      "--hip-circumference 1010 (mm, kg, years); 'manikin generate --list' lists them with their\n"
      "ranges. Items not given are completed from the population. The body is written in the\n"
      "format of BODY's extension (mm, Y up), and the requested, target and achieved value of\n"
      "every item is printed (--json for machines). --batch reads a CSV with a 'gender' column\n"
      "and item columns (an empty cell leaves the item out) and writes DIR/<row>.<format> per\n"
      "row plus DIR/summary.csv of the achieved values and of each refused row's reason, on\n"
      "--threads threads (default all cores).\n"
      "BODY.glb / BODY.gltf hold the skeleton, skin, landmarks and items too. --posture poses the\n"
      "body (seated: the H-point, eye point and seat angles are printed; --h-point places it).");
  app.add_option("--model", model_option, "the model file (default: $MANIKIN_MODEL, then the built-in model)");
  auto* gender = add_choice<int>(app, "--gender", req.gender, {{"female", MNK_GENDER_FEMALE}, {"male", MNK_GENDER_MALE}},
                                 "the body's gender");
  auto* output_opt =
      app.add_option("-o,--output", output, "the body's file (.stl .ply .obj .off .glb .gltf)")->type_name("BODY");
  auto* json_opt = app.add_flag("--json", json, "print the item table as JSON");
  auto* list_opt = app.add_flag("--list", list, "list the model's size items with each gender's range");
  app.add_flag_callback("--no-refine", [&] { req.refine_iterations = 0; }, "skip the final refinement");
  add_choice<int>(app, "--completion", req.completion,
                  {{"gaussian", MNK_COMPLETION_GAUSSIAN}, {"local", MNK_COMPLETION_LOCAL_AVERAGE}},
                  "how missing items are completed (default gaussian)");
  add_choice<int>(app, "--blend", req.blend, {{"iic", MNK_BLEND_IIC}, {"linear", MNK_BLEND_LINEAR}},
                  "how the samples are blended (default iic)");
  add_number(app, "--extrapolate", req.extrapolation, "allow values beyond the population range by this share of it")
      ->type_name("FRACTION");
  auto* batch_opt = app.add_option("--batch", batch, "one body per row of this CSV file")->type_name("PEOPLE.csv");
  auto* dir_opt = app.add_option("--out-dir", out_dir, "the folder of the batch bodies and summary.csv")->type_name("DIR");
  auto* format_opt = app.add_option("--format", format, "the batch bodies' format (default stl)")
                         ->check(CLI::IsMember({"stl", "ply", "obj", "off", "glb", "gltf"}));
  auto* threads_opt = app.add_option("--threads", threads, "threads for the batch bodies (default 0: all cores)");
  auto* timing_opt =
      app.add_flag("--timing", timing, "print where each batch thread's time went (CPU, waiting for a core, blocked)");
  add_pose_options(app, pose);
  add_shared_dir_option(app, shared);
  batch_opt->needs(dir_opt)->excludes(gender)->excludes(output_opt)->excludes(json_opt);
  dir_opt->needs(batch_opt);
  format_opt->needs(batch_opt);
  threads_opt->needs(batch_opt);
  timing_opt->needs(batch_opt);
  list_opt->excludes(batch_opt);
  app.footer("Size items: --ITEM VALUE for every item of 'manikin generate --list' (e.g. --stature 1640).");
  // The size items are options too, but the model that names them is known only after parsing:
  // the first pass keeps unknown arguments, the second adds the model's items and parses again.
  app.allow_extras();
  if (const auto exit = parse_options(app, args)) return *exit;
  const bool with_items = !app.remaining().empty();
  if (!list && batch.empty() && gender->count() == 0) return usage_error("generate", "needs --gender female or male");
  if (const auto exit = resolve(pose, "generate")) return *exit;
  if (pose.posture.empty() && pose.adjusted())
    return usage_error("generate", "--joint, the seat angles and --h-point need --posture");
  if (!batch.empty() && !pose.posture.empty()) return usage_error("generate", "--posture makes one body, not a --batch");
  if (!batch.empty() && with_items)
    return usage_error("generate", "--batch takes the items from the CSV, not '" + app.remaining().front() + "'");

  const std::string path = model_path(model_option);
  mnk_model* model = open_shape_model(path);
  if (!model) return kFailure;
  const std::vector<std::string> ids = size_items(model);
  std::vector<mnk_synth_item> items(ids.size());  // ids point into `ids`
  std::vector<const CLI::Option*> given(ids.size());
  int result = kOk;
  if (with_items) {
    for (std::size_t k = 0; k < ids.size(); ++k) {
      std::string flag = "--" + ids[k];
      std::replace(flag.begin(), flag.end(), '_', '-');
      items[k].id = ids[k].c_str();
      given[k] = add_number(app, flag, items[k].value, "size item");
    }
    if (const auto exit = parse_options(app, args)) {
      result = *exit;
    } else if (!app.remaining().empty()) {
      result = usage_error("generate", "unknown option or size item '" + app.remaining().front() +
                                           "' ('manikin generate --list' lists the model's items)");
    }
  }
  std::size_t n = 0;  // keep the given items, in the model's order
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (given[k] && given[k]->count()) items[n++] = items[k];
  items.resize(n);
  req.items = items.data();
  req.item_count = items.size();

  if (result != kOk) {
  } else if (list) {
    result = list_items(model);
  } else if (!batch.empty()) {
    BodyWriter writer(shared_dir(shared));
    result = generate_batch(model, req, batch, out_dir, format.empty() ? "stl" : format, threads, timing, writer);
  } else {
    BodyWriter writer(shared_dir(shared));
    result = generate_one(model, path, req, output, json, pose, writer);
  }
  mnk_model_free(model);
  return result;
}

}  // namespace cli
