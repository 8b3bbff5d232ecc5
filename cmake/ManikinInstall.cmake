# Installation: headers, libmanikin.so + libmanikin.a, the CLI, a CMake package
# (find_package(manikin) -> manikin::manikin, manikin::manikin_static) and manikin.pc.
include(CMakePackageConfigHelpers)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/manikin DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/manikin/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/manikin)

install(TARGETS manikin EXPORT manikinTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS manikin_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The static library needs its third-party libraries at the consumer's link step. They are
# recorded as plain link items (not build-tree targets) so that the exported target is usable
# without the project's find modules.
set(MANIKIN_STATIC_LINK_LIBS "${ARPACK_LINK_LIBRARIES};${XXHASH_LINK_LIBRARIES};${PNG_LIBRARIES};${ZLIB_LIBRARIES}")
if(MANIKIN_SPARSE_BACKEND STREQUAL "CHOLMOD")
  list(APPEND MANIKIN_STATIC_LINK_LIBS ${CHOLMOD_LIBRARY})
endif()
set_target_properties(manikin_static PROPERTIES EXPORT_NAME manikin_static)
install(FILES $<TARGET_FILE:manikin_static> DESTINATION ${CMAKE_INSTALL_LIBDIR})

set(MANIKIN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/manikin)
install(EXPORT manikinTargets NAMESPACE manikin:: DESTINATION ${MANIKIN_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/manikinConfig.cmake.in
  ${PROJECT_BINARY_DIR}/manikinConfig.cmake INSTALL_DESTINATION ${MANIKIN_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/manikinConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/manikinConfig.cmake ${PROJECT_BINARY_DIR}/manikinConfigVersion.cmake
        DESTINATION ${MANIKIN_CMAKE_DIR})

string(JOIN " " MANIKIN_PC_PRIVATE_LIBS "-larpack" "-lxxhash" "-lpng16" "-lz" "-lstdc++" "-lm")
if(MANIKIN_SPARSE_BACKEND STREQUAL "CHOLMOD")
  string(APPEND MANIKIN_PC_PRIVATE_LIBS " -lcholmod")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/manikin.pc.in ${PROJECT_BINARY_DIR}/manikin.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/manikin.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
