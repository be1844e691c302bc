/*
 * force.c — POST /force: one capillary force.
 *
 * Parse strictly (input.c), normalise and canonicalise (12 significant
 * digits, larger sphere first), look the canonical key up in the cache; on a
 * miss solve the ROUNDED normalised case and queue the result; then rescale
 * into the caller's units and labels with pendular_rescale (pure arithmetic,
 * so a cached answer is bit-identical to a fresh one).
 */
#include <stdlib.h>
#include <string.h>

#include "cache.h"
#include "canon.h"
#include "errors.h"
#include "input.h"
#include "metrics.h"

/* solve_cached: the normalised result for nc, from the cache or a fresh
 * solve.  Returns 0 (with *cached set), or -1 with the error reply. */
static int solve_cached(const pd_context *ctx, const pendular_ncase *nc,
                        const pendular_options *o, pendular_nresult *nr, int *cached,
                        pd_reply *out)
{
    char key[PD_KEY_MAX];
    int have_key = ctx->cache && pd_force_key(key, nc, o) > 0;
    *cached = 0;
    if (have_key) {
        void *blob;
        size_t len;
        if (pd_cache_get(ctx->cache, key, &blob, &len)) {
            int bad = pd_decode_nresult(blob, len, nr);
            free(blob);
            if (!bad) {
                *cached = 1;
                return 0;
            }
        }
    }
    pendular_error e;
    memset(&e, 0, sizeof e);
    uint64_t t0 = pd_now_ns();
    pendular_status s = pendular_solve(nc, o, NULL, nr, &e);
    pd_metrics_solve(ctx->metrics, pd_now_ns() - t0);
    if (s != PENDULAR_OK) {
        if (e.status == PENDULAR_OK) e.status = s;
        pd_reply_lib_error(out, &e, NULL);
        return -1;
    }
    if (have_key) {
        unsigned char blob[PD_NRESULT_BLOB];
        pd_encode_nresult(nr, blob);
        pd_cache_put(ctx->cache, key, blob, sizeof blob);
    }
    return 0;
}

/* build_reply: the 200 JSON of a physical result.  Returns NULL on a build
 * failure (a non-finite number, no memory). */
static json_t *build_reply(const pendular_result *r, const pendular_ncase *nc, int swapped,
                           int cached)
{
    json_t *o = json_object(), *n = json_object(), *s = json_object();
    int bad = !o || !n || !s;
    if (!bad) {
        bad |= pd_set_real(o, "force", r->force);
        bad |= pd_set_real(o, "force_normalised", r->force_normalised);
        bad |= pd_set_real(o, "force_tension", r->force_tension);
        bad |= pd_set_real(o, "force_pressure", r->force_pressure);
        bad |= pd_set_real(o, "pressure_difference", r->pressure_difference);
        bad |= pd_set_bool(o, "ruptured", r->ruptured);
        bad |= pd_set_str(o, "status", r->ruptured ? "ruptured" : "ok");
        bad |= pd_set_real(o, "rupture_distance", r->rupture_distance);
        bad |= pd_set_str(o, "rupture_criterion", r->rupture_criterion);
        bad |= pd_set_real(o, "filling_angle_a", r->filling_angle_a);
        bad |= pd_set_real(o, "filling_angle_b", r->filling_angle_b);
        bad |= pd_set_real(o, "neck_radius", r->neck_radius);
        bad |= pd_set_real(o, "meridian_radius", r->meridian_radius);
        bad |= pd_set_real(o, "centre_x", r->centre_x);
        bad |= pd_set_real(o, "centre_y", r->centre_y);
        bad |= pd_set_str(o, "model", r->model);
        bad |= pd_set_real(n, "radius_ratio", nc->radius_ratio);
        bad |= pd_set_real(n, "separation", nc->separation);
        bad |= pd_set_real(n, "volume", nc->volume);
        bad |= pd_set_real(n, "contact_angle_a", nc->contact_angle_a);
        bad |= pd_set_real(n, "contact_angle_b", nc->contact_angle_b);
        bad |= pd_set_bool(n, "swapped", swapped);
        bad |= pd_set_int(s, "iterations", r->iterations);
        bad |= pd_set_real(s, "residual", r->residual);
        bad |= pd_set_bool(o, "cached", cached);
    }
    if (!bad) {
        bad |= json_object_set(o, "normalised", n);
        bad |= json_object_set(o, "solver", s);
    }
    json_decref(n);
    json_decref(s);
    if (bad) {
        json_decref(o);
        return NULL;
    }
    return o;
}

/* pd_handle_force: POST /force (see the top of this file). */
void pd_handle_force(const pd_context *ctx, const pd_request *req, pd_reply *out)
{
    pd_input in;
    pendular_ncase nc;
    pendular_nresult nr;
    pendular_result res;
    int swapped = 0, cached = 0;
    if (pd_parse_input(req, PD_FORCE, &in, out)) return;
    if (pd_input_normalise(&in, &nc, &swapped, out) ||
        solve_cached(ctx, &nc, &in.o, &nr, &cached, out))
        goto done;
    pendular_rescale(&in.c, &nc, &nr, &in.o, &res);
    pd_reply_json(out, 200, build_reply(&res, &nc, swapped, cached));
    if (ctx->cache) out->cache = cached;
done:
    pd_input_free(&in);
}
