/*
 * benchutil.h — what the benchmarks share: a monotonic clock, this
 * process's CPU time and the qsort order of doubles.
 */
#ifndef PENDULAR_BENCHUTIL_H
#define PENDULAR_BENCHUTIL_H

#include <time.h>

/* now_ns: CLOCK_MONOTONIC in nanoseconds. */
static inline double now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

/* cpu_s: this process's CPU time (all threads) in seconds: the machine may
 * be shared, and wall time would count the other sessions. */
static inline double cpu_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* cmp_double: qsort order of doubles. */
static inline int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

#endif
