#!/usr/bin/env bash
# All set-up, then the whole test suite: install the Debian packages, configure, build with
# two jobs, run ctest. Exits non-zero on any failure. This is what .ci/run calls.
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHOPSWEEP_BUILD_TESTS=ON
cmake --build build -j2
ctest --test-dir build -j2 --output-on-failure --timeout 600
