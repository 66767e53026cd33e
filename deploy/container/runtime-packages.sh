#!/usr/bin/env bash
# Prints, one per line, the Debian packages holding the shared libraries that the given
# programs load (ldd): the runtime stage of deploy/container/Containerfile installs exactly
# these, so it follows the build's dependencies without a hand-kept list.
#   runtime-packages.sh PROGRAM...
# Fails, naming the library, when one is not found or belongs to no package.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 PROGRAM..." >&2; exit 2; }
missing=$(ldd "$@" | awk '/not found/ {print $1}' | sort -u)
[ -z "$missing" ] || { echo "runtime-packages.sh: not found: $missing" >&2; exit 1; }
libs=$(ldd "$@" | awk '$2 == "=>" && $3 ~ /^\// {print $3}' | sort -u)
# dpkg knows a file by the path its package ships: before or after /usr-merge, or behind a
# symlink (the BLAS alternative lives under openblas-pthread/). One dpkg-query for all of them
# (it reads every package's file list, ~1 s, each time).
candidates() { echo "$1"; readlink -f "$1"; echo "/usr$1"; echo "${1#/usr}"; }
owners=$(for lib in $libs; do candidates "$lib"; done | sort -u | xargs dpkg-query -S 2>/dev/null || true)
for lib in $libs; do
  owner=""
  for path in $(candidates "$lib"); do
    owner=$(awk -v p="$path" '{ split($0, f, ": "); if (f[2] == p) { sub(/:.*/, "", f[1]); print f[1]; exit } }' <<<"$owners")
    [ -n "$owner" ] && break
  done
  [ -n "$owner" ] || { echo "runtime-packages.sh: no Debian package holds $lib" >&2; exit 1; }
  echo "$owner"
done | sort -u
