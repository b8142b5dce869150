#!/usr/bin/env bash
# The SDL front end under AddressSanitizer and UndefinedBehaviorSanitizer (clang): its unit
# tests, then libFuzzer for a bounded time (OSGPOV_FUZZ_SECONDS, default 60) from the seeds in
# tests/fuzz/seeds. A crash leaves its input in build-sanitize/fuzz-crashes/ and fails the run:
# add that file to tests/fuzz/regressions once fixed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-sanitize"
jobs="$(nproc 2>/dev/null || echo 2)"
seconds="${OSGPOV_FUZZ_SECONDS:-60}"

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DOSGPOV_FRONTEND_ONLY=ON -DOSGPOV_SANITIZE=ON -DOSGPOV_FUZZ=ON >/dev/null
cmake --build "$build" -j "$jobs" --target osgPov_scene_tests osgPov_sdl_tests osgPov_sdl_fuzzer

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
echo "== front-end tests under ASan+UBSan"
"$build/bin/osgPov_scene_tests" --gtest_brief=1
"$build/bin/osgPov_sdl_tests" --gtest_brief=1

echo "== fuzzing the SDL front end for ${seconds} s"
corpus="$build/fuzz-corpus"
crashes="$build/fuzz-crashes"
mkdir -p "$corpus" "$crashes"
cp -n "$root"/tests/fuzz/seeds/* "$corpus"/ 2>/dev/null || true
"$build/bin/osgPov_sdl_fuzzer" "$corpus" -max_total_time="$seconds" -timeout=10 \
    -seed=1 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 -artifact_prefix="$crashes/" \
    2>"$build/fuzz.log" || {
    tail -40 "$build/fuzz.log"
    echo "FAIL: the fuzzer found a crash; its input is in $crashes"
    exit 1
}
grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/fuzz.log" || true
echo "fuzzing: no crash in ${seconds} s"
