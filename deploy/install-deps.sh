#!/usr/bin/env bash
# Installs exactly the Debian 12 packages hopsweep builds, tests and runs with.
# Idempotent: packages already present are skipped, and `apt-get update` runs at most once
# (only when something is missing). Must run as root (CI and fresh machines are root).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake git pkg-config
  # science core (libsundials-dev: its sources are rebuilt with -O2 by build-sundials.sh below;
  # the package itself serves HOPSWEEP_SYSTEM_SUNDIALS=ON)
  libsundials-dev libsuitesparse-dev libeigen3-dev libboost-math-dev
  libopenblas0-pthread  # optimised BLAS/LAPACK alternative: SPQR/CHOLMOD's dense kernels ~10x faster than netlib
  # DDS transport and its code generator
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # storage, specs, CLI, JSON; zstd compresses result blocks on the wire and on disk
  libsqlite3-dev sqlite3 libzstd-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  # plotting
  libplplot-dev plplot-driver-cairo
  # hopsweep design: the search over design variables (Subplex, client/design)
  libnlopt-cxx-dev
  # hopsweep export --format netcdf, and the test that reads its files with xarray and pandas
  libnetcdf-dev python3-xarray python3-netcdf4 python3-pandas python3-matplotlib
  # hopsweep serve: the dashboard's HTTP server (header-only, SSE via chunked responses)
  libcpp-httplib-dev
  # the report's and the dashboard's HTML templates (header-only Mustache, escaping by default)
  libkainjow-mustache-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # network namespaces for integration tests; bc for the benchmark scripts
  iproute2 util-linux procps bc
  # workers started by Slurm (deploy/slurm/) and the one-node Slurm cluster of
  # tests/integration/slurm_test.sh; munge authenticates its daemons
  slurm-wlm munge
  # the image built and the fleet run in containers (tests/integration/container_test.sh):
  # podman with the runc runtime (crun fails on a hybrid cgroup hierarchy), catatonit for pods,
  # mmdebstrap for a base image made from Debian's packages where no registry is reachable
  podman runc catatonit mmdebstrap
  # deploy/compose.yaml rendered by tests/deploy/compose_render_test.sh (`docker-compose config`)
  docker-compose
  # render-check of deploy/k8s/ (tests/deploy/k8s_check.py parses every manifest)
  python3-yaml
  # DDS-Security: OpenSSL's library for `hopsweep certs`, its command line for the tests'
  # hostile identities, tcpdump to check that a secured run's packets carry no plain text
  libssl-dev openssl tcpdump
  # the report's screenshot check (headless Chromium) and the start-up benchmark (hyperfine)
  chromium hyperfine
  # the dashboard's browser test (serve_test): headless Chromium driven by Selenium from
  # Debian's own python3 (/usr/bin/python3), ChromeDriver matching the browser
  chromium chromium-driver python3-selenium
  # the dashboard's interactive plots: dygraphs, read by hopsweep serve from /usr/share/javascript
  libjs-dygraphs
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$'; then
    missing+=("$p")
  fi
done
# --count-missing: how many would be installed (deploy/run-paper.sh says so before it starts).
if [ "${1:-}" = "--count-missing" ]; then
  echo "${#missing[@]}"
  exit 0
fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: missing packages (${missing[*]}); run this script as root" >&2
    exit 1
  fi
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# SUNDIALS with optimisation (Debian's libsundials-dev above is built at -O0; CMake links the
# project's build unless HOPSWEEP_SYSTEM_SUNDIALS=ON). Skips itself when already built.
bash "$(dirname "$0")/build-sundials.sh"
