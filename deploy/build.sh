#!/usr/bin/env bash
# Configures and builds one CMake preset (default: release) with one job per core.
# Usage: deploy/build.sh [release|asan] [extra cmake --build args]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
shift || true
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)" "$@"
