# A genuinely poison job beside infrastructure faults: job 2 of the sweep aborts every worker
# that starts it (tests/integration/poison_worker.cc, a test program); a supervisor loop here
# starts each worker again under its id, as Slurm or Kubernetes would, and the restarted worker
# reports the crash from its crash journal. The same workers are also killed with kill -9 twice
# while they run other jobs: no record, no evidence. Exactly job 2 is quarantined, after exactly
# --max-failures (3) crash reports; its points are missing and every other point is stored once.
# (docs/architecture.md, "Failures and quarantine".)
source "$(dirname "$0")/lib.sh"
: "${HOPSWEEP_POISON_WORKER:?path of hopsweep_poison_worker}"
export TMPDIR="$WORK"  # the crash journals: this test's alone
poison=2
cp "$HOPSWEEP_SOURCE_DIR/tests/integration/poison-sweep.toml" "$WORK/spec.toml"
total=4040
db="$WORK/results.db"
start_coordinator "$db"
declare -A pid_of
start_poison() {
  "$HOPSWEEP_POISON_WORKER" "$1" "$poison" >>"$WORK/$1.log" 2>&1 &
  pid_of[$1]=$!
  PIDS+=("$!")
}
start_poison p1
start_poison p2
id=$("$HOPSWEEP" submit "$WORK/spec.toml" --timeout 20) || fail "submit failed"
job_size=$(sql "$db" "SELECT job_size FROM sweeps WHERE id = '$id'")
# Supervise: start a dead worker again; kill -9 each once mid-sweep, while it runs another job.
crashes=0 kills=0
deadline=$((SECONDS + 150))
# Part B of issue 20 ends such a sweep `incomplete`, not `done`: wait for any end.
ended() { [ "$(sweep_state "$db" "$id")" != running ]; }
until ended; do
  [ "$SECONDS" -lt "$deadline" ] || fail "the sweep did not finish in 150 s: $(coordinator_status)"
  for w in p1 p2; do
    if ! kill -0 "${pid_of[$w]}" 2>/dev/null; then
      wait "${pid_of[$w]}" 2>/dev/null && rc=0 || rc=$?
      [ "$rc" = 137 ] || crashes=$((crashes + 1))  # 134: SIGABRT, the poison job
      start_poison "$w"
    fi
  done
  if [ "$kills" -lt 2 ] && [ "$(done_points "$db" "$id")" -ge $(( (kills + 1) * total / 4 )) ]; then
    victim=$([ "$kills" = 0 ] && echo p1 || echo p2)
    kill -9 "${pid_of[$victim]}"
    kills=$((kills + 1))
    echo "kill -9 of $victim at $(done_points "$db" "$id") points"
  fi
  sleep 0.2
done
status=$(coordinator_status) || fail "status"
reports=$(status_counter "$status" crash_reports)
echo "workers crashed $crashes times on the poison job, $kills killed with kill -9; $reports crash reports counted"
[ "$kills" = 2 ] || fail "the kill -9s did not land mid-sweep"
[ "$reports" = 3 ] || fail "expected exactly 3 crash reports (max failures), got $reports"
[ "$crashes" -ge 3 ] || fail "only $crashes crashes, yet the job was quarantined"
grep -q "crashed computing job $poison" "$WORK"/p*.log || fail "no restarted worker read its crash journal"
pass "the poison job was quarantined after 3 crash reports; the two kill -9s counted nothing"

read -r qjob qcrashes qerror < <(sql "$db" "SELECT job, crashes, error FROM quarantine WHERE sweep_id = '$id'" | tr '|' ' ')
[ "$(sql "$db" "SELECT count(*) FROM quarantine WHERE sweep_id = '$id'")" = 1 ] || fail "more than one job quarantined"
[ "$qjob" = "$poison" ] && [ "$qcrashes" = 3 ] || fail "quarantined job $qjob after $qcrashes, expected job $poison after 3"
echo "$qerror" | grep -q "crashed" || fail "quarantine reason: $qerror"
# The sweep's end: `incomplete` (or, before that state existed, `done`) with the missing points said.
state=$(sweep_state "$db" "$id")
[ "$state" = incomplete ] || [ "$state" = done ] || fail "the sweep ended $state"
message=$(sql "$db" "SELECT message FROM sweeps WHERE id = '$id'")
echo "$message" | grep -q "1 job(s) quarantined" || fail "message: $message"
lo=$((poison * job_size)); hi=$(((poison + 1) * job_size))
IFS='|' read -r n distinct inside < <(rows "$db" "SELECT count(*), count(DISTINCT idx),
    sum(idx >= $lo AND idx < $hi) FROM sample_rows WHERE sweep_id = '$id'")
[ "$inside" = 0 ] || fail "$inside points of the poison job are stored"
[ "$n" = $((total - job_size)) ] && [ "$distinct" = "$n" ] ||
  fail "$n points stored ($distinct distinct), expected every other point once: $((total - job_size))"
pass "exactly the poison job's $job_size points are missing; the other $n are stored once"
