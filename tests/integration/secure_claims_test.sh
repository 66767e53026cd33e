# Made-up worker ids claiming crashes: issue 20's second insider attack in its sharpest form. A
# legitimate worker identity (worker-m) sends work requests under made-up ids fake-1..3, each
# reporting that it crashed computing every job of a sweep, right after the coordinator restarted
# (a resumed sweep's earlier holders are unknown, so a claim to have held a job is believed, and
# an unchecked claim counts once per identity and job: docs/architecture.md, "Failures and
# quarantine"). Three made-up ids are three pieces of evidence against every job. The real
# coordinator refuses every request whose worker id is not its sender's certificate name (or
# NAME/SUFFIX) and counts them; the same claims under worker-m/a..c, ids worker-m may use, count
# once per job, as one identity's. Nothing is quarantined, and the honest worker completes the
# sweep. The counterpart: a coordinator built without the id check
# (tests/integration/unchecked_coordinator.cc) quarantines every job, and the sweep ends
# incomplete with no point computed.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/secure_lib.sh"
insiders_domain

# coordinator KIND DB: the real coordinator or the one without the check, on DB (sets COORD).
coordinator() {
  if [ "$1" = real ]; then
    start_coordinator "$2" --identity "$ca/coord"; COORD=$COORDINATOR_PID
  else
    "$HOPSWEEP_UNCHECKED_COORDINATOR" "$2" "$ca/coord" >>"$WORK/unchecked.log" 2>&1 & COORD=$!
    PIDS+=("$COORD")
  fi
}
# claims KIND DB: a sweep with no worker yet, the coordinator killed and started again, then the
# made-up ids' crash claims (3 s of repeated reports). Sets id, jobs, quarantined.
claims() {
  local kind=$1 db=$2
  coordinator "$kind" "$db"
  id=$(as alice "$HOPSWEEP" submit "$WORK/spec.toml" --timeout 30) || fail "alice's submit failed ($kind)"
  jobs=$(sql "$db" "SELECT (total + job_size - 1) / job_size FROM sweeps WHERE id = '$id'")
  kill -9 "$COORD"; wait "$COORD" 2>/dev/null || true
  coordinator "$kind" "$db"
  as worker-m "$HOPSWEEP_INJECT" claim-crashes "$id" "$jobs" fake-1,fake-2,fake-3,worker-m/a,worker-m/b,worker-m/c \
    >>"$WORK/claim.log" 2>&1 ||
    fail "the claimer failed: $(cat "$WORK/claim.log")"
  sleep 1  # the last reports through the coordinator's loop
  quarantined=$(sql "$db" "SELECT count(*) FROM quarantine WHERE sweep_id = '$id'")
}

db="$WORK/results.db"
claims real "$db"
grep -q "claim: 6 made-up ids claimed crashes of $jobs jobs" "$WORK/claim.log" || fail "no claim was sent: $(cat "$WORK/claim.log")"
status=$(as alice "$HOPSWEEP" status --json --timeout 20) || fail "status"
foreign=$(echo "$status" | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["refused_messages"]["foreign_worker_ids"])')
reports=$(status_counter "$status" crash_reports)
echo "real coordinator: $foreign requests under made-up ids refused, $reports crash reports counted, $quarantined of $jobs jobs quarantined"
[ "$foreign" -gt 0 ] || fail "no request under a made-up id was refused"
[ "$reports" = "$jobs" ] && [ "$quarantined" = 0 ] ||
  fail "expected one report per job (worker-m's, under its three ids) and none quarantined: $reports reports, $quarantined jobs quarantined"
start_worker worker-b --identity "$ca/worker-b"
wait_until 90 is_done "$db" "$id"
check_exactly_once "$db" "$id" "$total"
pass "crash claims under made-up ids refused ($foreign requests), worker-m's three ids counted once per job; nothing quarantined; the honest worker completed the sweep"
kill -TERM "$WORKER_PID" "$COORD"; wait "$WORKER_PID" "$COORD" 2>/dev/null || true

# The counterpart: no check of the declared worker id against the sender's certificate.
unchecked_db="$WORK/unchecked.db"
: >"$WORK/claim.log"
claims unchecked "$unchecked_db"
state=$(sweep_state "$unchecked_db" "$id")
echo "without the check: $quarantined of $jobs jobs quarantined, the sweep $state with $(done_points "$unchecked_db" "$id") points"
[ "$quarantined" = "$jobs" ] && [ "$state" = incomplete ] ||
  fail "without the check the claims did no harm: $quarantined of $jobs jobs quarantined, the sweep $state"
pass "without the check three made-up ids quarantine all $jobs jobs and end the sweep incomplete: the check is what refused them"
