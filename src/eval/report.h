// The evaluation's outputs: a CSV with one row per scenario x method x item x kind, a latency
// CSV, and a Markdown summary with the tables.
#pragma once

#include <string>

#include "eval/evaluation.h"

namespace mnk::eval {

// scenario,method,item,unit,kind,n,failures,mean_abs,p95_abs,iso_limit,share_within_limit
// (empty fields where a value does not exist: no ISO limit, no sample).
std::string format_metrics_csv(const EvalReport& r);
// scenario,method,n,median_ms,p95_ms
std::string format_latency_csv(const EvalReport& r);
std::string format_summary_markdown(const EvalReport& r);

// Writes eval_metrics.csv, eval_latency.csv and eval_summary.md into out_dir (created when
// missing). IoError when it cannot.
void write_report(const EvalReport& r, const std::string& out_dir);

}  // namespace mnk::eval
