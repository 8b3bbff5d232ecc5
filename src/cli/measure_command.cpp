// manikin measure BODY [--json] [--items a,b,...] [--table protocol|thesis] [--density KG_PER_L] [--shared DIR]
// manikin measure --list [--table ...] [--shared DIR]: the items (id, unit, ANSUR II column, ISO class, posture,
// how). The protocol table (default) holds the 93 ANSUR II columns and the tape-only items; thesis the 29
// items of the model.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli_common.h"
#include "manikin/manikin.h"
#include "shared_dir.h"

namespace cli {

namespace {

mnk_item_protocol protocol_of(const mnk_tape* tape, size_t k) {
  mnk_item_protocol p = MNK_ITEM_PROTOCOL_INIT;
  mnk_tape_item_protocol(tape, k, &p);
  return p;
}

int list_items(const std::string& shared, const mnk_tape_options& to) {
  mnk_template* t = nullptr;
  mnk_tape* tape = nullptr;
  if (mnk_template_load(&t, shared_dir(shared).c_str()) != MNK_OK || mnk_tape_new(&tape, t, &to) != MNK_OK) {
    mnk_template_free(t);
    return report_failure("cannot make the tape");
  }
  std::printf("%-32s %-5s %-32s %-15s %5s %-24s %-14s %s\n", "id", "unit", "ANSUR II", "ISO class", "limit", "posture",
              "instrument", "how");
  for (size_t k = 0; k < mnk_tape_item_count(tape); ++k) {
    mnk_item_info info;
    mnk_tape_item_info(tape, k, &info);
    const mnk_item_protocol p = protocol_of(tape, k);
    std::printf("%-32s %-5s %-32s %-15s %5.0f %-24s %-14s %s\n", info.id, info.unit, info.ansur_column,
                info.iso_class, info.iso_limit_mm, p.posture, p.instrument, info.how);
  }
  mnk_tape_free(tape);
  mnk_template_free(t);
  return kOk;
}

}  // namespace

int measure_command(const Args& args) {
  const std::string usage =
      "manikin measure BODY [--json] [--items ID,ID,...] [--table protocol|thesis] [--density KG_PER_L] "
      "[--shared DIR] | manikin measure --list [--table protocol|thesis]";
  std::string in, shared, item_list;
  bool json = false, list = false;
  mnk_tape_options to = MNK_TAPE_OPTIONS_INIT;
  to.table = MNK_TAPE_TABLE_PROTOCOL;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help") {
      std::printf(
          "usage: %s\nMeasures a body with the template's topology (mm, Y up, e.g. written by 'manikin\n"
          "template'): every ANSUR II item in its protocol posture and the tape-only items (--table\n"
          "protocol, the default; thesis ids are aliases), or the model's 29 items (--table thesis).\n"
          "Each item has a status; failed items have no value and say why.\n",
          usage.c_str());
      return kOk;
    } else if (a == "--list") {
      list = true;
    } else if (a == "--json") {
      json = true;
    } else if ((a == "--items" || a == "--density" || a == "--shared" || a == "--table") && i + 1 == args.size()) {
      return usage_error("measure", a + " needs a value", usage);
    } else if (a == "--items") {
      item_list = args[++i];
    } else if (a == "--table") {
      const std::string v = args[++i];
      if (v == "protocol")
        to.table = MNK_TAPE_TABLE_PROTOCOL;
      else if (v == "thesis")
        to.table = MNK_TAPE_TABLE_THESIS;
      else
        return usage_error("measure", "--table is protocol or thesis, not '" + v + "'", usage);
    } else if (a == "--density") {
      to.density_kg_per_l = std::atof(args[++i].c_str());
    } else if (a == "--shared") {
      shared = args[++i];
    } else if (a.rfind("-", 0) != 0 && in.empty()) {
      in = a;
    } else {
      return usage_error("measure", "unexpected argument '" + a + "'", usage);
    }
  }
  if (list) return list_items(shared, to);
  if (in.empty()) return usage_error("measure", "no mesh file given", usage);

  mnk_mesh* mesh = nullptr;
  mnk_template* t = nullptr;
  mnk_tape* tape = nullptr;
  int result = kOk;
  if (mnk_mesh_read(&mesh, in.c_str(), nullptr) != MNK_OK) return report_failure("cannot read " + in);
  if (mnk_template_load(&t, shared_dir(shared).c_str()) != MNK_OK || mnk_tape_new(&tape, t, &to) != MNK_OK) {
    result = report_failure("cannot make the tape");
  } else {
    std::vector<size_t> items;
    for (std::size_t b = 0; b < item_list.size();) {
      std::size_t e = item_list.find(',', b);
      if (e == std::string::npos) e = item_list.size();
      size_t idx = 0;
      if (mnk_tape_find_item(tape, item_list.substr(b, e - b).c_str(), &idx) != MNK_OK) {
        result = report_failure("--items");
        break;
      }
      items.push_back(idx);
      b = e + 1;
    }
    if (items.empty() && result == kOk)
      for (size_t k = 0; k < mnk_tape_item_count(tape); ++k) items.push_back(k);
    std::vector<mnk_item_value> values(items.size());
    if (result == kOk && mnk_tape_measure(tape, mesh, items.data(), items.size(), values.data()) != MNK_OK)
      result = report_failure("cannot measure " + in);
    if (result == kOk) {
      if (json)
        std::printf("{\n  \"file\": %s,\n  \"items\": [\n", json_string(in.c_str()).c_str());
      else
        std::printf("%-32s %10s %-5s  %-32s %-15s %-24s %s\n", "item", "value", "unit", "ANSUR II", "ISO class",
                    "posture", "status");
      for (size_t k = 0; k < items.size(); ++k) {
        mnk_item_info info;
        mnk_tape_item_info(tape, items[k], &info);
        const mnk_item_value& v = values[k];
        if (json) {
          const mnk_item_protocol p = protocol_of(tape, items[k]);
          std::printf("    {\"id\": %s, \"name\": %s, \"unit\": %s, \"ansur\": %s, \"iso_class\": %s, "
                      "\"iso_limit\": %g, \"posture\": %s, \"instrument\": %s, \"aliases\": %s, \"grade\": %s, "
                      "\"how\": %s, \"value\": ",
                      json_string(info.id).c_str(), json_string(info.name).c_str(), json_string(info.unit).c_str(),
                      json_string(info.ansur_column).c_str(), json_string(info.iso_class).c_str(), info.iso_limit_mm,
                      json_string(p.posture).c_str(), json_string(p.instrument).c_str(),
                      json_string(p.aliases).c_str(), json_string(p.grade).c_str(), json_string(info.how).c_str());
          if (v.status == MNK_ITEM_OK)
            std::printf("%.3f", v.value);
          else
            std::printf("null");
          std::printf(", \"status\": %s, \"message\": %s}%s\n", json_string(mnk_item_status_string(v.status)).c_str(),
                      json_string(v.message).c_str(), k + 1 < items.size() ? "," : "");
        } else {
          char value[32] = "-";
          if (v.status == MNK_ITEM_OK) std::snprintf(value, sizeof value, "%.1f", v.value);
          std::printf("%-32s %10s %-5s  %-32s %-15s %-24s %s%s%s\n", info.id, value, info.unit, info.ansur_column,
                      info.iso_class, protocol_of(tape, items[k]).posture, mnk_item_status_string(v.status),
                      v.message[0] ? ": " : "", v.message);
        }
      }
      if (json) std::printf("  ]\n}\n");
    }
  }
  mnk_tape_free(tape);
  mnk_template_free(t);
  mnk_mesh_free(mesh);
  return result;
}

}  // namespace cli
