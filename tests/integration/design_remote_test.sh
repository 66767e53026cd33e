# hopsweep design --remote: a design on a long-running coordinator and its workers, the
# coordinator killed (-9) mid-search and started again on the same database: the search goes on
# (its running evaluations resumed by the new coordinator, a lost submit asked again), every
# evaluation is stored once, and the answer is the in-process search's, bit for bit.
source "$(dirname "$0")/lib.sh"
db="$WORK/remote.db"
write_design_2d "$WORK/2d.toml"
"$HOPSWEEP" design "$WORK/2d.toml" --json | design_best >"$WORK/here.txt" || fail "in-process design failed"

start_coordinator "$db" --commit-interval 0.05
first=$COORDINATOR_PID
start_worker w1
start_worker w2
wait_until 20 test -f "$db"
"$HOPSWEEP" design "$WORK/2d.toml" --db "$db" --remote --timeout 3 --json >"$WORK/remote.json" 2>"$WORK/design.log" &
client=$!
PIDS+=("$client")
done_sweeps() { sql "$db" "SELECT count(*) FROM sweeps WHERE state = 'done'" 2>/dev/null || echo 0; }
wait_until 60 bash -c "[ \$(sqlite3 '$db' \"SELECT count(*) FROM sweeps WHERE state = 'done'\" 2>/dev/null || echo 0) -ge 30 ]"
before=$(done_sweeps)
kill -9 "$first"
sleep 1
start_coordinator "$db" --commit-interval 0.05
wait "$client" || fail "the design failed across the coordinator's restart: $(tail -3 "$WORK/design.log")"
design_best <"$WORK/remote.json" >"$WORK/remote.txt"
cmp -s "$WORK/here.txt" "$WORK/remote.txt" || fail "remote best differs: $(cat "$WORK/remote.txt") vs $(cat "$WORK/here.txt")"
n=$(awk '{print $NF}' "$WORK/here.txt")
[ "$(sql "$db" "SELECT count(DISTINCT spec) FROM sweeps WHERE state = 'done'")" = "$n" ] || fail "expected $n distinct evaluations stored"
[ "$(sql "$db" "SELECT count(*) - count(DISTINCT spec) FROM sweeps")" = 0 ] || fail "an evaluation was submitted twice"
[ "$before" -ge 30 ] || fail "the coordinator was killed after only $before evaluations"
pass "coordinator killed after $before of $n evaluations and restarted: the design finished with the in-process best ($(grep -o '[0-9]* evaluation.*resumed' "$WORK/design.log"))"

# Recorded in the coordinator's database (the client may only read it): `design ID` replays it
# from its stored evaluations, with the same best; run again, it is the same design.
[ "$(sql "$db" "SELECT count(*) FROM designs")" = 1 ] || fail "the remote design is not recorded in designs"
design_id=$(sql "$db" "SELECT id FROM designs")
"$HOPSWEEP" design "$design_id" --db "$db" --json | design_best >"$WORK/stored.txt" || fail "design $design_id --db failed"
cmp -s "$WORK/here.txt" "$WORK/stored.txt" || fail "the stored design's best differs: $(cat "$WORK/stored.txt")"
"$HOPSWEEP" design "$WORK/2d.toml" --db "$db" --remote --timeout 3 >"$WORK/again.txt" 2>"$WORK/again.log" ||
  fail "the design run again failed: $(tail -3 "$WORK/again.log")"
grep -q "^design id $design_id " "$WORK/again.txt" || fail "run again, it names another id: $(head -1 "$WORK/again.txt")"
grep -q ": 0 evaluation sweep(s) computed," "$WORK/again.log" || fail "run again, it computed: $(tail -1 "$WORK/again.log")"
pass "recorded as $design_id: design ID replays it with the same best; run again under the same id, nothing computed"
