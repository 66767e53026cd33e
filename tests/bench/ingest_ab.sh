#!/usr/bin/env bash
# Two coordinator builds, interleaved: A, B, A, B, ... under the same ingest_bench, and the median
# of each. On a shared 2-core machine one run's CPU per sample moves by ±20 % with the host's load,
# so only pairs run back to back compare two builds (docs/benchmarks.md).
#   tests/bench/ingest_ab.sh BUILD_DIR PAIRS COORDINATOR_A COORDINATOR_B [ingest_bench options...]
# Copy each build's coordinator/hopsweep-coordinator aside first; the last two lines are the medians.
set -euo pipefail
if [ $# -lt 4 ]; then
  sed -n 2,6p "$0" >&2
  exit 2
fi
build=$1 pairs=$2 a=$3 b=$4
shift 4
bench=$build/tests/bench/ingest_bench
[ -x "$bench" ] || { echo "ingest_ab: no $bench (build the tree first)" >&2; exit 2; }
for c in "$a" "$b"; do [ -x "$c" ] || { echo "ingest_ab: $c is not a program" >&2; exit 2; }; done
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for ((i = 1; i <= pairs; i++)); do
  for arm in A B; do
    coordinator=$a
    [ $arm = B ] && coordinator=$b
    line=$("$bench" --coordinator "$coordinator" "$@" 2>/dev/null | tail -1)
    echo "$arm $line" | tee -a "$out"
  done
done
python3 - "$out" <<'EOF'
import json, statistics, sys
runs = {"A": [], "B": []}
for line in open(sys.argv[1]):
    arm, text = line.split(" ", 1)
    runs[arm].append(json.loads(text))
for arm, rs in runs.items():
    cpu = [r["coordinator_cpu_us_per_sample"] for r in rs]
    wall = [r["samples_per_s"] for r in rs]
    once = all(r["exactly_once"] for r in rs)
    print(f"{arm}: median {statistics.median(cpu):.3f} us/sample ({1 / statistics.median(cpu):.2f} M/s per core), "
          f"median {statistics.median(wall):,.0f} samples/s wall, runs {cpu}, exactly once in all: {once}")
EOF
