/*
 * testutil.h — what every pendular test shares: cmocka's headers in the order
 * it needs, a relative-difference assertion that prints both numbers, and a
 * reader for the two-column CSV files of ../shared/data.
 */
#ifndef PENDULAR_TESTUTIL_H
#define PENDULAR_TESTUTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* rel_diff: |a - b| / max(|a|, |b|), 0 when both are 0. */
static inline double rel_diff(double a, double b)
{
    double m = fmax(fabs(a), fabs(b));
    return m == 0.0 ? 0.0 : fabs(a - b) / m;
}

/* assert_rel: fail (printing both values) unless rel_diff(got, want) <= tol. */
#define assert_rel(got, want, tol)                                                  \
    do {                                                                            \
        double g_ = (got), w_ = (want);                                             \
        if (!(rel_diff(g_, w_) <= (tol)))                                           \
            fail_msg("%s = %.15g, want %.15g (rel diff %.3g > %.3g)", #got, g_, w_, \
                     rel_diff(g_, w_), (double)(tol));                              \
    } while (0)

/* assert_finite: fail unless x is finite. */
#define assert_finite(x)                                                    \
    do {                                                                    \
        double x_ = (x);                                                    \
        if (!isfinite(x_)) fail_msg("%s = %g is not finite", #x, x_);       \
    } while (0)

/* data_path: the path of a file of ../shared/data (relative to the repo
 * root, where the tests run); PENDULAR_DATA overrides the folder. */
static inline const char *data_path(const char *name, char *buf, size_t n)
{
    const char *dir = getenv("PENDULAR_DATA");
    snprintf(buf, n, "%s/%s", dir ? dir : "../shared/data", name);
    return buf;
}

/* read_xy: read a two-column CSV with one header row into x[], y[] (at most
 * cap rows).  Returns the number of rows, or -1 if the file cannot be read. */
static inline int read_xy(const char *path, double *x, double *y, int cap)
{
    FILE *f = fopen(path, "r");
    char line[256];
    int n = 0;
    if (!f) return -1;
    if (!fgets(line, sizeof line, f)) { fclose(f); return -1; }
    while (n < cap && fgets(line, sizeof line, f))
        if (sscanf(line, "%lf,%lf", &x[n], &y[n]) == 2) n++;
    fclose(f);
    return n;
}

#endif
