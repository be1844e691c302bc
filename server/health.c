/*
 * health.c — GET /health: liveness and versions, {"status": "ok",
 * "version": ..., "solver_version": ..., "cache": true|false, "cache_problem":
 * null or why the cache asked for is not in use, "models": [...]}.
 * It is the baseline of the HTTP benchmark (the cost of HTTP alone), so the
 * body is written straight with the library's string builder (text.h), as
 * jansson's pack-and-dump would write it, not built as a tree and dumped
 * (that was ~28 000 of the ~50 000 instructions of a /health request).
 */
#include <stdlib.h>

#include "cache.h"
#include "errors.h"

/* pd_handle_health: GET /health. */
void pd_handle_health(const pd_context *ctx, const pd_request *req, pd_reply *out)
{
    (void)req;
    const char *problem = ctx->cache ? pd_cache_problem(ctx->cache) : ctx->cache_off;
    pendular_sbuf b = {malloc(512), 0, 512, 0, 0};
    if (!b.buf) b.failed = 1;
    PENDULAR_SB_LIT(&b, "{\"status\":\"ok\",\"version\":");
    pendular_sb_json(&b, PENDULAR_VERSION);
    PENDULAR_SB_LIT(&b, ",\"solver_version\":");
    pendular_sb_int(&b, PENDULAR_SOLVER_VERSION);
    if (ctx->cache != NULL && !problem)
        PENDULAR_SB_LIT(&b, ",\"cache\":true,\"cache_problem\":");
    else
        PENDULAR_SB_LIT(&b, ",\"cache\":false,\"cache_problem\":");
    if (problem)
        pendular_sb_json(&b, problem);
    else
        PENDULAR_SB_LIT(&b, "null");
    PENDULAR_SB_LIT(&b, ",\"models\":[");
    for (size_t i = 0; i < pendular_model_count(); i++) {
        if (i) PENDULAR_SB_LIT(&b, ",");
        pendular_sb_json(&b, pendular_model_name(i));
    }
    PENDULAR_SB_LIT(&b, "]}");
    pd_reply_built(out, "application/json", &b);
}
