# hopsweep design on the fleet (docs/design.md): every evaluation an adaptive sweep computed by
# real worker processes through an embedded coordinator, stored once, reused by a second run
# and by a run with wider bounds, resumed after the coordinator is killed mid-search, and read
# back by `hopsweep design ID --db`; the fleet's answer is the in-process search's, bit for bit.
source "$(dirname "$0")/lib.sh"
spec="$HOPSWEEP_SOURCE_DIR/examples/redesign-fig3.toml"
db="$WORK/design.db"

"$HOPSWEEP" design "$spec" --json | design_best >"$WORK/here.txt" || fail "in-process design failed"
"$HOPSWEEP" run "$spec" --workers 2 --db "$db" >"$WORK/fleet.out" 2>"$WORK/fleet.log" || fail "hopsweep run of a design exited $?"
id=$(sql "$db" "SELECT id FROM designs")
[ -n "$id" ] || fail "no design recorded"
n=$(cut -d' ' -f2- "$WORK/here.txt" | awk '{print $NF}')
grep -q "$n evaluation sweep(s) computed, 0 reused" "$WORK/fleet.log" || fail "first run: $(grep 'design:' "$WORK/fleet.log")"
[ "$(sql "$db" "SELECT count(*) FROM sweeps WHERE state = 'done'")" = "$n" ] || fail "expected $n done evaluation sweeps"
pass "a design on the fleet: $n evaluations, each one adaptive sweep"

"$HOPSWEEP" design "$id" --db "$db" --json | design_best >"$WORK/stored.txt" || fail "design ID --db failed"
cmp -s "$WORK/here.txt" "$WORK/stored.txt" || fail "stored best differs from in-process: $(cat "$WORK/stored.txt") vs $(cat "$WORK/here.txt")"
"$HOPSWEEP" design "$id" --db "$db" | grep -q "active constraints motor_feasible" || fail "text output lacks the active constraint"
pass "design ID --db prints the in-process search's best, bit for bit: $(cut -c1-80 "$WORK/here.txt")"
for kind in pareto pareto_stability convergence; do
  "$HOPSWEEP" plot "$id" "$kind" --db "$db" --out "$WORK/$kind.png" >/dev/null || fail "plot $kind failed"
  [ "$(head -c 4 "$WORK/$kind.png" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "plot $kind wrote no PNG"
done
"$HOPSWEEP" report "$id" --db "$db" --out "$WORK/report" >/dev/null || fail "report of a design failed"
[ "$(grep -c 'data:image/png' "$WORK/report/index.html")" = 3 ] || fail "the design report lacks its 3 figures"
grep -q "<td>active constraints</td><td>motor_feasible</td>" "$WORK/report/index.html" || fail "the design report lacks the best design"
pass "plot ID pareto|pareto_stability|convergence and report ID draw the stored design"

"$HOPSWEEP" serve --db "$db" --listen 127.0.0.1:0 --no-live >"$WORK/serve.out" 2>"$WORK/serve.log" &
serve_pid=$!
PIDS+=("$serve_pid")
wait_until 20 grep -q "^hopsweep serve: http://127.0.0.1:" "$WORK/serve.out"
url=$(sed -nE 's|^hopsweep serve: (http://127.0.0.1:[0-9]+)/.*|\1|p' "$WORK/serve.out")
"$HOPSWEEP" design "$id" --db "$db" --json >"$WORK/design.json" || fail "design ID --db --json failed"
ehat=$(python3 -c 'import json,sys; print("%.6g" % json.load(open(sys.argv[1]))["best"]["ehat"])' "$WORK/design.json")
curl -sf "$url/designs/$id" >"$WORK/design.html" || fail "GET /designs/$id failed"
grep -q "<td>e_hat</td><td>$ehat</td>" "$WORK/design.html" || fail "the design page lacks the best e_hat $ehat"
[ "$(grep -c '<img src="/api/designs/' "$WORK/design.html")" = 3 ] || fail "the design page lacks its 3 figures"
curl -sf "$url/api/designs/$id" | python3 -c 'import json,sys; sys.exit(json.load(sys.stdin) != json.load(open(sys.argv[1])))' \
  "$WORK/design.json" || fail "GET /api/designs/$id is not design ID --json"
kill "$serve_pid"
wait "$serve_pid" 2>/dev/null || true
pass "serve shows the stored design at /designs/ID (best e_hat $ehat, 3 figures) and /api/designs/ID"

"$HOPSWEEP" design "$spec" --db "$db" 2>"$WORK/again.log" >/dev/null || fail "second run exited $?"
grep -q "0 evaluation sweep(s) computed, $n reused" "$WORK/again.log" || fail "second run: $(grep 'design:' "$WORK/again.log")"
sed 's/^to = 2000.0/to = 4000.0/' "$spec" >"$WORK/wider.toml"
"$HOPSWEEP" design "$WORK/wider.toml" --db "$db" 2>"$WORK/wider.log" >/dev/null || fail "wider run exited $?"
reused=$(grep -o "[0-9]* reused" "$WORK/wider.log" | cut -d' ' -f1)
[ "${reused:-0}" -ge 1 ] || fail "the wider design reused nothing: $(grep 'design:' "$WORK/wider.log")"
[ "$(sql "$db" "SELECT count(*) - count(DISTINCT spec) FROM sweeps")" = 0 ] || fail "an evaluation was computed twice"
pass "a repeated design recomputes nothing; one with wider bounds reuses $reused stored evaluations"

# Killed mid-search (the embedded coordinator with it), then run again: it resumes.
write_design_2d "$WORK/2d.toml"
"$HOPSWEEP" design "$WORK/2d.toml" --json | design_best >"$WORK/2d-here.txt" || fail "in-process 2-D design failed"
db2="$WORK/resume.db"
"$HOPSWEEP" design "$WORK/2d.toml" --db "$db2" --workers 2 >"$WORK/killed.out" 2>"$WORK/killed.log" &
killed=$!
PIDS+=("$killed")
wait_until 60 bash -c "[ \"\$(sqlite3 '$db2' \"SELECT count(*) FROM sweeps WHERE state = 'done'\" 2>/dev/null || echo 0)\" -ge 30 ]"
kill -9 "$killed"
wait "$killed" 2>/dev/null || true
for pid in $(pgrep -f "hopsweep-worker.*--id local-$killed-" || true); do kill -9 "$pid"; done
before=$(sql "$db2" "SELECT count(*) FROM sweeps WHERE state = 'done'")
"$HOPSWEEP" design "$WORK/2d.toml" --db "$db2" --workers 2 --json 2>"$WORK/resumed.log" | design_best >"$WORK/2d-fleet.txt" ||
  fail "resumed run failed: $(tail -3 "$WORK/resumed.log")"
cmp -s "$WORK/2d-here.txt" "$WORK/2d-fleet.txt" || fail "resumed best differs: $(cat "$WORK/2d-fleet.txt") vs $(cat "$WORK/2d-here.txt")"
reused=$(grep -o "[0-9]* reused" "$WORK/resumed.log" | cut -d' ' -f1)
[ "${reused:-0}" -ge "$before" ] || fail "resumed run reused $reused of the $before stored: $(grep 'design:' "$WORK/resumed.log")"
[ "$(sql "$db2" "SELECT count(*) - count(DISTINCT spec) FROM sweeps WHERE state = 'done'")" = 0 ] || fail "an evaluation was stored twice"
pass "killed after $before evaluations, resumed: $(grep -o '[0-9]* evaluation.*resumed' "$WORK/resumed.log"), same best as in-process"

# A bad design spec is refused with the field, the value and the allowed range, and writes nothing.
sed 's/^to = 2000.0/to = 10.0/' "$spec" >"$WORK/empty.toml"
set +e
"$HOPSWEEP" run "$WORK/empty.toml" --db "$WORK/none.db" >"$WORK/bad.out" 2>"$WORK/bad.log"
code=$?
set -e
[ "$code" = 2 ] || fail "bad design exited $code, not 2"
grep -q "design.variables\[0\].to = 10: empty bounds: needs from < to (from = 10)" "$WORK/bad.log" || fail "bad design: $(cat "$WORK/bad.log")"
[ ! -e "$WORK/none.db" ] || fail "a refused design wrote a database"
# No evaluated design feasible: said plainly, exit 3, no best.
sed 's/^motor_feasible = true/motor_feasible = true\nmin_speed = 40.0/' "$spec" >"$WORK/slow.toml"
set +e
"$HOPSWEEP" run "$WORK/slow.toml" --db "$WORK/slow.db" >"$WORK/slow.out" 2>>"$WORK/bad.log"
code=$?
set -e
[ "$code" = 3 ] || fail "an infeasible design exited $code, not 3"
grep -q "no evaluated design is feasible (9 evaluated" "$WORK/slow.out" || fail "infeasible design: $(cat "$WORK/slow.out")"
! grep -q "best design" "$WORK/slow.out" || fail "an infeasible design printed a best design"
pass "bad design refused before anything is written; an infeasible one ends saying so (exit 3)"
