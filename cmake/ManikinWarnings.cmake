# Warnings for the project's own targets (not for third-party headers, which are SYSTEM).
add_library(manikin_warnings INTERFACE)
target_compile_options(manikin_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter>
  $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Wpedantic>)
