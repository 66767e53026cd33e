#!/usr/bin/env bash
# End-to-end sweep benchmark (issue 3 §8), against the in-process single-thread rate measured in
# the same run. Needs root (private network namespace). Usage, from the repository root:
#   bash tests/bench/e2e_bench.sh [BUILD_DIR]      (default build/)
# Environment:
#   BENCH_REPS=3            repetitions; each one measures the baseline again, at its start and
#                           at its end, and divides by their mean (this machine's speed drifts
#                           by 10-20 % from minute to minute); the summary gives the median of
#                           each ratio
#   BENCH_RTOL=1e-10        also run the same grid at this rtol (the default solver tolerance;
#                           the spec's own is 1e-9); empty to skip
#   BENCH_LARGE=1           also run the grid with 4x the masses (161,600 points, rtol 1e-9): the
#                           fixed start of a sweep (client discovery, the first job) weighs a
#                           quarter as much; 0 to skip
#   BENCH_1E6_SECONDS=60    how long to run the 10^6-point memory check; 0 to skip
# CPU times come from /proc/PID/task/*/schedstat (nanoseconds on the CPU), not from the 10 ms
# ticks of /proc/PID/stat, which were +-4 % of the coordinator's total here.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d /tmp/hopsweep-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
env BENCH_REPS="${BENCH_REPS:-3}" BENCH_RTOL="${BENCH_RTOL-1e-10}" BENCH_LARGE="${BENCH_LARGE:-1}" \
  BENCH_1E6_SECONDS="${BENCH_1E6_SECONDS:-60}" unshare -n bash -s "$build" "$src" "$work" <<'INNER'
set -euo pipefail
build=$1 src=$2 work=$3
ip link set lo up
source "$src/tests/dds_domain.sh"
export HOPSWEEP_DOMAIN=$(dds_domain bench.e2e)
hopsweep=$build/client/hopsweep coordinator=$build/coordinator/hopsweep-coordinator worker=$build/worker/hopsweep-worker
started=()
cleanup() { for p in "${started[@]}"; do kill -9 "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }  # SIGKILL: a worker told to stop (SIGTERM) would wait up to 30 s for the coordinator it lost
trap cleanup EXIT

cpu_ns() {  # CPU time of every thread of a process, ns
  local t=0 x
  for x in /proc/"$1"/task/*/schedstat; do t=$((t + $(cut -d' ' -f1 "$x" 2>/dev/null || echo 0))); done
  echo "$t"
}
rss_of() { awk '/VmHWM/ {print $2 / 1024}' "/proc/$1/status"; }  # peak resident set, MB
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

# One sweep on a running coordinator and n single-thread workers. Prints
#   wall_s steady_per_s coordinator_cpu_s workers_cpu_s
# wall: submit (a new client process, 0.2-0.9 s of it DDS discovery) to done; accepted: the
# coordinator's own created_at to finished_at; steady: first to last stored result; CPU: submit
# to done only (start-up is a service's fixed cost).
sweep() {
  local spec=$1 n=$2 c pids=() i id start end c0 c1 w0 w1
  rm -f "$work"/r.db*
  "$coordinator" --db "$work/r.db" >"$work/c.log" 2>&1 & c=$!; started+=("$c")
  for i in $(seq 1 "$n"); do
    "$worker" --threads 1 --id "b$i" >"$work/w$i.log" 2>&1 & pids+=($!); started+=($!)
  done
  sleep 1.5   # discovery
  workers_ns() { local t=0 p; for p in "${pids[@]}"; do t=$((t + $(cpu_ns "$p"))); done; echo "$t"; }
  c0=$(cpu_ns "$c") w0=$(workers_ns)
  start=$(date +%s.%N)
  id=$("$hopsweep" submit "$spec" --timeout 20)
  # Polled slowly: each poll is a new sqlite3 process, and at 50 polls/s those took ~20 % of a
  # core from the workers. The end time is the coordinator's own finished_at, not the poll's.
  until [ "$(sqlite3 "$work/r.db" "SELECT state FROM sweeps WHERE id='$id'")" = done ]; do sleep 0.25; done
  read -r accepted end < <(sqlite3 -separator ' ' "$work/r.db" "SELECT created_at, finished_at FROM sweeps WHERE id='$id'")
  c1=$(cpu_ns "$c") w1=$(workers_ns)
  local span
  span=$(sqlite3 "$work/r.db" "SELECT max(created_at) - min(created_at) FROM blocks")
  kill "${pids[@]}" "$c"; wait "${pids[@]}" "$c" 2>/dev/null || true
  awk -v s="$start" -v a="$accepted" -v e="$end" -v span="$span" -v c=$((c1 - c0)) -v w=$((w1 - w0)) \
    'BEGIN {printf "%.3f %.3f %.4f %.4f %.3f\n", e - s, span, c / 1e9, w / 1e9, e - a}'
}

# `hopsweep run SPEC --workers n`, the whole command (coordinator, workers, discovery, exit).
run_command() {
  local spec=$1 n=$2 start end
  rm -f "$work"/run.db*
  start=$(date +%s.%N)
  "$hopsweep" run "$spec" --workers "$n" --db "$work/run.db" >"$work/run.log" 2>&1
  end=$(date +%s.%N)
  awk -v s="$start" -v e="$end" 'BEGIN {printf "%.3f\n", e - s}'
  # Where the command's time went, from the process start: the sweep accepted, each worker's
  # first stored result (its first job is ~0.3 s of work), the sweep finished, the process gone.
  sqlite3 -separator ' ' "$work/run.db" "SELECT (SELECT created_at FROM sweeps),
      (SELECT group_concat(t, ' ') FROM (SELECT min(created_at) AS t FROM blocks GROUP BY provenance)),
      (SELECT finished_at FROM sweeps)" |
    awk -v s="$start" -v e="$end" '{printf "hopsweep run timeline: accepted +%.2f s, first results", $1 - s
      for (i = 2; i < NF; ++i) printf " +%.2f", $i - s
      printf " s, finished +%.2f s, exit +%.2f s\n", $NF - s, e - s}' >"$work/run_timeline"
}

specs=("$work/spec.toml")
cp "$src/tests/integration/fault-sweep.toml" "$work/spec.toml"  # 40,400 SLIP points, rtol 1e-9
if [ -n "$BENCH_RTOL" ]; then
  sed "s/^rtol = .*/rtol = $BENCH_RTOL/" "$work/spec.toml" >"$work/spec-rtol.toml"
  grep -q "^rtol = $BENCH_RTOL" "$work/spec-rtol.toml"
  specs+=("$work/spec-rtol.toml")
fi
if [ "$BENCH_LARGE" = 1 ]; then
  sed 's/^m = { linspace = \[8.0, 12.0, 10\] }/m = { linspace = [8.0, 12.0, 40] }/' "$work/spec.toml" >"$work/spec-large.toml"
  grep -q "^m = { linspace = \[8.0, 12.0, 40\] }" "$work/spec-large.toml"
  specs+=("$work/spec-large.toml")
fi

for spec in "${specs[@]}"; do
  rtol=$(awk -F' = ' '/^rtol/ {print $2}' "$spec")
  echo "== $(basename "$spec"): rtol $rtol"
  : >"$work/ratios"
  for rep in $(seq 1 "$BENCH_REPS"); do
    # The baseline is measured at both ends of the repetition and averaged: this machine's
    # speed drifts within a minute, and every ratio below divides by it. The whole command
    # comes first, next to the first baseline.
    read -r points base_a _ < <(taskset -c 0 "$build/tests/bench/inprocess_sweep" "$spec")
    r2=$(run_command "$spec" 2)
    # The machine's own two-core scaling, the ceiling for two workers: two copies of the
    # baseline at once, one per core.
    taskset -c 0 "$build/tests/bench/inprocess_sweep" "$spec" >"$work/pair0" & pair=$!
    taskset -c 1 "$build/tests/bench/inprocess_sweep" "$spec" >"$work/pair1"
    wait "$pair"
    pair_s=$(cat "$work/pair0" "$work/pair1" | awk '$2 > m {m = $2} END {print m}')
    read -r w1 s1 c1 k1 _ < <(sweep "$spec" 1)
    read -r w2 s2 c2 k2 a2 < <(sweep "$spec" 2)
    read -r _ base_b _ < <(taskset -c 0 "$build/tests/bench/inprocess_sweep" "$spec")
    base_s=$(awk -v a="$base_a" -v b="$base_b" 'BEGIN {print (a + b) / 2}')
    echo "rep $rep: baseline $base_a s at the start, $base_b s at the end; $(cat "$work/run_timeline")"
    awk -v rep="$rep" -v n="$points" -v b="$base_s" -v w1="$w1" -v c1="$c1" -v k1="$k1" \
        -v w2="$w2" -v s2="$s2" -v c2="$c2" -v k2="$k2" -v a2="$a2" -v r2="$r2" -v p="$pair_s" 'BEGIN {
      printf "rep %d: in-process %.0f/s, two copies at once %.2fx | 1 worker %.2fx, coordinator %.2f%% of worker (%.2f us/sample) | 2 workers %.2fx submit-to-done, %.2fx accepted-to-done, %.2fx steady, coordinator %.2f%% of workers (%.2f us/sample), workers %.1f us/sample over in-process | hopsweep run --workers 2: %.2f s = %.2fx\n",
        rep, n / b, 2 * b / p, b / w1, 100 * c1 / k1, 1e6 * c1 / n, b / w2, b / a2, b / s2, 100 * c2 / k2, 1e6 * c2 / n,
        1e6 * (k2 - b) / n, r2, b / r2
      print b / w2, b / s2, 100 * c2 / k2, 1e6 * c2 / n, b / r2, 100 * c1 / k1, b / a2, 2 * b / p > "/dev/stderr"
    }' 2>>"$work/ratios"
  done
  for col in 1 2 3 4 5 6 7 8; do cut -d' ' -f"$col" "$work/ratios" | median; done | paste -sd' ' | awk '{
    printf "median of %s: 2 workers %.2fx submit-to-done, %.2fx accepted-to-done, %.2fx steady; coordinator %.2f%% of the workers (%.2f us/sample), %.2f%% with 1 worker; hopsweep run --workers 2 %.2fx; two in-process copies at once %.2fx\n",
      "'"$BENCH_REPS"' reps", $1, $7, $2, $3, $4, $6, $5, $8 }'
done

[ "$BENCH_1E6_SECONDS" -gt 0 ] || exit 0
# 10^6 points: coordinator memory while the sweep runs (the grid is never materialised).
cat >"$work/big.toml" <<'TOML'
name = "bench-1e6"
model = "slip"
[robot]
m = { linspace = [8.0, 12.0, 40] }
k = { linspace = [8000.0, 12000.0, 50] }
L = 0.5
h = 0.6
theta0 = { from = 5.0, to = 29.75, step = 0.05 }
[solver]
rtol = 1e-9
TOML
rm -f "$work"/r.db*
"$coordinator" --db "$work/r.db" >"$work/c.log" 2>&1 & c=$!; started+=("$c")
pids=()
for i in 1 2; do "$worker" --threads 1 --id "m$i" >"$work/m$i.log" 2>&1 & pids+=($!); started+=($!); done
sleep 1.5
id=$("$hopsweep" submit "$work/big.toml" --timeout 20)
for s in $(seq 1 "$BENCH_1E6_SECONDS"); do
  sleep 1
  [ "$(sqlite3 "$work/r.db" "SELECT state FROM sweeps WHERE id='$id'")" = done ] && break
done
done_points=$(sqlite3 "$work/r.db" "SELECT sum(points) FROM blocks WHERE sweep_id='$id'")
printf "10^6-point sweep: coordinator peak RSS %.1f MB after %s of 1000000 points\n" "$(rss_of "$c")" "$done_points"
INNER
