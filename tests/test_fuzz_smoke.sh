#!/bin/sh
# test_fuzz_smoke.sh — the fuzz smoke of `make test`: build the libFuzzer
# targets of tests/fuzz/ into $PENDULAR_BUILD/fuzz and run each for
# FUZZ_SMOKE_SECONDS (default 5) on a copy of its seed corpus, with the
# fixed seed FUZZ_SEED (default 1) so that a failure repeats.  Run by
# tests/run_tests.sh like the test binaries (a test_*.sh is run with sh),
# so its result counts in the summary.  Fails on any crash, sanitizer report
# or leak.  When clang's libFuzzer runtime is not installed (tests/deps.sh
# installs it as root) it fails under CI=true and otherwise skips, saying so.
B=${PENDULAR_BUILD:-build}
cd "$(dirname "$0")/.." || exit 1
probe=$(mktemp -d "${TMPDIR:-/tmp}/pendular-fuzzprobe.XXXXXX") || exit 1
printf 'int LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n);\n%s\n' \
    'int LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n) { (void)d; (void)n; return 0; }' \
    >"$probe/p.c"
if ! "${FUZZ_CC:-clang}" -fsanitize=fuzzer "$probe/p.c" -o "$probe/p" >/dev/null 2>&1; then
    rm -rf "$probe"
    echo "fuzz smoke: SKIPPED (no clang with libFuzzer; apt-get install clang libclang-rt-14-dev)"
    [ "${CI:-}" = true ] && exit 1
    exit 0
fi
rm -rf "$probe"
FUZZ_SEED=${FUZZ_SEED:-1} exec sh tests/fuzz/run_fuzz.sh "$B" "${FUZZ_SMOKE_SECONDS:-5}"
