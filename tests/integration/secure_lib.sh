# Identities for the secured-domain tests (sourced after lib.sh). Real ones come from
# `hopsweep certs`; the hostile ones are made here with the openssl command line, as an
# attacker or a careless administrator would make them.

# issue CA_DIR ROLE NAME: a real identity, CA_DIR/NAME.
issue() { "$HOPSWEEP" certs issue "$1" --role "$2" --name "$3" >/dev/null; }

# insiders_domain: the insider tests' domain, a CA in $WORK/ca (sets ca) with a coordinator
# (coord), an honest worker (worker-b), the insider (worker-m) and a client (alice); their sweep
# is poison-sweep.toml's 4040 points in $WORK/spec.toml (sets total). `as NAME CMD...` runs CMD
# with NAME's identity.
insiders_domain() {
  ca="$WORK/ca"
  "$HOPSWEEP" certs init "$ca" >/dev/null
  issue "$ca" coordinator coord
  issue "$ca" worker worker-b
  issue "$ca" worker worker-m
  issue "$ca" client alice
  cp "$HOPSWEEP_SOURCE_DIR/tests/integration/poison-sweep.toml" "$WORK/spec.toml"
  total=4040
}
as() { local who=$1; shift; HOPSWEEP_IDENTITY="$ca/$who" "$@"; }

# allow_all_xml SUBJECT: permissions that let SUBJECT publish and read every topic in every
# partition: the DDS layer's role checks switched off.
allow_all_xml() {
  local now; now=$(date -u +%s)
  cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds><permissions><grant name="allow-all">
  <subject_name>$1</subject_name>
  <validity><not_before>$(date -u -d @$((now - 86400)) +%Y-%m-%dT%H:%M:%S)</not_before><not_after>$(date -u -d @$((now + 86400)) +%Y-%m-%dT%H:%M:%S)</not_after></validity>
  <allow_rule>
    <domains><id_range><min>0</min><max>232</max></id_range></domains>
    <publish><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions></publish>
    <subscribe><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions></subscribe>
  </allow_rule>
  <default>DENY</default>
</grant></permissions></dds>
XML
}

# sign_document IN OUT CA_CERT CA_KEY: S/MIME clear-signed, as Fast DDS reads it.
sign_document() { openssl smime -sign -text -in "$1" -out "$2" -signer "$3" -inkey "$4"; }

# allow_all CA_DIR NAME ROLE: a real identity of ROLE whose permissions, signed by the real
# permissions CA, allow everything (a misconfigured domain).
allow_all() {
  local ca=$1 name=$2 role=$3
  issue "$ca" "$role" "$name"
  allow_all_xml "CN=$name,OU=$role,O=hopsweep" >"$ca/$name/allow-all.xml"
  rm "$ca/$name/permissions.p7s"
  sign_document "$ca/$name/allow-all.xml" "$ca/$name/permissions.p7s" "$ca/permissions_ca.pem" "$ca/permissions_ca.key"
}

# forged_permissions CA_DIR NAME ROLE: a real certificate of ROLE (the real identity CA signed
# it) with allow-all permissions signed by a permissions CA of its own. Its own side trusts
# both CAs (the real one listed first, so its permissions token names the real CA and its own
# checks of the others pass): it behaves as a stack that skips its own checks would, and only
# the other side's access control can refuse it.
forged_permissions() {
  local ca=$1 name=$2 role=$3 dir="$1/$2"
  issue "$ca" "$role" "$name"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/forged_ca.key" 2>/dev/null
  openssl req -x509 -new -key "$dir/forged_ca.key" -subj "/O=hopsweep/CN=forged permissions CA" -days 2 \
    -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" -out "$dir/forged_ca.pem" 2>/dev/null
  allow_all_xml "CN=$name,OU=$role,O=hopsweep" >"$dir/allow-all.xml"
  rm "$dir/permissions.p7s"
  sign_document "$dir/allow-all.xml" "$dir/permissions.p7s" "$dir/forged_ca.pem" "$dir/forged_ca.key"
  cat "$ca/permissions_ca.pem" "$dir/forged_ca.pem" >"$dir/permissions_ca.pem"
}
