#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer and UndefinedBehaviorSanitizer (g++, -O1 with
# line tables: it builds in ~11 min on 2 cores where -O2 -g was on course for over 30, and stack
# traces keep file:line)
# into ./build-asan and runs it, leak checking on. Third-party leaks are suppressed by name
# in tests/sanitizers/lsan.supp (each entry says which library and why); undefined
# behaviour stops the test that hit it. The Python module and its tests (ctest label
# `python`) are left out: an instrumented extension in Debian's uninstrumented python3
# needs the ASan runtime preloaded, and then reports the interpreter's own allocations.
#
# usage: tools/sanitize.sh [CTEST_ARGS...]   (e.g. -R Scene to run a subset)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-asan
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -g1" \
  -DTESTBED_SANITIZE=address,undefined \
  -DTESTBED_BUILD_BENCH=OFF -DTESTBED_BUILD_PYTHON=OFF -DTESTBED_WERROR="${TESTBED_WERROR:-OFF}" >/dev/null
cmake --build "$build" -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$root/tests/sanitizers/ubsan.supp
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "$@"
