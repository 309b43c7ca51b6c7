#!/usr/bin/env bash
# Configures and builds one CMake preset (default: release) with one job per core.
# Usage: deploy/build.sh [release|asan|tsan] [extra cmake --build args]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
shift || true
# A build folder configured before the presets used Ninja keeps Make's cache: start it anew.
cache="build/$preset/CMakeCache.txt"
if [[ -f "$cache" ]] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$cache"; then
  rm -rf "$cache" "build/$preset/CMakeFiles"
fi
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)" "$@"
