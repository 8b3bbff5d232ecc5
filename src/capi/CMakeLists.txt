# One C API file per capability.
set(manikin_capi_sources
  error_capi.cpp
  eval_capi.cpp
  families_capi.cpp
  gltf_capi.cpp
  iic_capi.cpp
  manifold_capi.cpp
  measure_capi.cpp
  mesh_capi.cpp
  model_capi.cpp
  population_capi.cpp
  pose_capi.cpp
  render_capi.cpp
  scan_capi.cpp
  reparam_capi.cpp
  adjust_capi.cpp
  spectrum_capi.cpp
  synth_capi.cpp
  table_capi.cpp
  tetra_capi.cpp
)
target_sources(manikin_obj PRIVATE ${manikin_capi_sources})

# Debug info lets the ABI guard (abidw/abidiff) see the public types, and every public type
# crosses one of these files, so they alone carry it: with -g on the whole core, the Release
# tree was 7 GB (an 800 MB libmanikin.a, linked into every test) and a CI run filled its disk.
# The sanitizer builds keep their own (line tables): the ABI guard runs in the Release suite.
if(NOT MANIKIN_SANITIZE AND NOT MANIKIN_SANITIZE_THREAD)
  set_source_files_properties(${manikin_capi_sources} TARGET_DIRECTORY manikin_obj
                              PROPERTIES COMPILE_OPTIONS -g)
endif()
