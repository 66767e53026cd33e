#!/usr/bin/env bash
# Completes an installed tree (`cmake --install BUILD --prefix PREFIX`) into what the image's
# runtime stage copies to /usr/local: the pods' profile renderer, the script that readies the
# runtime, and the list of Debian packages the runtime needs, in
# PREFIX/share/hopsweep/container/runtime-packages.txt: those holding the programs' shared
# libraries (runtime-packages.sh, from ldd) and the extras below. The Containerfile's build
# stage and tests/integration/container_test.sh (which passes a host build as the context of the
# `prebuilt` target) both run it, so the two images hold the same files.
#   stage-tree.sh PREFIX
set -euo pipefail
[ $# -eq 1 ] && [ -x "$1/bin/hopsweep-worker" ] ||
  { echo "usage: $0 PREFIX (an installed tree with bin/hopsweep-worker)" >&2; exit 2; }
prefix=$1
here=$(cd "$(dirname "$0")" && pwd)
share="$prefix/share/hopsweep"
install -D -m 755 "$here/../k8s/render-udp-profile.sh" "$share/k8s/render-udp-profile.sh"
install -D -m 755 "$here/install-runtime.sh" "$share/container/install-runtime.sh"
# fastdds-tools: fast-discovery-server; plplot-driver-cairo: PLplot loads it at run time (no
# ldd entry); sqlite3: to look at the database from `podman exec` or `kubectl exec`.
extras="fastdds-tools plplot-driver-cairo sqlite3"
{
  bash "$here/runtime-packages.sh" "$prefix"/bin/* "$prefix"/libexec/hopsweep/* "$prefix"/lib/hopsweep/*
  printf '%s\n' $extras
} | sort -u >"$share/container/runtime-packages.txt"
