# A worker paused (SIGSTOP) past its lease: when it resumes, its results are taken (it held the
# jobs), nothing is stored twice, and the pause costs at most the jobs it held.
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
# results then arrive after "done" (it rediscovers the coordinator first).
sleep 3  # its last batches, if any are still on their way
check_exactly_once "$db" "$id" "$BIG_TOTAL"
# What a pause costs: nothing recomputed, by design (its jobs wait behind fresh ones for a grace
# longer than the pause, and its results are taken from it as an earlier holder); at most the 2
# jobs a one-thread worker holds (one running, one queued) if the grace ran out, in refused or
# in stored-again (duplicate) samples. A worker also writes its recently acknowledged batches
# again to a coordinator it matches anew: those copies, found stored as they are, count as
# rewritten, not as duplicates.
read -r duplicates refused job_size < <(sql "$db" "SELECT duplicates, refused_samples, job_size FROM sweeps WHERE id = '$id'" | tr "|" " ")
reissued=$(status_counter "$(coordinator_status)" reissued_jobs)
echo "pause cost: $refused samples in refused batches, $reissued jobs reissued, $duplicates duplicates (job size $job_size)"
[ "$refused" -le $((2 * job_size)) ] ||
  fail "the pause cost $refused refused samples, more than the 2 jobs ($((2 * job_size))) it held"
[ "$duplicates" -le $((2 * job_size)) ] ||
  fail "the pause cost $duplicates duplicates, more than the 2 jobs ($((2 * job_size))) it held"
[ "$reissued" -le 2 ] || fail "the pause had $reissued jobs handed out again, more than the 2 it held"
pass "the pause cost at most the 2 jobs the worker held ($refused refused samples, $reissued jobs reissued)"
