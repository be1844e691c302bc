#!/bin/sh
# run_bench.sh BUILD — the accuracy-vs-time benchmark (`make bench`).
# Runs BUILD/bench/accuracy (the tables, and BUILD/bench/accuracy.csv) and
# BUILD/bench/scene (10^5 spheres: pair search, solves, JSON; then the same
# scene through the daemon, run_bench_scene_http.sh) and
# BUILD/bench/batch (CPU microseconds per `pendular batch` line, JSONL and
# CSV, against the solve alone) and BUILD/bench/yl_domain (young-laplace's
# coverage of a 625-case grid at three gaps), then
# draws BUILD/bench/accuracy.png (log-log: median relative error in F against
# median time per force) with gnuplot.  gnuplot-nox is installed here when
# missing and running as root (not in tests/deps.sh: `make test` needs no
# plotting); without it the tables and the CSV are still produced.
# Finishes in a few minutes on 2 cores.
set -e
B=${1:-build}
OUT="$B/bench"
mkdir -p "$OUT"
echo "machine: $(nproc) cores, $(uname -m), $(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | cut -d: -f2 | sed 's/^ *//')"
"$OUT/accuracy" "$OUT"
echo
echo "wrote $OUT/accuracy.csv"
echo
"$OUT/scene"
echo
# The same scene through pendulard's POST /scene: first request and repeat.
sh "$(dirname "$0")/run_bench_scene_http.sh" "$B"
echo
# What `pendular batch` costs per line around the solve (JSONL and CSV).
"$OUT/batch" "$B"
echo
# How much of the domain young-laplace covers (a 625-case grid at three gaps).
"$OUT/yl_domain"
echo
# Every model's error on fresh random cases (seed 2; the shipped bounds in
# lib/auto_bounds.c were fitted on seed 1 by `make bounds`): do they hold?
echo
"$OUT/bounds" "$OUT/auto_bounds.c" 2000 2

if ! command -v gnuplot >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ]; then
        echo "bench: installing gnuplot-nox"
        export DEBIAN_FRONTEND=noninteractive
        apt-get install -y -qq gnuplot-nox >/dev/null 2>&1 ||
            { apt-get update -qq && apt-get install -y -qq gnuplot-nox >/dev/null 2>&1; } || true
    fi
fi
if ! command -v gnuplot >/dev/null 2>&1; then
    echo "bench: gnuplot not available; no plot (apt-get install gnuplot-nox)" >&2
    exit 0
fi

# The error of the reference against itself is 0: plot it at the floor 1e-16.
gnuplot <<GP
set datafile separator ","
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set terminal pngcairo size 900,600 enhanced
set output "$OUT/accuracy.png"
set xlabel "median time per force (ns)"
set ylabel "median relative error in F vs young-laplace at 1e-12"
set title "pendular: what accuracy costs in time"
set grid
set key outside right
lowest(e) = e > 1e-16 ? e : 1e-16
plot for [m in "toroidal toroidal-newton young-laplace willett rabinovich young-laplace-table auto"] \
     "$OUT/accuracy.csv" using (strcol(1) eq m ? \$3 : 1/0):(lowest(\$5)) \
     with linespoints pointsize 1.5 title m
GP
echo "wrote $OUT/accuracy.png"
