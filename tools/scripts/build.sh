#!/usr/bin/env bash
# Configures and builds umbra into build/ (two jobs: the machine has two cores).
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${UMBRA_CMAKE_ARGS:-} >/dev/null
cmake --build build -j"${UMBRA_JOBS:-2}"
