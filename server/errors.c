/*
 * errors.c — the status table and the error/JSON reply builders of
 * errors.h.  A client can never cause a 5xx: every library status a request
 * can provoke maps to 400 or 422 here; 500 is reserved for an internal fault
 * (out of memory, a NaN that slipped through).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "budget.h"
#include "errors.h"
#include "text.h"

/* The HTTP status of each library status; the error codes are the
 * library's own (pendular_status_code), so the CLI prints the same. */
static const struct {
    pendular_status status;
    unsigned http;
} status_table[] = {
    {PENDULAR_OK, 200},        {PENDULAR_EINVAL, 400},    {PENDULAR_ENOBRIDGE, 422},
    {PENDULAR_EMAXITER, 422},  {PENDULAR_EBADFUNC, 422},  {PENDULAR_ENOTSUP, 422},
    {PENDULAR_EBUDGET, 422},
};

/* pd_status_http: see errors.h.  Unknown statuses (a newer library) are 422:
 * still "the solver could not do this case", never a 5xx. */
unsigned pd_status_http(pendular_status s)
{
    for (size_t i = 0; i < sizeof status_table / sizeof status_table[0]; i++)
        if (status_table[i].status == s) return status_table[i].http;
    return 422;
}

static const char fallback_500[] =
    "{\"error\":{\"code\":\"internal_error\",\"message\":\"out of memory\"}}";

/* set_fallback: a static 500 reply (copied, since replies own their body). */
static void set_fallback(pd_reply *out)
{
    out->status = 500;
    out->content_type = "application/json";
    out->body = malloc(sizeof fallback_500);
    if (out->body) {
        memcpy(out->body, fallback_500, sizeof fallback_500);
        out->body_len = sizeof fallback_500 - 1;
    } else {
        out->body_len = 0;
    }
}

/* pd_reply_json: see errors.h. */
void pd_reply_json(pd_reply *out, unsigned http, json_t *obj)
{
    char *s = obj ? json_dumps(obj, JSON_COMPACT | JSON_REAL_PRECISION(17)) : NULL;
    json_decref(obj);
    if (!s) {
        set_fallback(out);
        return;
    }
    out->status = http;
    out->content_type = "application/json";
    out->body = s; /* jansson allocates with malloc by default */
    out->body_len = strlen(s);
}

/* pd_reply_error: see errors.h.  The body is the library's error writer's
 * (text.h), as the CLI prints it. */
void pd_reply_error(pd_reply *out, unsigned http, const char *code, const char *field,
                    const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    pendular_sbuf b = {NULL, 0, 0, 0, 0};
    pendular_write_error_json(&b, code, field, msg);
    if (b.failed) {
        free(b.buf);
        set_fallback(out);
        return;
    }
    out->status = http;
    out->content_type = "application/json";
    out->body = b.buf;
    out->body_len = b.len;
}

/* pd_reply_lib_error: see errors.h. */
void pd_reply_lib_error(pd_reply *out, const pendular_error *err, const char *field_override)
{
    if (err->status == PENDULAR_EBUDGET && pd_budget_was_cut()) { /* not the request's fault */
        pd_budget_reply_shutdown(out);
        return;
    }
    const char *field = field_override ? field_override : err->field;
    const char *msg = err->message[0] ? err->message : pendular_strerror(err->status);
    pd_reply_error(out, pd_status_http(err->status), pendular_error_code(err), field, "%s", msg);
}

/* pd_reply_built: see errors.h. */
void pd_reply_built(pd_reply *out, const char *content_type, pendular_sbuf *b)
{
    if (b->failed) {
        free(b->buf);
        b->buf = NULL;
        pd_reply_error(out, 500, PD_E_INTERNAL, NULL, "could not write the reply");
        return;
    }
    out->status = 200;
    out->content_type = content_type;
    out->body = b->buf;
    out->body_len = b->len;
}

/* pd_reply_text: see errors.h. */
void pd_reply_text(pd_reply *out, unsigned http, const char *content_type, const char *text,
                   size_t len)
{
    out->body = malloc(len + 1);
    if (!out->body) {
        set_fallback(out);
        return;
    }
    memcpy(out->body, text, len);
    out->body[len] = '\0';
    out->body_len = len;
    out->status = http;
    out->content_type = content_type;
}

/* pd_set_real: see errors.h (json_real refuses NaN and Inf). */
int pd_set_real(json_t *obj, const char *key, double v)
{
    return json_object_set_new(obj, key, json_real(v));
}

/* pd_set_int: see errors.h. */
int pd_set_int(json_t *obj, const char *key, long long v)
{
    return json_object_set_new(obj, key, json_integer((json_int_t)v));
}

/* pd_set_bool: see errors.h. */
int pd_set_bool(json_t *obj, const char *key, int v)
{
    return json_object_set_new(obj, key, json_boolean(v));
}

/* pd_set_str: see errors.h. */
int pd_set_str(json_t *obj, const char *key, const char *v)
{
    return json_object_set_new(obj, key, v ? json_string(v) : json_null());
}
