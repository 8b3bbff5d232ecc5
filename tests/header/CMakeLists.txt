# Every public header compiles alone as C99 with -Wall -Wextra -pedantic -Werror (and as C++).
file(GLOB MANIKIN_PUBLIC_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/manikin/*.h)
set(MANIKIN_PUBLIC_HEADERS ${MANIKIN_PUBLIC_HEADERS} ${PROJECT_BINARY_DIR}/include/manikin/version.h)
set(sources)
foreach(header ${MANIKIN_PUBLIC_HEADERS})
  get_filename_component(stem ${header} NAME_WE)
  set(c_file ${CMAKE_CURRENT_BINARY_DIR}/alone_${stem}.c)
  file(CONFIGURE OUTPUT ${c_file} CONTENT "#include \"manikin/${stem}.h\"\nint manikin_header_${stem}_compiles(void) { return 0; }\n")
  set(cpp_file ${CMAKE_CURRENT_BINARY_DIR}/alone_${stem}.cpp)
  file(CONFIGURE OUTPUT ${cpp_file} CONTENT "#include \"manikin/${stem}.h\"\nint manikin_header_${stem}_compiles_cpp() { return 0; }\n")
  list(APPEND sources ${c_file} ${cpp_file})
endforeach()
add_library(manikin_header_check OBJECT ${sources})
target_include_directories(manikin_header_check PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)
# UNITY_BUILD OFF: each header must compile in a unit of its own, or one header's includes
# would hide another's missing ones.
set_target_properties(manikin_header_check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                      UNITY_BUILD OFF)
target_compile_options(manikin_header_check PRIVATE -Wall -Wextra -pedantic -Werror)
# The compile itself is the test; ctest checks that it is built and up to date.
add_test(NAME header.compile_alone_c99
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target manikin_header_check)
