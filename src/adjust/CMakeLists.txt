target_sources(manikin_obj PRIVATE contacts.cpp deformation_basis.cpp item_measurer.cpp adjuster.cpp crossing_repair.cpp)
