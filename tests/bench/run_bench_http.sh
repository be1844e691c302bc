#!/bin/sh
# run_bench_http.sh BUILD — the HTTP benchmark of pendulard (`make bench-http`).
#
# Starts BUILD/pendulard on an ephemeral loopback port with a fresh cache in a
# temporary directory, and runs wrk (bounded: BENCH_SECONDS per run, default
# 10 s; BENCH_CONNECTIONS connections, default 64) against /health, /force
# with all-distinct parameters (cache misses, a Lua script), /force with one
# repeated body (cache hits) and /curve with 1001 points.  Loopback only.  The
# daemon logs one line per request as usual (to a file in the temporary
# directory).
#
# Method (printed at the start of every run):
#  - Placement.  wrk needs about as much CPU per request as the daemon, so on
#    a machine with few cores the two fight for them and every scenario's p99
#    measures the scheduler (shared 2 cores: /health p99 ~15 ms).  With
#    BENCH_PIN=1 (the default when there are >= 2 cores) the daemon runs on
#    CPU 0 with --threads 1 (one worker per core it is given) and wrk on
#    CPU 1 with -t1.  BENCH_PIN=0 runs both unpinned: daemon --threads = cores,
#    wrk -t BENCH_THREADS (default 2), the older method.
#  - Warm-up: 2 s of /health and 2 s of /force misses (not reported); the
#    1001-point curve is computed once, so /curve measures hits.
#  - BENCH_RUNS rounds (default 3), each running the four scenarios in turn
#    (interleaved, so a disturbance hits all of them alike); every figure
#    printed is the median over the rounds, each column taken separately.
#  - Besides wrk's req/s, p50 and p99, the daemon's own CPU time per request
#    (user + system of all its threads, from /proc, over the run) and how busy
#    it kept its core(s).  When the daemon is well below 100 % busy the client
#    is the bottleneck and req/s understates what the daemon can serve; the
#    CPU-cost ratio health/miss is then the better measure of the extra work
#    of a miss.
set -eu
B=${1:-build}
SECS=${BENCH_SECONDS:-10}
CONNS=${BENCH_CONNECTIONS:-64}
RUNS=${BENCH_RUNS:-3}
NCPU=$(nproc)
PIN=${BENCH_PIN:-$([ "$NCPU" -ge 2 ] && echo 1 || echo 0)}
HERE=$(cd "$(dirname "$0")" && pwd)
command -v wrk >/dev/null || { echo "bench-http: wrk is not installed (apt-get install wrk)" >&2; exit 1; }
if [ "$PIN" = 1 ]; then
    command -v taskset >/dev/null || { echo "bench-http: BENCH_PIN=1 needs taskset" >&2; exit 1; }
    DPRE="taskset -c 0"; DTHREADS=1; DCORES=1
    WPRE="taskset -c 1"; WT=${BENCH_THREADS:-1}
else
    DPRE=""; DTHREADS=$NCPU; DCORES=$NCPU
    WPRE=""; WT=${BENCH_THREADS:-2}
fi
TMP=$(mktemp -d)
$DPRE "$B/pendulard" --port 0 --threads "$DTHREADS" --cache "$TMP/cache.sqlite" ${PENDULARD_ARGS:-} \
    >"$TMP/out" 2>"$TMP/log" &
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
TCK=$(getconf CLK_TCK)
echo "pendulard on $URL, $NCPU cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "daemon: ${DPRE:+$DPRE }pendulard --threads $DTHREADS; client: ${WPRE:+$WPRE }wrk -t$WT -c$CONNS -d${SECS}s --latency"
echo "warm-up 2 s /health + 2 s /force misses; $RUNS interleaved rounds; medians shown"

# to_ms VALUE: wrk's "12.34us" / "1.2ms" / "1.00s" in milliseconds.
to_ms() { echo "$1" | awk '{v=$1; if (v ~ /us$/) {sub(/us$/,"",v); v/=1000} else if (v ~ /ms$/) {sub(/ms$/,"",v)} else if (v ~ /s$/) {sub(/s$/,"",v); v*=1000}; printf "%.3f", v}'; }
# cpu_ticks: user + system clock ticks of the daemon, all threads.
cpu_ticks() { awk '{print $14 + $15}' "/proc/$PID/stat"; }
# median: the median of the numbers on stdin.
median() { sort -g | awk '{v[NR] = $1} END {if (NR % 2) print v[(NR + 1) / 2]; else printf "%.3f\n", (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

# run NAME PATH SECONDS [SCRIPT [ARG]]: one wrk run; appends
# "rps p50 p99 cpu_us_per_req busy% errors" to $TMP/res.NAME.
run() {
    name=$1; path=$2; secs=$3; script=${4:-}; arg=${5:-}
    set -- -t"$WT" -c"$CONNS" -d"${secs}s" --timeout 2s --latency
    [ -n "$script" ] && set -- "$@" -s "$HERE/$script"
    set -- "$@" "$URL$path"
    [ -n "$arg" ] && set -- "$@" -- "$arg"
    c0=$(cpu_ticks); t0=$(date +%s.%N)
    $WPRE wrk "$@" >"$TMP/wrk.$name" 2>&1 || { cat "$TMP/wrk.$name" >&2; exit 1; }
    c1=$(cpu_ticks); t1=$(date +%s.%N)
    awk -v c="$((c1 - c0))" -v tck="$TCK" -v wall="$t0 $t1" -v cores="$DCORES" '
        function ms(v) { if (v ~ /us$/) { sub(/us$/, "", v); return v / 1000 }
                         if (v ~ /ms$/) { sub(/ms$/, "", v); return v + 0 }
                         if (v ~ /s$/) { sub(/s$/, "", v); return v * 1000 } return v }
        /requests in/ { n = $1 }
        /^Requests\/sec/ { rps = $2 }
        $1 == "50%" { p50 = ms($2) }
        $1 == "99%" { p99 = ms($2) }
        /Non-2xx|Socket errors/ { err = err $0 " " }
        END { split(wall, w, " "); cpu = c / tck
              printf "%s %.3f %.3f %.2f %.1f %s\n", rps, p50, p99, n ? cpu * 1e6 / n : 0,
                     100 * cpu / ((w[2] - w[1]) * cores), err == "" ? "-" : err }' \
        "$TMP/wrk.$name" >>"$TMP/res.$name"
}

# Warm-up: the connection path, the allocator and the cache file; the curve.
run warm /health 2
run warm /force 2 force_miss.lua 0
curl -s -o /dev/null -H 'Content-Type: application/json' --data-binary \
  '{"radius_a":2.381e-3,"radius_b":1.588e-3,"volume":1.32e-11,"contact_angle":20,"surface_tension":0.0206,"points":1001}' \
  "$URL/curve"

r=1
while [ $r -le "$RUNS" ]; do
    run health /health "$SECS"
    run force_miss /force "$SECS" force_miss.lua "$r"
    run force_hit /force "$SECS" force_hit.lua
    run curve1001 /curve "$SECS" curve1001.lua
    r=$((r + 1))
done

printf "%-12s %12s   %9s   %9s   %14s   %9s\n" scenario req/s "p50 ms" "p99 ms" "daemon us/req" "busy"
for name in health force_miss force_hit curve1001; do
    f=$TMP/res.$name
    rps=$(awk '{print $1}' "$f" | median)
    p50=$(awk '{print $2}' "$f" | median)
    p99=$(awk '{print $3}' "$f" | median)
    cpu=$(awk '{print $4}' "$f" | median)
    busy=$(awk '{print $5}' "$f" | median)
    errs=$(awk '$6 != "-" {$1 = $2 = $3 = $4 = $5 = ""; print}' "$f" | sort -u | tr '\n' ' ')
    printf "%-12s %12.0f   %9.3f   %9.3f   %14.2f   %8.0f%%  %s\n" "$name" "$rps" "$p50" "$p99" "$cpu" "$busy" "$errs"
    eval "RPS_$name=$rps; CPU_$name=$cpu; P99_$name=$p99"
done
echo "per-round p99 ms: health $(awk '{printf "%s ", $3}' "$TMP/res.health")| force_miss $(awk '{printf "%s ", $3}' "$TMP/res.force_miss")"
awk -v m="$RPS_force_miss" -v h="$RPS_health" -v cm="$CPU_force_miss" -v ch="$CPU_health" \
    -v pm="$P99_force_miss" -v ph="$P99_health" 'BEGIN {
    printf "ratio /force-miss / /health = %.3f (target >= 0.8)\n", m / h
    printf "daemon CPU per request, health / miss = %.3f (the same ratio free of client limits)\n", ch / cm
    printf "p99: /health %.3f ms, /force-miss %.3f ms (target <= 5 ms)\n", ph, pm }'
curl -s "$URL/metrics" >"$TMP/metrics"
misses=$(awk '/^pendulard_cache_misses_total/ {print $2}' "$TMP/metrics")
stored=$(awk '/^pendulard_cache_stored_total/ {print $2}' "$TMP/metrics")
dropped=$(awk '/^pendulard_cache_dropped_total/ {print $2}' "$TMP/metrics")
echo "cache misses counted by the daemon: $misses (every /force-miss request must be one);" \
     "stored $stored, dropped $dropped (the writer must keep up: dropped 0)"
echo "load average at the end $(cut -d' ' -f1-3 /proc/loadavg)"
