// manikin measure BODY [--json] [--items a,b,...] [--table protocol|thesis] [--density KG_PER_L] [--shared DIR]
// manikin measure --list [--table ...] [--shared DIR]: the items (id, unit, ANSUR II column, ISO class, posture,
// how). The protocol table (default) holds the 93 ANSUR II columns and the tape-only items; thesis the 29
// items of the model.
#include <cmath>
#include <cstdio>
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
  std::string in, shared;
  std::vector<std::string> item_ids;
  bool json = false, list = false;
  mnk_tape_options to = MNK_TAPE_OPTIONS_INIT;
  to.table = MNK_TAPE_TABLE_PROTOCOL;
  CLI::App app = command_app(
      "measure",
      "Measures a body with the template's topology (mm, Y up, e.g. written by 'manikin template'): every\n"
      "ANSUR II item in its protocol posture and the tape-only items (--table protocol, the default; thesis ids\n"
      "are aliases), or the model's 29 items (--table thesis). Each item has a status; failed items have no value\n"
      "and say why.");
  auto* body = app.add_option("body", in, "the body's mesh file");
  auto* list_flag = app.add_flag("--list", list, "list the items (id, unit, ANSUR II column, ISO class, posture, instrument, how) instead");
  body->excludes(list_flag);
  app.add_flag("--json", json, "print JSON");
  app.add_option("--items", item_ids, "only these items")->delimiter(',')->type_name("ID,ID,...");
  add_choice(app, "--table", to.table, {{"protocol", MNK_TAPE_TABLE_PROTOCOL}, {"thesis", MNK_TAPE_TABLE_THESIS}},
             "the item table");
  add_number(app, "--density", to.density_kg_per_l, "body density for the weight, kg per litre");
  add_shared_dir_option(app, shared);
  if (const auto exit = parse_options(app, args)) return *exit;
  if (list) return list_items(shared, to);
  if (in.empty()) return usage_error("measure", "no mesh file given");

  mnk_mesh* mesh = nullptr;
  mnk_template* t = nullptr;
  mnk_tape* tape = nullptr;
  int result = kOk;
  if (mnk_mesh_read(&mesh, in.c_str(), nullptr) != MNK_OK) return report_failure("cannot read " + in);
  if (mnk_template_load(&t, shared_dir(shared).c_str()) != MNK_OK || mnk_tape_new(&tape, t, &to) != MNK_OK) {
    result = report_failure("cannot make the tape");
  } else {
    std::vector<size_t> items;
    for (const std::string& id : item_ids) {
      size_t idx = 0;
      if (mnk_tape_find_item(tape, id.c_str(), &idx) != MNK_OK) {
        result = report_failure("--items");
        break;
      }
      items.push_back(idx);
    }
    if (items.empty() && result == kOk)
      for (size_t k = 0; k < mnk_tape_item_count(tape); ++k) items.push_back(k);
    std::vector<mnk_item_value> values(items.size());
    if (result == kOk && mnk_tape_measure(tape, mesh, items.data(), items.size(), values.data()) != MNK_OK)
      result = report_failure("cannot measure " + in);
    if (result == kOk && json) {
      nlohmann::ordered_json entries = nlohmann::ordered_json::array();
      for (size_t k = 0; k < items.size(); ++k) {
        mnk_item_info info;
        mnk_tape_item_info(tape, items[k], &info);
        const mnk_item_value& v = values[k];
        const mnk_item_protocol p = protocol_of(tape, items[k]);
        entries.push_back({{"id", info.id},
                           {"name", info.name},
                           {"unit", info.unit},
                           {"ansur", info.ansur_column},
                           {"iso_class", info.iso_class},
                           {"iso_limit", info.iso_limit_mm},
                           {"posture", p.posture},
                           {"instrument", p.instrument},
                           {"aliases", p.aliases},
                           {"value", json_number(v.status == MNK_ITEM_OK ? v.value : NAN)},
                           {"status", mnk_item_status_string(v.status)},
                           {"message", v.message}});
      }
      print_json({{"file", in}, {"items", std::move(entries)}});
    } else if (result == kOk) {
      std::printf("%-32s %10s %-5s  %-32s %-15s %-24s %s\n", "item", "value", "unit", "ANSUR II", "ISO class",
                  "posture", "status");
      for (size_t k = 0; k < items.size(); ++k) {
        mnk_item_info info;
        mnk_tape_item_info(tape, items[k], &info);
        const mnk_item_value& v = values[k];
        char value[32] = "-";
        if (v.status == MNK_ITEM_OK) std::snprintf(value, sizeof value, "%.1f", v.value);
        std::printf("%-32s %10s %-5s  %-32s %-15s %-24s %s%s%s\n", info.id, value, info.unit, info.ansur_column,
                    info.iso_class, protocol_of(tape, items[k]).posture, mnk_item_status_string(v.status),
                    v.message[0] ? ": " : "", v.message);
      }
    }
  }
  mnk_tape_free(tape);
  mnk_template_free(t);
  mnk_mesh_free(mesh);
  return result;
}

}  // namespace cli
