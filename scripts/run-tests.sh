#!/usr/bin/env bash
# Runs every test: installs the packages, builds (Release, GCC), runs ctest, then builds with clang
# and runs the unit and CLI tests once more under AddressSanitizer + UndefinedBehaviorSanitizer
# (building only the programs those tests run: scripts/test-targets.py), with the libFuzzer short
# runs of tests/fuzz beside them. Each step prints how long it took.
# Usage: scripts/run-tests.sh            (from anywhere; build trees go to build/ and build-sanitize/)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
started=$(date +%s)
step_started=$started
step_done() {  # prints how long the step just finished took, and the total so far
  local now
  now=$(date +%s)
  echo "== $1 took $((now - step_started)) s ($((now - started)) s so far)"
  step_started=$now
}

scripts/install-dependencies.sh
step_done "installing packages"

echo "== Release build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$jobs"
step_done "Release build"

# The CPU drivers (llvmpipe, lavapipe) without LLVM's optimisation passes: the tests' shaders then
# compile in seconds instead of minutes (gpu_parity_quick: lavapipe's compute shader 3.8 s instead
# of 225 s) and the parity set's results stay the same (README, "GPU parity"). Timings from such a
# run are not representative: the benchmark report says so when it sees this.
export GALLIVM_PERF=nopt

echo "== Tests (Release): every label"
ctest --test-dir build --output-on-failure --parallel "$jobs" --timeout 1500
step_done "Release tests"

echo "== Unit and CLI tests under AddressSanitizer + UndefinedBehaviorSanitizer (clang), and the fuzz short runs"
# clang, RelWithDebInfo (-O2 -g). clang compiles these programs in half GCC's time (2026-12-21, this
# VM: 55 programs in 488 CPU-s of compile against GCC's 1,049 s for its 58, the build 301 s against
# 583 s), and with clang tests/fuzz
# builds the libFuzzer targets, whose short runs (label fuzz) then run here. The GLSL-as-C++ tests
# need GCC (-fsingle-precision-constant), so the tree leaves them out: they run in the Release tree
# above (host/monte_carlo's 26 among them).
# Without the CLI's GPU backends: they would run Mesa's drivers (not built with the sanitizers)
# inside the sanitized CLI tests; the Release tree tests them.
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHCLIP_SANITIZE=ON \
  -DSHCLIP_BUILD_BENCHMARKS=OFF -DSHCLIP_BUILD_GPU_BACKENDS=OFF -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
sanitizer_targets=$(scripts/test-targets.py build "unit|cli" build-sanitize)
cmake --build build-sanitize --parallel "$jobs" --target $sanitizer_targets shclip-fuzz-integrators shclip-fuzz-cli
step_done "sanitizer build"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure --parallel "$jobs" -L "unit|cli|fuzz"
step_done "sanitizer tests"
