#!/bin/sh
# run_tests.sh BUILD TEST... — run every test binary from the repo root, print
# each one's cmocka output, and a closing "N passed, N failed" line.  A TEST
# ending in .sh is a shell script, run with sh.
B=$1; shift
pass=0; fail=0; failed=""
for t in "$@"; do
    echo "== $t"
    case $t in *.sh) run="sh $t" ;; *) run=$t ;; esac
    if PENDULAR_BUILD="$B" $run; then pass=$((pass + 1)); else fail=$((fail + 1)); failed="$failed $t"; fi
done
echo
[ -n "$failed" ] && echo "failed:$failed"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
