#!/usr/bin/env bash
# The DDS profile of hopsweep's pods: the discovery-server client profile
# (deploy/dds/hopsweep-discovery-client.xml.in, UDPv4 its only transport) for a server named by
# host name.
#   render-udp-profile.sh SERVER_HOST SERVER_PORT > profile.xml
# UDPv4 only matters here in particular: Fast DDS offers shared memory to every participant on
# the same host, and pods on one node share the host but not /dev/shm (no IPC namespace in
# common), so data sent that way never arrives. SERVER_HOST may be a DNS name (the discovery Service); it is
# resolved here, once, to an IPv4 address, and the script fails while it cannot be (an init
# container then retries until the discovery pod is up).
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 SERVER_HOST SERVER_PORT" >&2; exit 2; }
dds=${HOPSWEEP_DDS_DIR:-$(cd "$(dirname "$0")/../dds" && pwd)}
address=$(getent ahosts "$1" | awk '$1 ~ /^[0-9]+[.][0-9]+[.][0-9]+[.][0-9]+$/ {print $1; exit}')
[ -n "$address" ] || { echo "render-udp-profile.sh: cannot resolve $1 to an IPv4 address" >&2; exit 1; }
bash "$dds/render-discovery-profile.sh" "$address" "$2"
