#include <chrono>
#include <cstdio>
#include <cstdlib>
#include "spectrum/spectrum.h"
#include "spectrum/spectrum_fixtures.h"
using namespace mnk;
int main(int argc, char** argv) {
  int k = argc > 1 ? atoi(argv[1]) : 100;
  int s = argc > 2 ? atoi(argv[2]) : 40;
  int single = argc > 3 ? atoi(argv[3]) : 0;
  TriMesh body = test::makehuman_body();
  spectrum::SpectrumOptions o; o.k = k; o.slice_size = s; o.slicing = !single; o.tol = argc > 4 ? atof(argv[4]) : 0.0;
  for (int rep = 0; rep < 2; ++rep) {
  auto t0 = std::chrono::steady_clock::now();
  auto sp = spectrum::compute_spectrum(body, o);
  double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  printf("k=%d s=%d single=%d: %.3f s  slices %d fact %d ops %d restarts %d  l2=%.6g l_last=%.6g L1=%.6f Llast=%.6f\n", k, s, single, dt,
    sp.stats.slices, sp.stats.factorizations, sp.stats.op_applications, sp.stats.restarts,
    sp.eigenvalues[1], sp.eigenvalues[k+1], sp.descriptor[0], sp.descriptor[k-1]);
  }
}
