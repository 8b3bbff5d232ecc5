cmake_minimum_required(VERSION 3.25)

# The single place where the library version is set; manikin.h gets it via version.h.in.
project(manikin VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Statistical 3-D human body meshes from body measurements")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
# Installed programs find the installed library next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(MANIKIN_BUILD_TESTS "Build the test suite" ON)
# CI (scripts/test.sh) builds and runs the unit, C API and CLI tests once, in the ASan tree; its
# Release tree then builds only what needs the Release library (tests/CMakeLists.txt lists it).
option(MANIKIN_RELEASE_STAGE_TESTS
       "Build only the tests that need the Release library: bindings, SDK examples, install, ABI guard, memory test, and the CHOLMOD backend's solver and end-to-end tests" OFF)
option(MANIKIN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MANIKIN_BUILD_FUZZERS "Build the libFuzzer targets (needs clang and MANIKIN_SANITIZE; the debug-asan preset)" OFF)
option(MANIKIN_BUILD_BINDINGS "Build and test the C#, Java and Rust bindings (each when its toolchain is found)" ON)
option(MANIKIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MANIKIN_SANITIZE_THREAD "Build with ThreadSanitizer (not together with MANIKIN_SANITIZE)" OFF)
# Unity builds: the library one unit per capability folder (src/CMakeLists.txt), every other
# target (the tool, tests, benchmarks) in CMake's batches of 8 sources. For the tool and the
# test programs, whose files each parse CLI11, GoogleTest and Eigen, that is about a third of
# the compile time (docs/testing.md); fresh builds (CI, the Quick start) gain, and incremental
# development is better served by OFF.
option(MANIKIN_UNITY_BUILD "Compile in unity units (fresh builds; OFF for incremental development)" ON)
if(MANIKIN_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
set(MANIKIN_SPARSE_BACKEND "CHOLMOD" CACHE STRING
    "Sparse Cholesky backend: CHOLMOD (SuiteSparse; its supernodal module is GPL) or EIGEN (no GPL code)")
set_property(CACHE MANIKIN_SPARSE_BACKEND PROPERTY STRINGS CHOLMOD EIGEN)
set(MANIKIN_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
    "Folder holding the shared reference data (spec/, data/); read at run time, never copied")

include(ManikinDependencies)
include(ManikinWarnings)

if(MANIKIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # The C API tests and the C examples link with the C driver, which leaves out the C++ part of
  # the UBSan runtime (the vptr and function checks) that the C++ library calls, and the C++
  # standard library that part needs.
  if(CMAKE_C_COMPILER_ID MATCHES "Clang")
    add_link_options("$<$<LINK_LANGUAGE:C>:-fsanitize-link-c++-runtime;-lstdc++>")
  endif()
endif()
if(MANIKIN_SANITIZE_THREAD)
  if(MANIKIN_SANITIZE)
    message(FATAL_ERROR "manikin: ThreadSanitizer and AddressSanitizer cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

add_subdirectory(src)

if(MANIKIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(sdk-examples/c)
endif()
if(MANIKIN_BUILD_BINDINGS AND NOT MANIKIN_SANITIZE)  # the hosts' runtimes would need the sanitizer runtime
  add_subdirectory(bindings)
endif()
if(MANIKIN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(MANIKIN_BUILD_FUZZERS)  # in the debug-asan build, on its sanitized library
  add_subdirectory(fuzz)
endif()

include(ManikinInstall)
