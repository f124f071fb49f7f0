#!/usr/bin/env bash
# The whole test suite, in three stages, as CI runs it (.ci/run):
#   release  the Release build (build/) and its ctest suite: the thesis references, the
#            bad-input catalog, the fault-injection tests, the replay of every fuzz corpus;
#   asan     the same suite built with AddressSanitizer + UndefinedBehaviorSanitizer
#            (build-asan/, scripts/check-asan.sh): any report fails it;
#   fuzz     every libFuzzer harness of tests/fuzz for RINGTIRE_FUZZ_SECONDS (default 60) each
#            (build-fuzz/, scripts/fuzz.sh): a crash, leak, UB, timeout or OOM fails it.
#
#   scripts/test-all.sh                 all three stages
#   scripts/test-all.sh release         one stage (or several, in the order given)
set -euo pipefail
cd "$(dirname "$0")/.."

stages=("$@")
if [ ${#stages[@]} -eq 0 ]; then stages=(release asan fuzz); fi
jobs="$(nproc)"
for stage in "${stages[@]}"; do
  start=$(date +%s)
  echo "== test-all: stage ${stage}"
  case "${stage}" in
    release)
      cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
      cmake --build build -j"${jobs}"
      ctest --test-dir build --output-on-failure -j"${jobs}"
      ;;
    asan) scripts/check-asan.sh ;;
    fuzz) scripts/fuzz.sh "${RINGTIRE_FUZZ_SECONDS:-60}" ;;
    *)
      echo "test-all: unknown stage '${stage}' (release, asan, fuzz)" >&2
      exit 2
      ;;
  esac
  echo "== test-all: stage ${stage} passed in $(( $(date +%s) - start )) s"
done
