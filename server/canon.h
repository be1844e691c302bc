/*
 * canon.h — cache keys and exact result encodings.
 *
 * KEYS.  A request is normalised by the library (larger sphere first, so the
 * a/b swap is already folded in), then r, d*, V*, theta_a, theta_b are rounded
 * to 12 significant decimal digits (printf "%.12g" and back; -0.0 becomes
 * +0.0) and the solve runs ON THE ROUNDED VALUES.  A rescaled copy of a
 * request (lengths x k, volume x k^3, sigma x s) has normalised values that
 * differ only in the last bits, so it rounds to the same key and the cached
 * answer is, bit for bit, what a fresh solve would give.  The key text holds
 * the rounded doubles in "%.17g" (which round-trips), the model, rupture
 * criterion, tolerance and increments (as requested; 0 = default), the
 * solver version and this encoding's version, each field length-prefixed or
 * numeric, so distinct parameters never share a key.
 *
 * VALUES.  A pendular_nresult is stored as 20 little-endian 8-byte words (the
 * IEEE-754 bit patterns of its doubles, its ints as int64), a curve as a
 * header and 3 words per point: decoding gives back the very same bits.
 */
#ifndef PD_CANON_H
#define PD_CANON_H

#include <stddef.h>

#include "pendular.h"

#define PD_CANON_VERSION 1
#define PD_KEY_MAX 512
#define PD_NRESULT_BLOB (20 * 8)

/* pd_round12: x rounded to 12 significant decimal digits; -0.0 -> +0.0;
 * non-finite values are returned unchanged. */
double pd_round12(double x);

/* pd_canon_ncase: round every field of *nc with pd_round12. */
void pd_canon_ncase(pendular_ncase *nc);

/* pd_force_key: write the key of a /force solve into buf (PD_KEY_MAX bytes).
 * nc must already be canonical; o's model/rupture must not be NULL.
 * Returns the key length, or -1 if it does not fit. */
int pd_force_key(char *buf, const pendular_ncase *nc, const pendular_options *o);

/* pd_curve_key: the key of a /curve: the force key's parameters (nc's
 * separation ignored) plus the canonical normalised d-range (d_max < 0 means
 * "the rupture distance"), the number of points and the spacing. */
int pd_curve_key(char *buf, const pendular_ncase *nc, const pendular_options *o, double d_min,
                 double d_max, size_t points, pendular_spacing spacing);

/* pd_encode_nresult: write PD_NRESULT_BLOB bytes of r into buf. */
void pd_encode_nresult(const pendular_nresult *r, unsigned char *buf);

/* pd_decode_nresult: the inverse; returns 0, or -1 if len is wrong. */
int pd_decode_nresult(const void *buf, size_t len, pendular_nresult *r);

/* pd_curve_blob_size: the encoded size of a curve of n points. */
size_t pd_curve_blob_size(size_t n);

/* pd_encode_curve: write a curve (d_rup, n points) into buf, which must hold
 * pd_curve_blob_size(n) bytes. */
void pd_encode_curve(double d_rup, const pendular_npoint *pts, size_t n, unsigned char *buf);

/* pd_decode_curve: decode a curve blob of exactly n points into pts (n
 * entries) and *d_rup.  Returns 0, or -1 if the blob does not hold n points. */
int pd_decode_curve(const void *buf, size_t len, size_t n, pendular_npoint *pts, double *d_rup);

#endif
