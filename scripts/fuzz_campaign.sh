#!/usr/bin/env bash
# Fuzz every libFuzzer target in build-fuzz/fuzz/ for SECONDS each, PARALLEL at a time, at the
# lowest CPU priority so that it can share a workstation. Each target keeps its growing corpus in
# build-fuzz/corpus-long/<target>/, findings in build-fuzz/artifacts/<target>/, and a log with
# libFuzzer's final statistics (executions, coverage, peak memory) in build-fuzz/logs/<target>.log.
# A summary line per target goes to stdout when it ends.
#
#   scripts/fuzz_campaign.sh [SECONDS=1800] [PARALLEL=2] [TARGET ...]
set -uo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-1800}
parallel=${2:-2}
shift $(($# < 2 ? $# : 2))
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for fuzzer in build-fuzz/fuzz/fuzz_*; do targets+=("$(basename "$fuzzer")"); done
fi
mkdir -p build-fuzz/logs

fuzz_one() {
  local target=$1 corpus=build-fuzz/corpus-long/$1 artifacts=build-fuzz/artifacts/$1/
  mkdir -p "$corpus" "$artifacts"
  local started
  started=$(date +%s)
  : >"build-fuzz/logs/$target.log"
  # The user CPU seconds show how much of the wall time the target really ran when shared.
  # libFuzzer stops at its first finding: start it again on the grown corpus until the time is
  # used up, so one finding does not end the campaign of its target. The timeout is generous
  # because a niced target can wait long for the CPU; replay a timeout at full priority to see
  # whether it is real.
  local left=$seconds runs_total=0 cpu_total=0 rc=0
  while [ "$left" -gt 0 ]; do
    local round_start
    round_start=$(date +%s)
    /usr/bin/time -o "build-fuzz/logs/$target.time" -f '%U' nice -n 19 "build-fuzz/fuzz/$target" \
      "$corpus" "fuzz/corpus/$target" -max_total_time="$left" -rss_limit_mb=2048 -timeout=120 \
      -print_final_stats=1 -artifact_prefix="$artifacts" >>"build-fuzz/logs/$target.log" 2>&1
    local status=$?
    [ "$status" -gt "$rc" ] && rc=$status
    cpu_total=$(echo "$cpu_total + $(tail -1 "build-fuzz/logs/$target.time")" | bc)
    runs_total=$((runs_total + $(grep -o 'number_of_executed_units: *[0-9]*' \
      "build-fuzz/logs/$target.log" | tail -1 | grep -o '[0-9]*$')))
    local took=$(($(date +%s) - round_start))
    left=$((left - took))
    [ "$took" -lt 2 ] && break  # failing at once (a crash in the seed corpus): no point looping
  done
  echo "$target rc=$rc wall=$(($(date +%s) - started))s cpu=${cpu_total}s execs=$runs_total" \
       "corpus=$(ls "$corpus" | wc -l) findings=$(ls "$artifacts" | wc -l)"
}

running=0
for target in "${targets[@]}"; do
  fuzz_one "$target" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel" ]; then wait -n; running=$((running - 1)); fi
done
wait
