#!/usr/bin/env bash
# Runs a test script inside a fresh private network namespace with only the loopback up, so no
# DDS traffic of a test can leave the machine or meet another test's.
set -euo pipefail
exec unshare -n bash -c 'ip link set lo up && exec bash "$@"' in-netns "$@"
