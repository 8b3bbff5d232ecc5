// The C boundary: every mnk_* entry point runs its body inside guard(), which turns any C++
// exception into a pinned status code and records the message for mnk_error_last().
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <initializer_list>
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

// How many bytes of a versioned struct a caller of `version` has: `older_sizes` lists the sizes
// of the versions before the newest, oldest first (empty while the struct never grew), so that a
// caller compiled against an older header is neither written nor read past its struct's end.
template <class Struct>
std::size_t struct_size(uint32_t version, std::initializer_list<std::size_t> older_sizes) {
  return version <= older_sizes.size() ? *(older_sizes.begin() + (version - 1)) : sizeof(Struct);
}

// The whole of an mnk_*_init(struct, version) function (MNK_CAPI_DEFINE_INIT below): `s` (the
// argument `argument`) gets the struct's _INIT defaults, with the caller's version (in
// [1, newest]); only the fields that version has are written.
template <class Struct>
int init_struct(const char* function, Struct* s, const char* argument, uint32_t version, uint32_t newest,
                const char* struct_name, const Struct& defaults,
                std::initializer_list<std::size_t> older_sizes = {}) noexcept {
  return guard(function, [&] {
    require(s, argument);
    check_struct_version(version, newest, struct_name);
    Struct d = defaults;
    d.version = version;
    std::memcpy(s, &d, struct_size<Struct>(version, older_sizes));
  });
}

// A caller's options struct, or `defaults` for NULL; its version must be in [1, newest]. The
// fields an older version does not have keep their defaults.
template <class Struct>
Struct options_or_defaults(const Struct* options, uint32_t newest, const char* struct_name, const Struct& defaults,
                           std::initializer_list<std::size_t> older_sizes = {}) {
  if (!options) return defaults;
  check_struct_version(options->version, newest, struct_name);
  Struct o = defaults;
  std::memcpy(&o, options, struct_size<Struct>(options->version, older_sizes));
  return o;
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

// Defines `int TYPE_init(TYPE* arg, uint32_t version)` of a versioned struct whose header has
// PREFIX_VERSION and PREFIX_INIT. A struct that grew calls init_struct itself, with the sizes of
// its older versions.
#define MNK_CAPI_DEFINE_INIT(TYPE, PREFIX, arg)                                                         \
  int TYPE##_init(TYPE* arg, uint32_t version) {                                                        \
    return mnk::capi::init_struct(__func__, arg, #arg, version, PREFIX##_VERSION, #TYPE, TYPE PREFIX##_INIT); \
  }
