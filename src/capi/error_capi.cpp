// Thread-local error state and status-code descriptions.
#include <cstring>
#include <string>

#include "capi/guard.h"
#include "manikin/common.h"

namespace mnk::capi {

namespace {
struct ThreadError {
  int code = MNK_OK;
  std::string message = "no error";
  mnk_error view{MNK_OK, "no error"};
};
thread_local ThreadError t_error;
}  // namespace

int set_error(int code, const char* function, const char* message) noexcept {
  t_error.code = code;
  try {
    t_error.message = std::string(function) + ": " + message;
  } catch (...) {
    t_error.message.clear();  // keep the code; the message falls back to the static text below
  }
  t_error.view.code = code;
  t_error.view.message = t_error.message.empty() ? mnk_strerror(code) : t_error.message.c_str();
  return code;
}

void check_struct_version(uint32_t version, uint32_t newest, const char* struct_name) {
  if (version < 1 || version > newest)
    throw VersionError(std::string(struct_name) + ".version is " + std::to_string(version) +
                       "; this library supports versions 1 to " + std::to_string(newest) +
                       " (initialize the struct with its _INIT macro or _init function)");
}

}  // namespace mnk::capi

extern "C" {

const mnk_error* mnk_error_last(void) { return &mnk::capi::t_error.view; }

void mnk_error_clear(void) {
  auto& e = mnk::capi::t_error;
  e.code = MNK_OK;
  e.message = "no error";
  e.view = {MNK_OK, e.message.c_str()};
}

const char* mnk_strerror(int code) {
  switch (code) {
    case MNK_OK: return "success";
    case MNK_ERROR: return "error";
    case MNK_EINVAL: return "invalid argument";
    case MNK_ENOMEM: return "out of memory";
    case MNK_EBUFS: return "buffer too small";
    case MNK_EIO: return "input/output error";
    case MNK_EPARSE: return "malformed file";
    case MNK_EFORMAT: return "unsupported format";
    case MNK_EMESH: return "mesh does not meet a requirement";
    case MNK_ETOPOLOGY: return "topology mismatch";
    case MNK_ESOLVER: return "numerical solve failed";
    case MNK_ENOCONV: return "no convergence";
    case MNK_ERANGE: return "value out of range";
    case MNK_EVERSION: return "unsupported version";
    case MNK_ECORRUPT: return "corrupt or truncated data";
    case MNK_ENOTFOUND: return "not found";
    case MNK_ECANCELLED: return "cancelled";
    case MNK_EINTERNAL: return "internal error";
    default: return "unknown status code";
  }
}

}  // extern "C"
