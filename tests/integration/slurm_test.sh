# slurm_test.sh BUILD_DIR: hopsweep workers started only by Slurm. A one-node Slurm cluster of
# the test's own (tests/integration/slurm_cluster.sh) runs deploy/slurm/hopsweep-worker.sbatch
# as a job array of 3 single-CPU tasks on a two-CPU node (so the third waits for a free CPU);
# one running task is scancelled after its worker has stored results, mid-sweep. The sweep
# completes with every point stored exactly once and the values of a fault-free run, the
# cancelled worker drains (finishes its jobs, then exits on SIGTERM) before Slurm's SIGKILL,
# and the remaining tasks end by themselves (--exit-when-idle) once the work is done.
#
# The Slurm daemons cannot run inside `unshare -n` here (/work/shared/TOOLCHAIN.md), so this
# test runs in the machine's own network namespace: the daemons bind to 127.0.0.1 only, and
# every hopsweep process uses the loopback-only profile (deploy/dds/hopsweep-local.xml) on a
# DDS domain of this test. Where Slurm cannot run, it says why and fails: a test that cannot
# run here is not a pass (deploy/install-deps.sh installs slurm-wlm and munge).
# Last line: "slurm: <N> array tasks, <P> points, exactly once: yes|no".
set -euo pipefail
BUILD=$(cd "${1:?usage: slurm_test.sh BUILD_DIR}" && pwd)  # absolute: jobs run in their own folder
here=$(cd "$(dirname "$0")" && pwd)
: "${HOPSWEEP:=$BUILD/client/hopsweep}" "${HOPSWEEP_COORDINATOR:=$BUILD/coordinator/hopsweep-coordinator}"
: "${HOPSWEEP_WORKER:=$BUILD/worker/hopsweep-worker}" "${HOPSWEEP_DOMAIN:=41}"
: "${HOPSWEEP_SOURCE_DIR:=$(cd "$here/../.." && pwd)}"
export HOPSWEEP HOPSWEEP_COORDINATOR HOPSWEEP_WORKER HOPSWEEP_DOMAIN HOPSWEEP_SOURCE_DIR
source "$here/lib.sh"
source "$here/slurm_cluster.sh"

TASKS=3 TOTAL=160400 IDLE_S=8
SUMMARY="slurm: $TASKS array tasks, $TOTAL points, exactly once: no"
cannot_run() { SUMMARY="slurm: cannot run here: $*"; fail "Slurm cannot run here: $*"; }
# Workers left running (none, unless the test failed before their tasks ended): their pids are
# on the first line of each task's output.
stop_leftover_workers() {
  local f pid
  for f in "$WORK"/task-*.log; do
    [ -f "$f" ] || continue
    pid=$(sed -n 's/.* pid \([0-9]*\)$/\1/p' "$f" | head -n 1)
    # Only while that pid is still the worker (not a later process that reused it).
    [ -n "$pid" ] && [ "$(readlink "/proc/$pid/exe" 2>/dev/null)" = "$(readlink -f "$HOPSWEEP_WORKER")" ] &&
      kill -9 "$pid" 2>/dev/null || true
  done
  return 0
}
# Daemons first (they are not our children), then lib.sh's cleanup in a subshell (it ends
# with `exit`), then the summary, which must be the last line.
trap 'rc=$?; set +e; [ $rc -eq 0 ] || slurm_logs; stop_slurm_cluster; stop_leftover_workers
      ( (exit $rc); cleanup ); echo "$SUMMARY"; exit $rc' EXIT

reason=$(slurm_cannot_run_reason)
[ -z "$reason" ] || cannot_run "$reason"
# Only this test runs in the machine's namespace: a second copy at once (another checkout)
# would share its DDS domain, so copies take turns.
exec 9>/tmp/hopsweep-slurm-test.lock
flock -w 300 9 || fail "another slurm_test.sh has held /tmp/hopsweep-slurm-test.lock for 300 s"

export HOPSWEEP_DDS_PROFILE="$HOPSWEEP_SOURCE_DIR/deploy/dds/hopsweep-local.xml"
chmod 755 "$WORK"  # munged's socket lives below it
start_slurm_cluster "$WORK/slurm"
pass "one-node Slurm cluster up ($(sinfo -h -o '%c CPUs, %t'), daemons on 127.0.0.1 only)"

# Points stored from the worker of array task N.
task_points() {
  sql "$db" "SELECT coalesce(sum(b.points), 0) FROM blocks b JOIN provenance w ON w.id = b.provenance
             WHERE b.sweep_id = '$id' AND instr(w.worker_id, '-slurm${job}_$1-') > 0" 2>/dev/null || echo 0
}
task_has_points() { [ "$(task_points "$1")" -gt 0 ]; }
# The same, but a task that ended first fails the test at once (with its output).
task_stored_before_ending() {
  task_has_points "$1" && return 0
  task_gone "$1" && fail "array task $1 ended before storing anything: $(tail -n 3 "$WORK/task-${job}_$1.log")"
  return 1
}
task_running() { [ "$(squeue -h -j "${job}_$1" -t R -o %i 2>/dev/null)" = "${job}_$1" ]; }
task_gone() { [ -z "$(squeue -h -j "${job}_$1" 2>/dev/null)" ]; }
array_gone() { [ -z "$(squeue -h -j "$job" 2>/dev/null)" ]; }

cp "$HOPSWEEP_SOURCE_DIR/tests/integration/slurm-sweep.toml" "$WORK/spec.toml"
db="$WORK/results.db"
start_coordinator "$db" --dds-profile "$HOPSWEEP_DDS_PROFILE"
id=$("$HOPSWEEP" submit "$WORK/spec.toml" --timeout 20) || fail "submit failed"
submitted_at=$SECONDS

job=$(sbatch --parsable --array=0-$((TASKS - 1)) --cpus-per-task=1 --time=10 --chdir="$WORK" \
        --output="$WORK/task-%A_%a.log" \
        --export=ALL,HOPSWEEP_WORKER_BIN="$HOPSWEEP_WORKER",HOPSWEEP_EXIT_WHEN_IDLE=$IDLE_S \
        "$HOPSWEEP_SOURCE_DIR/deploy/slurm/hopsweep-worker.sbatch") || fail "sbatch failed"
pass "sweep $id submitted; workers: Slurm job array $job (tasks 0-$((TASKS - 1)))"

victim=0
wait_until 60 task_running "$victim"
wait_until 120 task_stored_before_ending "$victim"
# Its count is read before the scancel: a job in hand takes tens of milliseconds, so read after,
# the count could already hold what the drain stored.
before=$(task_points "$victim")
scancel "${job}_$victim"
at_cancel=$(done_points "$db" "$id")
[ "$at_cancel" -lt "$TOTAL" ] && ! is_done "$db" "$id" ||
  fail "the sweep had ended ($at_cancel of $TOTAL points) before task $victim was cancelled"
echo "scancel ${job}_$victim at $at_cancel of $TOTAL points; its worker had stored $before"
wait_until 60 task_gone "$victim"
grep -q 'stopped on a signal after finishing its jobs' "$WORK/task-${job}_$victim.log" ||
  fail "task $victim's worker did not drain on SIGTERM: $(tail -n 3 "$WORK/task-${job}_$victim.log")"
# Drained means its jobs in hand were finished and stored, not dropped: its points grew after
# the scancel (it held jobs then: it was computing mid-sweep), and no job had to be re-issued.
# Its last batches reach the database within the coordinator's commit interval (0.25 s), which
# can end after the task is gone.
for _ in $(seq 50); do [ "$(task_points "$victim")" -gt "$before" ] && break; sleep 0.2; done
after=$(task_points "$victim")
[ "$after" -gt "$before" ] ||
  fail "task $victim's worker stored nothing after the scancel ($before points before, $after after)"
pass "task $victim cancelled mid-sweep; its worker finished its jobs ($before -> $after points) and exited before SIGKILL"

wait_until 300 is_done "$db" "$id"
check_exactly_once "$db" "$id" "$TOTAL"
reissued=$(status_counter "$(coordinator_status)" reissued_jobs)
[ "$reissued" = 0 ] || fail "$reissued job(s) re-issued: the cancelled worker left work behind"
pass "sweep completed $((SECONDS - submitted_at)) s after its submission; every point stored once, no job re-issued"
per_task=""
for t in $(seq 0 $((TASKS - 1))); do per_task+=" task $t: $(task_points "$t")"; done
echo "points per array task:$per_task"
task_has_points 1 || fail "task 1's worker stored nothing"
wait_until $((IDLE_S + 30)) array_gone
for t in $(seq 1 $((TASKS - 1))); do
  grep -q 'exiting (--exit-when-idle)' "$WORK/task-${job}_$t.log" ||
    fail "task $t did not end by --exit-when-idle: $(tail -n 3 "$WORK/task-${job}_$t.log")"
done
pass "the other tasks ended by themselves ${IDLE_S}s after the work ran out"

check_matches_fault_free_run "$WORK/spec.toml" "$db" "$TOTAL"
kill -TERM "$COORDINATOR_PID" && wait "$COORDINATOR_PID" || fail "the coordinator did not stop cleanly"
SUMMARY="slurm: $TASKS array tasks, $TOTAL points, exactly once: yes"
