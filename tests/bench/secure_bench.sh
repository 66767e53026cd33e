#!/usr/bin/env bash
# The cost of DDS-Security (issue 11): the same sweep over UDP between three simulated hosts
# (network namespaces, tests/integration/netns_lib.sh; coordinator and client on A, one
# single-thread worker on B and one on C, discovery by unicast initial peers), with and
# without identities (secured: authentication, access control, AES-GCM on discovery, RTPS
# messages and data). The two variants alternate, each repetition starting every process
# afresh; the summary gives medians and the median of the paired ratios. Needs root.
#   bash tests/bench/secure_bench.sh [BUILD_DIR]     (default build/)
# Environment: BENCH_REPS=5 repetitions of each variant.
# Each line: repetition, variant, accepted-to-done s (the coordinator's own created_at to
# finished_at), submit-to-done s, coordinator CPU s, both workers' CPU s, first-to-last stored
# result s (the steady part), all CPU s. On a shared machine the wall times follow what CPU the
# workers get (the same sweep took 2.6-10.6 s here, each worker computing half); the CPU times
# are the steadier measure of what encryption costs.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
src=$(cd "$(dirname "$0")/../.." && pwd)
source "$src/tests/dds_domain.sh"
export HOPSWEEP=$build/client/hopsweep HOPSWEEP_COORDINATOR=$build/coordinator/hopsweep-coordinator \
  HOPSWEEP_WORKER=$build/worker/hopsweep-worker HOPSWEEP_SOURCE_DIR=$src HOPSWEEP_DOMAIN=$(dds_domain bench.secure)
reps=${BENCH_REPS:-5}
exec unshare -n bash -s "$reps" <<'INNER'
set -euo pipefail
ip link set lo up
reps=$1
source "$HOPSWEEP_SOURCE_DIR/tests/integration/lib.sh"
source "$HOPSWEEP_SOURCE_DIR/tests/integration/secure_lib.sh"
source "$HOPSWEEP_SOURCE_DIR/tests/integration/netns_lib.sh"
three_hosts >/dev/null
peer_profiles
ca="$WORK/ca"
"$HOPSWEEP" certs init "$ca" >/dev/null
for who in "coordinator coordinator-a" "worker worker-b" "worker worker-c" "client alice"; do issue "$ca" $who; done
write_big_spec "$WORK/spec.toml"  # 40,400 SLIP points, rtol 1e-9
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

cpu_s() {  # CPU time of every thread of a process so far, s (/proc/PID/task/*/schedstat, ns)
  local t=0 x
  for x in /proc/"$1"/task/*/schedstat; do t=$((t + $(cut -d' ' -f1 "$x" 2>/dev/null || echo 0))); done
  awk -v t="$t" 'BEGIN {printf "%.3f", t / 1e9}'
}

# run MODE: prints "accepted_to_done_s submit_to_done_s coordinator_cpu_s workers_cpu_s" of one
# sweep in MODE (secured | plain); CPU over each process's whole life (start-up included).
run() {
  local mode=$1 db="$WORK/bench.db" procs=() id start
  local -a coordinator_id=() b_id=() c_id=() client=()
  if [ "$mode" = secured ]; then
    coordinator_id=(--identity "$ca/coordinator-a") b_id=(--identity "$ca/worker-b") c_id=(--identity "$ca/worker-c")
    client=(env "HOPSWEEP_IDENTITY=$ca/alice")
  fi
  rm -f "$db"*
  ip netns exec "$A" "$HOPSWEEP_COORDINATOR" --db "$db" --dds-profile "$WORK/host1.xml" "${coordinator_id[@]}" \
    >"$WORK/c.log" 2>&1 & procs+=($!)
  ip netns exec "$B" "$HOPSWEEP_WORKER" --threads 1 --id worker-b --dds-profile "$WORK/host2.xml" "${b_id[@]}" \
    >"$WORK/b.log" 2>&1 & procs+=($!)
  ip netns exec "$C" "$HOPSWEEP_WORKER" --threads 1 --id worker-c --dds-profile "$WORK/host3.xml" "${c_id[@]}" \
    >"$WORK/w.log" 2>&1 & procs+=($!)
  PIDS+=("${procs[@]}")
  ready() { ip netns exec "$A" "${client[@]}" "$HOPSWEEP" status --json --dds-profile "$WORK/host1.xml" --timeout 5 \
              2>/dev/null | grep -q '"workers_alive":2'; }
  wait_until 30 ready
  # The coordinator hears a worker (its request) before its own assignment writer has matched
  # that worker's reader, and an assignment sent in between is resent only after 1 s: longer
  # with security (the crypto tokens follow discovery). Deployed workers are long-lived, so
  # the sweep starts once every match is made, as it would on a running domain.
  sleep "${BENCH_SETTLE_S:-3}"
  start=$(date +%s.%N)
  id=$(ip netns exec "$A" "${client[@]}" "$HOPSWEEP" submit "$WORK/spec.toml" --dds-profile "$WORK/host1.xml" --timeout 30)
  # Polled slowly (each poll is a process); the end is the coordinator's own finished_at.
  until [ "$(sweep_state "$db" "$id")" = done ]; do sleep 0.25; done
  check_exactly_once "$db" "$id" "$BIG_TOTAL"
  local c w
  c=$(cpu_s "${procs[0]}")
  w=$(awk -v b="$(cpu_s "${procs[1]}")" -v c="$(cpu_s "${procs[2]}")" 'BEGIN {printf "%.3f", b + c}')
  kill -9 "${procs[@]}"; wait "${procs[@]}" 2>/dev/null || true
  sqlite3 -separator ' ' "$db" "SELECT finished_at - created_at, finished_at,
      (SELECT max(created_at) - min(created_at) FROM samples) FROM sweeps WHERE id = '$id'" |
    awk -v s="$start" -v c="$c" -v w="$w" '{printf "%.3f %.3f %s %s %.3f\n", $1, $2 - s, c, w, $3}'
}

: >"$WORK/results"
for rep in $(seq 1 "$reps"); do
  # Alternate which variant goes first, so a drift in the machine's speed favours neither.
  if [ $((rep % 2)) = 1 ]; then order="plain secured"; else order="secured plain"; fi
  for mode in $order; do
    run "$mode" >"$WORK/one"  # not in a subshell: its processes are in PIDS for cleanup
    read -r accepted submitted coordinator_cpu workers_cpu steady <"$WORK/one"
    total_cpu=$(awk -v c="$coordinator_cpu" -v w="$workers_cpu" 'BEGIN {printf "%.3f", c + w}')
    echo "$rep $mode $accepted $submitted $coordinator_cpu $workers_cpu $steady $total_cpu" | tee -a "$WORK/results"
  done
done
for mode in plain secured; do
  a=$(awk -v m="$mode" '$2 == m {print $3}' "$WORK/results" | median)
  s=$(awk -v m="$mode" '$2 == m {print $4}' "$WORK/results" | median)
  c=$(awk -v m="$mode" '$2 == m {print $5}' "$WORK/results" | median)
  w=$(awk -v m="$mode" '$2 == m {print $6}' "$WORK/results" | median)
  f=$(awk -v m="$mode" '$2 == m {print $7}' "$WORK/results" | median)
  echo "median $mode: accepted-to-done $a s, submit-to-done $s s, first-to-last result $f s," \
    "CPU coordinator $c s, workers $w s (of $reps)"
done
ratio() {  # median over repetitions of secured / plain, column $1
  awk -v c="$1" '{v[$1 " " $2] = $c} END {for (k in v) {split(k, p, " "); if (p[2] == "secured") print v[k] / v[p[1] " plain"]}}' \
    "$WORK/results" | median
}
echo "median secured/plain: accepted-to-done $(ratio 3), submit-to-done $(ratio 4)," \
  "first-to-last result $(ratio 7), CPU coordinator $(ratio 5), workers $(ratio 6), all $(ratio 8)"
INNER
