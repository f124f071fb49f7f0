#!/usr/bin/env bash
# Fuzzes the input parsers with libFuzzer (tests/fuzz/README.md). Builds the harnesses with clang
# in build-fuzz/ (every library instrumented, ASan + UBSan), then runs each target for
# SECONDS_PER_TARGET seconds on one worker, two targets at a time, and prints per target the
# executions, exec/s and the final coverage (libFuzzer's cov: and ft:). Exits non-zero when a
# target found an input that crashes, leaks, times out or runs out of memory, naming the input.
#
#   scripts/fuzz.sh              60 s per target: about 3 minutes of fuzzing after the build
#   scripts/fuzz.sh 600          10 minutes per target
#   FUZZ_TARGETS="fuzz_sweep_spec fuzz_params_toml" scripts/fuzz.sh 300
#   FUZZ_PARALLEL=1 scripts/fuzz.sh                 one target at a time (default 2)
#
# The working corpus of each target is build-fuzz/corpus/TARGET (the committed seeds of
# tests/fuzz/corpus/TARGET plus the seeds made here; it grows from run to run), the findings go to
# build-fuzz/artifacts/TARGET/, the logs to build-fuzz/logs/TARGET.log: a run never writes the
# repository. A finding is replayed with build-fuzz/tests/fuzz/TARGET FILE; minimised with
# build-fuzz/tests/fuzz/TARGET -minimize_crash=1 -runs=100000 FILE, and kept as a regression test in
# tests/fuzz/regressions/TARGET/.
set -euo pipefail

seconds=${1:-60}
if ! [[ $seconds =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: scripts/fuzz.sh [SECONDS_PER_TARGET]  (a positive integer, default 60)" >&2
  exit 2
fi
parallel=${FUZZ_PARALLEL:-2}  # targets run at the same time (one core each)
timeout_s=10                   # an input that runs longer is a finding (libFuzzer -timeout)
rss_limit_mb=2048              # so is one that needs more memory (-rss_limit_mb, -malloc_limit_mb)

cd "$(dirname "$0")/.."
src=$PWD
build=$src/build-fuzz
start_s=$SECONDS

# ---- build --------------------------------------------------------------------------------------
# -O1 -g without NDEBUG: assertions stay on, stacks stay readable.
mkdir -p "$build"
CC=clang CXX=clang++ cmake -S . -B "$build" -DRINGTIRE_FUZZ=ON -DBUILD_TESTING=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" >"$build/configure.log" \
  || { cat "$build/configure.log"; exit 1; }
# The generated version header first: ringtire_reports includes it but does not depend on it.
cmake --build "$build" --target ringtire_version
cmake --build "$build" --target fuzzers -j"$(nproc)"
build_s=$((SECONDS - start_s))

if [ -n "${FUZZ_TARGETS:-}" ]; then
  read -r -a targets <<<"$FUZZ_TARGETS"
else
  targets=()
  for f in tests/fuzz/fuzz_*.cc; do targets+=("$(basename "$f" .cc)"); done
fi

# ---- seeds --------------------------------------------------------------------------------------
mkdir -p "$build/logs" "$build/tmp"
# The harnesses' temporary files (the shard files of fuzz_sweep_merge): in memory when possible,
# where the merge's fsync costs nothing.
tmp=$(mktemp -d /dev/shm/ringtire-fuzz.XXXXXX 2>/dev/null || mktemp -d "$build/tmp/XXXXXX")
trap 'rm -rf "$tmp"' EXIT
for t in "${targets[@]}"; do
  [ -x "$build/tests/fuzz/$t" ] || { echo "fuzz: no harness '$t' (tests/fuzz/$t.cc)" >&2; exit 2; }
  mkdir -p "$build/corpus/$t"
  cp tests/fuzz/corpus/"$t"/* "$build/corpus/$t/"
done
for t in "${targets[@]}"; do
  case $t in
    fuzz_sweep_spec)  # the example sweeps
      for f in sweeps/examples/*.toml; do cp "$f" "$build/corpus/$t/example-$(basename "$f")"; done
      ;;
    fuzz_report_diff_csv)  # real report CSVs (their first 40 lines: small inputs run fast), each
      # against itself and against one changed value (awk reads to the end: no SIGPIPE for zcat)
      for name in fig-3.6a fig-5.3 fig-6.2a fig-X.1 table-3.2 table-X.1; do
        zcat "tests/baseline/$name.csv.gz" | awk 'NR <= 40' >"$build/tmp/a.csv"
        awk '/^#/ { print; next } { if (++n == 3) sub(/[0-9]$/, $0 ~ /9$/ ? "1" : "9"); print }' \
          "$build/tmp/a.csv" >"$build/tmp/b.csv"
        { cat "$build/tmp/a.csv"; printf '\0'; cat "$build/tmp/a.csv"; } >"$build/corpus/$t/$name-same"
        { cat "$build/tmp/a.csv"; printf '\0'; cat "$build/tmp/b.csv"; } >"$build/corpus/$t/$name-changed"
      done
      ;;
  esac
done

# ---- fuzzing ------------------------------------------------------------------------------------
run_target() {
  local t=$1
  local args=(-max_total_time="$seconds" -print_final_stats=1 -timeout="$timeout_s"
              -rss_limit_mb="$rss_limit_mb" -artifact_prefix="$build/artifacts/$t/")
  [ -f "tests/fuzz/$t.dict" ] && args+=(-dict="tests/fuzz/$t.dict")
  rm -rf "$build/artifacts/$t" "$build/logs/$t.rc"
  mkdir -p "$build/artifacts/$t"
  local rc=0
  TMPDIR="$tmp" UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/tests/fuzz/$t" "${args[@]}" "$build/corpus/$t" >"$build/logs/$t.log" 2>&1 || rc=$?
  echo "$rc" >"$build/logs/$t.rc"
}

echo "fuzz: ${#targets[@]} targets, ${seconds} s each, $parallel at a time (build: ${build_s} s)"
running=0
for t in "${targets[@]}"; do
  run_target "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel" ]; then
    wait -n
    running=$((running - 1))
  fi
done
wait

# ---- summary ------------------------------------------------------------------------------------
stat() {  # stat NAME LOG: a value of -print_final_stats
  sed -n "s/^stat::$1: *//p" "$2" | tail -n 1
}
failed=0
printf '\n%-22s %12s %9s %7s %8s %8s  %s\n' target executions exec/s cov ft rss_mb result
for t in "${targets[@]}"; do
  log=$build/logs/$t.log
  rc=$(cat "$build/logs/$t.rc" 2>/dev/null || echo killed)
  last=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -n 1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  findings=$(find "$build/artifacts/$t" -type f ! -name 'slow-unit-*' | sort)
  result=ok
  if [ "$rc" != 0 ] || [ -n "$findings" ]; then
    result="FAILED (exit $rc)"
    failed=1
  fi
  printf '%-22s %12s %9s %7s %8s %8s  %s\n' "$t" "$(stat number_of_executed_units "$log")" \
    "$(stat average_exec_per_sec "$log")" "${cov:-?}" "${ft:-?}" "$(stat peak_rss_mb "$log")" "$result"
done
for t in "${targets[@]}"; do
  rc=$(cat "$build/logs/$t.rc" 2>/dev/null || echo killed)
  findings=$(find "$build/artifacts/$t" -type f ! -name 'slow-unit-*' | sort)
  [ "$rc" = 0 ] && [ -z "$findings" ] && continue
  echo
  echo "==== $t: exit $rc; log $build/logs/$t.log"
  grep -E '^==[0-9]+==ERROR|^SUMMARY|runtime error|terminate called|ALARM|out-of-memory|^    #[0-9]+ ' \
    "$build/logs/$t.log" | head -n 40 || true
  for f in $findings; do
    echo "crashing input: $f"
    echo "  replay: $build/tests/fuzz/$t $f"
  done
  echo "  (a leak's allocation stack through a library without frame pointers:"
  echo "   ASAN_OPTIONS=fast_unwind_on_malloc=0 before the replay command)"
  [ -n "$findings" ] || echo "no input was written; see the log"
done
echo
echo "fuzz: total $((SECONDS - start_s)) s (build ${build_s} s)"
exit "$failed"
