find_program(ABIDIFF abidiff)
find_program(ABIDW abidw)
if(NOT ABIDIFF OR NOT ABIDW)
  message(FATAL_ERROR "manikin: abidiff/abidw not found. On Debian 12: apt-get install abigail-tools")
endif()
add_test(NAME abi.guard COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_abi.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(abi.guard PROPERTIES PASS_REGULAR_EXPRESSION "ABI guard passed")

# The Eigen-only build must not depend on any GPL library (CHOLMOD's Supernodal module is GPL).
if(MANIKIN_SPARSE_BACKEND STREQUAL "EIGEN")
  add_test(NAME abi.no_gpl_dependency
    COMMAND sh -c "readelf -d \"$1\" | grep NEEDED; ! readelf -d \"$1\" | grep -iE 'cholmod|suitesparse|spqr|umfpack'"
            sh $<TARGET_FILE:manikin>)
endif()
