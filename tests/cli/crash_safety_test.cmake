# `manikin build` and `manikin generate --batch` when their output cannot be written, through the
# CLI binary: a full disk (a file size limit: `ulimit -f` with SIGXFSZ ignored, so that the write
# fails with EFBIG instead of killing the tool) and an unwritable output. Each must exit 1 naming
# the path, and leave no file that reads as complete: the old model stays as it was, no body
# file is half written, no temporary file is left.
#   build_unwritable  -o inside a plain file, and -o a folder: refused before the build starts
#   build_disk_full   the build runs, its model cannot be written: the old file is untouched
#   batch_disk_full   every body fails to be written: each row fails naming its file, no body
#                     file exists, the exit code is 1
#   batch_summary_disk_full  a summary.csv larger than the disk's room: the old summary stays
#                     byte for byte, no temporary file is left; with room, the whole new one
#                     replaces it
# Inputs: -DCASE= -DMANIKIN=<tool> -DMODEL=<small shape model> -DPOPULATION=<its population>
#         -DWORK=<scratch folder>
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

# run(<expected exit code> <file size limit in KiB, or "none"> args...)
function(run expected limit)
  if(limit STREQUAL "none")
    execute_process(COMMAND "${MANIKIN}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  else()
    execute_process(COMMAND bash -c "trap '' XFSZ; ulimit -f ${limit} && exec \"$0\" \"$@\"" "${MANIKIN}" ${ARGN}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  endif()
  if(NOT rc STREQUAL "${expected}")
    message(FATAL_ERROR "manikin ${ARGN} (file size limit ${limit}): exit ${rc}, expected ${expected}\nstdout:\n${o}\nstderr:\n${e}")
  endif()
  set(out "${o}" PARENT_SCOPE)
  set(err "${e}" PARENT_SCOPE)
endfunction()

function(expect_match text regex what)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: expected to match '${regex}' in:\n${text}")
  endif()
endfunction()

# Nothing in WORK but the files named (no temporary file left behind).
function(expect_only)
  file(GLOB left RELATIVE "${WORK}" "${WORK}/*")
  foreach(f ${left})
    if(NOT f IN_LIST ARGN)
      message(FATAL_ERROR "left behind in ${WORK}: ${f} (expected only: ${ARGN})")
    endif()
  endforeach()
endfunction()

set(small --population "${POPULATION}" --k 30 --neighbors 8 --max-per-gender 30)

if(CASE STREQUAL "build_unwritable")
  file(WRITE "${WORK}/plain" "a file, not a folder")
  run(1 none build ${small} -o "${WORK}/plain/m.mnk")
  expect_match("${err}" "plain/m.mnk" "an output inside a file is named")
  expect_match("${err}" "is not a folder" "and why")
  if(err MATCHES "spectra")
    message(FATAL_ERROR "the build started before its output was checked:\n${err}")
  endif()
  file(MAKE_DIRECTORY "${WORK}/folder")
  run(1 none build ${small} -o "${WORK}/folder")
  expect_match("${err}" "folder': it is a folder" "an output that is a folder")
  expect_only(plain folder)

elseif(CASE STREQUAL "build_disk_full")
  file(COPY_FILE "${MODEL}" "${WORK}/m.mnk")
  file(SHA256 "${WORK}/m.mnk" before)
  run(1 256 build ${small} -o "${WORK}/m.mnk")
  expect_match("${err}" "m.mnk': File too large" "the full disk is named with the path")
  file(SHA256 "${WORK}/m.mnk" after)
  if(NOT before STREQUAL after)
    message(FATAL_ERROR "a failed build changed the model it was to replace")
  endif()
  expect_only(m.mnk)

elseif(CASE STREQUAL "batch_disk_full")
  file(WRITE "${WORK}/people.csv" "gender,stature\nfemale,1650\nmale,1780\n")
  file(MAKE_DIRECTORY "${WORK}/out")
  # 64 KiB: room for the summary, not for a body (a PLY body of the template is ~700 KB).
  run(1 64 generate --model "${MODEL}" --batch "${WORK}/people.csv" --out-dir "${WORK}/out" --format ply)
  expect_match("${err}" "out/1.ply': File too large" "the first body's file is named with the reason")
  expect_match("${err}" "out/2.ply': File too large" "the second body's file too")
  file(GLOB left RELATIVE "${WORK}/out" "${WORK}/out/*")
  if(NOT left STREQUAL "summary.csv")
    message(FATAL_ERROR "after a full disk, out/ holds: ${left} (expected only summary.csv)")
  endif()
  file(READ "${WORK}/out/summary.csv" summary)
  expect_match("${summary}" "1\\.ply': File too large" "the summary lists the failure")
elseif(CASE STREQUAL "batch_summary_disk_full")
  # 40 rows that fail before any synthesis (text in a number): a summary of ~2.5 KB, over a
  # 1 KiB limit; ofstream would have left its first KiB at the path.
  set(rows "gender,stature\n")
  foreach(i RANGE 1 40)
    string(APPEND rows "female,tall${i}\n")
  endforeach()
  file(WRITE "${WORK}/people.csv" "${rows}")
  file(MAKE_DIRECTORY "${WORK}/out")
  file(WRITE "${WORK}/out/summary.csv" "the summary of an earlier run\n")
  set(batch generate --model "${MODEL}" --batch "${WORK}/people.csv" --out-dir "${WORK}/out" --format ply)
  run(1 1 ${batch})
  expect_match("${err}" "cannot write '[^']*out/summary.csv': File too large" "the summary's path and the reason")
  file(READ "${WORK}/out/summary.csv" summary)
  if(NOT summary STREQUAL "the summary of an earlier run\n")
    message(FATAL_ERROR "a summary that could not be written changed the old one:\n${summary}")
  endif()
  file(GLOB left RELATIVE "${WORK}/out" "${WORK}/out/*")
  if(NOT left STREQUAL "summary.csv")
    message(FATAL_ERROR "after a full disk, out/ holds: ${left} (expected only summary.csv)")
  endif()
  run(1 none ${batch})
  file(STRINGS "${WORK}/out/summary.csv" lines)
  list(LENGTH lines n)
  list(GET lines 40 last)
  if(NOT n EQUAL 41 OR NOT last MATCHES "^40,41,female,.*'tall40' is not a number")
    message(FATAL_ERROR "the new summary is not whole (${n} lines, last '${last}')")
  endif()
else()
  message(FATAL_ERROR "unknown CASE '${CASE}'")
endif()
