#!/usr/bin/env bash
# Builds (if needed) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/scripts/build.sh
cd build && ctest --output-on-failure -j"${UMBRA_JOBS:-2}" "$@"
