#!/bin/sh
# run_tests.sh BUILD TEST... — run every test binary from the repo root, print
# each one's cmocka output, and a closing "N passed, N failed" line.
B=$1; shift
pass=0; fail=0; failed=""
for t in "$@"; do
    echo "== $t"
    if PENDULAR_BUILD="$B" "$t"; then pass=$((pass + 1)); else fail=$((fail + 1)); failed="$failed $t"; fi
done
echo
[ -n "$failed" ] && echo "failed:$failed"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
