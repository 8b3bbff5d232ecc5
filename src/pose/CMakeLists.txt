# Posing: postures as data (postures.txt, compiled in as a string constant), the body's
# skeleton and the skinning.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/postures.txt)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/postures.txt MANIKIN_POSTURES)
configure_file(posture_table.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/posture_table.cpp @ONLY)
target_sources(manikin_obj PRIVATE posture.cpp body_skeleton.cpp skinning.cpp pose.cpp pose_derivative.cpp seat.cpp
               ${CMAKE_CURRENT_BINARY_DIR}/posture_table.cpp)
