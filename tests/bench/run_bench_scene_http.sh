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
# solve, write), with its counts; the daemon is started and stopped by
# tests/daemon.sh.  Needs curl.
set -eu
B=${1:-build}
ROUNDS=${ROUNDS:-3}
command -v curl >/dev/null || { echo "bench scene-http: curl is not installed" >&2; exit 1; }
TMP=$(mktemp -d)
DAEMON_DIR=$TMP
. "$(dirname "$0")/../daemon.sh"
cleanup() {
    [ -f "$TMP/scene.pid" ] && { kill "$(cat "$TMP/scene.pid")" 2>/dev/null || true; }
    rm -rf "$TMP"
}
trap cleanup EXIT INT TERM
"$B/bench/scene" --write "$TMP/scene.json"
r=0
while [ $r -lt "$ROUNDS" ]; do
    r=$((r + 1))
    rm -f "$TMP"/cache.sqlite*
    daemon_start "$B" scene --quiet --cache "$TMP/cache.sqlite" || exit 1
    PORT=$DAEMON_PORT
    for run in first repeat; do
        t=$(curl -s -o "$TMP/reply" -w '%{time_total}' -H 'Content-Type: application/json' \
            --data-binary @"$TMP/scene.json" "http://127.0.0.1:$PORT/scene")
        counts=$(grep -o '"counts":{[^}]*}' "$TMP/reply" || echo "no counts: $(head -c 200 "$TMP/reply")")
        handler=$(grep -o '"time_seconds":[0-9.e+-]*' "$TMP/reply" | cut -d: -f2)
        printf 'daemon round %d %-6s %.3f s (handler %.3f s)  %s\n' "$r" "$run" "$t" "$handler" "$counts"
    done
    echo "daemon cache: $(curl -s "http://127.0.0.1:$PORT/metrics" | grep -E '^pendulard_cache_(hits|misses|stored|dropped)_total' | sed 's/pendulard_cache_//; s/_total//' | tr '\n' ' ')"
    daemon_stop scene || exit 1
done
