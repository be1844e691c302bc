/*
 * force.c — POST /force: one capillary force, as JSON or (Accept: text/csv)
 * CSV.  Read the body (input.h), take the one solve path (solve.h: canonical
 * form, cache, solve, rescale) and write the result with the library's
 * writer (text.h): the same bytes as `pendular force [--format csv]` prints,
 * plus "cached" in JSON.
 */
#include <stdlib.h>

#include "errors.h"
#include "input.h"
#include "solve.h"
#include "text.h"

/* pd_handle_force: POST /force (see the top of this file). */
void pd_handle_force(const pd_context *ctx, const pd_request *req, pd_reply *out)
{
    pendular_input in;
    pendular_result res;
    int cached = 0;
    if (pd_parse_input(req, PD_FORCE, &in, out) || pd_solve_force(ctx, &in, &res, &cached, out))
        return;
    pendular_sbuf b = {malloc(1024), 0, 1024, 0, 0}; /* a result is ~600 bytes: no regrowth */
    if (!b.buf) b.failed = 1;
    int csv = pd_wants_csv(req->accept);
    if (csv) {
        pendular_write_result_csv_header(&b);
        pendular_write_result_csv(&b, &res);
    } else if (pendular_write_result_json(&b, &res, cached) != 0) {
        b.failed = 1;
    }
    pd_reply_built(out, csv ? "text/csv; charset=utf-8" : "application/json", &b);
    if (ctx->cache && !b.failed) out->cache = cached;
}
