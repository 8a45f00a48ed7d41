#!/usr/bin/env bash
# Fuzzes the scenario, brain, motor-file and URDF loaders with libFuzzer (clang, with ASan and
# UBSan), seeded with the shipped files and with every input that ever crashed a loader.
#   tools/fuzz.sh                    15 s per loader (what CI runs)
#   tools/fuzz.sh --seconds 3600     a longer run; the corpus grows in build-fuzz/corpus/
#   tools/fuzz.sh --only urdf        one loader
# Refusals without a line are counted (each loader's unlocated-<loader>.txt in build-fuzz/).
#   tools/fuzz.sh --no-build         fuzz what build-fuzz/ holds
# A crash stops the run with the input in build-fuzz/crashes/; once fixed, keep the input as a
# regression case in tests/fuzz/regressions/<loader>/ (the unit tests load each of them too).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=15 only="" build=1
while (($#)); do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --no-build) build=0; shift ;;
    *) echo "usage: tools/fuzz.sh [--seconds S] [--only scenario|brain|motion|urdf|sdf] [--no-build]" >&2; exit 2 ;;
  esac
done

if ((build)); then
  cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
    -DNEUROLOOP_FUZZ=ON -DNEUROLOOP_TESTS=OFF -DNEUROLOOP_BENCH=OFF -DNEUROLOOP_NATIVE=OFF >/dev/null
  cmake --build build-fuzz -j"$(nproc)" --target fuzz_scenario fuzz_brain fuzz_motion fuzz_urdf fuzz_sdf
fi

seeds_of() {
  case "$1" in
    scenario) ls scenes/*.yaml ;;
    brain) ls brains/*.yaml brains/reference/*.yaml ;;
    motion) ls models/*/motions.yaml ;;
    urdf) ls models/*/*.urdf ;;
    sdf) ls models/*/*.sdf ;;
  esac
}

mkdir -p build-fuzz/crashes
export ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for loader in scenario brain motion urdf sdf; do
  [ -n "$only" ] && [ "$only" != "$loader" ] && continue
  corpus=build-fuzz/corpus/$loader seeds=build-fuzz/seeds/$loader
  rm -f build-fuzz/crashes/"$loader"-*
  mkdir -p "$corpus" "$seeds"
  seeds_of "$loader" | xargs -I{} cp {} "$seeds/"
  regressions=tests/fuzz/regressions/$loader
  [ -d "$regressions" ] && cp "$regressions"/* "$seeds/" 2>/dev/null || true
  echo "== fuzz_$loader: ${seconds} s =="
  unlocated=build-fuzz/unlocated-$loader.txt
  rm -f "$unlocated"
  NEUROLOOP_FUZZ_UNLOCATED="$unlocated" build-fuzz/tests/fuzz/fuzz_$loader "$corpus" "$seeds" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="build-fuzz/crashes/$loader-" 2>&1 |
    grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss|==[0-9]+==ERROR|SUMMARY|artifact_prefix|Test unit written)" || true
  # the fuzzer's status is lost in the pipe: a crash leaves its input behind
  if compgen -G "build-fuzz/crashes/$loader-*" >/dev/null; then echo "fuzz_$loader: crashed, inputs in build-fuzz/crashes/" >&2; exit 1; fi
  echo "fuzz_$loader: $( [ -f "$unlocated" ] && wc -l < "$unlocated" || echo 0) refusals without a line (in $unlocated)"
done
