#!/usr/bin/env bash
# Makes the image's runtime base where no image registry is reachable: Debian 12 from Debian's
# own packages (mmdebstrap), with the runtime packages already in it, so that building the
# `prebuilt` target from it needs no network. Imports it into podman and prints its name.
#   local-base.sh PACKAGE_LIST     (share/hopsweep/container/runtime-packages.txt of a tree)
# The tarball is cached in $HOPSWEEP_CACHE (default /var/cache/hopsweep/container), named by a
# hash of the suite, the variant and the package list: a changed list makes a new one (and the
# old one is deleted); an unchanged one is imported again in seconds. Must run as root.
set -euo pipefail
[ $# -eq 1 ] && [ -s "$1" ] || { echo "usage: $0 PACKAGE_LIST (one package a line)" >&2; exit 2; }
for tool in mmdebstrap podman; do
  command -v "$tool" >/dev/null || { echo "local-base.sh: $tool is missing (deploy/install-deps.sh)" >&2; exit 1; }
done
suite=bookworm variant=apt
# passwd: useradd, for install-runtime.sh (the apt variant has only Essential packages and apt).
packages=$( (sort -u "$1"; echo passwd) | sort -u | paste -sd, -)
key=$(printf '%s %s %s\n' "$suite" "$variant" "$packages" | sha256sum | cut -c1-12)
cache=${HOPSWEEP_CACHE:-/var/cache/hopsweep/container}
tarball="$cache/base-$key.tar"
image="localhost/hopsweep-base:$key"
mkdir -p "$cache"
if [ ! -s "$tarball" ]; then
  echo "local-base: making $tarball (mmdebstrap $suite, $(tr ',' '\n' <<<"$packages" | wc -l) packages)" >&2
  find "$cache" -maxdepth 1 -name 'base-*.tar' -delete
  mmdebstrap --quiet --format=tar --variant="$variant" --include="$packages" "$suite" "$tarball.part" >&2
  mv "$tarball.part" "$tarball"
fi
# Without PATH, podman's runtime finds no `sh` (the tarball carries no image configuration).
podman import --quiet --change "ENV PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin" \
  "$tarball" "$image" >/dev/null
echo "$image"
