#!/usr/bin/env bash
# Build the libFuzzer targets (clang++, ASan + UBSan) in build-fuzz/ and run each one for
# FUZZ_SECONDS (default 60) from its seed corpus fuzz/corpus/<target>/. Fails when any target
# finds a crash, a sanitizer report, a leak, a broken property or an input slower than 10 s;
# the input is saved as build-fuzz/artifacts/<target>/crash-* (or timeout-*, leak-*).
#   scripts/fuzz.sh                     all targets, 60 s each
#   FUZZ_SECONDS=30 scripts/fuzz.sh     shorter (CI)
#   scripts/fuzz.sh fuzz_read_msh ...   only these targets
#   FUZZ_JOBS=N                         targets run side by side (default: cores, at most 2)
#   FUZZ_SEED=S FUZZ_RUNS=N             reproducible: libFuzzer seed S and at most N inputs per
#                                       target, FUZZ_RUNS_<target>=N for one target (CI uses
#                                       them, so a clean clone replays the same input sequence
#                                       that passed here; FUZZ_SECONDS still caps the time)
# New inputs found while fuzzing go to build-fuzz/corpus/<target>/ (not committed; copy small,
# interesting ones into fuzz/corpus/ by hand).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-60}
seed_args=()
[ -n "${FUZZ_SEED:-}" ] && seed_args+=(-seed="$FUZZ_SEED")
jobs=${FUZZ_JOBS:-$(nproc)}
((jobs > 2)) && jobs=2
build=build-fuzz
all=(fuzz_read_msh fuzz_read_vtk fuzz_read_vtu fuzz_read_obj fuzz_read_off fuzz_polygon_json
     fuzz_fields_json fuzz_mesh_quad)
targets=("$@")
((${#targets[@]})) || targets=("${all[@]}")

cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DILA_FUZZ=ON -DILA_BUILD_TESTS=OFF -DILA_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$jobs" --target "${targets[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
logs=$build/fuzz-logs
mkdir -p "$logs"

run_one() {  # run_one TARGET: fuzz it, print one summary line, return libFuzzer's status
  local t=$1 rc=0 runs_var="FUZZ_RUNS_$1" extra=("${seed_args[@]}")
  # FUZZ_RUNS_<target> overrides FUZZ_RUNS for one target (slow targets need fewer inputs).
  local runs=${!runs_var:-${FUZZ_RUNS:-}}
  [ -n "$runs" ] && extra+=(-runs="$runs")
  mkdir -p "$build/corpus/$t" "$build/artifacts/$t"
  TMPDIR=$build/artifacts/$t "$build/fuzz/$t" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 "${extra[@]}" \
    -artifact_prefix="$build/artifacts/$t/" "$build/corpus/$t" "fuzz/corpus/$t" \
    >"$logs/$t.log" 2>&1 || rc=$?
  local execs rate
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$logs/$t.log" | tail -n 1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$logs/$t.log" | tail -n 1)
  if [ "$rc" = 0 ]; then
    printf 'ok    %-18s %4ss %10s runs %7s/s\n' "$t" "$seconds" "${execs:-?}" "${rate:-?}"
  else
    printf 'FAIL  %-18s exit %s after %s runs; see %s\n' "$t" "$rc" "${execs:-?}" "$logs/$t.log"
    grep -E "ERROR: |SUMMARY: |fuzz property broken|Test unit written" "$logs/$t.log" | head -n 8 |
      sed 's/^/      /'
  fi
  return "$rc"
}

fail=0
pids=()
names=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  names+=("$t")
  if ((${#pids[@]} >= jobs)); then
    wait "${pids[0]}" || fail=1
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || fail=1; done
if [ "$fail" != 0 ]; then
  echo "fuzz: crash found (inputs in $build/artifacts/)"
  exit 1
fi
echo "fuzz: no crash in ${#targets[@]} targets x ${seconds} s"
