# C#: Manikin.dll (P/Invoke, compiled by Mono's mcs; the code is valid for .NET too), NUnit tests,
# the SDK example and the overhead benchmark.
find_program(MANIKIN_MCS mcs)
find_program(MANIKIN_MONO mono)
find_program(MANIKIN_NUNIT_CONSOLE nunit-console)
file(GLOB MANIKIN_NUNIT_FRAMEWORK /usr/lib/cli/nunit.framework-2.6*/nunit.framework.dll)
if(NOT MANIKIN_MCS OR NOT MANIKIN_MONO)
  message(WARNING "manikin: C# binding skipped: mcs/mono not found. On Debian 12: apt-get install mono-mcs mono-devel")
  return()
endif()
if(NOT MANIKIN_NUNIT_CONSOLE OR NOT MANIKIN_NUNIT_FRAMEWORK)
  message(WARNING "manikin: C# binding skipped: NUnit not found. On Debian 12: apt-get install nunit-console libnunit-cil-dev")
  return()
endif()
list(GET MANIKIN_NUNIT_FRAMEWORK 0 MANIKIN_NUNIT_FRAMEWORK)
message(STATUS "manikin: C# binding with ${MANIKIN_MCS}")

set(out ${CMAKE_CURRENT_BINARY_DIR})
file(GLOB cs_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cs)
file(GLOB cs_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cs)
set(mcs ${MANIKIN_MCS} -nologo -optimize+ -warn:4 -warnaserror)
add_custom_command(OUTPUT ${out}/Manikin.dll
  COMMAND ${mcs} -target:library -nowarn:1591 -doc:${out}/Manikin.xml -out:${out}/Manikin.dll ${cs_sources}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/Manikin.dll.config ${out}/Manikin.dll.config
  DEPENDS ${cs_sources} ${CMAKE_CURRENT_SOURCE_DIR}/Manikin.dll.config COMMENT "mcs Manikin.dll")
add_custom_command(OUTPUT ${out}/Manikin.Tests.dll
  COMMAND ${mcs} -target:library -r:${out}/Manikin.dll -r:${MANIKIN_NUNIT_FRAMEWORK} -out:${out}/Manikin.Tests.dll
          ${cs_tests}
  DEPENDS ${out}/Manikin.dll ${cs_tests} COMMENT "mcs Manikin.Tests.dll")
add_custom_command(OUTPUT ${out}/MakeBody.exe
  COMMAND ${mcs} -r:${out}/Manikin.dll -out:${out}/MakeBody.exe ${PROJECT_SOURCE_DIR}/sdk-examples/csharp/MakeBody.cs
  DEPENDS ${out}/Manikin.dll ${PROJECT_SOURCE_DIR}/sdk-examples/csharp/MakeBody.cs COMMENT "mcs MakeBody.exe")
add_custom_command(OUTPUT ${out}/Overhead.exe
  COMMAND ${mcs} -r:${out}/Manikin.dll -out:${out}/Overhead.exe ${CMAKE_CURRENT_SOURCE_DIR}/bench/Overhead.cs
  DEPENDS ${out}/Manikin.dll ${CMAKE_CURRENT_SOURCE_DIR}/bench/Overhead.cs COMMENT "mcs Overhead.exe")
add_custom_target(manikin_csharp ALL
  DEPENDS ${out}/Manikin.dll ${out}/Manikin.Tests.dll ${out}/MakeBody.exe ${out}/Overhead.exe)
add_dependencies(manikin_csharp manikin)

add_test(NAME bindings.csharp
  COMMAND ${MANIKIN_NUNIT_CONSOLE} -nologo -noshadow -xml=${out}/TestResult.xml ${out}/Manikin.Tests.dll
  WORKING_DIRECTORY ${out})
# ProgressTest cancels a model build of the small population of tests/capi's fixture.
set_tests_properties(bindings.csharp PROPERTIES
  ENVIRONMENT "${MANIKIN_BINDING_TEST_ENV};MANIKIN_TEST_POPULATION=${MANIKIN_TEST_SHAPE_POPULATION};MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR}"
  FIXTURES_REQUIRED "${MANIKIN_BINDING_FIXTURES};shape_model_file" TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "Errors: [1-9]|Failures: [1-9]|Not run: [1-9]")
add_test(NAME sdk_example.csharp_make_body
  COMMAND ${MANIKIN_MONO} ${out}/MakeBody.exe ${MANIKIN_EXAMPLE_ARGS} ${out}/body-csharp.stl ${MANIKIN_EXAMPLE_ITEMS})
set_tests_properties(sdk_example.csharp_make_body PROPERTIES ENVIRONMENT "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:manikin>"
  PASS_REGULAR_EXPRESSION "${MANIKIN_EXAMPLE_PASS}")

install(FILES ${out}/Manikin.dll ${out}/Manikin.dll.config ${out}/Manikin.xml
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cli/manikin)
