#!/usr/bin/env bash
# Builds the fuzz targets (tests/fuzz, docs/reliability.md) with clang, libFuzzer, AddressSanitizer
# and UndefinedBehaviorSanitizer into build-fuzz/, then runs each for SECONDS (default 20) on its
# seeds: tests/fuzz/corpus/<target>, the kept inputs of tests/fuzz/regressions/<target>, the CLI
# tests' scenes and the files of ../shared/data, and what earlier runs here added to
# build-fuzz/corpus/<target>. Any finding (a crash, a sanitizer report, an exception that escapes a
# reader, a broken invariant, a leak, an input slower than 10 s or a single allocation over 2 GiB)
# fails the run; its input is in build-fuzz/findings/<target>/ and its log in build-fuzz/logs/.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     (default: every target)
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${1:-20}"
shift || true
all_targets=(scene scene_prepare cyhair usc obj ply hid_descriptor pen_report recording input_script)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")

# clang 14 and its libFuzzer runtime (Debian 12), next to what scripts/build.sh installs.
source scripts/packages.sh
install_packages clang-14 libclang-rt-14-dev

out=build-fuzz
CC=clang-14 CXX=clang++-14 HAIRSKETCH_BUILD_TARGET=hs_fuzzers \
  scripts/build.sh "$out" -DHAIRSKETCH_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo

# Seeds that live outside tests/fuzz, copied where libFuzzer reads folders (it runs a file given
# on its command line once instead of fuzzing).
shared=../shared/data
declare -A extra=([scene]="tests/cli/*.json" [scene_prepare]="tests/cli/*.json" [cyhair]="$shared/Bangs_100.hair"
                  [obj]="$shared/demosthenes-low-res.obj" [ply]="$shared/Bangs_head.ply")

export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=()
for t in "${targets[@]}"; do
  [ -x "$out/tests/fuzz/hs_fuzz_$t" ] || { echo "no fuzz target $t (targets: ${all_targets[*]})"; exit 2; }
  mkdir -p "$out/corpus/$t" "$out/seeds/$t" "$out/findings/$t" "$out/logs"
  for f in ${extra[$t]:-}; do [ -f "$f" ] && cp "$f" "$out/seeds/$t/"; done
  inputs=$t
  [ "$t" = scene_prepare ] && inputs=scene # the same files as scene
  dict=()
  [ -f "tests/fuzz/$inputs.dict" ] && dict=(-dict="tests/fuzz/$inputs.dict")
  log="$out/logs/$t.log"
  echo "== fuzz $t for ${seconds}s"
  status=0
  # The first folder takes what the run finds; libFuzzer refuses a folder that does not exist.
  folders=("$out/corpus/$t")
  for d in "tests/fuzz/corpus/$inputs" "tests/fuzz/regressions/$inputs" "$out/seeds/$t"; do
    [ -d "$d" ] && folders+=("$d")
  done
  "$out/tests/fuzz/hs_fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$out/findings/$t/" "${dict[@]}" "${folders[@]}" >"$log" 2>&1 || status=$?
  runs=$(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  if [ "$status" -ne 0 ]; then
    echo "   FINDING (exit $status) after $runs runs: input in $out/findings/$t/, log $log"
    grep -E 'ERROR|SUMMARY|terminate called|what\(\)|Test unit written' "$log" | head -20 | sed 's/^/   /'
    failed+=("$t")
  else
    echo "   $runs runs, nothing found; corpus $(ls "$out/corpus/$t" | wc -l) inputs"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzzing found something in: ${failed[*]}"
  exit 1
fi
echo "fuzzing: ${#targets[@]} targets, ${seconds}s each, nothing found"
