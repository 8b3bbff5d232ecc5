// Resident memory of a long synthesis loop: one synthesizer on one model makes BODIES bodies
// (default 10,000) through the C API, as a CAD host would, each freed before the next, and the
// resident set size (VmRSS) is printed every INTERVAL bodies. After a warm-up (the first 10%
// of the bodies, at least one interval: caches, the allocator's arenas) it must stay flat:
// the program exits 1 when it grows by more than --max-growth-mb (default 16) from the end of
// the warm-up to the end.
//
//   build/bench/synth_memory [--model FILE] [--bodies N] [--interval N] [--max-growth-mb MB]
//
// The requests cycle through both genders and a few item subsets, with values spread over each
// item's range, so that every body differs. Default model: MANIKIN_MODEL, else the committed
// models/default.mnk.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "manikin/manikin.h"
#include "resident_memory.h"

namespace {

struct Args {
  std::string model;
  long bodies = 10000;
  long interval = 500;
  double max_growth_mb = 16;
};

bool parse(int argc, char** argv, Args& a) {
  const char* env = std::getenv("MANIKIN_MODEL");
  a.model = env && *env ? env : std::string(MANIKIN_SOURCE_DIR) + "/models/default.mnk";
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (i + 1 == argc) return false;
    const char* v = argv[++i];
    if (k == "--model") a.model = v;
    else if (k == "--bodies") a.bodies = std::atol(v);
    else if (k == "--interval") a.interval = std::atol(v);
    else if (k == "--max-growth-mb") a.max_growth_mb = std::atof(v);
    else return false;
  }
  return a.bodies > 0 && a.interval > 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) {
    std::fprintf(stderr, "usage: synth_memory [--model FILE] [--bodies N] [--interval N] [--max-growth-mb MB]\n");
    return 2;
  }
  mnk_model* model = nullptr;
  mnk_synth* synth = nullptr;
  if (mnk_model_open(&model, a.model.c_str(), nullptr) != MNK_OK || mnk_synth_new(&synth, model) != MNK_OK) {
    std::fprintf(stderr, "synth_memory: %s\n", mnk_error_last()->message);
    return 1;
  }
  const char* subsets[][4] = {{"stature", nullptr},
                              {"stature", "weight", nullptr},
                              {"age", "stature", "hip_circumference", nullptr},
                              {"weight", "chest_circumference", "waist_circumference", nullptr}};
  std::printf("model %s\nopened: %.1f MiB resident\n%8s %10s %10s\n", a.model.c_str(), mnk::bench::vm_rss_mb(),
              "bodies", "rss_mib", "s");
  const long warmup = std::max(a.interval, (a.bodies / 10 / a.interval) * a.interval);
  double rss_warm = -1, rss_peak = 0;
  const auto start = std::chrono::steady_clock::now();
  for (long n = 0; n < a.bodies; ++n) {
    mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
    req.gender = n % 2 ? MNK_GENDER_MALE : MNK_GENDER_FEMALE;
    std::vector<mnk_synth_item> items;
    const char* const* subset = subsets[(n / 2) % 4];
    for (int k = 0; subset[k]; ++k) {
      double lo = 0, hi = 0;
      if (mnk_model_item_range(model, req.gender, subset[k], &lo, &hi) != MNK_OK) continue;
      const double t = 0.2 + 0.6 * static_cast<double>((n * 7919 + 131 * k) % 1000) / 1000.0;
      items.push_back({subset[k], lo + t * (hi - lo)});
    }
    req.items = items.data();
    req.item_count = items.size();
    mnk_body* body = nullptr;
    if (mnk_synth_generate(&body, synth, &req) != MNK_OK) {
      std::fprintf(stderr, "synth_memory: body %ld: %s\n", n, mnk_error_last()->message);
      return 1;
    }
    mnk_body_free(body);
    if ((n + 1) % a.interval == 0 || n + 1 == a.bodies) {
      const double rss = mnk::bench::vm_rss_mb();
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("%8ld %10.1f %10.1f\n", n + 1, rss, s);
      std::fflush(stdout);
      if (n + 1 == warmup) rss_warm = rss;
      if (n + 1 > warmup) rss_peak = std::max(rss_peak, rss);
    }
  }
  mnk_synth_free(synth);
  mnk_model_free(model);
  if (rss_warm < 0 || rss_peak == 0) {
    std::printf("too few bodies to judge flatness (warm-up %ld bodies)\n", warmup);
    return 0;
  }
  const double growth = rss_peak - rss_warm;
  std::printf("after warm-up (%ld bodies): %.1f MiB; peak after it %.1f MiB; growth %.1f MiB (limit %.1f)\n", warmup,
              rss_warm, rss_peak, growth, a.max_growth_mb);
  return growth <= a.max_growth_mb ? 0 : 1;
}
