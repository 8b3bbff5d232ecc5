// The accuracy evaluation: every method is asked for a body for every test person in every
// scenario; each item the body has is compared with the person's real ANSUR II value, as
// fidelity (items the caller gave) or prediction (items it did not).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "eval/method.h"
#include "eval/metrics.h"
#include "eval/scenarios.h"
#include "eval/subjects.h"

namespace mnk::eval {

struct EvalOptions {
  std::string ansur_dir;           // the two ANSUR II CSVs and split.csv
  std::size_t subjects = 0;        // test people, spread over the split; 0: all
  uint64_t seed = 1;               // scenario (d)'s item draws
  Genders genders = Genders::Both; // which test people
  std::vector<Scenario> scenarios = {Scenario::A, Scenario::B, Scenario::C, Scenario::D};
};

enum class ErrorKind { Requested = 0, Unrequested = 1 };
const char* error_kind_name(ErrorKind k);  // "requested" (fidelity), "unrequested" (prediction)

struct MetricRow {
  Scenario scenario;
  std::string method;
  int item;        // index into measure::standard_items()
  ErrorKind kind;
  ErrorSample errors;
};

struct LatencyRow {
  Scenario scenario;
  std::string method;
  LatencyStats latency;
};

struct EvalReport {
  EvalOptions options;
  std::size_t subjects = 0;
  std::vector<std::pair<std::string, std::string>> methods;  // name, description
  std::vector<MetricRow> rows;         // scenario-major, then method, item, kind; rows with no sample are left out
  std::vector<LatencyRow> latency;
  double seconds = 0;                  // wall time of the whole run
};

// Called after each person of each scenario (done of total calls); return false to stop
// (CancelledError).
using EvalProgress = std::function<bool(std::size_t done, std::size_t total)>;

// Evaluates `methods` on `test` people. InvalidInputError for no method, no scenario or two
// methods with one name. A method's exception passes through, with the person and scenario
// prepended to the message when it is an mnk::Error.
EvalReport run_evaluation(const EvalOptions& options, const std::vector<Method*>& methods,
                          const std::vector<Subject>& test, const EvalProgress& progress = {});

// The same on the test split read from options.ansur_dir (options.subjects of it).
EvalReport run_evaluation(const EvalOptions& options, const std::vector<Method*>& methods,
                          const EvalProgress& progress = {});

}  // namespace mnk::eval
