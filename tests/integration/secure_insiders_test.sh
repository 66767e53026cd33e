# An insider with a legitimate worker identity (docs/security.md, "Workers are their
# certificates"): worker-m answers every assignment of the honest worker-b at once, with results
# claiming to be worker-b's (e_hat = 1.0 everywhere, each point at its grid angle, so every shape
# check passes). The real coordinator refuses them (the worker id is not worker-m's) and counts
# them; every stored point is worker-b's real one. The counterpart: the same attack against a
# coordinator built without the check (tests/integration/unchecked_coordinator.cc, a test program)
# stores the forged points as worker-b's. Made-up worker ids that claim jobs and leave, and a
# hoarder announcing 100,000 threads, are refused by the scheduler itself (no failure is counted
# from a worker leaving; credits by what a worker has stored): tests/coordinator/scheduler_test.cc.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/secure_lib.sh"
ca="$WORK/ca"
"$HOPSWEEP" certs init "$ca" >/dev/null
issue "$ca" coordinator coord
issue "$ca" worker worker-b
issue "$ca" worker worker-m
issue "$ca" client alice
as() { local who=$1; shift; HOPSWEEP_IDENTITY="$ca/$who" "$@"; }
cp "$HOPSWEEP_SOURCE_DIR/tests/integration/poison-sweep.toml" "$WORK/spec.toml"
total=4040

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
start_coordinator "$db" --identity "$ca/coord"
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
