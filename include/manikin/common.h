/*
 * manikin: conventions shared by every part of the C API.
 *
 * - Every function that can fail returns an int status: MNK_OK (0) or a negative MNK_E* code.
 *   The codes are pinned: a released value never changes meaning.
 * - mnk_error_last() describes, in words, the most recent failure on the calling thread.
 * - Handles are opaque. A handle handed back through an `out` parameter belongs to the caller,
 *   who releases it with the matching _free function; _free(NULL) does nothing.
 * - Option structs start with `uint32_t version`; set it with the _INIT macro or the
 *   _init() function. A NULL options pointer means the defaults.
 * - Bulk output goes into caller buffers: (buffer, capacity in elements, *needed). When the
 *   capacity is too small the call returns MNK_EBUFS and writes the needed size to *needed;
 *   a NULL buffer with capacity 0 is the way to ask for the size.
 * - Paths are UTF-8. No C++ exception ever crosses this boundary.
 */
#ifndef MANIKIN_COMMON_H
#define MANIKIN_COMMON_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32)
#  if defined(MANIKIN_BUILDING_LIBRARY)
#    define MNK_API __declspec(dllexport)
#  else
#    define MNK_API __declspec(dllimport)
#  endif
#else
#  define MNK_API __attribute__((visibility("default")))
#endif

/* Status codes. Values are pinned forever; new codes are only ever appended. */
#define MNK_OK          0   /* success */
#define MNK_ERROR      -1   /* failure that fits no other code */
#define MNK_EINVAL     -2   /* an argument is invalid (NULL, NaN, wrong size, out of its range) */
#define MNK_ENOMEM     -3   /* memory could not be allocated */
#define MNK_EBUFS      -4   /* the caller's buffer is too small; *needed says how large it must be */
#define MNK_EIO        -5   /* a file could not be opened, read or written */
#define MNK_EPARSE     -6   /* a file is malformed; the message gives the line or byte offset */
#define MNK_EFORMAT    -7   /* a file format is unknown or not supported */
#define MNK_EMESH      -8   /* a mesh does not meet a requirement (manifold, closed, finite, ...) */
#define MNK_ETOPOLOGY  -9   /* data do not match the topology they are used with */
#define MNK_ESOLVER   -10   /* a numerical solve failed (singular or ill-conditioned system) */
#define MNK_ENOCONV   -11   /* an iterative method did not converge */
#define MNK_ERANGE    -12   /* a value lies outside the range the model supports */
#define MNK_EVERSION  -13   /* a struct or file version this library does not support */
#define MNK_ECORRUPT  -14   /* a file fails its checksum or is truncated */
#define MNK_ENOTFOUND -15   /* a named item, group or file does not exist */
#define MNK_ECANCELLED -16  /* a progress callback asked to stop */
#define MNK_EINTERNAL -17   /* a bug in manikin: please report it with the message */

/* The most recent failure on the calling thread. */
typedef struct mnk_error {
  int code;            /* an MNK_E* code, or MNK_OK when nothing has failed on this thread */
  const char *message; /* UTF-8, never NULL; valid until the next failing call on this thread */
} mnk_error;

/* Never NULL. Describes the last call on this thread that failed; a successful call leaves it. */
MNK_API const mnk_error *mnk_error_last(void);

/* Forget the last error of this thread (mnk_error_last() then reports MNK_OK). */
MNK_API void mnk_error_clear(void);

/* A short static description of a status code ("buffer too small"); never NULL. */
MNK_API const char *mnk_strerror(int code);

/* Progress callback: `done` of `total` units of `stage`; return non-zero to cancel. */
typedef int (*mnk_progress_cb)(const char *stage, uint64_t done, uint64_t total, void *payload);

#ifdef __cplusplus
}
#endif

#endif
