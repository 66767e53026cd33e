# Faults combined, as a Slurm cluster with preemption or a pool of spot machines produces them:
# one ~760k-point sweep on a coordinator and two single-thread workers, first fault-free (to
# measure the workers' CPU time), then with the issue's six faults, some of them on the same jobs,
# when these fractions T of the sweep's points are stored (by progress, not by the clock: the
# load of the machine changes between the two runs, and a fault placed by time can find the
# sweep already over):
#   0.10  kill -9 of the coordinator, started again 0.5 s later
#   0.25  kill -9 of worker w1, started again 0.5 s later
#   0.40  SIGSTOP of worker w2 for 5 s
#   0.52  kill -9 of the coordinator, started again 0.5 s later (the second restart), and right
#         after its first batch SIGSTOP of w1 for 3 s (the jobs it held see both)
#   0.65  kill -9 of w2, started again 0.5 s later
#   0.80  SIGSTOP of the coordinator for 4 s, with w1 stopped for 3 s inside it (both lose each
#         other and every lease expires)
# Asserted: the sweep ends done with 0 points lost and 0 stored twice (every point exactly once,
# nothing quarantined); at most the jobs the faulted processes held computed again (the sweep's
# `recomputed` samples: 2 jobs, one running and one queued, for each of the six faults); waste
# <= 10 % of the fault-free run's worker CPU time (a killed worker costs its job in flight, a
# killed coordinator its open commit group, a pause nothing; the faults of the issue cost
# 20-70 %); each
# restarted coordinator stores its first batch within 2 s with the workers running (the issue's
# bound; 0.37-1.11 s in ten runs at load 4-10, docs/benchmarks.md, and the test runs alone in
# ctest). The machine's load changes the CPU time a point takes between the two runs, by several
# per cent in a fault-free run of ~14-20 s (waste measured from -1.8 to +8.5 % with nothing
# recomputed): the recomputed samples are the exact measure, the CPU time the sanity bound. (The poison-job
# counterpart that is quarantined is tests/integration/poison_job_test.sh.)
source "$(dirname "$0")/lib.sh"
export TMPDIR="$WORK"  # the workers' crash journals: this test's alone
cp "$HOPSWEEP_SOURCE_DIR/tests/integration/fault-combo.toml" "$WORK/spec.toml"
total=761520
# Waste bound of the issue; CPU time is read from /proc in clock ticks.
max_waste_percent=10
hz=$(getconf CLK_TCK)

declare -A ticks  # worker pid -> its CPU ticks when last read (kept after it dies)
cpu_of() { awk '{print $14 + $15}' "/proc/$1/stat" 2>/dev/null; }
read_cpu() {
  local pid t
  for pid in "${WORKERS[@]}"; do
    t=$(cpu_of "$pid") && [ -n "$t" ] && ticks[$pid]=$t
  done
  return 0
}
sum_ticks() { local s=0 pid; for pid in "${WORKERS[@]}"; do s=$((s + ${ticks[$pid]:-0})); done; echo "$s"; }
WORKERS=()
declare -A pid_of
worker() {  # worker NAME [args]: start (again) under its name
  local name=$1; shift
  start_worker "$name" "$@"
  pid_of[$name]=$WORKER_PID
  WORKERS+=("$WORKER_PID")
}
kill_worker() { read_cpu; kill -9 "${pid_of[$1]}"; wait "${pid_of[$1]}" 2>/dev/null || true; }
# Sleeps SECONDS while reading the workers' CPU every 0.2 s.
pause_for() {
  local end=$(( $(date +%s%N) + ${1/./} * 100000000 ))  # tenths of a second
  while [ "$(date +%s%N)" -lt "$end" ]; do read_cpu; sleep 0.2; done
}

# --- Fault-free: the CPU time the sweep takes -------------------------------------------------
clean_db="$WORK/clean.db"
clean_domain=$((HOPSWEEP_DOMAIN + 1))
HOPSWEEP_DOMAIN=$clean_domain start_coordinator "$clean_db"; clean_coordinator=$COORDINATOR_PID
HOPSWEEP_DOMAIN=$clean_domain worker c1
HOPSWEEP_DOMAIN=$clean_domain worker c2
start=$SECONDS
id=$(HOPSWEEP_DOMAIN=$clean_domain "$HOPSWEEP" submit "$WORK/spec.toml" --timeout 20) || fail "clean submit failed"
until is_done "$clean_db" "$id"; do
  [ $((SECONDS - start)) -lt 120 ] || fail "the fault-free run took over 120 s"
  read_cpu; sleep 0.2
done
read_cpu
clean_ticks=$(sum_ticks)
clean_s=$((SECONDS - start))
kill -9 "${pid_of[c1]}" "${pid_of[c2]}" "$clean_coordinator"
echo "fault-free: $clean_s s, worker CPU $((clean_ticks / hz)) s"
WORKERS=()
[ "$clean_s" -ge 10 ] || fail "the fault-free run took $clean_s s: too short to place the faults in"

# --- With faults -------------------------------------------------------------------------------
db="$WORK/results.db"
start_coordinator "$db"
worker w1
worker w2
id=$("$HOPSWEEP" submit "$WORK/spec.toml" --timeout 20) || fail "submit failed"
t0=$(date +%s%N)
# at FRACTION: waits (reading CPU) until FRACTION of the sweep's points are stored.
at() {
  local due; due=$(echo "$1 * $total / 1" | bc)
  while [ "$(done_points "$db" "$id")" -lt "$due" ]; do
    read_cpu
    [ $(( $(date +%s%N) - t0 )) -lt 150000000000 ] || fail "the sweep had not reached $1 T within 150 s of its start"
    sleep 0.2
  done
  is_done "$db" "$id" && fail "the sweep ended before the fault at $1 T: the schedule proves nothing"
  return 0
}
# Restarts the coordinator and measures how long it takes to store its first batch.
restart_coordinator() {
  sleep 0.5
  local before; before=$(done_points "$db" "$id")
  start_coordinator "$db"
  local started; started=$(date +%s%N)
  until [ "$(done_points "$db" "$id")" -gt "$before" ]; do
    read_cpu; sleep 0.1
    [ $(( $(date +%s%N) - started )) -lt 30000000000 ] || fail "the restarted coordinator stored nothing in 30 s"
  done
  local ms=$(( ($(date +%s%N) - started) / 1000000 ))
  echo "restarted coordinator stored its first batch after $ms ms"
  FIRST_BATCH_MS+=("$ms")
}
FIRST_BATCH_MS=()
kill_coordinator() { kill -9 "$COORDINATOR_PID"; wait "$COORDINATOR_PID" 2>/dev/null || true; }

at 0.10; kill_coordinator; restart_coordinator
at 0.25; kill_worker w1; sleep 0.5; worker w1
at 0.40; kill -STOP "${pid_of[w2]}"; pause_for 5.0; kill -CONT "${pid_of[w2]}"
at 0.52; kill_coordinator; restart_coordinator; kill -STOP "${pid_of[w1]}"; pause_for 3.0; kill -CONT "${pid_of[w1]}"
at 0.65; kill_worker w2; sleep 0.5; worker w2
at 0.80; kill -STOP "$COORDINATOR_PID"; pause_for 0.5; kill -STOP "${pid_of[w1]}"; pause_for 3.0
         kill -CONT "${pid_of[w1]}"; pause_for 0.5; kill -CONT "$COORDINATOR_PID"
echo "faults done at $(done_points "$db" "$id") of $total points"
until is_done "$db" "$id"; do
  [ $(( $(date +%s%N) - t0 )) -lt 150000000000 ] || fail "the sweep did not finish within 150 s of its start"
  read_cpu; sleep 0.2
done
read_cpu
faulty_ticks=$(sum_ticks)

check_exactly_once "$db" "$id" "$total"
[ "$(sql "$db" "SELECT count(*) FROM quarantine WHERE sweep_id = '$id'")" = 0 ] || fail "a job was quarantined"
[ -z "$(sql "$db" "SELECT message FROM sweeps WHERE id = '$id'")" ] || fail "message: $(sql "$db" "SELECT message FROM sweeps WHERE id = '$id'")"
pass "six faults: every point stored exactly once, nothing quarantined"

status=$(coordinator_status) || fail "status"
waste=$(echo "scale=2; 100 * ($faulty_ticks - $clean_ticks) / $clean_ticks" | bc)
echo "worker CPU: fault-free $clean_ticks ticks, with faults $faulty_ticks ticks: waste $waste %"
echo "since the last restart: $(echo "$status" | python3 -c 'import json,sys; s=json.load(sys.stdin); print({k: s[k] for k in ("reissued_jobs","adopted_jobs","earlier_holder_batches","dropped_jobs","crash_reports")}, s["ignored_messages"], [(w["recomputed"], w["duplicates"]) for w in s["sweeps"]])')"
recomputed=$(echo "$status" | python3 -c 'import json,sys; print(sum(w["recomputed"] for w in json.load(sys.stdin)["sweeps"]))')
job_points=$(sql "$db" "SELECT job_size FROM sweeps WHERE id = '$id'")
[ "$recomputed" -le $((6 * 2 * job_points)) ] ||
  fail "$recomputed samples computed again: more than the 12 jobs of $job_points points the faulted processes held"
pass "$recomputed samples computed again (at most the 12 jobs of $job_points points the faults held)"
[ "$(echo "$waste <= $max_waste_percent" | bc)" = 1 ] || fail "waste $waste % of the fault-free worker CPU, above $max_waste_percent %"
pass "waste $waste % of the fault-free run's worker CPU (<= $max_waste_percent %)"
for ms in "${FIRST_BATCH_MS[@]}"; do
  [ "$ms" -le 2000 ] || fail "a restarted coordinator took $ms ms to store its first batch (> 2 s)"
done
pass "each restarted coordinator stored its first batch within 2 s (${FIRST_BATCH_MS[*]} ms)"
