#!/usr/bin/env bash
# Set up and build as run.sh does, run the front end under ASan/UBSan with a bounded fuzzing run,
# then the whole CTest suite.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$root/scripts/setup.sh"
# The front end under sanitizers and the fuzzer first, so that CTest's summary closes the run.
"$root/scripts/sanitized.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
cd "$root/build"
# --no-tests=error: a build that registered no test is a failure, not a pass.
ctest --output-on-failure --no-tests=error -j "$jobs" "$@"
