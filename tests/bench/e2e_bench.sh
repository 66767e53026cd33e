#!/usr/bin/env bash
# End-to-end sweep benchmark (issue 3 §8), against the in-process single-thread rate measured in
# the same run. Needs root (private network namespace). Usage, from the repository root:
#   bash tests/bench/e2e_bench.sh [BUILD_DIR]      (default build/)
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d /tmp/hopsweep-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
exec unshare -n bash -s "$build" "$src" "$work" <<'INNER'
set -euo pipefail
build=$1 src=$2 work=$3
ip link set lo up
export HOPSWEEP_DOMAIN=31
hopsweep=$build/client/hopsweep coordinator=$build/coordinator/hopsweep-coordinator worker=$build/worker/hopsweep-worker
cp "$src/tests/integration/fault-sweep.toml" "$work/spec.toml"  # 40,400 SLIP points
cpu_of() { awk '{print ($14 + $15) / 100}' "/proc/$1/stat"; }   # utime + stime, s (100 Hz ticks)
rss_of() { awk '/VmHWM/ {print $2 / 1024}' "/proc/$1/status"; } # peak resident set, MB

read -r points base_s base_rate base_cpu < <(taskset -c 0 "$build/tests/bench/inprocess_sweep" "$work/spec.toml")
echo "in-process, 1 thread:  $points points in $base_s s = $base_rate samples/s (cpu $base_cpu s)"

for n in ${BENCH_WORKERS:-1 2}; do
  rm -f "$work"/r.db*
  "$coordinator" --db "$work/r.db" >"$work/c.log" 2>&1 & c=$!
  pids=()
  for i in $(seq 1 "$n"); do "$worker" --threads 1 --id "b$i" >"$work/w$i.log" 2>&1 & pids+=($!); done
  sleep 1.5   # discovery
  workers_cpu() { local t=0; for p in "${pids[@]}"; do t=$(echo "$t + $(cpu_of "$p")" | bc -l); done; echo "$t"; }
  c0=$(cpu_of "$c") w0=$(workers_cpu)   # start-up (participants, discovery) is not the sweep's
  start=$(date +%s.%N)
  id=$("$hopsweep" submit "$work/spec.toml" --timeout 20)
  until [ "$(sqlite3 "$work/r.db" "SELECT state FROM sweeps WHERE id='$id'")" = done ]; do sleep 0.05; done
  end=$(date +%s.%N)
  wcpu=$(workers_cpu)
  ccpu=$(cpu_of "$c")
  printf "  during the sweep only (submit to done): coordinator cpu %.2f s = %.1f%% of workers' %.2f s = %.1f us/sample\n" \
    "$(echo "$ccpu - $c0" | bc -l)" "$(echo "100 * ($ccpu - $c0) / ($wcpu - $w0)" | bc -l)" \
    "$(echo "$wcpu - $w0" | bc -l)" "$(echo "1000000 * ($ccpu - $c0) / $points" | bc -l)"
  span=$(sqlite3 "$work/r.db" "SELECT max(created_at) - min(created_at) FROM samples")
  # Coordinator CPU per thread (the loop thread is named hopsweep-loop; the rest are Fast DDS's).
  for t in /proc/"$c"/task/*; do printf "%s:%s " "$(cat "$t/comm")" "$(awk '{print ($14 + $15) / 100}' "$t/stat")"; done; echo
  kill "${pids[@]}" "$c"; wait 2>/dev/null || true
  wall=$(echo "$end - $start" | bc -l)
  rate=$(echo "$points / $wall" | bc -l)
  printf "%d worker(s): %.2f s submit-to-done = %.0f samples/s = %.2fx in-process; steady %.0f samples/s; coordinator cpu %.2f s = %.1f%% of workers' %.2f s = %.1f us/sample; worker overhead over compute %.1f us/sample\n" \
    "$n" "$wall" "$rate" "$(echo "$rate / $base_rate" | bc -l)" "$(echo "$points / $span" | bc -l)" \
    "$ccpu" "$(echo "100 * $ccpu / $wcpu" | bc -l)" "$wcpu" "$(echo "1000000 * $ccpu / $points" | bc -l)" \
    "$(echo "1000000 * ($wcpu - $base_cpu) / $points" | bc -l)"
done

[ "${BENCH_1E6_SECONDS:-60}" -gt 0 ] || exit 0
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
"$coordinator" --db "$work/r.db" >"$work/c.log" 2>&1 & c=$!
pids=()
for i in 1 2; do "$worker" --threads 1 --id "m$i" >"$work/m$i.log" 2>&1 & pids+=($!); done
sleep 1.5
id=$("$hopsweep" submit "$work/big.toml" --timeout 20)
for s in $(seq 1 "${BENCH_1E6_SECONDS:-60}"); do
  sleep 1
  [ "$(sqlite3 "$work/r.db" "SELECT state FROM sweeps WHERE id='$id'")" = done ] && break
done
done_points=$(sqlite3 "$work/r.db" "SELECT count(*) FROM sweep_points WHERE sweep_id='$id'")
printf "10^6-point sweep: coordinator peak RSS %.1f MB after %s of 1000000 points\n" "$(rss_of "$c")" "$done_points"
kill "${pids[@]}" "$c"; wait 2>/dev/null || true
INNER
