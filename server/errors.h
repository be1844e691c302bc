/*
 * errors.h — how failures become HTTP replies.  One table maps each
 * pendular_status to an HTTP status (the JSON error code is the library's,
 * pendular_error_code); every error body
 * has the one shape {"error": {"code": ..., "message": ..., "field": ...}}
 * ("field" only when a single request field is at fault).
 */
#ifndef PD_ERRORS_H
#define PD_ERRORS_H

#include <jansson.h>

#include "pendulard.h"
#include "text.h"

/* Server-side error codes that are not library statuses. */
#define PD_E_INVALID_JSON "invalid_json"
#define PD_E_UNKNOWN_FIELD "unknown_field"
#define PD_E_MISSING_FIELD "missing_field"
#define PD_E_WRONG_TYPE "wrong_type"
#define PD_E_INVALID_INPUT "invalid_input"
#define PD_E_NOT_FOUND "not_found"
#define PD_E_METHOD "method_not_allowed"
#define PD_E_MEDIA_TYPE "unsupported_media_type"
#define PD_E_TOO_LARGE "payload_too_large"
#define PD_E_INTERNAL "internal_error"

/* pd_status_http: the HTTP status for a library status (200 for OK, 400 for
 * EINVAL, 422 for the solver's "cannot do this case" statuses). */
unsigned pd_status_http(pendular_status s);

/* pd_reply_error: fill *out with an error reply.  field may be NULL; the
 * message is printf-formatted.  On allocation failure the body is a static
 * fallback copy, so *out is always valid. */
void pd_reply_error(pd_reply *out, unsigned http, const char *code, const char *field,
                    const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* pd_reply_lib_error: the reply for a failed library call (its status through
 * the table, its finer code when it has one: pendular_error_code; its field
 * and message).  field_override, if not NULL, replaces
 * err->field (the server knows the caller's field name better). */
void pd_reply_lib_error(pd_reply *out, const pendular_error *err, const char *field_override);

/* pd_reply_json: serialise obj (compact, 17 significant digits, so every
 * double round-trips) into *out with the given status, and decref obj.
 * A NULL obj (a failed build) gives a 500. */
void pd_reply_json(pd_reply *out, unsigned http, json_t *obj);

/* pd_reply_built: a 200 reply of content_type whose body is the text built
 * in *b (the reply takes b->buf); if building it failed (b->failed), a 500
 * internal_error instead and b->buf is freed. */
void pd_reply_built(pd_reply *out, const char *content_type, pendular_sbuf *b);

/* pd_reply_text: a reply with a copy of text as body. */
void pd_reply_text(pd_reply *out, unsigned http, const char *content_type, const char *text,
                   size_t len);

/* pd_set_real / pd_set_int / pd_set_bool / pd_set_str: obj[key] = value.
 * Return 0, or -1 (a non-finite real, no memory) so a builder can OR them. */
int pd_set_real(json_t *obj, const char *key, double v);
int pd_set_int(json_t *obj, const char *key, long long v);
int pd_set_bool(json_t *obj, const char *key, int v);
int pd_set_str(json_t *obj, const char *key, const char *v);

#endif
