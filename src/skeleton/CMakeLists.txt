# The skeleton: the MakeHuman rig files (JSON, read with nlohmann/json, header-only and private
# to the library), skin weights, body parts and the joint regressor. The regressor's learned
# weights are data (joint_regressor.txt), compiled in as a string constant.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(manikin_obj PRIVATE nlohmann_json::nlohmann_json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/joint_regressor.txt)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/joint_regressor.txt MANIKIN_JOINT_REGRESSOR)
configure_file(regressor_table.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/regressor_table.cpp @ONLY)
target_sources(manikin_obj PRIVATE rig.cpp skin_weights.cpp body_parts.cpp body_rig.cpp joint_regressor.cpp nnls.cpp
               ${CMAKE_CURRENT_BINARY_DIR}/regressor_table.cpp)
