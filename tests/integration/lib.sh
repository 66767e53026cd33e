# Shared set-up for hopsweep's integration and fault tests. Each test runs inside a private
# network namespace (tests/integration/in-netns.sh), on its own DDS domain, in its own
# temporary folder, and kills every process it started (by PID) when it exits.
set -euo pipefail

: "${HOPSWEEP:?path of the hopsweep program}"
: "${HOPSWEEP_COORDINATOR:?path of hopsweep-coordinator}"
: "${HOPSWEEP_WORKER:?path of hopsweep-worker}"
: "${HOPSWEEP_DOMAIN:?a DDS domain id for this test alone}"
export HOPSWEEP_DOMAIN HOPSWEEP_WORKER_BIN="$HOPSWEEP_WORKER"

WORK=$(mktemp -d /tmp/hopsweep-it.XXXXXX)
PIDS=()

# cleanup [CODE]: the exit trap; CODE is the test's exit status when another trap calls it.
cleanup() {
  local code=${1:-$?}
  for pid in "${PIDS[@]:-}"; do
    [ -n "$pid" ] && kill -CONT "$pid" 2>/dev/null || true
    [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null || true
  done
  wait 2>/dev/null || true
  fastdds shm clean >/dev/null 2>&1 || true
  if [ "$code" -ne 0 ]; then
    echo "--- logs of the failed test ---"
    for f in "$WORK"/*.log; do [ -f "$f" ] && { echo "== $f"; tail -20 "$f"; }; done
  fi
  [ -n "${KEEP_WORK:-}" ] && echo "kept $WORK" || rm -rf "$WORK"
  exit "$code"
}
trap cleanup EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }
pass() { echo "PASS: $*"; }

# start_coordinator DB [extra args...]  -> sets COORDINATOR_PID
start_coordinator() {
  local db=$1; shift
  "$HOPSWEEP_COORDINATOR" --db "$db" "$@" >>"$WORK/coordinator.log" 2>&1 &
  COORDINATOR_PID=$!
  PIDS+=("$COORDINATOR_PID")
}

# start_worker NAME [extra args...]  -> sets WORKER_PID
start_worker() {
  local name=$1; shift
  "$HOPSWEEP_WORKER" --threads 1 --id "$name" "$@" >>"$WORK/$name.log" 2>&1 &
  WORKER_PID=$!
  PIDS+=("$WORKER_PID")
}

sql() { sqlite3 -batch -noheader "$1" "$2"; }

# wait_until SECONDS COMMAND...: polls every 0.2 s; fails the test on timeout.
wait_until() {
  local limit=$1; shift
  local deadline=$((SECONDS + limit))
  until "$@"; do
    [ "$SECONDS" -lt "$deadline" ] || fail "timed out after ${limit}s waiting for: $*"
    sleep 0.2
  done
}

done_points() { sql "$1" "SELECT count(*) FROM sweep_points WHERE sweep_id = '$2'" 2>/dev/null || echo 0; }
sweep_state() { sql "$1" "SELECT state FROM sweeps WHERE id = '$2'" 2>/dev/null || echo none; }
is_done() { [ "$(sweep_state "$1" "$2")" = "done" ]; }
at_least() { [ "$(done_points "$1" "$2")" -ge "$3" ]; }

# status_counter JSON KEY: the first number named KEY in `hopsweep status --json` (each counter
# but "duplicates", which every sweep also has, appears once).
status_counter() { echo "$1" | grep -o "\"$2\":[0-9]*" | head -1 | cut -d: -f2; }
coordinator_status() { "$HOPSWEEP" status --json --timeout 20; }

# Every grid point exactly once, and nothing outside the grid.
check_exactly_once() {
  local db=$1 id=$2 total=$3
  local rows distinct lo hi
  rows=$(sql "$db" "SELECT count(*) FROM sweep_points WHERE sweep_id = '$id'")
  distinct=$(sql "$db" "SELECT count(DISTINCT idx) FROM sweep_points WHERE sweep_id = '$id'")
  lo=$(sql "$db" "SELECT min(idx) FROM sweep_points WHERE sweep_id = '$id'")
  hi=$(sql "$db" "SELECT max(idx) FROM sweep_points WHERE sweep_id = '$id'")
  [ "$rows" = "$total" ] || fail "$id has $rows stored points, expected $total"
  [ "$distinct" = "$total" ] || fail "$id has $distinct distinct points, expected $total"
  [ "$lo" = 0 ] && [ "$hi" = $((total - 1)) ] || fail "$id stores indices $lo..$hi, expected 0..$((total - 1))"
}

# Values of sweep A in DB_A equal those of sweep B in DB_B, point by point (joined on the
# content key). Re-issued jobs warm-start their gait solves from other neighbours, so results
# agree to the gait solver's tolerance, not bit for bit: 1e-9 relative on e_hat and x_dot0.
check_same_values() {
  local db_a=$1 db_b=$2 total=$3
  local joined differ
  joined=$(sqlite3 -batch -noheader "$db_a" "ATTACH '$db_b' AS b; SELECT count(*) FROM samples s JOIN b.samples t USING (key)")
  differ=$(sqlite3 -batch -noheader "$db_a" "ATTACH '$db_b' AS b; SELECT count(*) FROM samples s JOIN b.samples t USING (key)
    WHERE s.status != t.status OR abs(coalesce(s.ehat,0) - coalesce(t.ehat,0)) > 1e-9 * abs(coalesce(t.ehat,1))
       OR abs(coalesce(s.xdot0,0) - coalesce(t.xdot0,0)) > 1e-9 * abs(coalesce(t.xdot0,1))")
  [ "$joined" = "$total" ] || fail "only $joined of $total points are in both databases"
  [ "$differ" = 0 ] || fail "$differ points differ between the faulty and the fault-free run"
}

# check_matches_fault_free_run SPEC DB TOTAL: runs SPEC again with `hopsweep run` on a domain
# of its own, fault-free, and checks DB's values against it (check_same_values).
check_matches_fault_free_run() {
  local spec=$1 db=$2 total=$3
  "$HOPSWEEP" run "$spec" --workers 2 --db "$WORK/clean.db" --domain $((HOPSWEEP_DOMAIN + 1)) \
    >/dev/null 2>"$WORK/clean.log" || fail "fault-free run failed"
  check_same_values "$db" "$WORK/clean.db" "$total"
  pass "values equal the fault-free run"
}

# The ~40k-point fault-injection spec (tests/integration/fault-sweep.toml).
write_big_spec() { cp "$HOPSWEEP_SOURCE_DIR/tests/integration/fault-sweep.toml" "$1"; }
BIG_TOTAL=40400
