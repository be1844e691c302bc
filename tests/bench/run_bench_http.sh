#!/bin/sh
# run_bench_http.sh BUILD — the HTTP benchmark of pendulard (`make bench-http`).
#
# Starts BUILD/pendulard on an ephemeral loopback port with a fresh cache in a
# temporary directory, warms it, then runs wrk (bounded: BENCH_SECONDS, default
# 5 s per scenario, 64 connections, BENCH_THREADS wrk threads, default 2)
# against /health, /force with all-distinct parameters (cache misses, a Lua
# script), /force with one repeated body (cache hits) and /curve with 1001
# points, and prints req/s, p50 and p99 per scenario and the ratio
# /force-miss ÷ /health.  Loopback only.  The daemon logs one line per request
# as usual (to a file in the temporary directory).
set -eu
B=${1:-build}
SECS=${BENCH_SECONDS:-5}
CONNS=${BENCH_CONNECTIONS:-64}
WT=${BENCH_THREADS:-2}
HERE=$(cd "$(dirname "$0")" && pwd)
command -v wrk >/dev/null || { echo "bench-http: wrk is not installed (apt-get install wrk)" >&2; exit 1; }
TMP=$(mktemp -d)
"$B/pendulard" --port 0 --cache "$TMP/cache.sqlite" ${PENDULARD_ARGS:-} >"$TMP/out" 2>"$TMP/log" &
PID=$!
cleanup() { kill "$PID" 2>/dev/null || true; wait "$PID" 2>/dev/null || true; rm -rf "$TMP"; }
trap cleanup EXIT INT TERM
i=0
while ! grep -q 'listening' "$TMP/out" 2>/dev/null; do
    i=$((i + 1)); [ $i -gt 100 ] && { echo "bench-http: daemon did not start" >&2; cat "$TMP/log" >&2; exit 1; }
    sleep 0.05
done
PORT=$(sed -n 's/.* port \([0-9]*\).*/\1/p' "$TMP/out")
URL="http://127.0.0.1:$PORT"
echo "pendulard on $URL; wrk -t$WT -c$CONNS -d${SECS}s; $(nproc) cores"

# to_ms VALUE: wrk's "12.34us" / "1.2ms" / "1.00s" in milliseconds.
to_ms() { echo "$1" | awk '{v=$1; if (v ~ /us$/) {sub(/us$/,"",v); v/=1000} else if (v ~ /ms$/) {sub(/ms$/,"",v)} else if (v ~ /s$/) {sub(/s$/,"",v); v*=1000}; printf "%.3f", v}'; }

# run NAME PATH [SCRIPT]: one wrk run; prints a row and sets RPS_<NAME>.
run() {
    name=$1; path=$2; script=${3:-}
    set -- -t"$WT" -c"$CONNS" -d"${SECS}s" --timeout 2s --latency
    [ -n "$script" ] && set -- "$@" -s "$HERE/$script"
    wrk "$@" "$URL$path" >"$TMP/wrk.$name" 2>&1 || { cat "$TMP/wrk.$name" >&2; exit 1; }
    rps=$(awk '/^Requests\/sec/ {print $2}' "$TMP/wrk.$name")
    p50=$(awk '$1 == "50%" {print $2}' "$TMP/wrk.$name")
    p99=$(awk '$1 == "99%" {print $2}' "$TMP/wrk.$name")
    errs=$(awk '/Non-2xx|Socket errors/ {print}' "$TMP/wrk.$name" | tr '\n' ' ')
    printf "%-12s %12s req/s   p50 %8s ms   p99 %8s ms  %s\n" "$name" "$rps" "$(to_ms "$p50")" "$(to_ms "$p99")" "$errs"
    eval "RPS_$name=$rps"
}

# Warm up: the connection path, the curve in the cache.
wrk -t1 -c8 -d1s "$URL/health" >/dev/null 2>&1 || true
curl -s -o /dev/null -H 'Content-Type: application/json' --data-binary \
  '{"radius_a":2.381e-3,"radius_b":1.588e-3,"volume":1.32e-11,"contact_angle":20,"surface_tension":0.0206,"points":1001}' \
  "$URL/curve"

printf "%-12s %18s   %11s   %11s\n" scenario throughput p50 p99
run health /health
run force_miss /force force_miss.lua
run force_hit /force force_hit.lua
run curve1001 /curve curve1001.lua
awk -v m="$RPS_force_miss" -v h="$RPS_health" 'BEGIN { printf "ratio /force-miss / /health = %.3f (target >= 0.8)\n", m / h }'
misses=$(curl -s "$URL/metrics" | awk '/^pendulard_cache_misses_total/ {print $2}')
echo "cache misses counted by the daemon: $misses"
