#!/usr/bin/env bash
# End-to-end scaling run (issue 4): the benchmark tree at 10k, 100k and 1M points (10M with
# --with-10m) as binary PLY, skeletonized by the command line as a user runs it, with 1 and 2
# threads. Prints Markdown tables: wall time and peak memory of the CLI, per-stage times of the
# same run through geoskel_stage_times, the kNN graph alone, and the ratios the issue asks for.
# Every timing is the minimum of --repeat runs (the machine is shared). See README.md.
set -euo pipefail

usage() {
  cat <<'USAGE'
usage: bench/perf/scaling.sh [--build DIR] [--work DIR] [--sizes "N ..."] [--with-10m]
                             [--threads "T ..."] [--repeat R]
  --build DIR    build folder with geoskel and bench/perf/ (default: build)
  --work DIR     where the clouds and outputs go (default: /tmp/geoskel-scaling); clouds are
                 generated once and reused
  --sizes LIST   point counts (default: "10000 100000 1000000")
  --with-10m     also 10,000,000 points (about 3 GB of memory and several minutes a run)
  --threads LIST thread counts (default: "1 2")
  --repeat R     runs per timing, the minimum is reported (default: 3)
USAGE
}

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$root/build"
work="/tmp/geoskel-scaling"
sizes="10000 100000 1000000"
threads="1 2"
repeat=3

while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$(cd "$2" && pwd)"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --sizes) sizes="$2"; shift 2 ;;
    --with-10m) sizes="$sizes 10000000"; shift ;;
    --threads) threads="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    -h | --help) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
  esac
done

cli="$build/geoskel"
make_cloud="$build/bench/perf/geoskel_make_cloud"
stage_times="$build/bench/perf/geoskel_stage_times"
for tool in "$cli" "$make_cloud" "$stage_times" /usr/bin/time; do
  [[ -x "$tool" ]] || { echo "scaling.sh: $tool not found (build first, see README.md)" >&2; exit 1; }
done
mkdir -p "$work"
results="$work/results.tsv"  # lines: points threads key value
: >"$results"

record() { printf '%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$4" >>"$results"; }

label() {
  case "$1" in
    *000000) echo "$(($1 / 1000000))M" ;;
    *000) echo "$(($1 / 1000))k" ;;
    *) echo "$1" ;;
  esac
}

now() { echo "$EPOCHREALTIME"; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.4f", b - a }'; }

# The cloud of N points, generated once.
cloud_for() {
  local cloud
  cloud="$work/tree-$(label "$1").ply"
  [[ -s "$cloud" ]] || "$make_cloud" "$1" "$cloud" >&2
  echo "$cloud"
}

# One CLI run: records its wall time and peak RSS; the SWC is kept for the byte comparisons.
run_cli() {
  local points="$1" t="$2" run="$3" cloud="$4"
  local out start end
  out="$work/out-$(label "$points")-t$t-r$run.swc"
  start="$(now)"
  /usr/bin/time -v -o "$work/time.txt" "$cli" extract "$cloud" -o "$out" --threads "$t" \
    2>>"$work/cli.log"
  end="$(now)"
  record "$points" "$t" wall "$(elapsed "$start" "$end")"
  record "$points" "$t" rss_kb "$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$work/time.txt")"
  record "$points" "$t" cpu "$(awk -F': ' '/User time|System time/ { s += $2 } END { print s }' "$work/time.txt")"
  record "$points" "$t" cpu_pct "$(awk -F': ' '/Percent of CPU/ { print $2 + 0 }' "$work/time.txt")"
}

# One run of the stage driver and one of the kNN graph alone at the n it chose.
run_driver() {
  local points="$1" t="$2" cloud="$3" n
  "$stage_times" "$cloud" "$work/driver.swc" --threads "$t" >"$work/driver.txt"
  awk -v p="$points" -v t="$t" 'BEGIN { OFS = "\t" }
    $1 == "stage" { print p, t, "stage:" $2, $3 }
    $1 == "total" || $1 == "neighbors" || $1 == "nodes" { print p, t, $1, $2 }' \
    "$work/driver.txt" >>"$results"
  n="$(awk '$1 == "neighbors" { print $2 }' "$work/driver.txt")"
  "$stage_times" --knn-only "$cloud" --neighbors "$n" --threads "$t" >"$work/knn.txt"
  record "$points" "$t" knn "$(awk '$1 == "stage" { print $3 }' "$work/knn.txt")"
}

# Whether every SWC of this size (all thread counts, all runs) has the same bytes.
check_identical() {
  local points="$1" first="" same=yes file
  for file in "$work"/out-"$(label "$points")"-t*-r*.swc; do
    if [[ -z "$first" ]]; then first="$file"; elif ! cmp -s "$first" "$file"; then same=no; fi
  done
  record "$points" all identical "$same"
}

load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
for points in $sizes; do
  cloud="$(cloud_for "$points")"
  rm -f "$work"/out-"$(label "$points")"-t*-r*.swc
  for t in $threads; do
    for run in $(seq 1 "$repeat"); do
      echo "scaling.sh: $(label "$points") points, $t thread(s), run $run/$repeat" >&2
      run_cli "$points" "$t" "$run" "$cloud"
      run_driver "$points" "$t" "$cloud"
    done
  done
  check_identical "$points"
done

echo "Run $(date -u '+%Y-%m-%d %H:%M UTC'); $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p');" \
  "commit $(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet HEAD || echo ' (working tree on top of it)');" \
  "load average $load_before before, $(cut -d' ' -f1-3 /proc/loadavg) after; minimum of $repeat runs."
echo
# Tables from the results: minimum of the timings, maximum of the peak memory.
awk -F'\t' -v sizes="$sizes" -v threads="$threads" '
  function lab(p) { return p % 1000000 == 0 ? p / 1000000 "M" : (p % 1000 == 0 ? p / 1000 "k" : p) }
  function keep_min(k, v) { if (!(k in val) || v + 0 < val[k] + 0) val[k] = v }
  {
    k = $1 SUBSEP $2 SUBSEP $3
    if ($3 == "rss_kb" || $3 == "cpu_pct") { if (!(k in val) || $4 + 0 > val[k] + 0) val[k] = $4 }
    else if ($3 == "identical" || $3 == "neighbors" || $3 == "nodes") val[k] = $4
    else keep_min(k, $4)
    if ($3 ~ /^stage:/ && !($3 in seen)) { seen[$3] = 1; stages[++ns] = $3 }
  }
  function v(p, t, key) { return val[p, t, key] }
  END {
    np = split(sizes, P, " "); nt = split(threads, T, " ")
    print "End to end, the CLI (`geoskel extract cloud.ply -o out.swc --threads T`):\n"
    print "| points | threads | n | nodes | wall s | CPU s | CPU % | peak RSS MiB | bytes/point | kNN alone s | wall / kNN | outputs identical |"
    print "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|:---:|"
    for (i = 1; i <= np; ++i) for (j = 1; j <= nt; ++j) {
      p = P[i]; t = T[j]; rss = v(p, t, "rss_kb")
      printf "| %s | %s | %s | %s | %.3f | %.2f | %d | %.0f | %.0f | %.3f | %.2f | %s |\n", lab(p), t,
        v(p, t, "neighbors"), v(p, t, "nodes"), v(p, t, "wall"), v(p, t, "cpu"), v(p, t, "cpu_pct"),
        rss / 1024, rss * 1024 / p,
        v(p, t, "knn"), v(p, t, "wall") / v(p, t, "knn"), v(p, "all", "identical")
    }
    print "\nPer stage, seconds (geoskel_stage_times: read, Result::timings, write):\n"
    line = "| stage |"; rule = "|---|"
    for (i = 1; i <= np; ++i) for (j = 1; j <= nt; ++j) { line = line " " lab(P[i]) " T" T[j] " |"; rule = rule "---:|" }
    print line; print rule
    for (s = 1; s <= ns; ++s) {
      line = "| " substr(stages[s], 7) " |"
      for (i = 1; i <= np; ++i) for (j = 1; j <= nt; ++j) line = line sprintf(" %.3f |", v(P[i], T[j], stages[s]))
      print line
    }
    line = "| **total** |"
    for (i = 1; i <= np; ++i) for (j = 1; j <= nt; ++j) line = line sprintf(" **%.3f** |", v(P[i], T[j], "total"))
    print line
    if (nt >= 2) {
      t1 = T[1]; t2 = T[nt]
      print "\nRatios (" t2 " threads against " t1 "):\n"
      print "| points | kNN alone speed-up | neighborhood stage speed-up | end-to-end speed-up |"
      print "|---:|---:|---:|---:|"
      for (i = 1; i <= np; ++i) {
        p = P[i]
        printf "| %s | %.2f | %.2f | %.2f |\n", lab(p), v(p, t1, "knn") / v(p, t2, "knn"),
          v(p, t1, "stage:neighborhood") / v(p, t2, "stage:neighborhood"), v(p, t1, "wall") / v(p, t2, "wall")
      }
    }
    for (j = 1; j <= nt; ++j) if ((1000000, T[j], "wall") in val && (10000000, T[j], "wall") in val)
      printf "\n10M / 1M wall time, %s thread(s): %.2f\n", T[j], v(10000000, T[j], "wall") / v(1000000, T[j], "wall")
  }' "$results"
