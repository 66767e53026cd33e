# compose_render_test.sh: deploy/compose.yaml renders (`docker-compose config`, which needs no
# daemon) and keeps to the network rule: every service on the host's network, no network of
# compose's own (its default would be a bridge with private addresses in the machine's
# namespace), one image for all, the coordinator's database on a named volume. A copy without
# one service's network_mode is caught, so the check can fail. Nothing is started.
# Exit 77 when docker-compose is absent (deploy/install-deps.sh installs it).
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
command -v docker-compose >/dev/null || { echo "SKIP: docker-compose is not installed"; exit 77; }
WORK=$(mktemp -d /tmp/hopsweep-compose.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
export HOPSWEEP_CONFIG_DIR="$WORK"  # a folder that exists: the render resolves bind mounts

check() {
  python3 - "$1" <<'PY'
import sys, yaml
doc = yaml.safe_load(open(sys.argv[1]))
services, problems = doc.get("services", {}), []
if set(services) != {"coordinator", "worker"}:
    problems.append("services are %s" % sorted(services))
if doc.get("networks"):
    problems.append("defines networks %s" % sorted(doc["networks"]))
for name, s in services.items():
    if s.get("network_mode") != "host" or s.get("networks"):
        problems.append("%s is not on the host's network only" % name)
if len({s.get("image") for s in services.values()}) != 1:
    problems.append("services run different images")
if "hopsweep-db:/var/lib/hopsweep:rw" not in services.get("coordinator", {}).get("volumes", []):
    problems.append("the coordinator's database is not on the volume hopsweep-db")
if problems:
    print("; ".join(problems), file=sys.stderr)
    sys.exit(1)
PY
}
docker-compose -f "$SRC/deploy/compose.yaml" config >"$WORK/rendered.yaml" 2>"$WORK/render.log" ||
  fail "docker-compose config failed: $(cat "$WORK/render.log")"
check "$WORK/rendered.yaml" || fail "deploy/compose.yaml breaks a rule above"
grep -v 'network_mode' "$SRC/deploy/compose.yaml" >"$WORK/broken.yaml"
docker-compose -f "$WORK/broken.yaml" config >"$WORK/broken-rendered.yaml" 2>/dev/null || fail "the broken copy did not render"
! check "$WORK/broken-rendered.yaml" 2>/dev/null || fail "a compose file without network_mode passed the check"
echo "compose render: 2 services on the host's network, database on a volume, the check catches a bridge: yes"
