#!/usr/bin/env bash
# Installs what is missing, builds seaload and its tests, and runs the whole test suite (ctest).
#   bash scripts/test.sh              Release build in build/
#   bash scripts/test.sh --sanitize   AddressSanitizer + UndefinedBehaviorSanitizer build in build-sanitize/
# SEALOAD_WERROR=ON in the environment turns compiler warnings into errors (CI sets it).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build
flags=(-DCMAKE_BUILD_TYPE=Release -DSEALOAD_SANITIZE=OFF)
case "${1:-}" in
  "") ;;
  --sanitize) dir=build-sanitize; flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DSEALOAD_SANITIZE=ON) ;;
  *) echo "usage: bash scripts/test.sh [--sanitize]" >&2; exit 2 ;;
esac
bash scripts/setup.sh
flags+=(-DSEALOAD_WARNINGS_AS_ERRORS="${SEALOAD_WERROR:-OFF}")
cmake -S . -B "$dir" "${flags[@]}" >/dev/null
cmake --build "$dir" -j"$(nproc)"
cd "$dir"
ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions="$PWD/../tests/lsan.supp":print_suppressions=0 ctest --output-on-failure -j"$(nproc)"
