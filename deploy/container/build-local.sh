#!/usr/bin/env bash
# Builds the image from a host build, with no registry and no network: installs BUILD_DIR into
# a fresh tree, completes it (stage-tree.sh), makes the base with the tree's runtime packages
# baked in (local-base.sh, cached), and builds the Containerfile's `prebuilt` target from the
# tree. Prints the base image's name (the caller removes both when done with them).
#   build-local.sh BUILD_DIR IMAGE_NAME
# Must run as root. Podman's runtime is runc (crun fails on a hybrid cgroup hierarchy).
set -euo pipefail
[ $# -eq 2 ] && [ -f "$1/CMakeCache.txt" ] || { echo "usage: $0 BUILD_DIR IMAGE_NAME" >&2; exit 2; }
build=$1 image=$2
here=$(cd "$(dirname "$0")" && pwd)
tree=$(mktemp -d /tmp/hopsweep-image.XXXXXX)
trap 'rm -rf "$tree"' EXIT
cmake --install "$build" --prefix "$tree" >/dev/null
bash "$here/stage-tree.sh" "$tree"
base=$(bash "$here/local-base.sh" "$tree/share/hopsweep/container/runtime-packages.txt")
# --network none: every package is in the base already, so a step that tried to fetch fails.
podman --runtime runc build --quiet --network none -f "$here/Containerfile" --target prebuilt \
  --build-arg RUNTIME_BASE="$base" -t "$image" "$tree" >/dev/null
echo "$base"
