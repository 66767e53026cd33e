# k8s_render_test.sh BUILD_DIR: what can be checked of deploy/k8s and deploy/container without a
# cluster or a container engine (no cluster runs here; the image itself is built and run by
# tests/integration/container_test.sh).
#  1. Both kustomizations render (`kubectl kustomize` where kubectl exists, else the subset of
#     kustomize in k8s_check.py) and k8s_check.py finds every reference resolved; three
#     deliberate breakages are each caught, so the check can fail.
#  2. The image's layout: `cmake --install` of this build completed by stage-tree.sh,
#     from which the installed render-udp-profile.sh renders a profile that parses, with UDPv4
#     as its only transport and discovery through the server.
#  3. The runtime stage's packages: runtime-packages.sh lists the Debian packages of the
#     programs' shared libraries, stage-tree.sh adds the extras, and apt knows each of them.
set -euo pipefail
BUILD=$(cd "${1:?usage: k8s_render_test.sh BUILD_DIR}" && pwd)
SRC=$(cd "$(dirname "$0")/../.." && pwd)
WORK=$(mktemp -d /tmp/hopsweep-k8s.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
pass() { echo "PASS: $*"; }
check="python3 $SRC/tests/deploy/k8s_check.py"

# KUBECTL: the kubectl to render with (deploy/install-deps.sh installs it); a KUBECTL that does
# not exist takes k8s_check.py's subset instead, which must catch the same breakages.
KUBECTL=${KUBECTL:-kubectl}
for dir in deploy/k8s deploy/k8s/batch; do
  out="$WORK/$(echo "$dir" | tr / _).yaml"
  if command -v "$KUBECTL" >/dev/null; then
    "$KUBECTL" kustomize "$SRC/$dir" >"$out" 2>"$WORK/kustomize.err" || fail "kubectl kustomize $dir: $(cat "$WORK/kustomize.err")"
    $check "$out" || fail "$dir: references do not resolve"
    pass "$dir rendered by kubectl kustomize ($("$KUBECTL" version --client 2>/dev/null | grep -i kustomize)) and checked"
  else
    $check --render "$SRC/$dir" "$out" || fail "$dir: references do not resolve"
    pass "$dir rendered by k8s_check.py's kustomize subset (no kubectl here) and checked"
  fi
  [ -s "$out" ] || fail "$dir: no rendered file"
done

# The check must be able to fail: each breakage is made in the rendered fleet and reported.
fleet="$WORK/deploy_k8s.yaml"
breaks=(
  's/\$(HOPSWEEP_WORKER_THREADS)/$(HOPSWEEP_WORKER_THREAD)/|$(HOPSWEEP_WORKER_THREAD) is not defined'
  '/^  HOPSWEEP_DDS_PROFILE: /d|without HOPSWEEP_DDS_PROFILE'
  's/^\(\s*\)port: 11811$/\1port: 11812/|11812/UDP is no container'"'"'s port'
)
for b in "${breaks[@]}"; do
  sed -e "${b%%|*}" "$fleet" >"$WORK/broken.yaml"
  ! cmp -s "$fleet" "$WORK/broken.yaml" || fail "breakage '${b%%|*}' changed nothing"
  if $check "$WORK/broken.yaml" >"$WORK/broken.out"; then fail "k8s_check passed with '${b%%|*}'"; fi
  grep -qF "${b#*|}" "$WORK/broken.out" || fail "k8s_check missed '${b#*|}': $(cat "$WORK/broken.out")"
done
pass "k8s_check catches an undefined \$(VAR), a container without the DDS profile, a wrong Service port"

# 2. The image's file layout, installed from this build as the Containerfile's build stage does.
prefix="$WORK/opt/hopsweep"
cmake --install "$BUILD" --prefix "$prefix" >/dev/null || fail "cmake --install failed"
bash "$SRC/deploy/container/stage-tree.sh" "$prefix" || fail "stage-tree.sh failed"
for f in bin/hopsweep bin/hopsweep-coordinator bin/hopsweep-worker libexec/hopsweep/hopsweep-sweeps \
         libexec/hopsweep/hopsweep-analysis libexec/hopsweep/hopsweep-serve lib/hopsweep/libhopsweep_sqlite.so \
         share/hopsweep/dds/hopsweep-local.xml \
         share/hopsweep/dds/render-discovery-profile.sh; do
  [ -e "$prefix/$f" ] || fail "the image would lack $f"
done
bash "$prefix/share/hopsweep/k8s/render-udp-profile.sh" localhost 11811 >"$WORK/profile.xml" ||
  fail "the installed render-udp-profile.sh failed"
python3 - "$WORK/profile.xml" <<'EOF' || fail "the rendered pod profile is not as it should be"
import sys, xml.etree.ElementTree as ET
ns = {"d": "http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"}
root = ET.parse(sys.argv[1]).getroot()
kinds = [t.text for t in root.findall(".//d:transport_descriptor/d:type", ns)]
used = [t.text for t in root.findall(".//d:participant/d:rtps/d:userTransports/d:transport_id", ns)]
builtin = root.find(".//d:participant/d:rtps/d:useBuiltinTransports", ns)
protocol = root.find(".//d:discovery_config/d:discoveryProtocol", ns)
server = root.find(".//d:RemoteServer//d:address", ns)
assert kinds == ["UDPv4"] and used == ["hopsweep_udp"], (kinds, used)
assert builtin is not None and builtin.text == "false", "builtin transports (SHM) not disabled"
assert protocol.text == "CLIENT" and server.text == "127.0.0.1", (protocol.text, server.text)
EOF
pass "installed layout complete; the pod profile renders (UDPv4 only, builtin SHM off, discovery-server client)"

# 3. The runtime stage's packages.
# stage-tree.sh wrote the list: the libraries' packages (runtime-packages.sh) and the extras.
cp "$prefix/share/hopsweep/container/runtime-packages.txt" "$WORK/packages.txt"
extras="fastdds-tools plplot-driver-cairo sqlite3"
for p in $extras; do grep -qx "$p" "$WORK/packages.txt" || fail "the runtime packages lack $p"; done
# One apt-cache call (~1 s each); name the unknown package only when there is one.
if ! apt-cache show --no-all-versions $(cat "$WORK/packages.txt") >/dev/null 2>&1; then
  for p in $(cat "$WORK/packages.txt"); do
    apt-cache show --no-all-versions "$p" >/dev/null 2>&1 || fail "apt does not know package $p"
  done
fi
grep -qx libfastrtps2.9 "$WORK/packages.txt" || fail "runtime packages lack Fast DDS: $(tr '\n' ' ' <"$WORK/packages.txt")"
# The front end's programs in libexec load what bin/ does not (PLplot for plots and reports).
grep -q '^libplplot' "$WORK/packages.txt" || fail "runtime packages lack PLplot: $(tr '\n' ' ' <"$WORK/packages.txt")"
pass "runtime stage: $(wc -l <"$WORK/packages.txt") packages (libraries from ldd, and $extras), all known to apt"
for src in $(awk '$1 == "COPY" && $2 !~ /^--from/ {print $2}' "$SRC/deploy/container/Containerfile"); do
  [ -e "$SRC/$src" ] || fail "the Containerfile copies $src, which does not exist"
done
echo "k8s render: 2 kustomizations checked, image layout and runtime packages checked: yes"
