#!/bin/sh
# test_lint.sh — `make lint` (cppcheck: warning, performance and portability
# checks over lib/ and server/) reports nothing.  Skips (77) when cppcheck is
# not installed, except under CI=true.
cd "$(dirname "$0")/.." || exit 1
if ! command -v cppcheck >/dev/null; then
    echo "lint: SKIPPED (no cppcheck: run tests/deps.sh)"
    [ "${CI:-}" = true ] && exit 1
    exit 77
fi
if ! out=$(make --no-print-directory lint 2>&1); then
    printf '%s\n' "$out"
    echo "lint FAILED"
    exit 1
fi
echo "lint: cppcheck reports nothing on lib/ and server/"
