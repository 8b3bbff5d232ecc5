// Run-time version and build information (mnk_version, mnk_build_info).
#include "manikin/manikin.h"

extern "C" {

const char* mnk_version(void) { return MNK_VERSION_STRING; }

int mnk_version_number(void) { return MNK_VERSION_NUMBER; }

const char* mnk_build_info(void) {
#if defined(MANIKIN_WITH_CHOLMOD)
  return "sparse=CHOLMOD";
#else
  return "sparse=EIGEN";
#endif
}

}  // extern "C"
