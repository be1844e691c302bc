/*
 * numfmt.c — exact fast decimal conversions (see numfmt.h).
 *
 * A positive finite double is x = M * 2^E with M < 2^53.  Its n leading
 * decimal digits (n <= 17), correctly rounded, are D = round(x * 10^k) with
 * k = n - 1 - floor(log10 x) chosen so that 10^(n-1) <= x * 10^k < 10^n.
 * For 0 <= k <= 32, x * 10^k = M * 5^k * 2^(k+E), and M * 5^k < 2^128, so D
 * is an exact integer shift of a 128-bit product with round-half-even on the
 * bits shifted out: the same digits glibc's printf computes with its
 * multi-precision code (it rounds exactly, ties to even, in the default
 * rounding mode).  Outside that range (x < 1e-16 or x >= 1e17 for 17 digits,
 * subnormals, 0, non-finite) the functions call snprintf/strtod instead.
 *
 * Reading 12 digits back: D < 10^12 < 2^53 and 10^k (k <= 22) are exact
 * doubles, so the IEEE quotient D / 10^k (or the product D * 10 after a carry
 * into the next decade) is the correctly rounded value of the decimal, which is what strtod returns for it (Clinger's fast
 * path).  Beyond k = 22 strtod is called.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numfmt.h"

__extension__ typedef unsigned __int128 u128;

static const uint64_t pow10_u64[20] = {1ull,
                                       10ull,
                                       100ull,
                                       1000ull,
                                       10000ull,
                                       100000ull,
                                       1000000ull,
                                       10000000ull,
                                       100000000ull,
                                       1000000000ull,
                                       10000000000ull,
                                       100000000000ull,
                                       1000000000000ull,
                                       10000000000000ull,
                                       100000000000000ull,
                                       1000000000000000ull,
                                       10000000000000000ull,
                                       100000000000000000ull,
                                       1000000000000000000ull,
                                       10000000000000000000ull};

static const double pow10_f64[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                     1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                     1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* pow5: 5^k as a 128-bit integer, 0 <= k <= 32. */
static u128 pow5(int k)
{
    u128 p = 1;
    u128 b = 5;
    for (; k; k >>= 1, b *= b)
        if (k & 1) p *= b;
    return p;
}

/* exact_digits: the n (1..17) leading decimal digits of x > 0, correctly
 * rounded (ties to even), in *D (10^(n-1) <= *D < 10^n), and the decimal
 * exponent *X of the leading digit after rounding.  Returns 0, or -1 when x
 * lies outside the exact range (the caller then uses glibc). */
static int exact_digits(double x, int n, uint64_t *D, int *X)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    int be = (int)((bits >> 52) & 0x7ff);
    if (be == 0 || be == 0x7ff) return -1; /* zero, subnormal, Inf, NaN */
    uint64_t M = (bits & ((1ull << 52) - 1)) | (1ull << 52);
    int E = be - 1075;
    /* floor(e2 * log10 2) for |e2| < 1650; x's own floor(log10 x) is that or
     * one more, and the loop below settles which. */
    int t = (be - 1023) * 78913;
    int e10 = t >= 0 ? t >> 18 : -((-t + (1 << 18) - 1) >> 18);
    for (int tries = 0; tries < 4; tries++) {
        int k = n - 1 - e10;
        if (k < 0 || k > 32) return -1;
        u128 P = (u128)M * pow5(k);
        int s = k + E;
        u128 fl, q;
        if (s >= 0) {
            if (s >= 64 || (P >> (127 - s)) != 0) return -1;
            fl = q = P << s;
        } else {
            int sh = -s;
            if (sh >= 127) return -1;
            fl = P >> sh;
            u128 rem = P - (fl << sh), half = (u128)1 << (sh - 1);
            q = fl + (rem > half || (rem == half && (fl & 1)));
        }
        if (fl < pow10_u64[n - 1]) { /* x * 10^k < 10^(n-1): e10 too high */
            e10--;
            continue;
        }
        if (fl >= pow10_u64[n]) { /* x * 10^k >= 10^n: e10 too low */
            e10++;
            continue;
        }
        if (q == pow10_u64[n]) { /* 99...9.5 and above rounds up a decade */
            q = pow10_u64[n - 1];
            e10++;
        }
        *D = (uint64_t)q;
        *X = e10;
        return 0;
    }
    return -1;
}

static const char pairs[201] = "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
                               "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
                               "8081828384858687888990919293949596979899";

/* put_digits: the n (8 or 9) decimal digits of v < 10^n, zero-padded. */
static void put_digits(char *out, int n, uint32_t v)
{
    for (int i = n - 2; i >= 0; i -= 2) {
        memcpy(out + i, pairs + 2 * (v % 100), 2);
        v /= 100;
    }
    if (n & 1) out[0] = (char)('0' + v);
}

/* pd_fmt_g17: see numfmt.h.  %g with precision 17: %e style when the
 * exponent X < -4 or X >= 17, else %f style; trailing zeros and a trailing
 * decimal point removed. */
size_t pd_fmt_g17(char *buf, double x)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    int neg = (int)(bits >> 63);
    double a = neg ? -x : x;
    uint64_t D;
    int X;
    if (a == 0.0) {
        memcpy(buf, neg ? "-0" : "0", 3u - (unsigned)!neg);
        return 2u - (unsigned)!neg;
    }
    if (!(a > 0.0) || exact_digits(a, 17, &D, &X) != 0) {
        int n = snprintf(buf, PD_G17_MAX, "%.17g", x);
        return n > 0 ? (size_t)n : 0;
    }
    char dig[17];
    put_digits(dig, 9, (uint32_t)(D / 100000000u));
    put_digits(dig + 9, 8, (uint32_t)(D % 100000000u));
    int nd = 17;
    while (nd > 1 && dig[nd - 1] == '0') nd--;
    char *p = buf;
    if (neg) *p++ = '-';
    if (X >= -4 && X < 17) {
        if (X >= 0) {
            memcpy(p, dig, (size_t)X + 1);
            p += X + 1;
            if (nd > X + 1) {
                *p++ = '.';
                memcpy(p, dig + X + 1, (size_t)(nd - X - 1));
                p += nd - X - 1;
            }
        } else {
            *p++ = '0';
            *p++ = '.';
            for (int i = 0; i < -X - 1; i++) *p++ = '0';
            memcpy(p, dig, (size_t)nd);
            p += nd;
        }
    } else {
        *p++ = dig[0];
        if (nd > 1) {
            *p++ = '.';
            memcpy(p, dig + 1, (size_t)nd - 1);
            p += nd - 1;
        }
        *p++ = 'e';
        int e = X;
        *p++ = e < 0 ? '-' : '+';
        if (e < 0) e = -e;
        if (e >= 100) {
            *p++ = (char)('0' + e / 100);
            e %= 100;
        }
        *p++ = (char)('0' + e / 10);
        *p++ = (char)('0' + e % 10);
    }
    *p = '\0';
    return (size_t)(p - buf);
}

/* pd_round_sig12: see numfmt.h. */
double pd_round_sig12(double x)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    int neg = (int)(bits >> 63);
    double a = neg ? -x : x;
    uint64_t D;
    int X;
    if (a > 0.0 && exact_digits(a, 12, &D, &X) == 0 && 11 - X <= 22) {
        /* 11 - X is -1 only when rounding carried into 10^12 (D = 10^11). */
        double y = 11 - X >= 0 ? (double)D / pow10_f64[11 - X] : (double)D * 10.0;
        return neg ? -y : y;
    }
    char buf[40];
    snprintf(buf, sizeof buf, "%.12g", x);
    return strtod(buf, NULL);
}

/* pd_sb_mem: see numfmt.h. */
void pd_sb_mem(pd_sbuf *b, const char *s, size_t n)
{
    if (b->failed || n >= b->cap - b->len) {
        b->failed = 1;
        return;
    }
    memcpy(b->buf + b->len, s, n);
    b->len += n;
    b->buf[b->len] = '\0';
}

/* pd_sb_str: see numfmt.h. */
void pd_sb_str(pd_sbuf *b, const char *s)
{
    pd_sb_mem(b, s, strlen(s));
}

/* pd_sb_g17: see numfmt.h. */
void pd_sb_g17(pd_sbuf *b, double x)
{
    char t[PD_G17_MAX];
    size_t n = pd_fmt_g17(t, x);
    pd_sb_mem(b, t, n);
}

/* pd_sb_int: see numfmt.h. */
void pd_sb_int(pd_sbuf *b, long long v)
{
    char t[24], *p = t + sizeof t;
    unsigned long long u = v < 0 ? 0ull - (unsigned long long)v : (unsigned long long)v;
    do {
        *--p = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    if (v < 0) *--p = '-';
    pd_sb_mem(b, p, (size_t)(t + sizeof t - p));
}
