// Typed exceptions of the C++ core. The C boundary (src/capi/guard.h) turns each into its
// pinned MNK_E* status code and keeps the message for mnk_error_last().
#pragma once

#include <stdexcept>
#include <string>

#include "manikin/common.h"

namespace mnk {

class Error : public std::runtime_error {
 public:
  Error(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const noexcept { return code_; }

 private:
  int code_;
};

#define MNK_DEFINE_ERROR(Name, Code) \
  struct Name : Error {              \
    explicit Name(const std::string& m) : Error(Code, m) {} \
  };

MNK_DEFINE_ERROR(InvalidInputError, MNK_EINVAL)
MNK_DEFINE_ERROR(IoError, MNK_EIO)
MNK_DEFINE_ERROR(ParseError, MNK_EPARSE)
MNK_DEFINE_ERROR(FormatError, MNK_EFORMAT)
MNK_DEFINE_ERROR(MeshError, MNK_EMESH)
MNK_DEFINE_ERROR(TopologyError, MNK_ETOPOLOGY)
MNK_DEFINE_ERROR(SolverError, MNK_ESOLVER)
MNK_DEFINE_ERROR(ConvergenceError, MNK_ENOCONV)
MNK_DEFINE_ERROR(RangeError, MNK_ERANGE)
MNK_DEFINE_ERROR(VersionError, MNK_EVERSION)
MNK_DEFINE_ERROR(CorruptError, MNK_ECORRUPT)
MNK_DEFINE_ERROR(NotFoundError, MNK_ENOTFOUND)
MNK_DEFINE_ERROR(CancelledError, MNK_ECANCELLED)
MNK_DEFINE_ERROR(InternalError, MNK_EINTERNAL)

#undef MNK_DEFINE_ERROR

}  // namespace mnk
