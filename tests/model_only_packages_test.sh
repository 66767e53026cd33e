#!/usr/bin/env bash
# `cmake -DHOPSWEEP_MODEL_ONLY=ON` looks for SUNDIALS, Boost and GTest and nothing else: a fresh
# configure of the source tree, traced, may call no other find_package/pkg_check_modules/
# find_program/find_library/find_path from the project's own CMake files.
# Usage: model_only_packages_test.sh SOURCE_DIR
set -euo pipefail
src=$1
work=$(mktemp -d /tmp/hopsweep-model-only.XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake -S "$src" -B "$work" -DHOPSWEEP_MODEL_ONLY=ON -DHOPSWEEP_BUILD_TESTS=ON --trace-expand >"$work/out" 2>"$work/trace" ||
  { cat "$work/out" "$work/trace" | tail -20; echo "FAIL: the model-only configure failed" >&2; exit 1; }
# The packages asked for, by name (how each is looked up may change; which ones may not).
finds=$(grep -E "^$src/[^(]*\([0-9]+\): *(find_package|pkg_check_modules|find_program|find_library|find_path)\(" "$work/trace" |
        sed -E 's/^[^:]*: *([a-z_]+)\( *([^ )]+).*/\1 \2/' | sort -u)
other=$(grep -vxE 'find_package (SUNDIALS|Boost|GTest)' <<<"$finds" || true)
[ -z "$other" ] || { echo "FAIL: the model-only configure also looks for:"; echo "$other"; exit 1; } >&2
[ "$(wc -l <<<"$finds")" = 3 ] || { echo "FAIL: the model-only configure looks for: $finds" >&2; exit 1; }
echo "PASS: the model-only configure looks for SUNDIALS, Boost and GTest only"
