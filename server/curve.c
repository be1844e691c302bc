/*
 * curve.c — POST /curve: force against separation, as JSON or (Accept:
 * text/csv) CSV.  Read the body (input.h), take the one solve path
 * (solve.h), write with the library's writers (text.h): the same bytes as
 * `pendular curve` (--format csv) prints, plus "cached".  A point the model
 * cannot solve (no bridge, no convergence) does not fail the request: it
 * carries its status and null forces.  Errors of the request itself (a bad
 * range, an unsupported criterion) are 400/422.  Motion "cycle" is the
 * library's three curves (pendular_cycle_inputs), each through the solve
 * path and its cache, finished by pendular_cycle_finish.
 */
#include <stdlib.h>
#include <string.h>

#include "errors.h"
#include "input.h"
#include "solve.h"
#include "text.h"

/* solve_cycle: the cycle of in into approach and retract (n points each)
 * and *info; *cached 1 if all three curves were hits.  Returns 0, or -1
 * with the error reply in *out. */
static int solve_cycle(const pd_context *ctx, const pendular_input *in, pendular_point *approach,
                       pendular_point *retract, pendular_cycle_info *info, int *cached,
                       pd_reply *out)
{
    pendular_input k[3];
    pendular_curve_info ci[3];
    pendular_error e;
    int hit[3] = {0, 0, 0}, rc = -1;
    pendular_cycle_inputs(in, k);
    pendular_point *work = calloc(PENDULAR_WORK_POINTS, sizeof *work);
    if (!work) {
        pd_reply_error(out, 500, PD_E_INTERNAL, NULL, "out of memory");
        return -1;
    }
    pendular_point *dst[3] = {approach, retract, work};
    for (int i = 0; i < 3; i++)
        if (pd_solve_curve(ctx, &k[i], dst[i], &ci[i], &hit[i], out)) goto done;
    /* a work of rupture that cannot be computed is reported in the reply */
    pendular_cycle_finish(in, approach, (size_t)in->range.points, &ci[0], &ci[1], work,
                          PENDULAR_WORK_POINTS, info, &e);
    *cached = hit[0] && hit[1] && hit[2];
    rc = 0;
done:
    free(work);
    return rc;
}

/* pd_handle_curve: POST /curve (see the top of this file). */
void pd_handle_curve(const pd_context *ctx, const pd_request *req, pd_reply *out)
{
    pendular_input in;
    pendular_curve_info info;
    pendular_cycle_info cinfo;
    int cached = 0;
    if (pd_parse_input(req, PD_CURVE, &in, out)) return;
    int cycle = in.d.motion == PENDULAR_MOTION_CYCLE;
    size_t n = (size_t)in.range.points, cap = 64 + (cycle ? 2 : 1) * n * 160 + 1024;
    pendular_point *pts = calloc(cycle ? 2 * n : n, sizeof *pts);
    pendular_sbuf b = {malloc(cap), 0, cap, 0, 0};
    if (!pts || !b.buf) {
        pd_reply_error(out, 500, PD_E_INTERNAL, NULL, "out of memory");
        goto done;
    }
    int csv = pd_wants_csv(req->accept);
    if (cycle) {
        if (solve_cycle(ctx, &in, pts, pts + n, &cinfo, &cached, out)) goto done;
        if (csv) pendular_write_cycle_csv(&b, &cinfo, pts, pts + n, n);
        else pendular_write_cycle_json(&b, &cinfo, pts, pts + n, n, cached);
    } else {
        if (pd_solve_curve(ctx, &in, pts, &info, &cached, out)) goto done;
        if (csv) pendular_write_curve_csv(&b, &info, pts, n);
        else pendular_write_curve_json(&b, &info, pts, n, cached);
    }
    if (b.failed) {
        pd_reply_error(out, 500, PD_E_INTERNAL, NULL, "out of memory");
        goto done;
    }
    out->status = 200;
    out->content_type = csv ? "text/csv; charset=utf-8" : "application/json";
    out->body = b.buf;
    out->body_len = b.len;
    b.buf = NULL;
    if (ctx->cache) out->cache = cached;
done:
    free(b.buf);
    free(pts);
}
