#!/usr/bin/env bash
# Whole-program timings of build/bin/ribcat conversions on the benchmark data (bench_data.h):
# the median of RUNS runs (default 3, after one warm-up run) per conversion, output to /dev/null
# through stdout (never "-o /dev/null": ribcat writes through a temporary file next to the
# output and renames it into place). Uses hyperfine when installed, else bash timing.
#
#   bench/ribcat_timings.sh [BUILD_DIR]      (default: build)
#   RUNS=5 bench/ribcat_timings.sh
#   TIMER=bash bench/ribcat_timings.sh      (bash timing even when hyperfine is installed)
#
# Rates are 10^6 bytes per second of the input file; for gzip input also of the uncompressed
# RIB it holds.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
runs=${RUNS:-3}
ribcat=$build/bin/ribcat
data=${RIBKIT_BENCH_DATA:-$build/bench-data}
stem=$data/points_polygons_100MB

[[ -x $ribcat ]] || { echo "missing $ribcat (cmake --build build --target ribcat)" >&2; exit 1; }
if [[ ! -f $stem.rib || ! -f $stem.bin.rib || ! -f $stem.rib.gz ]]; then
  [[ -x $build/bin/bench_make_rib ]] ||
    { echo "missing data and $build/bin/bench_make_rib to make it" >&2; exit 1; }
  RIBKIT_BENCH_DATA=$data "$build/bin/bench_make_rib" >/dev/null
fi

size() { stat -c %s "$1"; }
timer=${TIMER:-$(command -v hyperfine >/dev/null && echo hyperfine || echo bash)}
ascii_bytes=$(size "$stem.rib")

# name | input file | uncompressed bytes | ribcat arguments (before the input)
conversions=(
  "ascii->ascii|$stem.rib|$ascii_bytes|"
  "ascii->binary|$stem.rib|$ascii_bytes|-b"
  "binary->ascii|$stem.bin.rib|$(size "$stem.bin.rib")|"
  "binary->binary|$stem.bin.rib|$(size "$stem.bin.rib")|-b"
  "ascii->gzip|$stem.rib|$ascii_bytes|-z"
  "gzip->ascii|$stem.rib.gz|$ascii_bytes|"
  "gzip->binary|$stem.rib.gz|$ascii_bytes|-b"
)

# Prints the median wall-clock seconds of `runs` runs of the shell command $1.
median_seconds() {
  local cmd=$1
  if [[ $timer == hyperfine ]]; then
    local json err
    json=$(mktemp)
    err=$(mktemp)
    hyperfine --style none --warmup 1 --runs "$runs" --export-json "$json" "$cmd" >/dev/null 2>"$err" ||
      { cat "$err" >&2; exit 1; }
    if grep -q outlier "$err"; then echo "  (hyperfine saw statistical outliers: a busy machine?)" >&2; fi
    if command -v jq >/dev/null; then
      jq -r '.results[0].median' "$json"
    else
      python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["results"][0]["median"])' "$json"
    fi
    rm -f "$json" "$err"
    return
  fi
  bash -c "$cmd" # warm-up
  local times=() t0 t1 i
  for ((i = 0; i < runs; ++i)); do
    t0=$(date +%s.%N)
    bash -c "$cmd" || exit 1
    t1=$(date +%s.%N)
    times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')")
  done
  printf '%s\n' "${times[@]}" | sort -g | awk '{ t[NR] = $1 } END { print t[int((NR + 1) / 2)] }'
}

echo "ribcat: $ribcat"
echo "timer: $([[ $timer == hyperfine ]] && hyperfine --version || echo 'bash date +%s.%N'), median of $runs run(s) after one warm-up run"
printf '%-16s %12s %10s %12s %14s\n' conversion "input MB" seconds "input MB/s" "RIB MB/s"
for entry in "${conversions[@]}"; do
  IFS='|' read -r name input rib_bytes args <<<"$entry"
  cmd="'$ribcat' $args '$input' > /dev/null"
  seconds=$(median_seconds "$cmd")
  file_bytes=$(size "$input")
  awk -v n="$name" -v f="$file_bytes" -v r="$rib_bytes" -v s="$seconds" 'BEGIN {
    printf "%-16s %12.1f %10.3f %12.1f %14.1f\n", n, f / 1e6, s, f / 1e6 / s, r / 1e6 / s }'
done
