/*
 * numfmt.h — fast, exact decimal conversions for the hot path of /force.
 *
 * glibc's printf("%.17g") goes through multi-precision arithmetic and costs
 * about 2 us per double; a /force reply and its cache key format 24 of them
 * and the key rounding (canon.c) 5 more, which made number formatting the
 * largest single cost of a cache miss (callgrind: 80k of ~210k instructions
 * per request).  These functions compute the same decimal digits with exact
 * 128-bit integer arithmetic and produce byte-for-byte what glibc produces;
 * whenever a value lies outside the range the exact integer path covers,
 * they fall back to snprintf (and strtod), so the result is always identical.
 * tests/test_server_units.c compares them with glibc on millions of values.
 */
#ifndef PD_NUMFMT_H
#define PD_NUMFMT_H

#include <stddef.h>

#define PD_G17_MAX 32 /* enough for any "%.17g" output and its NUL */

/* pd_fmt_g17: write x as snprintf(buf, PD_G17_MAX, "%.17g", x) would (in the
 * default rounding mode), NUL-terminated; returns the length. */
size_t pd_fmt_g17(char *buf, double x);

/* pd_round_sig12: strtod(snprintf("%.12g", x)): x rounded to 12 significant
 * decimal digits and read back, correctly rounded.  x finite. */
double pd_round_sig12(double x);

/* A bounded string builder: appends never write past cap - 1 bytes, the
 * text stays NUL-terminated, and an append that does not fit sets failed. */
typedef struct {
    char *buf;
    size_t len, cap; /* cap >= 1 */
    int failed;
} pd_sbuf;

void pd_sb_str(pd_sbuf *b, const char *s);        /* s verbatim */
void pd_sb_mem(pd_sbuf *b, const char *s, size_t n);
void pd_sb_g17(pd_sbuf *b, double x);             /* "%.17g" */
void pd_sb_int(pd_sbuf *b, long long v);          /* "%lld" */

#endif
