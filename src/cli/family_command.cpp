// manikin family percentile --gender female|male|both --items stature[,weight...] --percentiles 5,50,95
//                 --out-dir DIR
// manikin family boundary --gender female|male --items stature,weight[,...] --accommodation 90
//                 [--diagonals] --out-dir DIR
// Both: [--format obj|stl|ply|off|glb|gltf] [--posture NAME [seat angles, --h-point]] [--view front|side]
// Percentile manikins (the listed items at the p-th percentile, the rest completed by their
// conditional means) or a boundary family (the points of the population's accommodation
// ellipsoid in the key items, the rest completed). Writes one body per manikin, DIR/summary.csv
// (per item: target, achieved, |error| against the ISO 20685 limit; seated: the H-point, eye
// point and seat angles) and DIR/contact-sheet.png.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "body_batch.h"
#include "cli_common.h"
#include "generate_support.h"
#include "shared_dir.h"
#include "manikin/manikin.h"
#include "report_file.h"

namespace cli {

namespace {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, ',');)
    if (!part.empty()) out.push_back(dashes_to_underscores(part));
  return out;
}

std::string boundary_point_name(std::size_t index, std::size_t k) {
  if (index < 2 * k) return "axis" + std::to_string(index / 2 + 1) + (index % 2 ? "-" : "+");
  const std::size_t mask = index - 2 * k;
  std::string name = "diag";
  for (std::size_t i = 0; i < k; ++i) name += (mask & (std::size_t{1} << (k - 1 - i))) ? '-' : '+';
  return name;
}

}  // namespace

int family_command(const Args& args) {
  std::string kind, gender_text, items_text, percentiles_text = "5,50,95";
  double accommodation = 90;
  std::string shared;
  PoseRequest pose;
  int view = MNK_VIEW_FRONT;
  bool diagonals = false;
  BatchOptions batch;
  CLI::App app = command_app("family", "Percentile manikins or a boundary family (multivariate accommodation) of the model's population, "
               "with a summary CSV and a contact-sheet PNG.");
  app.add_option("kind", kind, "percentile or boundary")->required()->check(CLI::IsMember({"percentile", "boundary"}));
  app.add_option("--gender", gender_text, "female, male (or both, for percentile manikins)")->required();
  app.add_option("--items", items_text, "comma-separated item ids: the percentile items or the boundary key items")->required();
  app.add_option("--percentiles", percentiles_text, "comma-separated percentiles in (0, 100) (default 5,50,95)");
  app.add_option("--accommodation", accommodation,
                 "boundary: percent of the population inside (default 90); the radius is calibrated on the model's people, "
                 "so at most n / (n + 1) of them (99.93% for 1500 people)");
  app.add_flag("--diagonals", diagonals, "boundary: also the 2^k diagonal points");
  add_batch_options(app, batch, "where the bodies, summary.csv and contact-sheet.png go");
  add_pose_options(app, pose);
  add_choice<int>(app, "--view", view, {{"front", MNK_VIEW_FRONT}, {"side", MNK_VIEW_SIDE}},
                  "the contact sheet's view (default front)");
  add_shared_dir_option(app, shared);
  if (const auto exit = parse_options(app, args)) return *exit;
  if (const auto exit = resolve(pose, "family")) return *exit;
  if (pose.posture.empty() && pose.adjusted())
    return usage_error("family", "--joint, the seat angles and --h-point need --posture");
  BodyWriter writer(shared_dir(shared));
  if (!writer.prepare("." + batch.format) || (!pose.posture.empty() && (!writer.poser() || !writer.tmpl()))) return kFailure;
  std::vector<int> genders;
  if (gender_text == "both" && kind == "percentile") genders = {MNK_GENDER_FEMALE, MNK_GENDER_MALE};
  else if (parse_gender(gender_text) >= 0) genders = {parse_gender(gender_text)};
  else return usage_error("family", "--gender must be female or male (or both for percentile)");
  const std::vector<std::string> items = split_list(items_text);
  if (items.empty()) return usage_error("family", "--items names no item");

  mnk_model* model = open_shape_model(model_path(batch.model));
  if (!model) return kFailure;
  const std::vector<std::string> ids = size_items(model);
  std::vector<BodyJob> jobs;
  std::vector<std::string> names;
  const auto dir = std::filesystem::path(batch.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  auto fail = [&](const std::string& what) {
    const int rc = report_failure(what);
    mnk_model_free(model);
    return rc;
  };
  if (kind == "percentile") {
    for (int g : genders)
      for (const std::string& pt : split_list(percentiles_text)) {
        double pc = 0;
        if (!parse_double(pt, pc)) {
          mnk_model_free(model);
          return usage_error("family", "percentile '" + pt + "' is not a number");
        }
        BodyJob job;
        job.gender = g;
        for (const std::string& id : items) {
          double v = 0;
          if (mnk_percentile_value(model, g, id.c_str(), pc, &v) != MNK_OK) return fail("percentile " + pt + " of " + id);
          job.ids.push_back(id);
          job.values.push_back(v);
        }
        names.push_back(std::string(gender_string(g)) + "-p" + pt);
        jobs.push_back(job);
      }
  } else {
    std::vector<const char*> key;
    for (const auto& id : items) key.push_back(id.c_str());
    mnk_boundary_options bo = MNK_BOUNDARY_OPTIONS_INIT;
    bo.gender = genders[0];
    bo.items = key.data();
    bo.item_count = key.size();
    bo.accommodation = accommodation / 100.0;
    bo.diagonals = diagonals ? 1 : 0;
    size_t needed = 0;
    double radius = 0;
    if (mnk_boundary_family(model, &bo, nullptr, 0, &needed, &radius) != MNK_OK && needed == 0)
      return fail("boundary family");
    std::vector<double> points(needed);
    if (mnk_boundary_family(model, &bo, points.data(), points.size(), nullptr, &radius) != MNK_OK)
      return fail("boundary family");
    const std::size_t k = items.size();
    for (std::size_t i = 0; i < needed / k; ++i) {
      BodyJob job;
      job.gender = genders[0];
      job.ids = items;
      job.values.assign(points.begin() + static_cast<std::ptrdiff_t>(i * k), points.begin() + static_cast<std::ptrdiff_t>((i + 1) * k));
      names.push_back(std::string(gender_string(genders[0])) + "-" + boundary_point_name(i, k));
      jobs.push_back(job);
    }
    std::printf("boundary family: %zu points on the %.0f%% ellipsoid (Mahalanobis radius %.4f, calibrated on the "
                "model's people) of %zu key items\n",
                jobs.size(), accommodation, radius, k);
  }
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    jobs[j].file = (dir / (names[j] + "." + batch.format)).string();
    jobs[j].extrapolation = batch.extrapolation;
  }
  const std::vector<BodyOutcome> bodies =
      make_bodies(model, jobs, batch.threads, true, kind.c_str(), writer, &pose, pose.posture.empty() ? nullptr : writer.poser());

  // Summary: one row per manikin; per item its target, achieved value and error, and whether
  // the error is within the item's ISO 20685 limit.
  std::vector<double> iso(ids.size(), 0);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    mnk_model_item_info info = MNK_MODEL_ITEM_INFO_INIT;
    if (mnk_model_item_describe(model, k, &info) == MNK_OK) iso[k] = info.iso_limit_mm;
  }
  std::ostringstream summary;
  summary << "manikin,gender,file";
  for (std::size_t k = 1; k < ids.size(); ++k)
    summary << "," << ids[k] << "_target," << ids[k] << "_achieved," << ids[k] << "_within_iso";
  bool seated = false;
  for (const BodyOutcome& b : bodies) seated = seated || b.seated;
  if (seated)
    summary << ",h_point_x,h_point_y,h_point_z,eye_point_x,eye_point_y,eye_point_z,seat_height,thigh_angle_l,"
               "thigh_angle_r,knee_angle_l,knee_angle_r,trunk_angle";
  summary << ",error\n";
  std::size_t failed = 0, outside = 0, checked = 0;
  std::vector<mnk_mesh*> meshes;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const BodyOutcome& b = bodies[j];
    summary << names[j] << "," << gender_string(jobs[j].gender) << "," << (b.error.empty() ? jobs[j].file : "");
    for (std::size_t k = 1; k < ids.size(); ++k) {
      if (!b.error.empty()) {
        summary << ",,,";
        continue;
      }
      const double err = std::abs(b.achieved[k] - b.target[k]);
      const bool has = iso[k] > 0 && !std::isnan(err);
      summary << "," << csv_number(b.target[k]) << "," << csv_number(b.achieved[k]) << ","
              << (has ? (err <= iso[k] ? "yes" : "no") : "");
      checked += has;
      outside += has && err > iso[k];
    }
    if (seated) {
      const mnk_seat_report& r = b.seat;
      for (double v : {r.h_point[0], r.h_point[1], r.h_point[2], r.eye_point[0], r.eye_point[1], r.eye_point[2],
                       r.seat_height, r.thigh_angle[0], r.thigh_angle[1], r.knee_angle[0], r.knee_angle[1],
                       r.trunk_angle})
        summary << "," << (b.seated ? csv_number(v) : "");
    }
    summary << (b.error.empty() ? "," : ",\"" + b.error + "\"") << "\n";
    failed += !b.error.empty();
    meshes.push_back(b.mesh);
  }
  const bool summary_ok = write_report((dir / "summary.csv").string(), summary.str());
  const std::string sheet = (dir / "contact-sheet.png").string();
  const bool sheet_ok = write_contact_sheet(meshes, sheet, 150, view);
  for (mnk_mesh* m : meshes) mnk_mesh_free(m);
  mnk_model_free(model);
  std::printf("%zu of %zu manikins written to %s; %zu of %zu item values within their ISO limit of the target; "
              "summary.csv, contact-sheet.png\n",
              jobs.size() - failed, jobs.size(), batch.out_dir.c_str(), checked - outside, checked);
  return failed || !summary_ok || !sheet_ok ? kFailure : kOk;
}

}  // namespace cli
