#!/usr/bin/env bash
# Interleaved A/B of two model_bench builds: runs A, B, A, B, ... (ROUNDS each, default 7) on
# one core and prints, per benchmark the filter selects, the median per_sample_us (CPU time per
# sample) of each side and their ratio. Interleaving and medians keep a loaded machine's drift
# out of the ratio.
#   tests/bench/model_ab.sh A/model_bench B/model_bench ['WarmLine/Stability_(slip|full)_on'] [ROUNDS]
# e.g. A = a build of main (before), B = this build (after); docs/benchmarks.md lists the pairs.
# HOPSWEEP_BENCH_CPU picks the core (default 0); extra model_bench flags in HOPSWEEP_BENCH_FLAGS.
set -euo pipefail
a=$1
b=$2
filter=${3:-'WarmLine/Stability_(slip|full)_on'}
rounds=${4:-7}
cpu=${HOPSWEEP_BENCH_CPU:-0}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

for ((r = 0; r < rounds; ++r)); do
  for side in a b; do
    # shellcheck disable=SC2086
    taskset -c "$cpu" "${!side}" --benchmark_filter="$filter" --benchmark_min_time=0.2 \
      --benchmark_format=json ${HOPSWEEP_BENCH_FLAGS:-} 2>/dev/null > "$out/$side.$r.json"
  done
done

python3 - "$out" <<'EOF'
import glob, json, os, statistics, sys
out = sys.argv[1]
def read(side):
    data = {}
    for path in sorted(glob.glob(os.path.join(out, side + '.*.json'))):
        with open(path) as f:
            for b in json.load(f)['benchmarks']:
                if 'per_sample_us' in b:
                    data.setdefault(b['name'], []).append((b['per_sample_us'], 'us/sample'))
                else:
                    data.setdefault(b['name'], []).append((b['cpu_time'], b['time_unit'] + ' CPU'))
    return data
a, b = read('a'), read('b')
rounds = len(glob.glob(os.path.join(out, 'a.*.json')))
print(f"{'benchmark':44s} {'A':>10s} {'B':>10s} {'A/B':>6s}  (median of {rounds})")
for name in a:
    ma = statistics.median(v for v, _ in a[name])
    mb = statistics.median(v for v, _ in b.get(name, [(float('nan'), '')]))
    print(f"{name:44s} {ma:10.2f} {mb:10.2f} {ma / mb:6.2f}  {a[name][0][1]}")
EOF
