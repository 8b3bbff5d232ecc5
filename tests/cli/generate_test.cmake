# `manikin generate` and `manikin build` end to end on the small shape model of
# tests/capi/shape_model_fixture.cpp, for one CASE:
#   generate_stl    a body of the requested stature: STL written and closed, the item table printed
#   generate_json   --json: every item with requested, target and achieved values
#   generate_batch  a CSV of three people (one out of range): two bodies, the summary, exit 1
#   generate_errors exit code and message for an unknown flag, an out-of-range value, a missing
#                   gender, a missing model file (also through MANIKIN_MODEL); build's usage errors
#   build_small     `manikin build` on 30 bodies per gender of the fixture's population: the stages
#                   are drawn, the options recorded, and the model makes a body of the asked stature
# Inputs: -DCASE= -DMANIKIN=<tool> -DMODEL=<shape model> -DPOPULATION=<its population>
#         -DWORK=<scratch folder>
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(run expected)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc STREQUAL "${expected}")
    message(FATAL_ERROR "${ARGN}: exit ${rc}, expected ${expected}\nstdout:\n${o}\nstderr:\n${e}")
  endif()
  set(out "${o}" PARENT_SCOPE)
  set(err "${e}" PARENT_SCOPE)
endfunction()

function(expect_match text regex what)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: expected to match '${regex}' in:\n${text}")
  endif()
endfunction()

# A stature inside the model's female range (whole millimetres), from `generate --list`.
run(0 "${MANIKIN}" generate --list --model "${MODEL}")
if(NOT out MATCHES "\nstature +mm +([0-9]+)\\.[0-9]\\.\\.([0-9]+)\\.[0-9]")
  message(FATAL_ERROR "generate --list gives no stature range:\n${out}")
endif()
math(EXPR stature "(${CMAKE_MATCH_1} + ${CMAKE_MATCH_2}) / 2")

if(CASE STREQUAL "generate_stl")
  run(0 "${MANIKIN}" generate --model "${MODEL}" --gender female --age 34 --stature ${stature} -o "${WORK}/body.stl")
  expect_match("${out}" "female body from .* -> .*body.stl\n" "the heading")
  # stature: requested, target, achieved within 5 mm, deviation, unit.
  expect_match("${out}" "\nstature +${stature}\\.0 +${stature}\\.0 +[0-9.]+ +[+-][0-4]\\.[0-9] +mm\n"
               "stature achieved within 5 mm")
  expect_match("${out}" "\nage +34\\.0 +34\\.0 +- +- +years\n" "age is an input only")
  expect_match("${out}" "\nhip_circumference +- +[0-9.]+ +[0-9.]+ +[+-][0-9.]+ +mm\n" "a completed item")
  file(SIZE "${WORK}/body.stl" stl_size)
  math(EXPR expected_size "84 + 50 * 26756")
  if(NOT stl_size EQUAL expected_size)
    message(FATAL_ERROR "the body's binary STL has ${stl_size} bytes, expected ${expected_size}")
  endif()
  run(0 "${MANIKIN}" info "${WORK}/body.stl")
  expect_match("${out}" "watertight +yes\n" "the generated body is closed")
  run(0 "${MANIKIN}" generate --model "${MODEL}" --gender male --no-refine --completion local --blend linear
      -o "${WORK}/man.obj")
  expect_match("${out}" "male body from" "an average man")
  run(0 "${MANIKIN}" info "${WORK}/man.obj")
  expect_match("${out}" "vertices +13380\n" "the OBJ body")

elseif(CASE STREQUAL "generate_json")
  run(0 "${MANIKIN}" generate --model "${MODEL}" --gender female --stature ${stature} --json)
  expect_match("${out}" "^{\n  \"model\": \".*\",\n  \"gender\": \"female\",\n  \"output\": null,\n  \"items\": \\[\n"
               "the JSON head")
  expect_match("${out}" "{\"id\": \"stature\", \"unit\": \"mm\", \"requested\": true, \"requested_value\": ${stature}\\.000, \"target\": ${stature}\\.000, \"achieved\": [0-9]+\\.[0-9]+, \"deviation\": -?[0-4]\\.[0-9]+, \"status\": \"ok\", \"message\": \"\"}"
               "the stature entry")
  expect_match("${out}" "{\"id\": \"gender\", \"unit\": \"-\", \"requested\": false, \"requested_value\": null, \"target\": null, \"achieved\": null"
               "the gender entry")
  string(REGEX MATCHALL "{\"id\": " entries "${out}")
  list(LENGTH entries n)
  if(n LESS 29)
    message(FATAL_ERROR "--json lists ${n} items, expected every item of the table (29)")
  endif()

elseif(CASE STREQUAL "generate_batch")
  file(WRITE "${WORK}/people.csv" "gender,stature,age\nfemale,${stature},30\nMale,,\nfemale,3000,40\n")
  run(1 "${MANIKIN}" generate --model "${MODEL}" --batch "${WORK}/people.csv" --out-dir "${WORK}/out" --format ply)
  expect_match("${err}" "row 3: .*stature = 3000 is outside" "the bad row is named")
  expect_match("${out}" "2 of 3 bodies written" "the summary line")
  foreach(f 1.ply 2.ply summary.csv)
    if(NOT EXISTS "${WORK}/out/${f}")
      message(FATAL_ERROR "generate --batch wrote no ${f}")
    endif()
  endforeach()
  if(EXISTS "${WORK}/out/3.ply")
    message(FATAL_ERROR "generate --batch wrote a body for the refused row")
  endif()
  file(STRINGS "${WORK}/out/summary.csv" lines)
  list(GET lines 0 head)
  expect_match("${head}" "^row,gender,file,[a-z_,]*,stature,[a-z_,]*,error$" "the summary header")
  list(GET lines 1 first)
  expect_match("${first}" "^1,female,.*1\\.ply,[0-9]+\\.[0-9][0-9],.*,$" "the first body's achieved values")
  list(GET lines 3 third)
  expect_match("${third}" "^3,female,,.*,\"[^\"]*stature = 3000 is outside" "the refused row's reason")
  run(0 "${MANIKIN}" info "${WORK}/out/2.ply")
  expect_match("${out}" "watertight +yes\n" "a batch body is closed")

elseif(CASE STREQUAL "generate_errors")
  run(2 "${MANIKIN}" generate --model "${MODEL}" --gender female --tail-length 3)
  expect_match("${err}" "unknown option or size item '--tail-length'" "an unknown flag is named")
  run(1 "${MANIKIN}" generate --model "${MODEL}" --gender female --stature 3000)
  expect_match("${err}" "stature = 3000 is outside the range of the model's female population \\[[0-9.]+, [0-9.]+\\]"
               "an out-of-range value names the item and the range")
  run(2 "${MANIKIN}" generate --model "${MODEL}" --stature ${stature})
  expect_match("${err}" "needs --gender female or male" "a missing gender")
  run(2 "${MANIKIN}" generate --model "${MODEL}" --gender female --blend cubic)
  expect_match("${err}" "--blend must be iic or linear, not 'cubic'" "an unknown blend")
  run(2 "${MANIKIN}" generate --model "${MODEL}" --gender other)
  expect_match("${err}" "not 'other'" "an invalid gender")
  run(2 "${MANIKIN}" generate --model "${MODEL}" --gender female --stature tall)
  expect_match("${err}" "--stature needs a number, not 'tall'" "a non-numeric value")
  run(1 "${MANIKIN}" generate --model "${WORK}/no-such.mnk" --gender female)
  expect_match("${err}" "no model file at .*no-such.mnk\n.*manikin build --population" "a missing model says how to build one")
  run(1 ${CMAKE_COMMAND} -E env "MANIKIN_MODEL=${WORK}/env-model.mnk" "${MANIKIN}" generate --gender female)
  expect_match("${err}" "no model file at .*env-model.mnk" "MANIKIN_MODEL chooses the model")
  run(2 "${MANIKIN}" build -o "${WORK}/m.mnk")
  expect_match("${err}" "needs --population and -o" "build without a population")
  run(2 "${MANIKIN}" build --population p.mnkp -o "${WORK}/m.mnk" --k many)
  run(1 "${MANIKIN}" build --population "${WORK}/no-such.mnkp" -o "${WORK}/m.mnk")
  expect_match("${err}" "cannot build .*m.mnk: .*no-such.mnkp" "a missing population is named")
  run(0 "${MANIKIN}" generate --help)
  run(0 "${MANIKIN}" build --help)
elseif(CASE STREQUAL "build_small")
  # 30 bodies per gender: the fewest a Gaussian over the 28 size items allows.
  set(small --population "${POPULATION}" --k 30 --neighbors 8 --max-per-gender 30)
  run(0 "${MANIKIN}" build ${small} -o "${WORK}/small.mnk")
  expect_match("${err}" "spectra \\[#+\\] [0-9]+/[0-9]+ " "the spectra stage is drawn")
  expect_match("${err}" "manifold female \\[" "the manifold stage is named")
  expect_match("${out}" "small.mnk: shape model written" "the closing line")
  run(0 "${MANIKIN}" model-info "${WORK}/small.mnk")
  expect_match("${out}" "checksums +ok" "the model verifies")
  expect_match("${out}" "build.options = spectrum_k=30 neighbors=8 .*max_samples_per_gender=30" "the options are recorded")
  expect_match("${out}" "female.samples += 30\n" "30 women")
  run(0 "${MANIKIN}" generate --model "${WORK}/small.mnk" --gender male --stature 1750 -o "${WORK}/man.off")
  expect_match("${out}" "\nstature +1750\\.0 +1750\\.0 +[0-9.]+ +[+-][0-4]\\.[0-9] +mm\n" "a body of the new model")
  run(1 "${MANIKIN}" build ${small} --neighbors 2 -o "${WORK}/bad.mnk")
  expect_match("${err}" "neighbors must be >= 4" "an option out of its range")
else()
  message(FATAL_ERROR "unknown CASE '${CASE}'")
endif()
