# Revocation (docs/security.md): `hopsweep certs revoke` lists an identity in the identity CA's
# revocation list and copies the list into every identity folder; a program reads the list
# beside its own identity, so the coordinator refuses to authenticate the revoked client while
# it keeps serving the others. The protection off: a coordinator whose folder lacks the list
# still answers the revoked identity (the revocation would change nothing).
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/secure_lib.sh"
ca="$WORK/ca"
"$HOPSWEEP" certs init "$ca" >/dev/null
issue "$ca" coordinator coord
issue "$ca" client alice
issue "$ca" client bob
as() { local who=$1; shift; HOPSWEEP_IDENTITY="$ca/$who" "$@"; }
# The revoked holder keeps her folder as it was before the revocation (without the new list: a
# program that has the list refuses to start on a certificate it lists).
cp -r "$ca/alice" "$WORK/alice-before"
as_revoked() { HOPSWEEP_IDENTITY="$WORK/alice-before" "$@"; }

"$HOPSWEEP" certs revoke "$ca" --name alice >"$WORK/revoke.out" || fail "certs revoke failed: $(cat "$WORK/revoke.out")"
grep -q "^revoked alice: .* lists 1 certificate(s); copied into 3 identity folder(s)" "$WORK/revoke.out" ||
  fail "unexpected revoke output: $(cat "$WORK/revoke.out")"
for who in coord alice bob; do [ -f "$ca/$who/identity_ca.crl" ] || fail "no CRL in $who's folder"; done
as alice "$HOPSWEEP" status --timeout 4 >"$WORK/alice-own.out" 2>&1 && fail "alice started on a listed certificate"
grep -q "cannot create DDS participant" "$WORK/alice-own.out" || fail "alice failed for another reason: $(cat "$WORK/alice-own.out")"
pass "alice revoked; the list is in all 3 identity folders, and her own folder's copy refuses to start"

# Without the list: the same revoked identity is served.
cp -r "$ca/coord" "$WORK/coord-without-crl"
rm "$WORK/coord-without-crl/identity_ca.crl"
start_coordinator "$WORK/off.db" --identity "$WORK/coord-without-crl"
as_revoked "$HOPSWEEP" status --timeout 20 >"$WORK/off-alice.out" 2>&1 ||
  fail "without the list the revoked identity should still be served: $(cat "$WORK/off-alice.out")"
kill -9 "$COORDINATOR_PID"; wait "$COORDINATOR_PID" 2>/dev/null || true
pass "protection off: a coordinator without the list answered revoked alice"

start_coordinator "$WORK/on.db" --identity "$ca/coord"
as bob "$HOPSWEEP" status --timeout 20 >"$WORK/bob.out" 2>&1 || fail "bob was refused: $(cat "$WORK/bob.out")"
if as_revoked "$HOPSWEEP" status --timeout 6 >"$WORK/alice.out" 2>&1; then
  fail "revoked alice was answered: $(cat "$WORK/alice.out")"
fi
grep -q "no coordinator reachable" "$WORK/alice.out" || fail "alice failed for another reason: $(cat "$WORK/alice.out")"
as bob "$HOPSWEEP" status --timeout 20 >"$WORK/bob2.out" 2>&1 || fail "bob was refused after alice: $(cat "$WORK/bob2.out")"
pass "with the list: bob answered, revoked alice found no coordinator"
