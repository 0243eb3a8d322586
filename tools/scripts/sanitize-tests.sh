#!/usr/bin/env bash
# Builds everything (libraries, programs, tests) with AddressSanitizer and UBSan into
# build-asan/ (-DUMBRA_SANITIZE=ON, RelWithDebInfo) and runs the whole test suite there:
# the end-to-end suites run the sanitized programs too. Any sanitizer report, leak
# included, fails the test it happens in.
#   tools/scripts/sanitize-tests.sh [CTEST ARGS...]   (e.g. -L faults)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=build-asan
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUMBRA_SANITIZE=ON ${UMBRA_CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j"${UMBRA_JOBS:-2}"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build" && ctest --output-on-failure -j"${UMBRA_JOBS:-2}" "$@"
