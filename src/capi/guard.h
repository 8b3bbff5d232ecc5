// The C boundary: every mnk_* entry point runs its body inside guard(), which turns any C++
// exception into a pinned status code and records the message for mnk_error_last().
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <new>
#include <string>

#include "core/error.h"
#include "manikin/common.h"

namespace mnk::capi {

// Records `code` and "function: message" as this thread's last error; returns code. Never throws.
int set_error(int code, const char* function, const char* message) noexcept;

template <class Fn>
int guard(const char* function, Fn&& fn) noexcept {
  try {
    fn();
    return MNK_OK;
  } catch (const Error& e) {
    return set_error(e.code(), function, e.what());
  } catch (const std::bad_alloc&) {
    return set_error(MNK_ENOMEM, function, "out of memory");
  } catch (const std::exception& e) {
    return set_error(MNK_EINTERNAL, function, e.what());
  } catch (...) {
    return set_error(MNK_EINTERNAL, function, "unknown exception");
  }
}

// Throws InvalidInputError naming the argument when p is NULL.
template <class T>
T* require(T* p, const char* argument) {
  if (!p) throw InvalidInputError(std::string(argument) + " is NULL");
  return p;
}

// A caller's versioned struct: version must be in [1, newest]. Throws VersionError.
void check_struct_version(uint32_t version, uint32_t newest, const char* struct_name);

// The whole of an mnk_*_init(struct, version) function: `s` (the argument `argument`) gets the
// struct's _INIT defaults, with the caller's version (in [1, newest]).
template <class Struct>
int init_struct(const char* function, Struct* s, const char* argument, uint32_t version, uint32_t newest,
                const char* struct_name, const Struct& defaults) noexcept {
  return guard(function, [&] {
    require(s, argument);
    check_struct_version(version, newest, struct_name);
    *s = defaults;
    s->version = version;
  });
}

// A caller's options struct, or `defaults` for NULL; its version must be in [1, newest].
template <class Struct>
Struct options_or_defaults(const Struct* options, uint32_t newest, const char* struct_name, const Struct& defaults) {
  if (!options) return defaults;
  check_struct_version(options->version, newest, struct_name);
  return *options;
}

// Copies n elements into a caller buffer with MNK_EBUFS semantics. `needed` may be NULL.
// Returns the status itself (an EBUFS is recorded as the thread's last error as well).
template <class T>
int copy_out(const char* function, const T* src, std::size_t n, T* buffer, std::size_t capacity,
             std::size_t* needed) {
  if (needed) *needed = n;
  if (n == 0) return MNK_OK;
  if (!buffer || capacity < n) {
    const std::string msg = "buffer holds " + std::to_string(buffer ? capacity : 0) +
                            " elements, " + std::to_string(n) + " needed";
    throw Error(MNK_EBUFS, msg);
  }
  std::copy(src, src + n, buffer);
  return MNK_OK;
}

}  // namespace mnk::capi
