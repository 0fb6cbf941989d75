#!/usr/bin/env bash
# Installs what is missing, builds seaload and its tests, and runs the whole test suite (ctest).
#   bash scripts/test.sh              Release build in build/
#   bash scripts/test.sh --sanitize   AddressSanitizer + UndefinedBehaviorSanitizer build in build-sanitize/
# SEALOAD_WERROR=ON in the environment turns compiler warnings into errors (CI sets it).
#
# The sanitized build is made at -O1 with line tables only (-g1: ASan's reports keep file and line)
# and without the benchmark programs: at -O2 -g its translation units took 2-4 times as long to
# compile and the whole run 65 minutes on 2 cores. It leaves out the suite's slowest end-to-end
# tests (each over 8 s in the Release build), whose code the shorter ones run through as well.
# No test may take over 10 minutes (a hang must not eat CI's limit).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build
flags=(-DCMAKE_BUILD_TYPE=Release -DSEALOAD_SANITIZE=OFF)
skip=()
case "${1:-}" in
  "") ;;
  --sanitize)
    dir=build-sanitize
    flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DSEALOAD_SANITIZE=ON -DSEALOAD_BUILD_BENCH=OFF)
    skip=(EncounterGrid.MotionsAndLoadsAtSpeedMatchTheExactSolveWithFewerPanelSolves
          TranslatingPulsating.TheClosedFormInWavenumberAgreesWithTheReference
          Hemisphere.AgreesWithHulmeFromLongToShortWaves
          Hemisphere.SameMeshAccuracyWithTheSolverSurface
          BemFiniteDepth.BottomMountedCylinderMatchesMcCamyFuchs
          SectionalLoads.FromTheTranslatingPulsatingSolve
          DesignWaveStudy.TheWavesResponseIsTheDesignValueAndItsPressuresGiveTheCutLoad
          ResponseStudy.ForwardSpeedByTheTranslatingPulsatingSourceComparedWithTheEncounterMethod
          ResponseStudy.LongTermStatisticsWithRaosPerSeaState
          ResponseStudy.TheEncounterGridAndItsResultsDoNotDependOnTheCache
          SearchStudy.PolarsFromTheGridMatchTheDesignTableAtTheStudysHeadingsAndSpeeds
          SearchStudy.ReachesTheBruteForceMaximumOfAResponseWithSeveralLocalMaxima
          StructureStudy.TheShippedHydroelasticStudyRunsOnACoarserMesh)
    ;;
  *) echo "usage: bash scripts/test.sh [--sanitize]" >&2; exit 2 ;;
esac
bash scripts/setup.sh
flags+=(-DSEALOAD_WARNINGS_AS_ERRORS="${SEALOAD_WERROR:-OFF}")
cmake -S . -B "$dir" "${flags[@]}" >/dev/null
cmake --build "$dir" -j"$(nproc)"
cd "$dir"
exclude=()
if ((${#skip[@]})); then
  exclude=(-E "^($(IFS='|'; echo "${skip[*]}"))\$")
fi
ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions="$PWD/../tests/lsan.supp":print_suppressions=0 ctest --output-on-failure --timeout 600 -j"$(nproc)" "${exclude[@]}"
