/*
 * solve.c — the daemon's one solve path (solve.h): canonical form, key,
 * cache, solve, rescale.  Every step but the cache is the library's.
 */
#include <stdlib.h>
#include <string.h>

#include "cache.h"
#include "errors.h"
#include "metrics.h"
#include "solve.h"

/* A solve the cache can stand in for: computes into out (the decoded type
 * of the blob) and encodes it. */
typedef struct {
    size_t blob_size;                                     /* exact size of a blob */
    int (*decode)(const void *blob, size_t len, void *out, void *arg);
    void (*encode)(const void *out, unsigned char *blob, void *arg);
    pendular_status (*solve)(void *out, void *arg, pendular_error *e);
    int (*cacheable)(pendular_status st, const pendular_error *e); /* store this outcome? */
    void *arg;
    int wait_room; /* 1: pd_cache_put_wait (a scene's bridge), else pd_cache_put */
} cached_op;

/* run_cached: the value of key (NULL: no cache) from the cache, else from
 * op->solve (timed into the metrics) and stored when op says so.  Returns
 * the solve's status (PENDULAR_OK for a hit) with *cached set. */
static pendular_status run_cached(const pd_context *ctx, const char *key, const cached_op *op,
                                  void *out, int *cached, pendular_error *e)
{
    *cached = 0;
    if (key) {
        void *blob;
        size_t len;
        if (pd_cache_get(ctx->cache, key, &blob, &len)) {
            int bad = op->decode(blob, len, out, op->arg);
            free(blob);
            if (!bad) {
                *cached = 1;
                return PENDULAR_OK;
            }
            pd_cache_reject(ctx->cache, key); /* an error, never a hit */
        }
    }
    uint64_t t0 = pd_now_ns();
    pendular_status st = op->solve(out, op->arg, e);
    pd_metrics_solve(ctx->metrics, pd_now_ns() - t0);
    if (key && op->cacheable(st, e)) {
        unsigned char small[PENDULAR_NRESULT_BLOB];
        unsigned char *blob = op->blob_size <= sizeof small ? small : malloc(op->blob_size);
        if (blob) {
            op->encode(out, blob, op->arg);
            (op->wait_room ? pd_cache_put_wait : pd_cache_put)(ctx->cache, key, blob,
                                                               op->blob_size);
            if (blob != small) free(blob);
        }
    }
    return st;
}

/* key_of: the request's key into buf, or NULL (no cache, or too long). */
static const char *key_of(const pd_context *ctx, char *buf, const pendular_input *in,
                          const pendular_ncase *nc, double d_min, double d_max)
{
    if (!ctx->cache) return NULL;
    return pendular_key(buf, PENDULAR_KEY_MAX, in, nc, d_min, d_max) > 0 ? buf : NULL;
}

/* ---------------------------------------------------------------- force */

typedef struct {
    const pendular_ncase *nc;
    const pendular_options *o;
} force_arg;

static int force_decode(const void *blob, size_t len, void *out, void *arg)
{
    (void)arg;
    return pendular_nresult_decode(blob, len, out);
}
static void force_encode(const void *out, unsigned char *blob, void *arg)
{
    (void)arg;
    pendular_nresult_encode(out, blob);
}
static pendular_status force_solve(void *out, void *arg, pendular_error *e)
{
    const force_arg *a = arg;
    return pendular_solve(a->nc, a->o, NULL, out, e);
}
static int force_cacheable(pendular_status st, const pendular_error *e)
{
    (void)e;
    return st == PENDULAR_OK;
}

/* nforce_status: pd_solve_nforce_status; wait_room as in cached_op. */
static pendular_status nforce_status(const pd_context *ctx, const pendular_input *in,
                                     const pendular_ncase *nc, pendular_nresult *nr, int *cached,
                                     pendular_error *e, int wait_room)
{
    char buf[PENDULAR_KEY_MAX];
    memset(e, 0, sizeof *e);
    force_arg a = {nc, &in->o};
    const cached_op op = {PENDULAR_NRESULT_BLOB, force_decode, force_encode, force_solve,
                          force_cacheable, &a, wait_room};
    pendular_status st = run_cached(ctx, key_of(ctx, buf, in, nc, 0.0, -1.0), &op, nr, cached, e);
    if (st != PENDULAR_OK && e->status == PENDULAR_OK) e->status = st;
    return st;
}

/* pd_solve_nforce_status: see solve.h. */
pendular_status pd_solve_nforce_status(const pd_context *ctx, const pendular_input *in,
                                       const pendular_ncase *nc, pendular_nresult *nr,
                                       int *cached, pendular_error *e)
{
    return nforce_status(ctx, in, nc, nr, cached, e, 0);
}

/* force_status: pd_solve_force_status; wait_room as in cached_op. */
static pendular_status force_status(const pd_context *ctx, const pendular_input *in,
                                    pendular_result *res, int *cached, pendular_error *e,
                                    int wait_room)
{
    pendular_ncase nc;
    pendular_nresult nr;
    double d_min, d_max;
    int swapped;
    memset(e, 0, sizeof *e);
    *cached = 0;
    pendular_status st = pendular_canonical(in, &nc, &d_min, &d_max, &swapped, e);
    if (st == PENDULAR_OK) st = nforce_status(ctx, in, &nc, &nr, cached, e, wait_room);
    if (st != PENDULAR_OK) {
        memset(res, 0, sizeof *res);
        res->status = st;
        res->error = *e;
        res->error.status = st;
        return st;
    }
    pendular_rescale(&in->c, &nc, &nr, &in->o, res);
    pendular_apply_effects(&in->c, &in->d, res); /* arithmetic on the cached solve */
    if (res->status != PENDULAR_OK) *e = res->error;
    return res->status;
}

/* pd_solve_force_status: see solve.h. */
pendular_status pd_solve_force_status(const pd_context *ctx, const pendular_input *in,
                                      pendular_result *res, int *cached, pendular_error *e)
{
    return force_status(ctx, in, res, cached, e, 1);
}

/* pd_solve_force: see solve.h. */
int pd_solve_force(const pd_context *ctx, const pendular_input *in, pendular_result *res,
                   int *cached, pd_reply *err)
{
    pendular_error e;
    if (force_status(ctx, in, res, cached, &e, 0) == PENDULAR_OK) return 0;
    pd_reply_lib_error(err, &e, NULL);
    return -1;
}

/* ---------------------------------------------------------------- curve */

typedef struct {
    const pendular_input *in;
    const pendular_ncase *nc;
    double d_min, d_max, d_rup;
    pendular_npoint *pts;
    pendular_error *e;
} curve_arg;

static int curve_decode(const void *blob, size_t len, void *out, void *arg)
{
    curve_arg *a = arg;
    (void)out;
    return pendular_curve_decode(blob, len, (size_t)a->in->range.points, a->pts, &a->d_rup);
}
static void curve_encode(const void *out, unsigned char *blob, void *arg)
{
    const curve_arg *a = arg;
    (void)out;
    pendular_curve_encode(a->d_rup, a->pts, (size_t)a->in->range.points, blob);
}
static pendular_status curve_solve(void *out, void *arg, pendular_error *e)
{
    curve_arg *a = arg;
    (void)out;
    return pendular_curve_normalised(a->nc, &a->in->o, a->d_min, a->d_max,
                                     (size_t)a->in->range.points, (pendular_spacing)a->in->range.spacing,
                                     a->pts, &a->d_rup, e);
}
/* A curve whose points failed one by one is still an answer (each point
 * carries its status); a curve that failed as a whole is not stored. */
static int curve_cacheable(pendular_status st, const pendular_error *e)
{
    return pendular_curve_answered(st, e);
}

/* pd_solve_curve: see solve.h. */
int pd_solve_curve(const pd_context *ctx, const pendular_input *in, pendular_point *pts,
                   pendular_curve_info *info, int *cached, pd_reply *err)
{
    char buf[PENDULAR_KEY_MAX];
    pendular_ncase nc;
    pendular_error e;
    int swapped;
    size_t n = (size_t)in->range.points;
    memset(&e, 0, sizeof e);
    *cached = 0;
    curve_arg a = {in, &nc, 0.0, -1.0, 0.0, NULL, &e};
    if (pendular_canonical(in, &nc, &a.d_min, &a.d_max, &swapped, &e) != PENDULAR_OK) {
        pd_reply_lib_error(err, &e, NULL);
        return -1;
    }
    a.pts = calloc(n, sizeof *a.pts);
    if (!a.pts) {
        pd_reply_error(err, 500, PD_E_INTERNAL, NULL, "out of memory");
        return -1;
    }
    const cached_op op = {pendular_curve_blob_size(n), curve_decode, curve_encode, curve_solve,
                          curve_cacheable, &a, 0};
    pendular_status st =
        run_cached(ctx, key_of(ctx, buf, in, &nc, a.d_min, a.d_max), &op, NULL, cached, &e);
    if (!pendular_curve_answered(st, &e)) {
        if (e.status == PENDULAR_OK) e.status = st;
        pd_reply_lib_error(err, &e, NULL);
        free(a.pts);
        return -1;
    }
    pendular_rescale_curve(&in->c, &nc, &in->o, a.pts, n, a.d_rup, pts, info);
    free(a.pts);
    return 0;
}
