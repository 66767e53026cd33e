# A worker paused (SIGSTOP) past its lease: its jobs are re-issued; when it resumes, its late
# results are recognised as duplicates and change nothing.
source "$(dirname "$0")/lib.sh"
write_big_spec "$WORK/spec.toml"
db="$WORK/results.db"
start_coordinator "$db" --lease-ms 2000
start_worker w1; paused=$WORKER_PID
start_worker w2
id=$("$HOPSWEEP" submit "$WORK/spec.toml" --timeout 20) || fail "submit failed"
wait_until 60 at_least "$db" "$id" $((BIG_TOTAL / 10))
kill -STOP "$paused"
# Past both the 2 s job lease and the 2 s participant lease.
sleep 5
kill -CONT "$paused"
wait_until 180 is_done "$db" "$id"
check_exactly_once "$db" "$id" "$BIG_TOTAL"
# The other worker may finish the whole sweep while this one is paused; the paused worker's late
# results then arrive after "done" (it rediscovers the coordinator first): wait for them.
has_duplicates() { [ "$(sql "$db" "SELECT duplicates FROM sweeps WHERE id = '$id'")" -gt 0 ]; }
wait_until 30 has_duplicates
check_exactly_once "$db" "$id" "$BIG_TOTAL"
duplicates=$(sql "$db" "SELECT duplicates FROM sweeps WHERE id = '$id'")
pass "paused worker's jobs re-issued; its $duplicates late results counted as duplicates"
