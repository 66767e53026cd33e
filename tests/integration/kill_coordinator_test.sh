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
# A job takes a worker well under a second now, so both workers are paused across the restart
# to make sure each holds an unfinished job when the coordinator dies (what adoption is for);
# they resume once the new coordinator is up.
workers=("${PIDS[1]}" "${PIDS[2]}")
kill -STOP "${workers[@]}"
kill -9 "$first"
at_kill=$(done_points "$db" "$id")
echo "killed the coordinator at $at_kill of $BIG_TOTAL points"
sleep 1
start_coordinator "$db"
sleep 1
kill -CONT "${workers[@]}"
wait_until 180 is_done "$db" "$id"
check_exactly_once "$db" "$id" "$BIG_TOTAL"
[ "$at_kill" -lt "$BIG_TOTAL" ] || fail "the sweep had finished before the kill; the test proved nothing"
pass "sweep resumed after a coordinator restart; nothing lost or duplicated"
# Restart waste (issue 11): the restarted coordinator adopts the jobs the workers still hold, so
# at most one job per worker thread is computed twice (2 threads here): refused samples, stored
# duplicates and jobs handed out again all stay within that. A worker also writes its recently
# acknowledged batches again to a coordinator it matches anew (the dead one may not have
# committed them): those copies, found stored as they are, count as rewritten, not duplicates.
read -r dups refused job_size < <(sql "$db" "SELECT duplicates, refused_samples, job_size FROM sweeps WHERE id = '$id'" | tr "|" " ")
status=$("$HOPSWEEP" status --json --timeout 20) || fail "status after the restart"
read -r reissued adopted rewritten < <(echo "$status" | /usr/bin/python3 -c 'import json,sys; s=json.load(sys.stdin); print(s["reissued_jobs"], s["adopted_jobs"], s["rewritten_samples"])')
echo "restart waste: $dups duplicate results, $refused samples in refused batches, $reissued jobs reissued, $adopted adopted, $rewritten samples only written again (job size $job_size, 2 worker threads)"
[ "$refused" -le $((2 * job_size)) ] && [ "$dups" -le $((2 * job_size)) ] && [ "$reissued" -le 2 ] ||
  fail "restart cost more than one job per worker thread: $dups duplicates, $refused refused samples, $reissued reissued jobs"
pass "restart waste within one job per worker thread: $dups duplicate results, $refused refused samples, $reissued jobs reissued"
# What keeps the waste that low: each worker still held a job (running, its results waiting for a
# coordinator, or queued) and the restarted coordinator adopted it instead of handing it out again.
[ "$adopted" -ge 1 ] || fail "the restarted coordinator adopted none of the jobs the workers held (adopted_jobs $adopted)"
pass "the restarted coordinator adopted $adopted job(s) the workers held"
kill -0 "${PIDS[1]}" && kill -0 "${PIDS[2]}" || fail "a worker died with the coordinator"
pass "workers survived the coordinator restart"
