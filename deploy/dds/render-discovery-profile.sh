#!/usr/bin/env bash
# Renders the discovery-server client profile for one host:
#   render-discovery-profile.sh SERVER_ADDRESS SERVER_PORT > profile.xml
# then run any hopsweep program with --dds-profile profile.xml (or HOPSWEEP_DDS_PROFILE).
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 SERVER_ADDRESS SERVER_PORT" >&2; exit 2; }
sed -e "s/@SERVER_ADDRESS@/$1/g" -e "s/@SERVER_PORT@/$2/g" \
  "$(dirname "$0")/hopsweep-discovery-client.xml.in"
