/*
 * canon.c — canonical cache keys and bit-exact encodings (see canon.h for
 * the rules and why the solve runs on the rounded values).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "canon.h"
#include "numfmt.h"

/* pd_round12: see canon.h.  glibc's printf/strtod are correctly rounded, so
 * the result depends only on x; pd_round_sig12 computes the same value
 * without them (numfmt.c). */
double pd_round12(double x)
{
    if (x != x || x - x != 0.0) return x; /* NaN or infinite */
    double y = pd_round_sig12(x);
    return y == 0.0 ? 0.0 : y;
}

/* pd_canon_ncase: see canon.h. */
void pd_canon_ncase(pendular_ncase *nc)
{
    nc->radius_ratio = pd_round12(nc->radius_ratio);
    nc->separation = pd_round12(nc->separation);
    nc->volume = pd_round12(nc->volume);
    nc->contact_angle_a = pd_round12(nc->contact_angle_a);
    nc->contact_angle_b = pd_round12(nc->contact_angle_b);
}

/* params_key: the part shared by force and curve keys, the text of
 * "%s%d|s%d|m%zu:%s|u%zu:%s|t%.17g|i%d|r%.17g|v%.17g|a%.17g|b%.17g" (plus
 * "|d%.17g" with the separation), written without printf (numfmt.h: the
 * same bytes).  Returns the length written, or -1 on overflow. */
static int params_key(char *buf, size_t n, const char *kind, const pendular_ncase *nc,
                      const pendular_options *o, int with_separation)
{
    pd_sbuf b = {buf, 0, n, 0};
    buf[0] = '\0';
    pd_sb_str(&b, kind);
    pd_sb_int(&b, PD_CANON_VERSION);
    pd_sb_str(&b, "|s");
    pd_sb_int(&b, PENDULAR_SOLVER_VERSION);
    size_t ml = strlen(o->model), rl = strlen(o->rupture);
    pd_sb_str(&b, "|m");
    pd_sb_int(&b, (long long)ml);
    pd_sb_str(&b, ":");
    pd_sb_mem(&b, o->model, ml);
    pd_sb_str(&b, "|u");
    pd_sb_int(&b, (long long)rl);
    pd_sb_str(&b, ":");
    pd_sb_mem(&b, o->rupture, rl);
    pd_sb_str(&b, "|t");
    pd_sb_g17(&b, o->tolerance);
    pd_sb_str(&b, "|i");
    pd_sb_int(&b, o->increments);
    pd_sb_str(&b, "|r");
    pd_sb_g17(&b, nc->radius_ratio);
    pd_sb_str(&b, "|v");
    pd_sb_g17(&b, nc->volume);
    pd_sb_str(&b, "|a");
    pd_sb_g17(&b, nc->contact_angle_a);
    pd_sb_str(&b, "|b");
    pd_sb_g17(&b, nc->contact_angle_b);
    if (with_separation) {
        pd_sb_str(&b, "|d");
        pd_sb_g17(&b, nc->separation);
    }
    return b.failed ? -1 : (int)b.len;
}

/* pd_force_key: see canon.h. */
int pd_force_key(char *buf, const pendular_ncase *nc, const pendular_options *o)
{
    return params_key(buf, PD_KEY_MAX, "F", nc, o, 1);
}

/* pd_curve_key: see canon.h. */
int pd_curve_key(char *buf, const pendular_ncase *nc, const pendular_options *o, double d_min,
                 double d_max, size_t points, pendular_spacing spacing)
{
    int k = params_key(buf, PD_KEY_MAX, "C", nc, o, 0);
    if (k < 0) return -1;
    int j = snprintf(buf + k, PD_KEY_MAX - (size_t)k, "|lo%.17g|hi%.17g|n%zu|%s", d_min,
                     d_max < 0 ? -1.0 : d_max, points, spacing == PENDULAR_LOG ? "log" : "lin");
    if (j < 0 || k + j >= PD_KEY_MAX) return -1;
    return k + j;
}

/* put_u64 / get_u64: little-endian 8-byte words. */
static void put_u64(unsigned char *p, uint64_t v)
{
    for (int i = 0; i < 8; i++) p[i] = (unsigned char)(v >> (8 * i));
}
static uint64_t get_u64(const unsigned char *p)
{
    uint64_t v = 0;
    for (int i = 0; i < 8; i++) v |= (uint64_t)p[i] << (8 * i);
    return v;
}
/* put_f64 / get_f64: a double's exact bit pattern. */
static void put_f64(unsigned char *p, double d)
{
    uint64_t v;
    memcpy(&v, &d, 8);
    put_u64(p, v);
}
static double get_f64(const unsigned char *p)
{
    uint64_t v = get_u64(p);
    double d;
    memcpy(&d, &v, 8);
    return d;
}

/* pd_encode_nresult: see canon.h. */
void pd_encode_nresult(const pendular_nresult *r, unsigned char *buf)
{
    const double d[] = {r->force, r->force_tension, r->force_pressure, r->pressure,
                        r->filling_angle_a, r->filling_angle_b, r->neck_radius,
                        r->meridian_radius, r->centre_x, r->centre_y, r->rupture_distance,
                        r->residual, r->state[0], r->state[1], r->state[2], r->state[3],
                        r->state[4], r->state[5]};
    for (size_t i = 0; i < 18; i++) put_f64(buf + 8 * i, d[i]);
    put_u64(buf + 8 * 18, (uint64_t)(int64_t)r->ruptured);
    put_u64(buf + 8 * 19, (uint64_t)(int64_t)r->iterations);
}

/* pd_decode_nresult: see canon.h. */
int pd_decode_nresult(const void *buf, size_t len, pendular_nresult *r)
{
    const unsigned char *p = buf;
    if (len != PD_NRESULT_BLOB) return -1;
    memset(r, 0, sizeof *r);
    double *d[] = {&r->force, &r->force_tension, &r->force_pressure, &r->pressure,
                   &r->filling_angle_a, &r->filling_angle_b, &r->neck_radius,
                   &r->meridian_radius, &r->centre_x, &r->centre_y, &r->rupture_distance,
                   &r->residual, &r->state[0], &r->state[1], &r->state[2], &r->state[3],
                   &r->state[4], &r->state[5]};
    for (size_t i = 0; i < 18; i++) *d[i] = get_f64(p + 8 * i);
    r->ruptured = (int)(int64_t)get_u64(p + 8 * 18);
    r->iterations = (int)(int64_t)get_u64(p + 8 * 19);
    return 0;
}

/* pd_curve_blob_size: header (d_rup, n) + 3 words per point. */
size_t pd_curve_blob_size(size_t n)
{
    return 16 + 24 * n;
}

/* pd_encode_curve: see canon.h.  Per point: separation, force, and one word
 * holding ruptured (bit 0) and status (bits 8..). */
void pd_encode_curve(double d_rup, const pendular_npoint *pts, size_t n, unsigned char *buf)
{
    put_f64(buf, d_rup);
    put_u64(buf + 8, (uint64_t)n);
    for (size_t i = 0; i < n; i++) {
        unsigned char *p = buf + 16 + 24 * i;
        put_f64(p, pts[i].separation);
        put_f64(p + 8, pts[i].force);
        put_u64(p + 16, (uint64_t)(pts[i].ruptured ? 1 : 0) | ((uint64_t)pts[i].status << 8));
    }
}

/* pd_decode_curve: see canon.h. */
int pd_decode_curve(const void *buf, size_t len, size_t n, pendular_npoint *pts, double *d_rup)
{
    const unsigned char *p = buf;
    if (len != pd_curve_blob_size(n) || get_u64(p + 8) != (uint64_t)n) return -1;
    *d_rup = get_f64(p);
    for (size_t i = 0; i < n; i++) {
        const unsigned char *q = p + 16 + 24 * i;
        uint64_t w = get_u64(q + 16);
        pts[i].separation = get_f64(q);
        pts[i].force = get_f64(q + 8);
        pts[i].ruptured = (int)(w & 1u);
        pts[i].status = (pendular_status)(w >> 8);
    }
    return 0;
}
