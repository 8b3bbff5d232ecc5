# The landmark table is data (landmarks.csv); it is compiled in as a string constant.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/landmarks.csv)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/landmarks.csv MANIKIN_LANDMARKS_CSV)
configure_file(landmark_table.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/landmark_table.cpp @ONLY)
target_sources(manikin_obj PRIVATE template.cpp joint_points.cpp landmark_rules.cpp protocol_tape.cpp
               ${CMAKE_CURRENT_BINARY_DIR}/landmark_table.cpp)
