#!/usr/bin/env bash
# Builds SUNDIALS 6.4.1 -- the same release and Debian patches as Debian 12's libsundials-dev --
# with optimisation, into a project prefix that CMake finds by default (HOPSWEEP_SUNDIALS_PREFIX
# in the top-level CMakeLists.txt). Debian's own build is unoptimised (its debian/rules passes
# -DCMAKE_C_FLAGS=-fcommon, which replaces dpkg's -O2): most of a sample's time was spent in
# SUNDIALS's -O0 vector routines (docs/benchmarks.md).
#
# -O2 only: no -march=native and no -ffast-math, so every machine of a fleet computes the same
# bits. Only the modules hopsweep links (ARKODE, CVODE, the serial vector and the solvers they
# bring). Idempotent: a stamp in the prefix records what was built; when it matches, nothing runs.
# The source comes from Debian's source package through a private apt configuration, so the
# machine's own sources and package lists are never touched. Prints one or two lines; the full
# log goes to $prefix.log. Must run as root on a fresh machine (install-deps.sh calls it).
set -euo pipefail

version=6.4.1
debian_version=6.4.1+dfsg1-3
prefix=${HOPSWEEP_SUNDIALS_PREFIX:-/opt/hopsweep/sundials-$version}
c_flags="-O2 -DNDEBUG"
stamp_text="sundials $debian_version c_flags=$c_flags modules=arkode,cvode shared+static pic"
stamp="$prefix/hopsweep-build.stamp"
log="$prefix.log"

if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$stamp_text" ]; then
  echo "build-sundials: $version (-O2) present in $prefix"
  exit 0
fi
if [ "$(id -u)" -ne 0 ] && [ ! -w "$(dirname "$prefix")" ]; then
  echo "build-sundials: cannot write $prefix; run as root or set HOPSWEEP_SUNDIALS_PREFIX" >&2
  exit 1
fi

work=$(mktemp -d /tmp/hopsweep-sundials.XXXXXX)
trap 'rm -rf "$work"' EXIT
mkdir -p "$(dirname "$prefix")"
echo "build-sundials: building $version with $c_flags into $prefix (log: $log)"
(
  set -x
  # A private apt configuration with deb-src entries made from the machine's own sources.
  mkdir -p "$work/lists/partial" "$work/src"
  # Debian 12 keeps them in debian.sources (deb822); older set-ups in sources.list.
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    sed 's/^Types:.*/Types: deb-src/' /etc/apt/sources.list.d/debian.sources > "$work/src.sources"
    list="$work/src.sources"
  else
    sed -n 's/^deb /deb-src /p' /etc/apt/sources.list > "$work/src.list"
    list="$work/src.list"
  fi
  apt_opts=(-o "Dir::Etc::SourceList=$list" -o Dir::Etc::SourceParts=/nonexistent
            -o "Dir::State::Lists=$work/lists")
  apt-get "${apt_opts[@]}" update -qq
  (cd "$work/src" && apt-get "${apt_opts[@]}" source -qq "sundials=$debian_version")
  source_dir=$(find "$work/src" -maxdepth 1 -type d -name "sundials-$version*" | head -n 1)

  cmake -S "$source_dir" -B "$work/build" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_FLAGS_RELEASE="$c_flags" \
    -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib \
    -DBUILD_SHARED_LIBS=ON -DBUILD_STATIC_LIBS=ON -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
    -DBUILD_ARKODE=ON -DBUILD_CVODE=ON \
    -DBUILD_CVODES=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF -DBUILD_KINSOL=OFF \
    -DBUILD_FORTRAN_MODULE_INTERFACE=OFF -DENABLE_MPI=OFF -DENABLE_OPENMP=OFF \
    -DENABLE_PTHREAD=OFF -DENABLE_LAPACK=OFF -DENABLE_KLU=OFF \
    -DSUNDIALS_INDEX_SIZE=64 -DSUNDIALS_PRECISION=double \
    -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF
  cmake --build "$work/build" -j "$(nproc)"
  rm -rf "$prefix"
  cmake --install "$work/build"
) >"$log" 2>&1 &
# In the background so that `set -e` holds inside (a subshell tested by `||` or `if` ignores it).
wait $! || { echo "build-sundials: failed, see $log" >&2; exit 1; }
echo "$stamp_text" > "$stamp"
