#!/usr/bin/env bash
# Runs every test: installs the packages, builds (Release), runs ctest, then builds and runs the
# unit and CLI tests once more under AddressSanitizer + UndefinedBehaviorSanitizer (building only
# the programs those tests run: scripts/test-targets.py).
# Usage: scripts/run-tests.sh            (from anywhere; build trees go to build/ and build-sanitize/)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

scripts/install-dependencies.sh

echo "== Release build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$jobs"

# The CPU drivers (llvmpipe, lavapipe) without LLVM's optimisation passes: the tests' shaders then
# compile in seconds instead of minutes (gpu_parity_quick: lavapipe's compute shader 3.8 s instead
# of 225 s) and the parity set's results stay the same (README, "GPU parity"). Timings from such a
# run are not representative: the benchmark report says so when it sees this.
export GALLIVM_PERF=nopt

echo "== Tests (Release): every label"
ctest --test-dir build --output-on-failure --parallel "$jobs" --timeout 1500

echo "== Unit tests under AddressSanitizer + UndefinedBehaviorSanitizer"
# RelWithDebInfo (-O2 -g). Tried -O1 -g1 (2026-12-21): the sanitizer build took 927 s instead of
# ~570 s on the 2-core VM, so it stays at -O2 -g.
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHCLIP_SANITIZE=ON \
  -DSHCLIP_BUILD_BENCHMARKS=OFF
sanitizer_targets=$(scripts/test-targets.py build "unit|cli" build-sanitize)
cmake --build build-sanitize --parallel "$jobs" --target $sanitizer_targets
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure --parallel "$jobs" -L "unit|cli"
