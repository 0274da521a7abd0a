#!/usr/bin/env bash
# Longer libFuzzer runs than CI's (tests/fuzz, docs/TESTING.md): builds the fuzz targets with
# clang-14, ASan and UBSan into ./build-fuzz (BL_FUZZ_BUILD_DIR overrides) and runs each target
# for SECONDS (default 600) on BL_JOBS (default 2) workers, growing its corpus in
# build-fuzz/tests/fuzz/corpus_<name>/. Exits non-zero if any target finds a crash, a sanitizer
# report or a broken invariant; the input that did it is in build-fuzz/tests/fuzz/fuzz-artifacts/.
#
#   ./ci/fuzz.sh                 # both targets, 10 minutes each
#   SECONDS_EACH=3600 ./ci/fuzz.sh atlas_file
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BL_FUZZ_BUILD_DIR:-build-fuzz}
seconds=${SECONDS_EACH:-600}
jobs=${BL_JOBS:-2}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene_json atlas_file)
./ci/build-fuzz.sh "$build_dir"
dir=$build_dir/tests/fuzz
status=0
for t in "${targets[@]}"; do
  seeds=(tests/fuzz/corpus/"$t")
  [ "$t" = scene_json ] && seeds+=(scenes)
  echo "== fuzz_$t: ${seconds} s on $jobs workers"
  if ! "$dir/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -jobs="$jobs" -workers="$jobs" -artifact_prefix="$dir/fuzz-artifacts/" \
        "$dir/corpus_$t" "${seeds[@]}" > "$dir/fuzz_$t.log" 2>&1; then
    status=1
    echo "fuzz_$t: FAILED (log: $dir/fuzz_$t.log; inputs: $dir/fuzz-artifacts/)"
  fi
  # -jobs writes one fuzz-N.log per job; the executions add up over them.
  cat "$dir"/fuzz-*.log "$dir/fuzz_$t.log" 2>/dev/null | awk '/stat::number_of_executed_units/ {n += $2}
      END { printf "fuzz_'"$t"': %d executions\n", n }'
  rm -f "$dir"/fuzz-*.log
done
exit $status
