#!/usr/bin/env bash
# Readies the image's runtime stage (run by the Containerfile after the tree is copied to
# /usr/local): installs the runtime packages that the base image lacks -- none when the base
# was made with them (tests/integration/container_image.sh bakes them in, so that build needs no
# network) -- and makes the unprivileged user and the database folder, owned by it, that a
# volume mounted there starts from.
set -euo pipefail
list=/usr/local/share/hopsweep/container/runtime-packages.txt
[ -s "$list" ] || { echo "install-runtime.sh: $list is missing or empty" >&2; exit 1; }
mapfile -t packages <"$list"
missing=$({ dpkg-query -W -f='${db:Status-Abbrev} ${Package}\n' "${packages[@]}" 2>/dev/null || true; } |
            awk '$1 == "ii" {print $2}' | sort | comm -13 - <(printf '%s\n' "${packages[@]}" | sort))
if [ -n "$missing" ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086  # one package per word
  apt-get install -y -qq --no-install-recommends $missing
  apt-get clean  # the downloaded .deb files: not needed once installed
  rm -rf /var/lib/apt/lists/*
fi
useradd --uid 10001 --no-create-home --home-dir /nonexistent --shell /usr/sbin/nologin hopsweep
install -d -o 10001 -g 10001 -m 750 /var/lib/hopsweep
