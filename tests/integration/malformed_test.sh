# Malformed and wrong-version messages on every hopsweep topic: ignored and counted, answered
# with an error where a reply is due, and no process dies.
source "$(dirname "$0")/lib.sh"
db="$WORK/results.db"
start_coordinator "$db"; coordinator=$COORDINATOR_PID
start_worker w1; worker=$WORKER_PID
id=$("$HOPSWEEP" submit "$HOPSWEEP_SOURCE_DIR/examples/paper-fig6.toml" --timeout 20) || fail "submit failed"
"$HOPSWEEP_INJECT" coordinator "$id" >"$WORK/inject.out" 2>&1 || fail "injector failed: $(cat "$WORK/inject.out")"
"$HOPSWEEP_INJECT" worker w1 >>"$WORK/inject.out" 2>&1 || fail "worker injector failed"
grep -q "reply r1 ok=0 error=unknown command 'frobnicate'" "$WORK/inject.out" || fail "no error reply to a bad command"
grep -q "reply r2 ok=0 error=.*(syntax)" "$WORK/inject.out" || fail "no error reply to a bad spec"
grep -q "reply r3 ok=0 error=bad filter" "$WORK/inject.out" || fail "no error reply to a bad filter"
pass "bad control requests get error replies"

wait_until 60 is_done "$db" "$id"
check_exactly_once "$db" "$id" 202
kill -0 "$coordinator" || fail "the coordinator died"
kill -0 "$worker" || fail "the worker died"
pass "sweep completed; coordinator and worker alive"

status=$("$HOPSWEEP" status --json --timeout 20)
echo "$status" | grep -q '"wrong_version":[1-9]' || fail "wrong-version messages not counted: $status"
echo "$status" | grep -q '"malformed":[1-9]' || fail "malformed messages not counted: $status"
echo "$status" | grep -q '"stale":[1-9]' || fail "results for unknown sweeps not counted: $status"
[ "$(sql "$db" "SELECT count(*) FROM samples WHERE status NOT IN ('ok','motor_saturates','falls','no_periodic_gait','integrator_failed')")" = 0 ] \
  || fail "a malformed sample was stored"
pass "malformed messages ignored and counted: $(echo "$status" | grep -o '"ignored_messages":{[^}]*}')"
