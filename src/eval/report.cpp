#include "eval/report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/error.h"
#include "io/mesh_io.h"
#include "measure/items.h"

namespace mnk::eval {
namespace {

std::string num(double v, int decimals) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

double iso_limit(int item) {
  return measure::iso_limit_mm(measure::standard_items()[static_cast<std::size_t>(item)].iso_class);
}

const std::string& item_id(int item) { return measure::standard_items()[static_cast<std::size_t>(item)].id; }
const std::string& item_unit(int item) { return measure::standard_items()[static_cast<std::size_t>(item)].unit; }

std::string dash(const std::string& s) { return s.empty() ? "–" : s; }

}  // namespace

std::string format_metrics_csv(const EvalReport& r) {
  std::ostringstream o;
  o << "scenario,method,item,unit,kind,n,failures,mean_abs,p95_abs,iso_limit,share_within_limit\n";
  for (const auto& row : r.rows) {
    const double lim = iso_limit(row.item);
    o << scenario_key(row.scenario) << ',' << row.method << ',' << item_id(row.item) << ',' << item_unit(row.item) << ','
      << error_kind_name(row.kind) << ',' << row.errors.count() << ',' << row.errors.failures() << ','
      << num(row.errors.mean_abs(), 3) << ',' << num(row.errors.p95_abs(), 3) << ',' << (lim > 0 ? num(lim, 0) : "")
      << ',' << num(row.errors.share_within(lim), 4) << '\n';
  }
  return o.str();
}

std::string format_latency_csv(const EvalReport& r) {
  std::ostringstream o;
  o << "scenario,method,n,median_ms,p95_ms\n";
  for (const auto& l : r.latency)
    o << scenario_key(l.scenario) << ',' << l.method << ',' << l.latency.count << ',' << num(l.latency.median_ms, 4)
      << ',' << num(l.latency.p95_ms, 4) << '\n';
  return o.str();
}

std::string format_summary_markdown(const EvalReport& r) {
  std::ostringstream o;
  o << "# manikin accuracy evaluation\n\n"
    << r.subjects << " ANSUR II test people ("
    << (r.options.genders == Genders::Both ? "both genders" : r.options.genders == Genders::Male ? "men only" : "women only")
    << ", spread evenly over the test split), seed " << r.options.seed << ", "
    << num(r.seconds, 1) << " s. Errors are |produced - real| in the item's unit (mm; weight kg). "
    << "*Requested* (fidelity): items the caller gave; *unrequested* (prediction): items it did not. "
    << "ISO: the ISO 20685-1 limit; *in ISO*: share of people within it (failures count as outside). "
    << "p95: 95th percentile (linear interpolation).\n\nMethods:\n\n";
  for (const auto& [name, desc] : r.methods) o << "- `" << name << "`: " << desc << "\n";

  std::vector<std::string> methods;
  for (const auto& m : r.methods) methods.push_back(m.first);
  for (const Scenario sc : r.options.scenarios) {
    o << "\n## Scenario (" << scenario_key(sc) << "): " << scenario_description(sc) << "\n";
    for (const ErrorKind kind : {ErrorKind::Requested, ErrorKind::Unrequested}) {
      // item -> method -> row
      std::map<int, std::map<std::string, const MetricRow*>> table;
      for (const auto& row : r.rows)
        if (row.scenario == sc && row.kind == kind) table[row.item][row.method] = &row;
      if (table.empty()) continue;
      o << "\n### " << (kind == ErrorKind::Requested ? "Fidelity (requested items)" : "Prediction (unrequested items)")
        << "\n\n| item | ISO |";
      for (const auto& m : methods) o << " " << m << " n | " << m << " MAE | " << m << " p95 | " << m << " in ISO |";
      o << "\n|---|---|";
      for (std::size_t k = 0; k < methods.size(); ++k) o << "---|---|---|---|";
      o << "\n";
      std::map<std::string, std::pair<double, int>> mean_mm;  // method -> sum of MAE over mm items, count
      for (const auto& [item, by_method] : table) {
        const double lim = iso_limit(item);
        o << "| " << item_id(item) << (item_unit(item) == "kg" ? " (kg)" : "") << " | " << dash(lim > 0 ? num(lim, 0) : "")
          << " |";
        for (const auto& m : methods) {
          const auto it = by_method.find(m);
          if (it == by_method.end()) {
            o << " – | – | – | – |";
            continue;
          }
          const auto& e = it->second->errors;
          o << " " << e.count() << (e.failures() ? " (+" + std::to_string(e.failures()) + " failed)" : "") << " | "
            << dash(num(e.mean_abs(), 1)) << " | " << dash(num(e.p95_abs(), 1)) << " | "
            << dash(num(100.0 * e.share_within(lim), 1)) << (lim > 0 && e.count() ? "%" : "") << " |";
          if (item_unit(item) == "mm" && std::isfinite(e.mean_abs())) {
            mean_mm[m].first += e.mean_abs();
            mean_mm[m].second += 1;
          }
        }
        o << "\n";
      }
      o << "| **mean over mm items** | |";
      for (const auto& m : methods) {
        const auto it = mean_mm.find(m);
        o << " | " << (it == mean_mm.end() ? "–" : num(it->second.first / it->second.second, 1)) << " | | |";
      }
      o << "\n";
    }
  }
  o << "\n## Latency per body\n\nTime to produce one body (a statistical predictor: to predict the values), "
       "without training and without measuring it.\n\n| scenario | method | n | median ms | p95 ms |\n|---|---|---|---|---|\n";
  for (const auto& l : r.latency)
    o << "| " << scenario_key(l.scenario) << " | " << l.method << " | " << l.latency.count << " | "
      << dash(num(l.latency.median_ms, 3)) << " | " << dash(num(l.latency.p95_ms, 3)) << " |\n";
  return o.str();
}

void write_report(const EvalReport& r, const std::string& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw IoError("cannot create the folder " + out_dir + ": " + ec.message());
  io::write_file_bytes(out_dir + "/eval_metrics.csv", format_metrics_csv(r));
  io::write_file_bytes(out_dir + "/eval_latency.csv", format_latency_csv(r));
  io::write_file_bytes(out_dir + "/eval_summary.md", format_summary_markdown(r));
}

}  // namespace mnk::eval
