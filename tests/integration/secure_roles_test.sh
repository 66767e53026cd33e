# Roles on a secured domain, each refusal by both layers (docs/security.md): a worker identity
# submits and cancels, a client identity publishes results, a viewer cancels, a client forges an
# assignment and a "cancelled" progress to a worker. Refused, nothing changed, refusals counted.
# Each layer is shown to hold alone:
# - the DDS layer (signed permissions): with the real permissions, Fast DDS refuses to create
#   the writers at all, and the coordinator's role refusals do not move (the application never
#   saw the attempt); a certificate from the real identity CA with permissions signed by a
#   permissions CA of its own, from a participant that skips its own checks, is refused by the
#   coordinator's access control (never matched);
# - the application layer: identities whose permissions, signed by the real permissions CA,
#   allow everything (the DDS layer switched off) are still refused, by the receiver's own
#   check of the sender's role, and counted; and the same submit to a coordinator built without
#   that check (tests/integration/unchecked_coordinator.cc) goes through.
# Afterwards a real worker completes the sweep, every point once, none from the forger.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/secure_lib.sh"
ca="$WORK/ca"
"$HOPSWEEP" certs init "$ca" >/dev/null
issue "$ca" coordinator coord
issue "$ca" worker w1
issue "$ca" client alice
issue "$ca" viewer val
allow_all "$ca" worker-everything worker
allow_all "$ca" client-everything client
forged_permissions "$ca" worker-forged worker
export HOPSWEEP_INJECT_WAIT_S=5
as() { local who=$1; shift; HOPSWEEP_IDENTITY="$ca/$who" "$@"; }
inject() { local who=$1; shift; as "$who" "$HOPSWEEP_INJECT" "$@" >>"$WORK/inject-$who.log" 2>&1; }
refused() { status_counter "$(as val "$HOPSWEEP" status --json --timeout 20)" "$1"; }

db="$WORK/results.db"
start_coordinator "$db" --identity "$ca/coord"
# 200,400 SLIP points (the big spec at a finer theta0 step) at rtol 1e-11: ~8 s of one worker's
# time, so the worker-side forgeries below land while it runs (at the spec's 1e-9 the science
# core now takes ~3 s, too short under a loaded CI).
sed -e 's/step = 0.25/step = 0.05/' -e 's/rtol = 1e-9/rtol = 1e-11/' \
  "$HOPSWEEP_SOURCE_DIR/tests/integration/fault-sweep.toml" >"$WORK/spec.toml"
grep -q "rtol = 1e-11" "$WORK/spec.toml" || fail "fault-sweep.toml no longer has the rtol this test tightens"
total=200400
# No worker yet: the sweep stays running with nothing stored while the attacks run.
id=$(as alice "$HOPSWEEP" submit "$WORK/spec.toml" --timeout 20) || fail "alice's submit failed"
pass "alice (client) submitted $id"
unchanged() {
  [ "$(sql "$db" "SELECT count(*) FROM sweeps")" = 1 ] || fail "a sweep was created: $(sql "$db" "SELECT id FROM sweeps")"
  [ "$(sweep_state "$db" "$id")" = running ] || fail "$id is $(sweep_state "$db" "$id"), not running"
  [ "$(done_points "$db" "$id")" = 0 ] || fail "$id has stored points"
}

# The DDS layer: the real permissions refuse the writers in the attacker's own process.
rc=0; inject w1 submit "$WORK/spec.toml" || rc=$?
[ "$rc" = 3 ] || fail "w1's submit was not refused locally (exit $rc): $(cat "$WORK/inject-w1.log")"
rc=0; inject w1 cancel "$id" || rc=$?
[ "$rc" = 3 ] || fail "w1's cancel was not refused locally (exit $rc)"
rc=0; inject alice results "$id" || rc=$?
[ "$rc" = 3 ] || fail "alice's results were not refused locally (exit $rc)"
grep -q "refused locally: cannot create writer for hopsweep_control_requests" "$WORK/inject-w1.log" || fail "w1: no local refusal"
grep -q "refused locally: cannot create writer for hopsweep_results" "$WORK/inject-alice.log" || fail "alice: no local refusal"
unchanged
for kind in work_requests results controls; do
  [ "$(refused "$kind")" = 0 ] || fail "the coordinator refused $kind itself: the DDS layer let them through"
done
pass "real permissions: worker submit and cancel, client results refused by DDS; the coordinator never saw them"

# The DDS layer across the wire: permissions signed by a CA of the attacker's own.
rc=0; inject worker-forged submit "$WORK/spec.toml" || rc=$?
[ "$rc" = 1 ] || fail "the forged-permissions identity's submit was not refused (exit $rc)"
rc=0; inject worker-forged cancel "$id" || rc=$?
[ "$rc" = 1 ] || fail "the forged-permissions identity's cancel was not refused (exit $rc)"
grep -q "cancel: no coordinator matched" "$WORK/inject-worker-forged.log" || fail "the forged identity matched the coordinator"
grep -q "Error validating remote permissions" "$WORK/coordinator.log" || fail "the coordinator did not refuse the forged permissions"
unchanged
pass "permissions signed by another CA: refused by the coordinator's access control, never matched"

# The application layer alone: allow-everything permissions from the real permissions CA.
inject worker-everything submit "$WORK/spec.toml" || fail "worker-everything's submit was not answered"
grep -q "reply ok=0 error=refused: identity CN=worker-everything,OU=worker,O=hopsweep may not send control" \
  "$WORK/inject-worker-everything.log" || fail "worker-everything's submit not refused: $(cat "$WORK/inject-worker-everything.log")"
inject worker-everything cancel "$id" || fail "worker-everything's cancel failed"
[ "$(grep -c "reply ok=0 error=refused" "$WORK/inject-worker-everything.log")" = 2 ] || fail "worker-everything's cancel not refused"
inject client-everything results "$id" || fail "client-everything's results were not delivered"
grep -q "results: written, acknowledged" "$WORK/inject-client-everything.log" || fail "the forged results did not reach the coordinator"
as val "$HOPSWEEP" cancel "$id" --timeout 20 >"$WORK/viewer-cancel.out" 2>&1 && fail "the viewer's cancel succeeded"
grep -q "refused: identity CN=val,OU=viewer,O=hopsweep is a viewer" "$WORK/viewer-cancel.out" || fail "viewer: $(cat "$WORK/viewer-cancel.out")"
unchanged
# One refusal each for the submit, the cancel and the viewer's cancel. A sender resends a request
# it has had no answer to after 1 s (the CLI and the injector alike), and a secured reply can take
# longer than that on a loaded machine: the coordinator answers every copy but counts a request once.
refused_controls=$(refused controls)
[ "$refused_controls" = 3 ] ||
  fail "refused control requests: $refused_controls, expected 3 (submit, cancel, viewer cancel)"
[ "$(refused results)" = 1 ] || fail "refused results: $(refused results), expected 1"
pass "allow-everything permissions: submit, cancel, results and the viewer's cancel refused by the receiver and counted"

# The worker's check, with the DDS layer off: a forged assignment and a forged "cancelled" of
# the running sweep, written the moment the worker's readers match (the injectors start
# first). Believed, the cancel would make the worker drop the sweep's jobs ("the sweep has
# ended") and the assignment would be computed and its results counted as stale.
HOPSWEEP_INJECT_WAIT_S=20 inject client-everything assign w1 "$WORK/spec.toml" forged-sweep & assign=$!
HOPSWEEP_INJECT_WAIT_S=20 inject client-everything progress "$id" & progress=$!
PIDS+=("$assign" "$progress")
start_worker w1 --identity "$ca/w1"; worker=$WORKER_PID
wait "$assign" || fail "the forged assignment was not delivered"
wait "$progress" || fail "the forged progress was not delivered"
[ "$(done_points "$db" "$id")" -lt "$total" ] || fail "the sweep ended before the forgeries arrived: nothing was shown"
wait_until 60 is_done "$db" "$id"
[ "$(status_counter "$(as val "$HOPSWEEP" status --json --timeout 20)" stale)" = 0 ] || fail "the forged assignment was computed"
check_exactly_once "$db" "$id" "$total"
grep -q "the sweep has ended" "$WORK/w1.log" && fail "the worker believed the forged cancel: $(grep ended "$WORK/w1.log")"
[ "$(sql "$db" "SELECT count(*) FROM provenance WHERE worker_id != 'w1'")" = 0 ] || fail "results from another worker id were stored"
kill -TERM "$worker"
wait_until 20 grep -q "w1: stopped; " "$WORK/w1.log"
grep -q "w1: stopped; 0 message(s) ignored, 2 refused" "$WORK/w1.log" || fail "the worker: $(grep stopped "$WORK/w1.log")"
pass "the worker refused the client's forged assignment and cancel (2 refused); the sweep completed, every point once, all from w1"

# The counterpart: the same allow-everything submit, to a coordinator whose receiver does not check
# roles (a test-only build; hopsweep-coordinator has no such switch). It goes through: a worker
# identity creates a sweep. So the refusal above is the receiver's check, and nothing else.
kill -TERM "$COORDINATOR_PID"
wait "$COORDINATOR_PID" 2>/dev/null || true
unchecked_db="$WORK/unchecked.db"
"$HOPSWEEP_UNCHECKED_COORDINATOR" "$unchecked_db" "$ca/coord" >>"$WORK/unchecked.log" 2>&1 & unchecked=$!
PIDS+=("$unchecked")
wait_until 20 grep -q "unchecked coordinator: ready" "$WORK/unchecked.log"
: >"$WORK/inject-worker-everything.log"
inject worker-everything submit "$WORK/spec.toml" || fail "worker-everything's submit was not answered"
grep -q "reply ok=1" "$WORK/inject-worker-everything.log" ||
  fail "with the receiver's check off the submit was still refused: $(cat "$WORK/inject-worker-everything.log")"
[ "$(sql "$unchecked_db" "SELECT count(*) FROM sweeps")" = 1 ] || fail "no sweep was created with the check off"
kill -TERM "$unchecked"
wait "$unchecked" 2>/dev/null || true
pass "with the receiver's role check off, the worker identity's submit creates a sweep: the check is what refused it"
