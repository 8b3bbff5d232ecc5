# Java: manikin.jar (JNA direct mapping), JUnit 5 tests, the SDK example and the overhead benchmark,
# built offline with CMake's add_jar against Debian's jars in /usr/share/java.
find_package(Java 17 COMPONENTS Development QUIET)
find_file(MANIKIN_JNA_JAR jna.jar PATHS /usr/share/java NO_DEFAULT_PATH)
find_file(MANIKIN_JUNIT_CONSOLE junit-platform-console-standalone.jar PATHS /usr/share/java NO_DEFAULT_PATH)
find_file(MANIKIN_JUNIT_API junit-jupiter-api.jar PATHS /usr/share/java NO_DEFAULT_PATH)
find_file(MANIKIN_APIGUARDIAN apiguardian-api.jar PATHS /usr/share/java NO_DEFAULT_PATH)
find_file(MANIKIN_OPENTEST4J opentest4j.jar PATHS /usr/share/java NO_DEFAULT_PATH)
if(NOT Java_FOUND)
  message(WARNING "manikin: Java binding skipped: no JDK 17. On Debian 12: apt-get install openjdk-17-jdk-headless")
  return()
endif()
if(NOT MANIKIN_JNA_JAR)
  message(WARNING "manikin: Java binding skipped: JNA not found. On Debian 12: apt-get install libjna-java")
  return()
endif()
if(NOT MANIKIN_JUNIT_CONSOLE OR NOT MANIKIN_JUNIT_API OR NOT MANIKIN_APIGUARDIAN OR NOT MANIKIN_OPENTEST4J)
  message(WARNING "manikin: Java binding skipped: JUnit 5 not found. On Debian 12: apt-get install junit5")
  return()
endif()
message(STATUS "manikin: Java binding with ${Java_JAVAC_EXECUTABLE}")
include(UseJava)
set(CMAKE_JAVA_COMPILE_FLAGS -Xlint:all -Werror --release 17)

file(GLOB_RECURSE java_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/main/java/*.java)
file(GLOB_RECURSE java_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/test/java/*.java)
add_jar(manikin_java SOURCES ${java_sources} INCLUDE_JARS ${MANIKIN_JNA_JAR} OUTPUT_NAME manikin
        VERSION ${PROJECT_VERSION})
add_jar(manikin_java_tests SOURCES ${java_tests}
        INCLUDE_JARS manikin_java ${MANIKIN_JNA_JAR} ${MANIKIN_JUNIT_API} ${MANIKIN_APIGUARDIAN} ${MANIKIN_OPENTEST4J})
add_jar(manikin_java_example SOURCES ${PROJECT_SOURCE_DIR}/sdk-examples/java/MakeBody.java
        INCLUDE_JARS manikin_java ${MANIKIN_JNA_JAR} ENTRY_POINT MakeBody OUTPUT_NAME make-body)
add_jar(manikin_java_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/bench/java/manikin/Overhead.java
        INCLUDE_JARS manikin_java ${MANIKIN_JNA_JAR} OUTPUT_NAME manikin-overhead)
add_dependencies(manikin_java manikin)

get_target_property(manikin_jar manikin_java JAR_FILE)
get_target_property(tests_jar manikin_java_tests JAR_FILE)
get_target_property(example_jar manikin_java_example JAR_FILE)
add_test(NAME bindings.java
  COMMAND ${Java_JAVA_EXECUTABLE} -Djna.library.path=$<TARGET_FILE_DIR:manikin> -jar ${MANIKIN_JUNIT_CONSOLE}
          --disable-banner --details=tree --fail-if-no-tests
          --class-path ${tests_jar}:${manikin_jar}:${MANIKIN_JNA_JAR} --scan-class-path ${tests_jar})
set_tests_properties(bindings.java PROPERTIES ENVIRONMENT "${MANIKIN_BINDING_TEST_ENV}"
  FIXTURES_REQUIRED "${MANIKIN_BINDING_FIXTURES}" TIMEOUT 300)
add_test(NAME sdk_example.java_make_body
  COMMAND ${Java_JAVA_EXECUTABLE} -Djna.library.path=$<TARGET_FILE_DIR:manikin>
          -cp ${example_jar}:${manikin_jar}:${MANIKIN_JNA_JAR} MakeBody
          ${MANIKIN_EXAMPLE_ARGS} ${CMAKE_CURRENT_BINARY_DIR}/body-java.stl ${MANIKIN_EXAMPLE_ITEMS})
set_tests_properties(sdk_example.java_make_body PROPERTIES PASS_REGULAR_EXPRESSION "${MANIKIN_EXAMPLE_PASS}")

install_jar(manikin_java DESTINATION ${CMAKE_INSTALL_DATADIR}/java)
