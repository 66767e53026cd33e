# An insider with a legitimate worker identity (docs/security.md, "Workers are their
# certificates"): worker-m answers every assignment of the honest worker-b at once, with results
# claiming to be worker-b's (e_hat = 1.0 everywhere, each point at its grid angle, so every shape
# check passes). The real coordinator refuses them (the worker id is not worker-m's) and counts
# them; every stored point is worker-b's real one. The counterpart: the same attack against a
# coordinator built without the check (tests/integration/unchecked_coordinator.cc, a test program)
# stores the forged points as worker-b's. Then a hoarder: worker-m announces 100,000 threads,
# names every job it gets as held and computes nothing. The real coordinator gives it two jobs
# (nothing stored yet), renews no lease of it (no progress) and the honest worker completes the
# sweep; the coordinator without the caps gives it every job, and the honest worker stores
# nothing. Made-up worker ids that claim jobs and leave are refused as not the sender's here, and
# quarantine nothing anyway (no failure is counted from a worker leaving: scheduler_test.cc).
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/secure_lib.sh"
insiders_domain
# The hoarder's sweep: other stiffnesses, so none of its points is linked from the first sweep.
sed 's/^k = .*/k = [9500.0, 10500.0]/; s/^name = .*/name = "hoard-test"/' "$WORK/spec.toml" >"$WORK/hoard.toml"

# attack DB: a sweep submitted with no worker yet, the forger listening, then the honest worker.
attack() {
  local db=$1
  id=$(as alice "$HOPSWEEP" submit "$WORK/spec.toml" --timeout 30) || fail "alice's submit failed"
  as worker-m "$HOPSWEEP_INJECT" forge worker-b 25 >>"$WORK/forge.log" 2>&1 & forger=$!
  PIDS+=("$forger")
  sleep 4  # the forger's reader matches before the first assignment is written
  start_worker worker-b --identity "$ca/worker-b"; honest=$WORKER_PID
  wait_until 90 is_done "$db" "$id"
  wait "$forger" || fail "the forger failed: $(cat "$WORK/forge.log")"
  kill -TERM "$honest"; wait "$honest" 2>/dev/null || true
  forged=$(rows "$db" "SELECT count(*) FROM sample_rows WHERE sweep_id = '$id' AND ehat = 1.0")
}

db="$WORK/results.db"
# 5 s leases: the hoarder's two jobs come back within the test (the default is 30 s).
start_coordinator "$db" --identity "$ca/coord" --lease-ms 5000
attack "$db"
grep -q "forge: [1-9][0-9]* batches forged as worker-b" "$WORK/forge.log" || fail "nothing was forged: $(cat "$WORK/forge.log")"
status=$(as alice "$HOPSWEEP" status --json --timeout 20) || fail "status"
refused=$(status_counter "$status" foreign_worker_ids)
echo "the real coordinator: $(tail -1 "$WORK/forge.log"); $refused refused as another worker's id; $forged forged points stored"
[ "$refused" -gt 0 ] || fail "no forged batch was refused as another worker's id"
[ "$forged" = 0 ] || fail "$forged forged points were stored"
check_exactly_once "$db" "$id" "$total"
[ "$(sql "$db" "SELECT count(*) FROM provenance WHERE worker_id != 'worker-b'")" = 0 ] || fail "results of another worker id were stored"
pass "forged results under worker-b's id refused ($refused counted); every point is worker-b's own, once"

# hoard DB: a sweep with no worker yet, the hoarder asking first, then the honest worker.
hoard() {
  local db=$1
  id=$(as alice "$HOPSWEEP" submit "$WORK/hoard.toml" --timeout 30) || fail "alice's submit failed"
  : >"$WORK/hoard.log"
  as worker-m "$HOPSWEEP_INJECT" hoard worker-m 15 >>"$WORK/hoard.log" 2>&1 & hoarder=$!
  PIDS+=("$hoarder")
  sleep 4
  start_worker worker-b --identity "$ca/worker-b"; honest=$WORKER_PID
}
hoard "$db"
wait_until 150 is_done "$db" "$id"  # the hoarder's two jobs: its 15 s, their 5 s leases, then the orphans' grace
wait "$hoarder" || fail "the hoarder failed: $(cat "$WORK/hoard.log")"
kill -TERM "$honest"; wait "$honest" 2>/dev/null || true
held=$(grep -o "held [0-9]* jobs" "$WORK/hoard.log" | cut -d' ' -f2)
echo "the real coordinator: the hoarder held $held jobs at most; worker-b stored every point"
[ "$held" -le 2 ] || fail "the hoarder held $held jobs"
check_exactly_once "$db" "$id" "$total"
[ "$(sql "$db" "SELECT count(*) FROM quarantine")" = 0 ] || fail "the hoarder's expired leases quarantined a job"
pass "a 100,000-thread hoarder held $held jobs and lost them at their lease's end; the sweep completed, no job quarantined"
kill -TERM "$COORDINATOR_PID"; wait "$COORDINATOR_PID" 2>/dev/null || true

# The counterpart: no check of the declared worker id against the sender's certificate.
unchecked_db="$WORK/unchecked.db"
: >"$WORK/forge.log"
"$HOPSWEEP_UNCHECKED_COORDINATOR" "$unchecked_db" "$ca/coord" >>"$WORK/unchecked.log" 2>&1 & unchecked=$!
PIDS+=("$unchecked")
wait_until 20 grep -q "unchecked coordinator: ready" "$WORK/unchecked.log"
attack "$unchecked_db"
echo "without the check: $(tail -1 "$WORK/forge.log"); $forged forged points stored"
[ "$forged" -gt 0 ] || fail "without the check no forged point was stored: the attack proved nothing"
pass "without the check the forged results are stored as worker-b's ($forged points with e_hat = 1.0): the check is what refused them"

# The hoarder against the coordinator without the caps: every job is its, worker-b stores nothing.
kill -TERM "$unchecked"; wait "$unchecked" 2>/dev/null || true
unchecked_db="$WORK/unchecked-hoard.db"
"$HOPSWEEP_UNCHECKED_COORDINATOR" "$unchecked_db" "$ca/coord" >>"$WORK/unchecked.log" 2>&1 & unchecked=$!
PIDS+=("$unchecked")
wait_until 20 eval '[ "$(grep -c "unchecked coordinator: ready" "$WORK/unchecked.log")" = 2 ]'
hoard "$unchecked_db"
sleep 8
stored=$(points_from "$unchecked_db" "$id" worker-b)
wait "$hoarder" || true
held=$(grep -o "held [0-9]* jobs" "$WORK/hoard.log" | cut -d' ' -f2)
echo "without the caps: the hoarder held $held jobs; worker-b stored $stored points in 8 s"
[ "$stored" = 0 ] && [ "$held" -gt 2 ] || fail "without the caps the hoarder did no harm: it held $held jobs, worker-b stored $stored points"
pass "without the caps the hoarder holds every job ($held) and the honest worker stores nothing: the caps are what stopped it"
