#!/usr/bin/env bash
# All set-up, then the whole test suite: install the Debian packages, configure, build with
# two jobs, run ctest. Exits non-zero on any failure. This is what .ci/run calls.
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install-deps.sh
# ccache, when the machine has it (a developer's), only makes a rebuild faster; nothing needs it.
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHOPSWEEP_BUILD_TESTS=ON "${launcher[@]}"
cmake --build build -j2
ctest --test-dir build -j2 --output-on-failure --timeout 600
