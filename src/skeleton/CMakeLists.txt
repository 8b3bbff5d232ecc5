# The skeleton: the MakeHuman rig files (JSON, read with nlohmann/json, header-only and private
# to the library), skin weights, body parts and the joint regressor.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(manikin_obj PRIVATE nlohmann_json::nlohmann_json)
target_sources(manikin_obj PRIVATE rig.cpp skin_weights.cpp body_parts.cpp body_rig.cpp)
