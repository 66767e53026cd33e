# kill -9 one of two workers mid-sweep: the sweep completes, every point is stored exactly once,
# and the values equal those of a fault-free run of the same spec.
source "$(dirname "$0")/lib.sh"
write_big_spec "$WORK/spec.toml"
db="$WORK/faulty.db"
start_coordinator "$db"
start_worker w1; victim=$WORKER_PID
start_worker w2
id=$("$HOPSWEEP" submit "$WORK/spec.toml" --timeout 20) || fail "submit failed"
wait_until 60 at_least "$db" "$id" $((BIG_TOTAL / 5))
kill -9 "$victim"
echo "killed worker w1 at $(done_points "$db" "$id") of $BIG_TOTAL points"
wait_until 180 is_done "$db" "$id"
check_exactly_once "$db" "$id" "$BIG_TOTAL"
pass "sweep completed after a worker was killed; every point stored once"

check_matches_fault_free_run "$WORK/spec.toml" "$db" "$BIG_TOTAL"
