# Shared by the CLI end-to-end scripts (included after MANIKIN is set):
# run(<expected exit code> args...): runs the tool, fails unless it exits with that code;
# leaves stdout and stderr in `out` and `err`.
function(run expected)
  execute_process(COMMAND "${MANIKIN}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc STREQUAL "${expected}")
    message(FATAL_ERROR "manikin ${ARGN}: exit ${rc}, expected ${expected}\nstdout:\n${o}\nstderr:\n${e}")
  endif()
  set(out "${o}" PARENT_SCOPE)
  set(err "${e}" PARENT_SCOPE)
endfunction()
