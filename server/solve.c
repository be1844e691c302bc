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
    unsigned flags; /* WAIT_ROOM, LOOKED_UP */
} cached_op;

/* cached_op.flags: WAIT_ROOM stores with pd_cache_put_wait (a scene's
 * bridge), else pd_cache_put; LOOKED_UP: the caller has looked the key up
 * already (a batch), a miss: solve and store without a second lookup. */
enum { WAIT_ROOM = 1, LOOKED_UP = 2 };

/* run_cached: the value of key (NULL: no cache) from the cache, else from
 * op->solve (timed into the metrics) and stored when op says so.  Returns
 * the solve's status (PENDULAR_OK for a hit) with *cached set. */
static pendular_status run_cached(const pd_context *ctx, const char *key, const cached_op *op,
                                  void *out, int *cached, pendular_error *e)
{
    *cached = 0;
    if (key && !(op->flags & LOOKED_UP)) {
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
            (op->flags & WAIT_ROOM ? pd_cache_put_wait : pd_cache_put)(ctx->cache, key, blob,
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

/* nforce_status: pd_solve_nforce_status; flags as in cached_op. */
static pendular_status nforce_status(const pd_context *ctx, const pendular_input *in,
                                     const pendular_ncase *nc, pendular_nresult *nr, int *cached,
                                     pendular_error *e, unsigned flags)
{
    char buf[PENDULAR_KEY_MAX];
    memset(e, 0, sizeof *e);
    force_arg a = {nc, &in->o};
    const cached_op op = {PENDULAR_NRESULT_BLOB, force_decode, force_encode, force_solve,
                          force_cacheable, &a, flags};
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

/* force_result: the physical result into *res of the normalised one nr of
 * canonical nc (status st: on failure *res is the error). */
static pendular_status force_result(const pendular_input *in, const pendular_ncase *nc,
                                    const pendular_nresult *nr, pendular_status st,
                                    pendular_result *res, pendular_error *e)
{
    if (st != PENDULAR_OK) {
        memset(res, 0, sizeof *res);
        res->status = st;
        res->error = *e;
        res->error.status = st;
        return st;
    }
    pendular_rescale(&in->c, nc, nr, &in->o, res);
    pendular_apply_effects(&in->c, &in->d, res); /* arithmetic on the cached solve */
    if (res->status != PENDULAR_OK) *e = res->error;
    return res->status;
}

/* force_status: pd_solve_force_status; flags as in cached_op. */
static pendular_status force_status(const pd_context *ctx, const pendular_input *in,
                                    pendular_result *res, int *cached, pendular_error *e,
                                    unsigned flags)
{
    pendular_ncase nc;
    pendular_nresult nr = {0}; /* read only on success (cppcheck cannot tell) */
    double d_min, d_max;
    int swapped;
    memset(e, 0, sizeof *e);
    *cached = 0;
    pendular_status st = pendular_canonical(in, &nc, &d_min, &d_max, &swapped, e);
    if (st == PENDULAR_OK) st = nforce_status(ctx, in, &nc, &nr, cached, e, flags);
    return force_result(in, &nc, &nr, st, res, e);
}

/* pd_solve_force_status: see solve.h. */
pendular_status pd_solve_force_status(const pd_context *ctx, const pendular_input *in,
                                      pendular_result *res, int *cached, pendular_error *e)
{
    return force_status(ctx, in, res, cached, e, WAIT_ROOM);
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

/* ---------------------------------------------------------------- batch */

/* One request of a batch: its input, canonical form and key, and what the
 * batch lookup found. */
typedef struct {
    pendular_input in;
    pendular_ncase nc;
    pendular_status st; /* of the canonical form */
    const char *key;    /* into the item's buf, or NULL (no cache, too long) */
    void *blob;         /* the value found, or NULL */
    size_t len;
    char buf[PENDULAR_KEY_MAX];
} batch_item;

struct pd_force_batch {
    batch_item *item;
    const char **keys;
    void **blobs;
    size_t *lens;
    int *hits;
    size_t n, cap, next;
};

/* pd_batch_new: see solve.h. */
pd_force_batch *pd_batch_new(size_t cap)
{
    pd_force_batch *b = calloc(1, sizeof *b);
    if (!b) return NULL;
    b->item = malloc(cap * sizeof *b->item);
    b->keys = malloc(cap * sizeof *b->keys);
    b->blobs = malloc(cap * sizeof *b->blobs);
    b->lens = malloc(cap * sizeof *b->lens);
    b->hits = malloc(cap * sizeof *b->hits);
    b->cap = cap;
    if (!b->item || !b->keys || !b->blobs || !b->lens || !b->hits) {
        pd_batch_free(b);
        return NULL;
    }
    return b;
}

/* pd_batch_reset: see solve.h. */
void pd_batch_reset(pd_force_batch *b)
{
    for (size_t i = 0; i < b->n; i++) free(b->item[i].blob);
    b->n = b->next = 0;
}

/* pd_batch_free: see solve.h. */
void pd_batch_free(pd_force_batch *b)
{
    if (!b) return;
    if (b->item) pd_batch_reset(b);
    free(b->item);
    free(b->keys);
    free(b->blobs);
    free(b->lens);
    free(b->hits);
    free(b);
}

/* pd_batch_add: see solve.h. */
void pd_batch_add(pd_force_batch *b, const pd_context *ctx, const pendular_input *in)
{
    if (b->n == b->cap) return;
    batch_item *it = &b->item[b->n++];
    double d_min, d_max;
    int swapped;
    pendular_error e;
    it->in = *in;
    it->blob = NULL;
    it->len = 0;
    it->key = NULL;
    it->st = pendular_canonical(in, &it->nc, &d_min, &d_max, &swapped, &e);
    if (it->st == PENDULAR_OK) it->key = key_of(ctx, it->buf, in, &it->nc, 0.0, -1.0);
}

/* pd_batch_lookup: see solve.h. */
void pd_batch_lookup(pd_force_batch *b, const pd_context *ctx)
{
    size_t m = 0;
    for (size_t i = 0; i < b->n; i++)
        if (b->item[i].key) b->keys[m++] = b->item[i].key;
    if (!m || !ctx->cache) return;
    pd_cache_get_many(ctx->cache, m, b->keys, b->blobs, b->lens, b->hits);
    m = 0;
    for (size_t i = 0; i < b->n; i++)
        if (b->item[i].key) {
            b->item[i].blob = b->hits[m] ? b->blobs[m] : NULL;
            b->item[i].len = b->lens[m];
            m++;
        }
}

/* same_request: 1 if in is the request item was made of (their case,
 * dynamics and options compare equal byte for byte). */
static int same_request(const batch_item *it, const pendular_input *in)
{
    return memcmp(&it->in.c, &in->c, sizeof in->c) == 0 &&
           memcmp(&it->in.d, &in->d, sizeof in->d) == 0 &&
           memcmp(&it->in.o, &in->o, sizeof in->o) == 0;
}

/* pd_batch_solve: see solve.h. */
pendular_status pd_batch_solve(pd_force_batch *b, const pd_context *ctx, const pendular_input *in,
                               pendular_result *res, int *cached, pendular_error *e)
{
    batch_item *it = b->next < b->n ? &b->item[b->next] : NULL;
    if (it && same_request(it, in)) b->next++;
    else it = NULL;
    if (!it || it->st != PENDULAR_OK || !it->key) /* the whole path (an error, no cache) */
        return force_status(ctx, in, res, cached, e, WAIT_ROOM);
    memset(e, 0, sizeof *e);
    *cached = 0;
    pendular_nresult nr = {0};
    if (it->blob) {
        int bad = pendular_nresult_decode(it->blob, it->len, &nr);
        if (!bad) {
            *cached = 1;
            return force_result(in, &it->nc, &nr, PENDULAR_OK, res, e);
        }
        pd_cache_reject(ctx->cache, it->key); /* an error, never a hit */
    }
    force_arg a = {&it->nc, &in->o};
    const cached_op op = {PENDULAR_NRESULT_BLOB, force_decode, force_encode, force_solve,
                          force_cacheable, &a, WAIT_ROOM | LOOKED_UP};
    pendular_status st = run_cached(ctx, it->key, &op, &nr, cached, e);
    if (st != PENDULAR_OK && e->status == PENDULAR_OK) e->status = st;
    return force_result(in, &it->nc, &nr, st, res, e);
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
                          curve_cacheable, &a, 0u};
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
