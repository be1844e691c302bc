#!/bin/sh
# run_bench_scene_http.sh BUILD — the bench scene (10^5 spheres, toroidal)
# through the library and through pendulard's POST /scene, in one run
# (part of `make bench`).  BUILD/bench/scene --write writes the document and
# times the library on it (parse, search, solve on every core, write; best of
# 3).  Then, ROUNDS times (default 3), a daemon on an ephemeral loopback port
# with a fresh cache in a temporary directory gets the same document twice:
# the first request (every bridge a miss) and its repeat (every bridge
# should be a cache hit), each timed by curl (wall time, upload and reply
# included) and by the daemon (the reply's time_seconds: parse, search,
# solve, write), with its counts.  Needs curl.
set -eu
B=${1:-build}
ROUNDS=${ROUNDS:-3}
command -v curl >/dev/null || { echo "bench scene-http: curl is not installed" >&2; exit 1; }
TMP=$(mktemp -d)
PID=
cleanup() { [ -n "$PID" ] && { kill "$PID" 2>/dev/null || true; wait "$PID" 2>/dev/null || true; }; rm -rf "$TMP"; }
trap cleanup EXIT INT TERM
"$B/bench/scene" --write "$TMP/scene.json"
r=0
while [ $r -lt "$ROUNDS" ]; do
    r=$((r + 1))
    rm -f "$TMP"/cache.sqlite* "$TMP/out"
    "$B/pendulard" --port 0 --quiet --cache "$TMP/cache.sqlite" >"$TMP/out" 2>"$TMP/log" &
    PID=$!
    i=0
    while ! grep -q 'listening' "$TMP/out" 2>/dev/null; do
        i=$((i + 1)); [ $i -gt 100 ] && { echo "bench scene-http: daemon did not start" >&2; cat "$TMP/log" >&2; exit 1; }
        sleep 0.05
    done
    PORT=$(sed -n 's/.* port \([0-9]*\).*/\1/p' "$TMP/out")
    for run in first repeat; do
        t=$(curl -s -o "$TMP/reply" -w '%{time_total}' -H 'Content-Type: application/json' \
            --data-binary @"$TMP/scene.json" "http://127.0.0.1:$PORT/scene")
        counts=$(grep -o '"counts":{[^}]*}' "$TMP/reply" || echo "no counts: $(head -c 200 "$TMP/reply")")
        handler=$(grep -o '"time_seconds":[0-9.e+-]*' "$TMP/reply" | cut -d: -f2)
        printf 'daemon round %d %-6s %.3f s (handler %.3f s)  %s\n' "$r" "$run" "$t" "$handler" "$counts"
    done
    echo "daemon cache: $(curl -s "http://127.0.0.1:$PORT/metrics" | grep -E '^pendulard_cache_(hits|misses|stored|dropped)_total' | sed 's/pendulard_cache_//; s/_total//' | tr '\n' ' ')"
    kill "$PID"; wait "$PID" 2>/dev/null || true; PID=
done
