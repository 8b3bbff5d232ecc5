// Writes the small test model to the path given, for the C API tests written in C (which have
// no writer of their own). usage: model_fixture OUT.mnk
#include <cstdio>
#include <exception>

#include "model/model_test_util.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.mnk\n", argv[0]);
    return 2;
  }
  try {
    mnk::test::small_model_writer().write(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "model_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
