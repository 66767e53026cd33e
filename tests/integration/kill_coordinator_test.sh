# kill -9 the coordinator mid-sweep and start it again on the same database: the sweep resumes
# and completes with nothing lost or duplicated; the workers reconnect by themselves.
source "$(dirname "$0")/lib.sh"
write_big_spec "$WORK/spec.toml"
db="$WORK/results.db"
start_coordinator "$db"; first=$COORDINATOR_PID
start_worker w1
start_worker w2
id=$("$HOPSWEEP" submit "$WORK/spec.toml" --timeout 20) || fail "submit failed"
wait_until 60 at_least "$db" "$id" $((BIG_TOTAL / 4))
kill -9 "$first"
at_kill=$(done_points "$db" "$id")
echo "killed the coordinator at $at_kill of $BIG_TOTAL points"
sleep 1
start_coordinator "$db"
wait_until 180 is_done "$db" "$id"
check_exactly_once "$db" "$id" "$BIG_TOTAL"
[ "$at_kill" -lt "$BIG_TOTAL" ] || fail "the sweep had finished before the kill; the test proved nothing"
pass "sweep resumed after a coordinator restart; nothing lost or duplicated"
kill -0 "${PIDS[1]}" && kill -0 "${PIDS[2]}" || fail "a worker died with the coordinator"
pass "workers survived the coordinator restart"
