# One C API file per capability.
target_sources(manikin_obj PRIVATE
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
