/*
 * openapi.c — GET /openapi.json: the OpenAPI 3.1 document.  Its source is
 * api/openapi.json, embedded into the binary at build time (server/embed.sh
 * writes build/gen/openapi_spec.c); api/openapi.yaml is generated from the
 * same JSON (pendulard --openapi-yaml) and a test checks that they agree.
 */
#include "errors.h"

/* pd_handle_openapi: GET /openapi.json. */
void pd_handle_openapi(const pd_context *ctx, const pd_request *req, pd_reply *out)
{
    (void)ctx;
    (void)req;
    pd_reply_text(out, 200, "application/json", (const char *)pd_openapi_json,
                  pd_openapi_json_len);
}
