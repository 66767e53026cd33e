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

# Plain SQL over the results database; rows() also loads the hopsweep SQLite extension, whose
# sample_rows table reads every stored point (docs/results.md), as a researcher's sqlite3 would.
sql() { sqlite3 -batch -noheader "$1" "$2"; }
rows() { sqlite3 -batch -noheader -cmd ".load ${HOPSWEEP_SQLITE_EXTENSION:?path of the hopsweep SQLite extension}" "$1" "$2"; }

# wait_until SECONDS COMMAND...: polls every 0.2 s; fails the test on timeout.
wait_until() {
  local limit=$1; shift
  local deadline=$((SECONDS + limit))
  until "$@"; do
    [ "$SECONDS" -lt "$deadline" ] || fail "timed out after ${limit}s waiting for: $*"
    sleep 0.2
  done
}

done_points() {
  sql "$1" "SELECT (SELECT coalesce(sum(points), 0) FROM blocks WHERE sweep_id = '$2')
                 + (SELECT count(*) FROM links WHERE sweep_id = '$2')" 2>/dev/null || echo 0
}
# Points of sweep ID stored from results of the worker named WORKER_ID (blocks it sent).
points_from() {
  sql "$1" "SELECT coalesce(sum(b.points), 0) FROM blocks b JOIN provenance w ON w.id = b.provenance
             WHERE b.sweep_id = '$2' AND w.worker_id = '$3'" 2>/dev/null || echo 0
}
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
  IFS='|' read -r rows distinct lo hi < <(rows "$db" "SELECT count(*), count(DISTINCT idx), min(idx), max(idx)
                                                       FROM sample_rows WHERE sweep_id = '$id'")
  [ "$rows" = "$total" ] && [ "$(done_points "$db" "$id")" = "$total" ] || fail "$id has $rows stored points, expected $total"
  [ "$distinct" = "$total" ] || fail "$id has $distinct distinct points, expected $total"
  [ "$lo" = 0 ] && [ "$hi" = $((total - 1)) ] || fail "$id stores indices $lo..$hi, expected 0..$((total - 1))"
}

# Values of the newest sweep in DB_A equal those of the newest in DB_B, point by point (by idx:
# the same spec). Re-issued jobs warm-start their gait solves from other neighbours, so results
# agree to the gait solver's tolerance, not bit for bit: 1e-9 relative on e_hat and x_dot0.
check_same_values() {
  local db_a=$1 db_b=$2 total=$3 newest="SELECT id FROM sweeps ORDER BY created_at DESC LIMIT 1"
  rows "$db_a" "SELECT idx, status, ehat, xdot0 FROM sample_rows WHERE sweep_id = ($newest)" >"$WORK/values-a"
  rows "$db_b" "SELECT idx, status, ehat, xdot0 FROM sample_rows WHERE sweep_id = ($newest)" >"$WORK/values-b"
  python3 - "$WORK/values-a" "$WORK/values-b" "$total" <<'PY' || fail "the faulty and the fault-free run differ"
import sys
def load(path):
    with open(path) as f:
        return {row[0]: row[1:] for row in (line.rstrip("\n").split("|") for line in f)}
a, b, total = load(sys.argv[1]), load(sys.argv[2]), int(sys.argv[3])
common = a.keys() & b.keys()
def close(x, y):
    return (x == "" and y == "") or (x != "" and y != "" and abs(float(x) - float(y)) <= 1e-9 * max(abs(float(y)), 1.0))
differ = [k for k in common if a[k][0] != b[k][0] or not close(a[k][1], b[k][1]) or not close(a[k][2], b[k][2])]
if len(common) != total or differ:
    print(f"{len(common)} of {total} points in both; {len(differ)} differ, e.g. {differ[:3]}", file=sys.stderr)
    sys.exit(1)
PY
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

# The ~40k-point fault-injection spec (tests/integration/fault-sweep.toml) at rtol 1e-12: ~4x
# the work per point of the spec's 1e-9, a few seconds on two workers, so a fault placed while
# it runs lands in it (at 1e-9 the science core finishes it in well under a second).
write_big_spec() {
  sed 's/rtol = 1e-9/rtol = 1e-12/' "$HOPSWEEP_SOURCE_DIR/tests/integration/fault-sweep.toml" >"$1"
  grep -q "rtol = 1e-12" "$1" || fail "fault-sweep.toml no longer has the rtol write_big_spec tightens"
}
BIG_TOTAL=40400
# write_long_spec FILE: the big sweep ten times finer in theta0 (400,400 points, jobs of 2 lines of
# 1001): tens of seconds of work, for a test that must act on a sweep still running however fast
# the workers are. Cancel it; never wait for it.
write_long_spec() { sed 's/step = 0.25/step = 0.025/' "$HOPSWEEP_SOURCE_DIR/tests/integration/fault-sweep.toml" >"$1"; }
LONG_TOTAL=400400
LONG_JOB=2002

# Designs (docs/design.md). design_best: a `design --json` object's best design and evaluation
# count on one line, for comparing runs bit for bit.
design_best() { python3 -c 'import json,sys; j=json.load(sys.stdin); print(json.dumps(j["best"], sort_keys=True), j["evaluations"])'; }
# write_design_2d FILE: examples/redesign-fig3.toml with the spring k free too (a 5 x 5 scan, no
# fronts): 57 evaluations, enough to be killed part-way.
write_design_2d() {
  cat "$HOPSWEEP_SOURCE_DIR/examples/redesign-fig3.toml" - >"$1" <<'TOML'

[[design.variables]]
name = "k"
from = 5000.0
to = 20000.0
TOML
  sed -i 's/^scan = 9/scan = 5/; s/^front_points = 4.*/front_points = 0/' "$1"
}
