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
# Its late results are stored duplicates (the re-issued copy was stored first) or refused batches
# (the re-issued copy was still running): either way computed twice, and counted per sweep.
recomputed() { sql "$db" "SELECT duplicates + refused_samples FROM sweeps WHERE id = '$id'"; }
has_recomputed() { [ "$(recomputed)" -gt 0 ]; }
wait_until 30 has_recomputed
check_exactly_once "$db" "$id" "$BIG_TOTAL"
read -r duplicates refused job_size < <(sql "$db" "SELECT duplicates, refused_samples, job_size FROM sweeps WHERE id = '$id'" | tr "|" " ")
pass "paused worker's jobs re-issued; its late results counted: $duplicates duplicates, $refused samples in refused batches"
# What a pause costs: the jobs the paused worker held, no more. A one-thread worker holds at most
# two (one running, one queued: its credits), so at most 2 jobs' samples are computed twice and
# 2 jobs handed out again. (Issue 20 asks for a pause to cost nothing; this is today's bound.)
sleep 2  # its last batches, if any are still on their way
read -r duplicates refused < <(sql "$db" "SELECT duplicates, refused_samples FROM sweeps WHERE id = '$id'" | tr "|" " ")
reissued=$(status_counter "$(coordinator_status)" reissued_jobs)
echo "pause cost: $((duplicates + refused)) samples computed twice (job size $job_size), $reissued jobs reissued"
[ $((duplicates + refused)) -le $((2 * job_size)) ] ||
  fail "the pause cost $((duplicates + refused)) samples computed twice, more than the 2 jobs ($((2 * job_size))) it held"
[ "$reissued" -le 2 ] || fail "the pause had $reissued jobs handed out again, more than the 2 it held"
pass "the pause cost at most the 2 jobs the worker held"
