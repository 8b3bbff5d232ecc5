target_sources(manikin_obj PRIVATE
  alignment.cpp dense_types.cpp intrinsic_dimension.cpp knn.cpp local_space.cpp point_index.cpp
  shape_manifold.cpp)
