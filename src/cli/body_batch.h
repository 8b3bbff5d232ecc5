// Bodies for many size vectors at once (population samples, families): one synthesizer per
// thread, a shared progress bar, every body's achieved items, and a contact sheet.
#pragma once

#include <algorithm>
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "body_output.h"
#include "manikin/manikin.h"
#include "pose_options.h"

namespace cli {

// The options of the commands that make many bodies into one folder (family, sample).
struct BatchOptions {
  std::string out_dir;
  std::string format = "obj";  // the bodies' file extension
  double extrapolation = 0.2;  // mnk_synth_request.extrapolation, as generate's --extrapolate
  unsigned threads = 0;        // 0: all cores
  std::string model;           // --model; "" for $MANIKIN_MODEL or the built-in model (model_path)
};

// Adds --out-dir (required; `out_dir_help` says what goes there), --format, --extrapolate,
// --threads and --model to `app`.
void add_batch_options(CLI::App& app, BatchOptions& o, const std::string& out_dir_help);

struct BodyJob {
  int gender = MNK_GENDER_FEMALE;
  std::vector<std::string> ids;  // requested item ids
  std::vector<double> values;    // their values
  std::string file;              // the mesh to write (its extension picks the format); "" = none
  double extrapolation = 0;      // mnk_synth_request.extrapolation
};

struct BodyOutcome {
  std::string error;            // "" when the body was made
  std::vector<double> achieved; // per model size item (mnk_model_item_id order), NaN when not measured
  std::vector<double> target;   // the same items' targets: requested, or completed (conditional mean)
  mnk_mesh* mesh = nullptr;     // kept when keep_meshes (caller frees), else NULL; posed when asked
  bool seated = false;          // posed in a seated posture: `seat` holds its report
  mnk_seat_report seat = MNK_SEAT_REPORT_INIT;
};

// Where one worker thread's time went (Linux /proc/thread-self/schedstat; all 0 elsewhere):
// on a machine shared with other work, the time waiting for a core says how much faster the
// same threads would be on free cores (cpu + blocked).
struct ThreadTiming {
  double wall = 0;     // s, from the thread's start to its end
  double cpu = 0;      // s on a core
  double waiting = 0;  // s runnable but waiting for a core (other processes)
  double blocked() const { return std::max(0.0, wall - cpu - waiting); }  // I/O, locks
};

// Prints each thread's wall time split into CPU, waiting for a core and blocked, the CPU per
// body, and the rate the same threads would reach on free cores (each would take its CPU plus
// its blocked time; the slowest sets the pace), for `bodies` bodies.
void print_thread_timing(const std::vector<ThreadTiming>& times, std::size_t bodies);

// Makes every job's body on `threads` threads (0 = all cores); `stage` names the progress bar.
// Writes each through `writer` (prepared for the jobs' format by the caller); `pose`, when given
// with a posture, poses every body first (the file and the kept mesh are posed) and, seated,
// reports the seat (the writer's template must be loaded). `base`, when given, holds the
// request's other knobs (completion, blend, refinement) for every job; each job sets its gender,
// items and extrapolation.
std::vector<BodyOutcome> make_bodies(const mnk_model* model, const std::vector<BodyJob>& jobs, unsigned threads,
                                     bool keep_meshes, const char* stage, const BodyWriter& writer,
                                     const PoseRequest* pose = nullptr, const mnk_poser* poser = nullptr,
                                     std::vector<ThreadTiming>* timing = nullptr,
                                     const mnk_synth_request* base = nullptr);

// The meshes side by side (gap mm apart) as one PNG `height` pixels high in `view`
// (MNK_VIEW_FRONT: along x; MNK_VIEW_SIDE: along -z), the first leftmost. false (message printed)
// on failure.
bool write_contact_sheet(const std::vector<mnk_mesh*>& meshes, const std::string& path, double gap = 150,
                         int view = MNK_VIEW_FRONT, int height = 600);

// "%.2f" or "" for NaN, for CSV cells.
std::string csv_number(double v);

}  // namespace cli
