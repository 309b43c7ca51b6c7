#!/usr/bin/env bash
# Installs, only when missing, the Debian packages Repose needs to build, test and run.
# Idempotent: a machine that has them all is left untouched and apt-get is never called.
# Usage: deploy/setup.sh [--bench]   (--bench adds the tools bench/ scripts use: wrk, nginx-light)
set -euo pipefail

# ninja-build: the generator of every CMake preset; ccache: the compiler cache (cmake/compiler_cache.cmake).
packages=(
  build-essential cmake pkg-config ninja-build ccache
  libeigen3-dev libboost-dev nlohmann-json3-dev libsqlite3-dev sqlite3 libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  curl
)
# clang with its sanitizer runtimes and its OpenMP runtime: the asan and tsan presets compile with
# it (it compiles them in about half of GCC's time, docs/build.md), and the fuzz preset needs it
# for libFuzzer. Release builds stay on GCC.
packages+=(clang libclang-rt-14-dev libomp-dev)
# Node.js and npm run the OpenAPI contract test (tests/openapi) and the dashboard's browser test
# (tests/web); any node and npm on PATH will do. The browser test drives Debian's chromium
# (/usr/bin/chromium) with playwright-core, which CTest installs by `npm ci` into the build folder.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(nodejs npm)
fi
packages+=(chromium)
if [[ "${1:-}" == "--bench" ]]; then
  packages+=(wrk nginx-light linux-perf valgrind hyperfine)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup: all ${#packages[@]} required packages are installed"
  exit 0
fi

echo "setup: installing missing packages: ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install packages" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
echo "setup: apt-get update"
$sudo apt-get update -qq
echo "setup: apt-get install"
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
