# Every third-party dependency is found here, and a missing one stops configure with the
# Debian package that provides it.

function(manikin_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "manikin: ${what} not found. On Debian 12: apt-get install ${package}")
  endif()
endfunction()

find_package(Eigen3 3.4 QUIET NO_MODULE)
manikin_require(Eigen3_FOUND "Eigen 3.4 (CMake package Eigen3)" libeigen3-dev)

find_package(PkgConfig QUIET)
manikin_require(PKG_CONFIG_FOUND "pkg-config" pkg-config)

pkg_check_modules(ARPACK QUIET IMPORTED_TARGET arpack)
manikin_require(ARPACK_FOUND "ARPACK-ng (pkg-config arpack)" libarpack2-dev)

pkg_check_modules(XXHASH QUIET IMPORTED_TARGET libxxhash)
manikin_require(XXHASH_FOUND "xxHash (pkg-config libxxhash)" libxxhash-dev)

find_package(nanoflann QUIET)
manikin_require(nanoflann_FOUND "nanoflann (CMake package nanoflann)" libnanoflann-dev)

if(MANIKIN_SPARSE_BACKEND STREQUAL "CHOLMOD")
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
    set(CHOLMOD_FOUND TRUE)
  endif()
  manikin_require(CHOLMOD_FOUND "CHOLMOD (SuiteSparse) for MANIKIN_SPARSE_BACKEND=CHOLMOD" libsuitesparse-dev)
  add_library(manikin_cholmod INTERFACE)
  target_include_directories(manikin_cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(manikin_cholmod INTERFACE ${CHOLMOD_LIBRARY})
elseif(NOT MANIKIN_SPARSE_BACKEND STREQUAL "EIGEN")
  message(FATAL_ERROR "manikin: MANIKIN_SPARSE_BACKEND must be CHOLMOD or EIGEN, not '${MANIKIN_SPARSE_BACKEND}'")
endif()

find_package(PNG QUIET)
manikin_require(PNG_FOUND "libpng" libpng-dev)

find_package(ZLIB QUIET)
manikin_require(ZLIB_FOUND "zlib (population file compression)" zlib1g-dev)

if(MANIKIN_BUILD_TESTS)
  find_package(GTest QUIET)
  manikin_require(GTest_FOUND "GoogleTest" "libgtest-dev libgmock-dev")
  find_package(cmocka QUIET)
  manikin_require(cmocka_FOUND "cmocka" libcmocka-dev)
endif()
if(MANIKIN_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  manikin_require(benchmark_FOUND "Google Benchmark" libbenchmark-dev)
endif()
