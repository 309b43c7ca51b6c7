#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite with CTest and the README's run command, then the
# fast unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer (skip with
# REPOSE_SKIP_ASAN=1), and the server, queue and refit tests under ThreadSanitizer (skip with
# REPOSE_SKIP_TSAN=1).
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/setup.sh
start=$(date +%s)
./deploy/build.sh release
echo "test: release build took $(( $(date +%s) - start )) s"
ctest --preset release -j "$(nproc)"
# The README's first command, run as a user runs it (build, start, health, predict, stop).
tests/deploy/run_command_test.sh
if [[ "${REPOSE_SKIP_ASAN:-0}" != "1" ]]; then
  start=$(date +%s)
  ./deploy/build.sh asan --target unit_tests
  echo "test: sanitizer build took $(( $(date +%s) - start )) s"
  ctest --preset asan -j "$(nproc)"
fi
if [[ "${REPOSE_SKIP_TSAN:-0}" != "1" ]]; then
  start=$(date +%s)
  ./deploy/build.sh tsan --target server_unit_tests refit_loop_tests storage_tests api_service_tests
  echo "test: thread-sanitizer build took $(( $(date +%s) - start )) s"
  ctest --preset tsan -j "$(nproc)"
fi
