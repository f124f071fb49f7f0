#!/usr/bin/env bash
# Builds the whole project with AddressSanitizer + UndefinedBehaviorSanitizer (CMakePresets.json:
# preset `asan`, in build-asan/) and runs the whole test suite under it. Any sanitizer report,
# also in a ringtire process that a test starts, aborts that process and fails the run.
#
#   scripts/check-asan.sh
set -euo pipefail
cd "$(dirname "$0")/.."

jobs="$(nproc)"
cmake --preset asan
cmake --build --preset asan -j"${jobs}"
ctest --preset asan -j"${jobs}"
