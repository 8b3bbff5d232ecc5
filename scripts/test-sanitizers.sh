#!/usr/bin/env bash
# The test suite under the sanitizers, as CI runs it after the regular suite:
#   1. every CTest test in the debug-asan preset (AddressSanitizer + UndefinedBehaviorSanitizer,
#      leak checking on), except the tests named in asan_skip below, each with its reason;
#   2. the tests that run threads (synthesizers sharing a model, the population build, the IIC
#      decoders, the model build's spectra, lazy verification, concurrent measuring) in the tsan
#      preset (ThreadSanitizer), building only what they need.
# Any sanitizer report fails the test it happens in. Suppressions (scripts/sanitizers/) cover
# only reports inside the uninstrumented Fortran/C libraries (ARPACK, OpenBLAS, CHOLMOD, gomp).
# Prints the build and test time of each stage: wall, and user + sys CPU (on a loaded machine
# the CPU time over the cores is the better estimate of a quiet run).
#   usage: scripts/test-sanitizers.sh [asan|tsan]...   (default: both)
# Environment: MANIKIN_SHARED_DIR (default ../shared).
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
shared=$(cd "${MANIKIN_SHARED_DIR:-$src/../shared}" && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
stages=${*:-asan tsan}
supp=$src/scripts/sanitizers

# Tests left out of the ASan run, with the reason (a regex for ctest -E). Not built in that tree
# at all (CMakeLists.txt): the bindings and their SDK examples (the JVM, Mono and Rust hosts
# would need the ASan runtime preloaded into a runtime that is not instrumented) and the install
# test (its consumer project would need the sanitizer flags too).
# The heavy numeric end-to-end tests after the ABI guard fit, adjust or synthesize many bodies and
# take 10-40 times as long under ASan at -O1 as in Release (docs/testing.md has the figures); the
# Release stage builds their programs and runs them (tests/CMakeLists.txt), and under ASan the
# same code runs in the lighter tests named with each. The check below the list fails the run if
# one of them is not a test of the Release tree, so that none of them runs nowhere.
asan_skip=(
  'abi\.guard'  # compares the Release library's full debug info with abi/; this build has line tables only
  '^ShapeModel\.|^Synthesizer\.'  # shape_model_tests, four small model builds (164-180 s each under ASan): capi.shape_model_fixture builds that model under ASan, capi.capi_synth_test synthesizes on it
  '^eval\.synthesis_ci$'  # the CI-sized evaluation's synthesis, 34 s in Release: capi.capi_synth_test, SynthesizerStages.*
  '^CiRun\.FiftyTestPeople'  # holds the evaluation to a speed bound (30 s) that means nothing on an instrumented build
  '^Fit20\.'  # 20 fits against the recorded per-item bounds (276 s under ASan): BodyFitter.*, PopulationBuilder.BuildsResumesAndStops
  '^PopulationBuilder\.TheProtocolAdjustmentBringsTheBodiesNearerTheirPeople$'  # 228 s under ASan: the other PopulationBuilder.* tests, TemplateAdjust.*
  '^TemplateAdjust\.EachItemAloneOntoPlusMinusTwoSdIsReachedOrReported$'  # every item to +-2 SD, 25 s in Release: the other TemplateAdjust.*, AdjustHostile.*, AdjustCApi.*
  # The times below are ctest's in the ASan run of 2026-12-17 21:00 UTC (ctest -j2 beside another
  # build: about twice a quiet run's; cli_adjust_conflict took 130 s there and 50 s alone).
  '^PopulationBuilder\.AnAdjustedBuildOnTwoThreadsEqualsOneOnOneThread$'  # 183 s: an adjusted build on 1 and 2 threads, for TSan (which runs it); under ASan PopulationBuilder.BuildsResumesAndStops, TemplateAdjust.*
  '^cli_build_small$'  # 147 s, a model build through the tool: capi.shape_model_fixture builds the same model under ASan (mnk_model_build), cli_build_unwritable runs the command's own code
  '^cli_build_disk_full$'  # 123 s, the same build until the disk fills: cli_build_unwritable, cli_batch_disk_full, PopulationCrashSafety.* (the writers' error paths) under ASan
  '^cli_adjust_(conflict|protocol|alias)$'  # 130, 24 and 22 s, the adjuster through the tool: cli_adjust, cli_adjust_given_twice, AdjustConflict.ATargetFarBeyondThePopulationIsInfeasibleAndSaysHowFar, TemplateAdjust.*
  '^AdjustConflict\.ContradictoryTargetsGiveAReportNotAWrongBody$'  # 52 s: AdjustConflict.ATargetFarBeyondThePopulationIsInfeasibleAndSaysHowFar reports under ASan
  '^AdjustCApi\.AnUnreachedRequestKeepsItsBodyUnlessPartialIsAllowed$'  # 45 s: the other AdjustCApi.* under ASan
  '^PopulationCrashSafety\.TwentyKillsAtRandomPointsThenResumeGiveTheUninterruptedFile$'  # 46 s, 20 killed builds: PopulationCrashSafety.DiskFull* resume under ASan
  '^cli_gltf_export$'  # 66 s, a synthesis and a seated pose through the tool, then the glTF validator: BodyExport.*, GltfScene.* write the same files under ASan
  # The times below are ctest's in the ASan run of 2026-12-18 00:50 UTC (a quiet machine).
  '^ScanFitter\.RoughRegistrationBringsTheTemplateTowardsAnotherBody$'  # 66 s: a tetgen ED-graph registration, off by default; ScanFitter.ProxyMeshVirtualScanOfAnotherBody and Tetrahedralize.* under ASan
  '^SpectrumProportionality\.MdsIsMoreLinearThanLaplaceBeltrami'  # 50 and 33 s, MDS and Laplace-Beltrami spectra (k = 30) of 5 bodies along each of 3 pairs: Spectrum.*, SlicedEigensolver.* solve the same operators under ASan
)

# The threaded tests (ctest -R) and the targets they need; the fixtures they require
# (capi.shape_model_fixture, the model fixture) are added by ctest itself. The gtest ones are all
# in one program in this tree, threaded_tests (tests/CMakeLists.txt). The population build's
# threads under the protocol adjustment are checked by the light
# PopulationBuilder.AnAdjustedBuildOnTwoThreadsEqualsOneOnOneThread (2 steps); the full
# PopulationBuilder.TheProtocolAdjustmentBringsTheBodiesNearerTheirPeople (25 steps, its
# assertions about accuracy, 1,198 s under TSan) runs in the Release stage.
tsan_tests='capi\.capi_synth_test|capi\.capi_model_test|capi\.capi_conventions_test|PopulationBuilder\.(BuildsResumesAndStops|AnUnfittableSubjectIsLeftOutAndListedAndTheBuildGoesOn|AnAdjustedBuildOnTwoThreadsEqualsOneOnOneThread)$|IicDecode\.DecodersSharingATopologyRunInParallel|ModelFile\.LazyVerificationIsThreadSafe|LazyFloatMatrix\.ConcurrentFirstUsesDecodeOnce|GaussianCompletion\.ConcurrentFirstUsesGiveTheSerialValues|RetryableOnce\.|SymmetricEigs\.SolvesFromSeveralThreadsAgree|Robustness\.ConcurrentMeasurementsAreIdenticalAndDeterministic|capi\.shape_model_fixture'
tsan_targets=(threaded_tests capi_synth_test capi_model_test capi_conventions_test shape_model_fixture model_fixture)

# The small shape model's population (the fixture capi.shape_model_file): read from the Release
# tree when scripts/test.sh has just made it there, rather than fitted again under the sanitizer
# (882 s under ASan; MANIKIN_TEST_SHAPE_POPULATION_FROM, tests/CMakeLists.txt). Run alone, the
# stages fit it themselves.
release_population=${MANIKIN_BUILD_DIR:-$src/build}/tests/small-shape-population.mnkp
[ -f "$release_population" ] || release_population=""

report=()

timed() {  # label command... : runs it, adds "label: W s wall, C s CPU" to the report
  local label=$1 t
  shift
  { t=$( { TIMEFORMAT="%R %U %S"; time "$@" >&3 2>&4; } 2>&1 ); } 3>&1 4>&2
  report+=("$(awk -v l="$label" '{printf "%s: %.0f s wall, %.0f s CPU (user + sys)", l, $1, $2 + $3}' <<<"$t")")
}

run_stage() {  # name preset ctest-args... ; builds targets from $targets (empty: all)
  local name=$1 preset=$2; shift 2
  local build=$src/build-$name
  (cd "$src" && cmake --preset "$preset" -DMANIKIN_SHARED_DIR="$shared" \
                -DMANIKIN_TEST_SHAPE_POPULATION_FROM="$release_population" >/dev/null)
  # shellcheck disable=SC2086
  timed "$name build" cmake --build "$build" -j"$jobs" ${targets:+--target $targets}
  timed "$name tests" ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 1800 "$@"
}

for stage in $stages; do
  case $stage in
    asan)
      release_tree=${MANIKIN_BUILD_DIR:-$src/build}
      if [ -f "$release_tree/CTestTestfile.cmake" ]; then
        for pattern in "${asan_skip[@]}"; do
          ctest --test-dir "$release_tree" -N -R "$pattern" | grep -q '^Total Tests: [1-9]' || {
            echo "asan_skip '$pattern' is no test of the Release tree $release_tree: it would run nowhere" >&2
            exit 1
          }
        done
      else
        echo "note: no Release tree at $release_tree; the tests in asan_skip run in neither stage here" >&2
      fi
      export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1"
      export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
      export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
      skip=()
      [ ${#asan_skip[@]} -eq 0 ] || skip=(-E "$(IFS='|'; echo "${asan_skip[*]}")")
      targets="" run_stage asan debug-asan "${skip[@]}"
      ;;
    tsan)
      # CHOLMOD's OpenMP (libgomp) synchronizes in ways TSan cannot see; one OpenMP thread keeps
      # the reports to the project's own threads. OpenBLAS is the serial build (install-deps.sh).
      export OMP_NUM_THREADS=1
      export TSAN_OPTIONS="suppressions=$supp/tsan.supp:halt_on_error=1:second_deadlock_stack=1"
      targets="${tsan_targets[*]}" run_stage tsan tsan -R "$tsan_tests"
      ;;
    *) echo "unknown stage '$stage' (asan or tsan)" >&2; exit 2 ;;
  esac
done
printf 'sanitizers: %s\n' "${report[@]}"
