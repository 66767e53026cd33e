# Every kind of bad spec is rejected with file, key, value and reason, and nothing is written:
# plan writes nothing, run creates no database, submit leaves the coordinator's database as it was.
source "$(dirname "$0")/lib.sh"
bad="$WORK/bad"
mkdir -p "$bad"
printf 'name = "x"\nfoo = 1\n[robot]\nh = 0.6\ntheta0 = [10]\n' >"$bad/unknown-key.toml"
printf 'name = "x"\n[robot]\nh = "high"\ntheta0 = [10]\n' >"$bad/wrong-type.toml"
printf 'name = "x"\n[robot]\nm = -3\nh = 0.6\ntheta0 = [10]\n' >"$bad/out-of-range.toml"
printf 'name = "x"\n[robot]\nh = 0.6\ntheta0 = []\n' >"$bad/empty-axis.toml"
printf 'name = "x"\n[robot]\nm = { linspace = [5, 30, 1000] }\nk = { linspace = [4000, 20000, 1000] }\nh = 0.6\ntheta0 = { from = 5, to = 30, step = 0.01 }\n' >"$bad/over-cap.toml"
printf 'name = "x"\n[robot\n' >"$bad/syntax.toml"
expect() { # file, text the message must contain
  local out
  if out=$("$HOPSWEEP" "${@:3}" "$1" 2>&1 >/dev/null); then fail "$1 was accepted by ${*:3}"; fi
  echo "$out" | grep -qF "$2" || fail "$1: message '$out' lacks '$2'"
  [ "$(echo "$out" | wc -l)" = 1 ] || fail "$1: message is not one line: $out"
}
for command in plan "run --db $WORK/never.db"; do
  expect "$bad/unknown-key.toml" "unknown-key.toml:2: foo = 1: unknown key" $command
  expect "$bad/wrong-type.toml" "wrong-type.toml:3: robot.h = \"high\": expected a number" $command
  expect "$bad/out-of-range.toml" "out-of-range.toml:3: robot.m: m = -3 is not allowed: expected a finite value > 0 kg" $command
  expect "$bad/empty-axis.toml" "empty-axis.toml:4: robot.theta0 = [...]: empty axis" $command
  expect "$bad/over-cap.toml" "the cap of 100000000 points" $command
  expect "$bad/syntax.toml" "syntax.toml:2: (syntax)" $command
done
[ ! -e "$WORK/never.db" ] || fail "a rejected run created its database"
pass "plan and run reject every bad spec and write nothing"

db="$WORK/coordinator.db"
start_coordinator "$db"
good="$HOPSWEEP_SOURCE_DIR/examples/paper-fig6.toml"
"$HOPSWEEP" submit "$good" --timeout 20 >/dev/null || fail "good spec was not accepted"
before=$(sqlite3 "$db" "SELECT count(*) FROM sweeps; SELECT count(*) FROM sweep_points; SELECT count(*) FROM samples" | tr '\n' ' ')
for f in "$bad"/*.toml; do
  if "$HOPSWEEP" submit "$f" --timeout 20 >/dev/null 2>&1; then fail "$f was submitted"; fi
done
after=$(sqlite3 "$db" "SELECT count(*) FROM sweeps; SELECT count(*) FROM sweep_points; SELECT count(*) FROM samples" | tr '\n' ' ')
[ "$before" = "$after" ] || fail "a rejected submit changed the database ($before -> $after)"
pass "submit rejects every bad spec and leaves the database untouched"
