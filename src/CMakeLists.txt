# The C++ core is compiled once into an object library and linked into libmanikin.so and
# libmanikin.a. Each capability folder adds its sources with target_sources(manikin_obj ...).
add_library(manikin_obj OBJECT)
target_include_directories(manikin_obj
  PUBLIC  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(manikin_obj PRIVATE MANIKIN_BUILDING_LIBRARY)
target_link_libraries(manikin_obj
  PUBLIC  Eigen3::Eigen
  PRIVATE manikin_warnings PkgConfig::ARPACK PkgConfig::XXHASH nanoflann::nanoflann PNG::PNG ZLIB::ZLIB)
if(MANIKIN_SPARSE_BACKEND STREQUAL "CHOLMOD")
  target_link_libraries(manikin_obj PUBLIC manikin_cholmod)
  target_compile_definitions(manikin_obj PUBLIC MANIKIN_WITH_CHOLMOD=1)
endif()

configure_file(${PROJECT_SOURCE_DIR}/include/manikin/version.h.in
               ${PROJECT_BINARY_DIR}/include/manikin/version.h @ONLY)

add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(io)
add_subdirectory(linalg)
add_subdirectory(spectrum)
add_subdirectory(body)
add_subdirectory(skeleton)
add_subdirectory(pose)
add_subdirectory(measure)
add_subdirectory(render)
add_subdirectory(model)
add_subdirectory(manifold)
add_subdirectory(reparam)
add_subdirectory(iic)
add_subdirectory(makehuman)
add_subdirectory(fit)
add_subdirectory(population)
add_subdirectory(eval)
add_subdirectory(adjust)
add_subdirectory(synth)
add_subdirectory(tetra)
add_subdirectory(gltf)
add_subdirectory(families)
add_subdirectory(scan)
add_subdirectory(capi)

set(MANIKIN_VERSION_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/capi/manikin.map)

add_library(manikin SHARED $<TARGET_OBJECTS:manikin_obj>)
target_link_libraries(manikin PRIVATE manikin_obj)
target_include_directories(manikin PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(manikin PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LINK_DEPENDS ${MANIKIN_VERSION_SCRIPT})
target_link_options(manikin PRIVATE "LINKER:--version-script=${MANIKIN_VERSION_SCRIPT}")
# Every symbol resolved at link time; not under the sanitizers, whose runtime the executable that
# loads the library brings (clang links it into executables only).
if(NOT MANIKIN_SANITIZE AND NOT MANIKIN_SANITIZE_THREAD)
  target_link_options(manikin PRIVATE "LINKER:--no-undefined")
endif()

add_library(manikin_static STATIC $<TARGET_OBJECTS:manikin_obj>)
target_link_libraries(manikin_static PUBLIC $<BUILD_INTERFACE:manikin_obj>)
target_include_directories(manikin_static PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(manikin_static PROPERTIES OUTPUT_NAME manikin)

add_library(manikin::manikin ALIAS manikin)
add_library(manikin::manikin_static ALIAS manikin_static)

add_subdirectory(cli)
