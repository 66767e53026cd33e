#!/usr/bin/env bash
# Instructions per sample of model_bench builds (valgrind --tool=callgrind): a noise-free
# complement to model_ab.sh's times on a shared machine. Counts only inside ComputeSample (the
# benchmark's set-up and the program's start are left out) over one iteration of each benchmark.
#   tests/bench/model_callgrind.sh 'WarmLine/Stability_slip_on' A/model_bench [B/model_bench ...]
# Prints: build, instructions per sample.
set -euo pipefail
filter=$1
shift
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for bin in "$@"; do
  valgrind --tool=callgrind --callgrind-out-file="$out/cg" \
    --toggle-collect='hopsweep::model::ComputeSample*' \
    "$bin" --benchmark_filter="$filter" --benchmark_min_time=0 --benchmark_format=csv \
    >"$out/csv" 2>"$out/log"
  # Samples in the run: one iteration of a warm line is 51 samples, of a cold sample 1.
  iterations=$(awk -F, '/^"/ {s += $2} END {print s}' "$out/csv")
  per_iteration=$([[ $filter == WarmLine* ]] && echo 51 || echo 1)
  ir=$(awk '/^summary:/ {print $2}' "$out/cg")
  printf '%-50s %12.0f\n' "$bin" "$(echo "$ir / ($iterations * $per_iteration)" | bc -l)"
done
