#!/usr/bin/env python3
"""Prints the build targets that a label's tests run, one per line, read from a built tree's ctest.

Usage: scripts/test-targets.py BUILD_DIR LABEL_REGEX [OTHER_TREE]
  e.g. scripts/test-targets.py build 'unit|cli' build-sanitize
With OTHER_TREE (configured, not yet built), only the targets that tree also defines are printed:
the sanitizer tree leaves the benchmarks out, and with them a test or two of these labels.

run-tests.sh uses it to build, under the sanitizers, only the programs the sanitizer run executes
(a full sanitizer build compiles the renderers, tools and SPIR-V tiers too, for tests it never runs).
A test's program is its command's first word when that lies inside BUILD_DIR, and any argument that
is an executable file inside BUILD_DIR (e.g. a tool a shell test calls). Executables are named after
their targets in this project. Programs that a test reaches by a compile-time path (cli_test runs
shclip-cli) come along through the add_dependencies beside those tests.
"""
import json
import os
import subprocess
import sys


def main() -> int:
    if len(sys.argv) not in (3, 4):
        print(__doc__, file=sys.stderr)
        return 2
    build_dir, labels = os.path.realpath(sys.argv[1]), sys.argv[2]
    listing = subprocess.run(["ctest", "--test-dir", build_dir, "-L", labels, "--show-only=json-v1"],
                             check=True, capture_output=True, text=True).stdout
    tests = json.loads(listing).get("tests", [])
    if not tests:
        print(f"test-targets.py: no test in {build_dir} has a label matching '{labels}'", file=sys.stderr)
        return 1
    targets = set()
    for test in tests:
        for word in test.get("command", []):
            path = os.path.realpath(word)
            if path.startswith(build_dir + os.sep) and os.path.isfile(path) and os.access(path, os.X_OK):
                targets.add(os.path.basename(path))
    if len(sys.argv) == 4:
        # Ninja's `help` lists every target as "NAME: phony"; Make's as "... NAME".
        listing = subprocess.run(["cmake", "--build", sys.argv[3], "--target", "help"],
                                 check=True, capture_output=True, text=True).stdout
        defined = {line.split(":")[0].strip() for line in listing.splitlines() if line.endswith(": phony")}
        defined |= {line[4:].strip() for line in listing.splitlines() if line.startswith("... ")}
        targets &= defined
    for target in sorted(targets):
        print(target)
    return 0


if __name__ == "__main__":
    sys.exit(main())
