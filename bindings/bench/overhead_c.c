/*
 * The C side of the binding overhead benchmark (bindings/bench/run-overhead.sh): the same two
 * measurements every binding's benchmark makes, through the C API directly.
 *   items: mnk_body_item over all items of one body, SWEEPS times (default 10,000)
 *   generate: mnk_synth_generate of the reference request, GENERATES times (default 5)
 * Every language first makes one untimed body and runs SWEEPS / 10 untimed sweeps (JIT warm-up),
 * so that all of them time the same steady state.
 * Prints one line: "c items_us_per_sweep=... generate_ms_median=... generate_ms_min=...".
 *   overhead_c MODEL [SWEEPS] [GENERATES]
 */
#include <manikin/manikin.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* CPU time of the calling thread: the generate runs on it alone, so this figure does not count
 * the time other processes of a loaded machine take from it. */
static double thread_cpu_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int by_value(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv) {
  mnk_synth_item items[] = {{"age", 34}, {"stature", 1640}, {"hip_circumference", 1010}};
  mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
  mnk_model *model = NULL;
  mnk_synth *synth = NULL;
  mnk_body *body = NULL;
  long sweeps = argc > 2 ? atol(argv[2]) : 10000, generates = argc > 3 ? atol(argv[3]) : 5, s, g;
  double t0, c0, sink = 0, *ms, *cpu;
  size_t k, n;

  if (argc < 2 || sweeps < 1 || generates < 1) {
    fprintf(stderr, "usage: %s MODEL [SWEEPS] [GENERATES]\n", argv[0]);
    return 2;
  }
  if (mnk_model_open(&model, argv[1], NULL) != MNK_OK || mnk_synth_new(&synth, model) != MNK_OK) {
    fprintf(stderr, "%s\n", mnk_error_last()->message);
    return EXIT_FAILURE;
  }
  req.items = items;
  req.item_count = sizeof items / sizeof items[0];
  ms = malloc((size_t)generates * sizeof *ms);
  cpu = malloc((size_t)generates * sizeof *cpu);
  for (g = -1; g < generates; ++g) { /* g = -1: the untimed warm-up body */
    if (body) mnk_body_free(body);
    t0 = now_s();
    c0 = thread_cpu_s();
    if (mnk_synth_generate(&body, synth, &req) != MNK_OK) {
      fprintf(stderr, "%s\n", mnk_error_last()->message);
      return EXIT_FAILURE;
    }
    if (g >= 0) {
      ms[g] = 1e3 * (now_s() - t0);
      cpu[g] = 1e3 * (thread_cpu_s() - c0);
    }
  }
  n = mnk_body_item_count(body);
  for (s = 0; s < sweeps / 10; ++s)
    for (k = 0; k < n; ++k) {
      mnk_body_item_info info = MNK_BODY_ITEM_INFO_INIT;
      mnk_body_item(body, k, &info);
      sink += info.target;
    }
  t0 = now_s();
  for (s = 0; s < sweeps; ++s)
    for (k = 0; k < n; ++k) {
      mnk_body_item_info info = MNK_BODY_ITEM_INFO_INIT;
      mnk_body_item(body, k, &info);
      sink += info.target;
    }
  t0 = now_s() - t0;
  qsort(ms, (size_t)generates, sizeof *ms, by_value);
  qsort(cpu, (size_t)generates, sizeof *cpu, by_value);
  printf("c items_us_per_sweep=%.3f generate_ms_median=%.1f generate_ms_min=%.1f generate_cpu_ms_median=%.1f"
         " (items=%zu sink=%g)\n", 1e6 * t0 / (double)sweeps, ms[generates / 2], ms[0], cpu[generates / 2], n, sink);
  free(ms);
  free(cpu);
  mnk_body_free(body);
  mnk_synth_free(synth);
  mnk_model_free(model);
  return EXIT_SUCCESS;
}
