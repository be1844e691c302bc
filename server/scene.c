/*
 * scene.c — POST /scene: the bridges and net forces of a whole assembly of
 * spheres.  The body (its own size limit, ctx->scene_max_body; 413 beyond,
 * in http.c) is read by the library's scene reader (jansson; at most
 * ctx->scene_max_particles particles), the pairs are found by the library's
 * cell grid, and every bridge is solved through the daemon's one solve path
 * (solve.h: canonical form, key, cache, solve, rescale) plus the library's
 * effects, on all online cores, in the library's blocks of 256 pairs whose
 * cache lookups are made at once (solve.h's batch: one SQLite read
 * transaction a block instead of one a bridge).  The reply is the library's scene writer
 * (as `pendular scene` prints it): JSON, or the bridges as CSV with
 * Accept: text/csv.  Like /force, the daemon solves the canonical (12-digit)
 * form of each bridge, so its numbers equal the CLI's where that rounding
 * changes nothing.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "errors.h"
#include "input.h"
#include "pendular_scene.h"
#include "solve.h"

/* as_request: the bridge (c, d, o) as a /force request into *in, from
 * base, an input that pendular_input_init made for PENDULAR_FOR_FORCE
 * (NULL: made here; a scene's blocks make it once). */
static void as_request(pendular_input *in, const pendular_input *base, const pendular_case *c,
                       const pendular_dynamics *d, const pendular_options *o)
{
    if (base) *in = *base;
    else pendular_input_init(in, PENDULAR_FOR_FORCE);
    pendular_options def = in->o; /* the names the key spells for defaults */
    in->c = *c;
    in->d = *d;
    in->o = *o;
    if (!in->o.model) in->o.model = def.model;
    if (!in->o.rupture) in->o.rupture = def.rupture;
}

/* daemon_bridge: a pendular_bridge_solver through the daemon's solve path:
 * the bridge as a /force request (canonical, cached), then the effects. */
static pendular_status daemon_bridge(void *arg, const pendular_case *c, const pendular_dynamics *d,
                                     const pendular_options *o, pendular_result *out, int *cached)
{
    const pd_context *ctx = arg;
    pendular_input in;
    as_request(&in, NULL, c, d, o);
    pendular_error e;
    return pd_solve_force_status(ctx, &in, out, cached, &e);
}

/* A block of a scene's pairs on one thread: the batch of its requests. */
typedef struct {
    const pd_context *ctx;
    const pendular_input *base; /* as_request's */
    pd_force_batch *batch;
} block_run;

/* collect_bridge: a pendular_bridge_solver that only adds the bridge's
 * request to the batch (its result is overwritten by serve_bridge's). */
static pendular_status collect_bridge(void *arg, const pendular_case *c, const pendular_dynamics *d,
                                      const pendular_options *o, pendular_result *out, int *cached)
{
    block_run *br = arg;
    pendular_input in;
    as_request(&in, br->base, c, d, o);
    pd_batch_add(br->batch, br->ctx, &in);
    memset(out, 0, sizeof *out);
    *cached = 0;
    return PENDULAR_OK;
}

/* serve_bridge: a pendular_bridge_solver answering from the batch's lookup
 * (pd_batch_solve: bit for bit daemon_bridge's answer). */
static pendular_status serve_bridge(void *arg, const pendular_case *c, const pendular_dynamics *d,
                                    const pendular_options *o, pendular_result *out, int *cached)
{
    block_run *br = arg;
    pendular_input in;
    as_request(&in, br->base, c, d, o);
    pendular_error e;
    return pd_batch_solve(br->batch, br->ctx, &in, out, cached, &e);
}

/* Every block of one scene. */
typedef struct {
    const pd_context *ctx;
    const pendular_scene *s;
    pendular_scene_result *r;
    pendular_input base; /* pendular_input_init's, for as_request */
} scene_run;

/* solve_block: pairs [begin, end) of the scene: their requests collected,
 * looked up in the cache at once, then each served from that lookup (a
 * miss solved and stored); without memory for a batch, bridge by bridge. */
static void solve_block(void *arg, size_t begin, size_t end)
{
    const scene_run *sr = arg;
    block_run br = {sr->ctx, &sr->base, pd_batch_new(end - begin)};
    if (!br.batch) {
        pendular_scene_solve(sr->s, sr->r, begin, end, daemon_bridge, (void *)(uintptr_t)sr->ctx);
        return;
    }
    pendular_scene_solve(sr->s, sr->r, begin, end, collect_bridge, &br);
    pd_batch_lookup(br.batch, sr->ctx);
    pendular_scene_solve(sr->s, sr->r, begin, end, serve_bridge, &br);
    pd_batch_free(br.batch);
}

/* wants_csv: 1 if the Accept header asks for text/csv. */
static int wants_csv(const char *accept)
{
    return accept && strstr(accept, "text/csv") != NULL;
}

/* pd_handle_scene: POST /scene (see the top of this file). */
void pd_handle_scene(const pd_context *ctx, const pd_request *req, pd_reply *out)
{
    uint64_t t0 = pd_now_ns();
    if (!pd_content_type_is_json(req->content_type)) {
        pd_reply_error(out, 415, PD_E_MEDIA_TYPE, NULL,
                       "Content-Type must be application/json (got %s)",
                       req->content_type ? req->content_type : "none");
        return;
    }
    pendular_scene_input in;
    pendular_scene_result r;
    pendular_error e;
    memset(&r, 0, sizeof r);
    if (pendular_scene_read_json(req->body, req->body_len, ctx->scene_max_particles, &in, &e)) {
        pd_reply_error(out, 400, in.code, e.field, "%s", e.message);
        goto done;
    }
    if (pendular_scene_pairs(&in.scene, &r) != PENDULAR_OK) {
        pd_reply_lib_error(out, &r.error, NULL);
        goto done;
    }
    scene_run sr = {ctx, &in.scene, &r, {0}};
    pendular_input_init(&sr.base, PENDULAR_FOR_FORCE);
    pendular_scene_solve_blocks(&r, 0, solve_block, &sr);
    if (pendular_scene_finish(&in.scene, &r, daemon_bridge, (void *)(uintptr_t)ctx) != PENDULAR_OK) {
        pd_reply_lib_error(out, &r.error, NULL);
        goto done;
    }
    int csv = wants_csv(req->accept);
    size_t len = 0;
    char *body = csv ? pendular_scene_write_csv(&in.scene, &r, &len)
                     : pendular_scene_write_json(&in.scene, &r,
                                                 (double)(pd_now_ns() - t0) * 1e-9, &len);
    if (!body) {
        pd_reply_error(out, 500, PD_E_INTERNAL, NULL, "could not write the reply");
        goto done;
    }
    out->status = 200;
    out->content_type = csv ? "text/csv" : "application/json";
    out->body = body;
    out->body_len = len;
done:
    pendular_scene_free(&r);
    pendular_scene_input_free(&in);
}
