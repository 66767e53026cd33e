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
# A valid spec padded with a comment past the one byte cap every program shares (1 MiB).
{ printf 'name = "big"\n[robot]\nh = 0.57\ntheta0 = 15.0\n#'; head -c 1048576 /dev/zero | tr '\0' x; echo; } >"$bad/oversize.toml"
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
  expect "$bad/over-cap.toml" "the cap of 1000000000 points" $command
  expect "$bad/syntax.toml" "syntax.toml:2: (syntax)" $command
done
[ ! -e "$WORK/never.db" ] || fail "a rejected run created its database"
pass "plan and run reject every bad spec and write nothing"

# `hopsweep submit` checks a spec before it connects, so the bad specs go to the coordinator
# raw, through the injector: the coordinator's own check must reject each with the same one
# line, and write nothing.
db="$WORK/coordinator.db"
start_coordinator "$db"
good="$HOPSWEEP_SOURCE_DIR/examples/paper-fig6.toml"
"$HOPSWEEP" submit "$good" --timeout 20 >/dev/null || fail "good spec was not accepted"
# The whole database as text; a created sweep is committed before the reply (CreateSweep).
snapshot() { sqlite3 "$db" .dump; }
before=$(snapshot)
coordinator_rejects() { # file, text the coordinator's error must contain
  local out
  out=$("$HOPSWEEP_INJECT" submit "$1" 2>&1) || fail "no reply to the submit of $1: $out"
  [ "$(echo "$out" | wc -l)" = 1 ] || fail "$1: reply is not one line: $out"
  case "$out" in "reply ok=0 error="*) ;; *) fail "$1 was accepted by the coordinator: $out" ;; esac
  echo "$out" | grep -qF "$2" || fail "$1: coordinator's error '$out' lacks '$2'"
}
coordinator_rejects "$bad/unknown-key.toml" "unknown-key.toml:2: foo = 1: unknown key"
coordinator_rejects "$bad/wrong-type.toml" "wrong-type.toml:3: robot.h = \"high\": expected a number"
coordinator_rejects "$bad/out-of-range.toml" "out-of-range.toml:3: robot.m: m = -3 is not allowed: expected a finite value > 0 kg"
coordinator_rejects "$bad/empty-axis.toml" "empty-axis.toml:4: robot.theta0 = [...]: empty axis"
coordinator_rejects "$bad/over-cap.toml" "the cap of 1000000000 points"
coordinator_rejects "$bad/syntax.toml" "syntax.toml:2: (syntax)"
coordinator_rejects "$bad/oversize.toml" "larger than the 1048576"
[ "$(snapshot)" = "$before" ] || fail "a rejected submit changed the database: $(diff <(echo "$before") <(snapshot) | head -5)"
pass "the coordinator rejects every bad spec with its one-line error and leaves the database untouched"

# The same path with a good spec does change the database, so the comparison above can fail.
sed 's/^name = "paper-fig6"/name = "raw-submit"/' "$good" >"$WORK/raw-submit.toml"
out=$("$HOPSWEEP_INJECT" submit "$WORK/raw-submit.toml" 2>&1) || fail "no reply to a good raw submit: $out"
case "$out" in "reply ok=1 error= body="*'"sweep_id":"raw-submit'*) ;; *) fail "good raw submit: $out" ;; esac
[ "$(snapshot)" != "$before" ] || fail "an accepted raw submit left the database as it was"
[ "$(sql "$db" "SELECT count(*) FROM sweeps WHERE name = 'raw-submit'")" = 1 ] || fail "raw-submit sweep not stored"
pass "a good spec through the same path is stored"

# The harm of caps that differ: a spec over the workers' byte cap that a coordinator took would
# reach every worker in its assignments, and each would skip the job (issue 22: such sweeps'
# jobs ended quarantined). Shown on domain + 1 with the injector as that coordinator: the worker
# skips the job, naming the cap. The real coordinator refused the same file above.
cap_domain=$((HOPSWEEP_DOMAIN + 1))
HOPSWEEP_DOMAIN=$cap_domain start_worker w-cap
HOPSWEEP_DOMAIN=$cap_domain "$HOPSWEEP_INJECT" assign w-cap "$bad/oversize.toml" cap-sweep >"$WORK/assign.out" 2>&1 ||
  fail "the injector's assignment failed: $(cat "$WORK/assign.out")"
wait_until 20 grep -q "skipped job 0 of cap-sweep: .*larger than 1048576 bytes" "$WORK/w-cap.log"
pass "a spec over the shared cap is refused by the coordinator; given to a worker anyway, the worker skips its job"
