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

# MANIKIN_UNITY_BUILD (on by default; CMakeLists.txt): each capability
# folder's sources compile as one unit, so Eigen's templates are parsed and instantiated once per
# folder rather than once per file (docs/testing.md has the times). Sources with their own
# compile options (the readers' fuzzing instrumentation, fuzz/CMakeLists.txt) stay on their own,
# and so do those below, whose file-local helpers share a name with another file's.
if(MANIKIN_UNITY_BUILD)
  set_target_properties(manikin_obj PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  get_target_property(manikin_sources manikin_obj SOURCES)
  foreach(source ${manikin_sources})
    get_filename_component(folder ${source} DIRECTORY)
    get_filename_component(folder ${folder} NAME)
    set_source_files_properties(${source} PROPERTIES UNITY_GROUP ${folder})
  endforeach()
  set_source_files_properties(
    measure/hull.cpp          # cross, as in gradient.cpp
    measure/surface_path.cpp  # other_face, as in slice.cpp
    mesh/validate.cpp         # struct HalfEdge, as in topology.cpp
    pose/seat.cpp             # kDegree, as in pose.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()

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
