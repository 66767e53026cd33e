#!/usr/bin/env bash
# The `hopsweep` front end: its own commands load neither Fast DDS nor PLplot nor SuiteSparse
# (what the dynamic loader opens, LD_DEBUG=files), and every other command is handed to the
# program that runs it (the analysis program's own message comes back; a program that is not
# there is named). Usage: front_end_test.sh HOPSWEEP SOURCE_DIR
set -euo pipefail
hopsweep=$1 src=$2
fail() { echo "FAIL: $*" >&2; exit 1; }

heavy='libfastrtps|libfastcdr|libplplot|libspqr|libcholmod|libsqlite3'
for args in "--help" "sample --model slip --h 0.57 --theta0 15 --json" \
            "optimum --model slip --h 0.57 --rtol 1e-10 --json" \
            "curve --model slip --h 0.57 --from 10 --to 12 --step 1 --csv" "plan $src/examples/paper.toml --json"; do
  # shellcheck disable=SC2086
  loaded=$(LD_DEBUG=files "$hopsweep" $args 2>&1 >/dev/null | grep -o 'file=[^ ]*' | sort -u | tr '\n' ' ')
  [ -n "$loaded" ] || fail "LD_DEBUG=files showed no library for: $args"
  if grep -Eq "$heavy" <<<"$loaded"; then fail "hopsweep $args loads $(grep -Eo "$heavy" <<<"$loaded" | tr '\n' ' ')"; fi
done

# A database read directly (query/list --db, export) goes to hopsweep-results, which loads SQLite
# but no Fast DDS (a one-cell query would otherwise pay for its start).
for args in "list --db /nonexistent.db" "query x --db /nonexistent.db" "export x --db /nonexistent.db"; do
  # shellcheck disable=SC2086
  loaded=$(LD_DEBUG=files "$hopsweep" $args 2>&1 >/dev/null | grep -o 'file=[^ ]*' | sort -u | tr '\n' ' ' || true)
  grep -q libsqlite3 <<<"$loaded" || fail "hopsweep $args did not reach the program that reads databases: $loaded"
  if grep -Eq 'libfastrtps|libfastcdr' <<<"$loaded"; then fail "hopsweep $args loads Fast DDS"; fi
done

# The same --help from the front end and from a program behind it: one table lists every command.
dir=$(dirname "$hopsweep")
diff <("$hopsweep" --help) <("$dir/hopsweep-analysis" --help) || fail "--help differs between programs"
for command in sample optimum curve plan submit watch status list cancel query export run certs errors fit plot report predict serve; do
  "$hopsweep" --help | grep -Eq "^  $command " || fail "--help does not list $command"
done

# A heavy command goes to its program: the analysis program's message for a bad plot kind.
set +e
out=$("$hopsweep" plot x histogram --db /nonexistent.db --out /tmp/x.png 2>&1); code=$?
set -e
[ "$code" = 2 ] || fail "plot with a bad kind exited $code: $out"
grep -q "kind = histogram is not allowed" <<<"$out" || fail "plot's message did not come back: $out"
[ "$(wc -l <<<"$out")" = 1 ] || fail "more than one line: $out"

# A program that cannot be found is named, exit 1 (not a user error).
set +e
out=$(HOPSWEEP_ANALYSIS_BIN=/nonexistent/hopsweep-analysis "$hopsweep" errors x --db y 2>&1); code=$?
set -e
[ "$code" = 1 ] || fail "a missing program exited $code: $out"
grep -q "cannot start /nonexistent/hopsweep-analysis" <<<"$out" || fail "the missing program is not named: $out"
echo "front end: own commands load none of $heavy; other commands reach their programs"
