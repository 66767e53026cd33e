# Replies belong to the authenticated sender of the request (docs/security.md). Two insiders with
# legitimate identities send requests under a client's own client and request ids before it does:
# - a viewer sends `list`, then alice sends `cancel X` with the same ids;
# - another client, carol, submits her spec, then alice submits hers with the same ids.
# Against a coordinator that keys its reply cache and submit de-duplication by those ids alone
# (tests/integration/unchecked_coordinator.cc, "replies") both attacks do harm: alice is handed
# the viewer's list as the answer to her cancel and X keeps running; alice is handed carol's
# sweep id and her own spec is never submitted. The real coordinator keys both per sender: alice's
# cancel is carried out and her spec becomes a sweep of her own. (The CLI's own ids are random
# 128-bit values, so these ids cannot be guessed; the injector plays alice to fix them.)
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/secure_lib.sh"
ca="$WORK/ca"
"$HOPSWEEP" certs init "$ca" >/dev/null
issue "$ca" coordinator coord
issue "$ca" client alice
issue "$ca" client carol
issue "$ca" viewer val
as() { local who=$1; shift; HOPSWEEP_IDENTITY="$ca/$who" "$@"; }
control() { local who=$1; shift; as "$who" "$HOPSWEEP_INJECT" control "$@"; }

write_big_spec "$WORK/alice.toml"
sed -e 's/^name = .*/name = "alice-spec"/' "$WORK/alice.toml" >"$WORK/alice-named.toml"
sed -e 's/^name = .*/name = "carol-spec"/' "$WORK/alice.toml" >"$WORK/carol.toml"

# attacks DB LABEL: both attacks against the coordinator on DB; leaves their replies in
# $WORK/LABEL-*.out and the cancel target's id in TARGET.
attacks() {
  local db=$1 label=$2
  TARGET=$(as alice "$HOPSWEEP" submit "$WORK/alice.toml" --timeout 20) || fail "$label: alice's first submit failed"
  control val list client-alice req-1 >"$WORK/$label-val.out" 2>&1 || fail "$label: the viewer's list: $(cat "$WORK/$label-val.out")"
  control alice cancel client-alice req-1 "$TARGET" >"$WORK/$label-cancel.out" 2>&1 ||
    fail "$label: alice's cancel got no reply: $(cat "$WORK/$label-cancel.out")"
  control carol submit client-alice req-2 "$WORK/carol.toml" >"$WORK/$label-carol.out" 2>&1 ||
    fail "$label: carol's submit: $(cat "$WORK/$label-carol.out")"
  control alice submit client-alice req-2 "$WORK/alice-named.toml" >"$WORK/$label-submit.out" 2>&1 ||
    fail "$label: alice's submit got no reply: $(cat "$WORK/$label-submit.out")"
}
sweep_id_of() { sed -n 's/.*"sweep_id":"\([^"]*\)".*/\1/p' "$1"; }

# The protection off.
"$HOPSWEEP_UNCHECKED_COORDINATOR" "$WORK/off.db" "$ca/coord" replies >>"$WORK/unchecked.log" 2>&1 & unchecked=$!
PIDS+=("$unchecked")
wait_until 20 grep -q "unchecked coordinator: ready" "$WORK/unchecked.log"
attacks "$WORK/off.db" off
grep -q 'body=\[' "$WORK/off-cancel.out" || fail "off: alice's cancel was not answered with the viewer's list: $(cat "$WORK/off-cancel.out")"
[ "$(sweep_state "$WORK/off.db" "$TARGET")" = running ] || fail "off: $TARGET was cancelled after all"
[ "$(sweep_id_of "$WORK/off-submit.out")" = "$(sweep_id_of "$WORK/off-carol.out")" ] ||
  fail "off: alice was not handed carol's sweep: $(cat "$WORK/off-submit.out")"
[ "$(sql "$WORK/off.db" "SELECT count(*) FROM sweeps WHERE name = 'alice-spec'")" = 0 ] || fail "off: alice's spec was submitted"
kill "$unchecked"; wait "$unchecked" 2>/dev/null || true
pass "protection off: alice's cancel got the viewer's list and $TARGET kept running; alice got carol's sweep id, her spec never submitted"

start_coordinator "$WORK/on.db" --identity "$ca/coord"
attacks "$WORK/on.db" on
grep -q 'reply ok=1' "$WORK/on-cancel.out" || fail "on: alice's cancel failed: $(cat "$WORK/on-cancel.out")"
grep -q 'body=\[' "$WORK/on-cancel.out" && fail "on: alice's cancel was answered with a list"
target_cancelled() { [ "$(sweep_state "$WORK/on.db" "$TARGET")" = cancelled ]; }
wait_until 10 target_cancelled
alice_id=$(sweep_id_of "$WORK/on-submit.out")
[ -n "$alice_id" ] && [ "$alice_id" != "$(sweep_id_of "$WORK/on-carol.out")" ] ||
  fail "on: alice was handed carol's sweep: $(cat "$WORK/on-submit.out")"
[ "$(sql "$WORK/on.db" "SELECT name || ' ' || owner FROM sweeps WHERE id = '$alice_id'")" = "alice-spec CN=alice,OU=client,O=hopsweep" ] ||
  fail "on: $alice_id is not alice's spec: $(sql "$WORK/on.db" "SELECT name, owner FROM sweeps WHERE id = '$alice_id'")"
# A true resend (alice again, same ids) is still answered from the cache, not run twice.
control alice submit client-alice req-2 "$WORK/alice-named.toml" >"$WORK/on-resend.out" 2>&1 || fail "on: the resend got no reply"
[ "$(sweep_id_of "$WORK/on-resend.out")" = "$alice_id" ] || fail "on: alice's resend made another sweep"
[ "$(sql "$WORK/on.db" "SELECT count(*) FROM sweeps WHERE name = 'alice-spec'")" = 1 ] || fail "on: alice's spec stored twice"
pass "with the rule: alice's cancel carried out, her spec is her own sweep $alice_id, and her resend is answered from the cache"
