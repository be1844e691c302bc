/*
 * input.c — the JSON reader of input.h: a fast path and jansson, both
 * feeding the library's reader (pendular_input_*), which knows the fields.
 */
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include <jansson.h>

#include "budget.h"
#include "errors.h"
#include "input.h"
#include "text.h"

/* pd_content_type_is_json: see input.h. */
int pd_content_type_is_json(const char *ct)
{
    static const char want[] = "application/json";
    if (!ct) return 0;
    while (*ct == ' ' || *ct == '\t') ct++;
    if (strncasecmp(ct, want, sizeof want - 1) != 0) return 0;
    ct += sizeof want - 1;
    while (*ct == ' ' || *ct == '\t') ct++;
    return *ct == '\0' || *ct == ';';
}

/* pd_wants_csv: see input.h. */
int pd_wants_csv(const char *accept)
{
    for (const char *p = accept; p && *p; p++)
        if (strncasecmp(p, "text/csv", 8) == 0) return 1;
    return 0;
}

/* FAST PATH.  Almost every request is a flat object of known keys with
 * plain numbers and short plain strings; jansson spends ~29k instructions
 * building, hashing and freeing a tree for it (callgrind), more than the
 * whole HTTP exchange of /health.  fast_read accepts only that subset
 * (ASCII [a-z_] keys, each a field of this endpoint given once, numbers in
 * strict JSON grammar, strings of printable ASCII without escapes, JSON
 * whitespace) whose every value the library's reader takes without error,
 * reading the numbers exactly as jansson does (pendular_text_scan_number);
 * anything else, valid or not, returns 0 and goes through jansson, so every
 * error reply is the one jansson's path gives. */

/* is_ws: JSON whitespace. */
static int is_ws(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

/* fast_read: see FAST PATH above.  Returns 1 with *in filled, or 0. */
static int fast_read(const char *s, size_t n, pendular_input *in)
{
    if (!s) return 0; /* (before s + n: no offset may be applied to NULL) */
    const char *p = s, *end = s + n;
    while (p < end && is_ws(*p)) p++;
    if (p == end || *p != '{') return 0;
    p++;
    while (p < end && is_ws(*p)) p++;
    if (p < end && *p == '}') {
        p++;
    } else {
        for (;;) {
            if (p == end || *p != '"') return 0;
            const char *k = ++p;
            while (p < end && ((*p >= 'a' && *p <= 'z') || *p == '_')) p++;
            if (p == end || *p != '"') return 0;
            int i = pendular_input_field(in, k, (size_t)(p - k), NULL);
            if (i < 0) return 0;
            p++;
            while (p < end && is_ws(*p)) p++;
            if (p == end || *p != ':') return 0;
            p++;
            while (p < end && is_ws(*p)) p++;
            if (p == end) return 0;
            if (*p == '"') {
                const char *v = ++p;
                while (p < end && *p != '"' && *p != '\\' && (unsigned char)*p >= 0x20 &&
                       (unsigned char)*p < 0x7f)
                    p++;
                if (p == end || *p != '"') return 0;
                if (pendular_input_set_string(in, i, v, (size_t)(p - v), NULL)) return 0;
                p++;
            } else {
                double d;
                long long iv;
                int is_int;
                if (!pendular_text_scan_number(&p, end, &d, &is_int, &iv)) return 0;
                if (pendular_input_set_number(in, i, d, is_int, iv, NULL)) return 0;
            }
            while (p < end && is_ws(*p)) p++;
            if (p == end) return 0;
            if (*p == ',') {
                p++;
                while (p < end && is_ws(*p)) p++;
                continue;
            }
            if (*p != '}') return 0;
            p++;
            break;
        }
    }
    while (p < end && is_ws(*p)) p++;
    return p == end;
}

/* invalid_json: fill err with an invalid_json error. */
static pendular_status invalid_json(pendular_error *err, const char *msg, int line, int col)
{
    err->status = PENDULAR_EINVAL;
    err->field = NULL;
    err->code = "invalid_json";
    if (line > 0)
        snprintf(err->message, sizeof err->message, "malformed JSON at line %d column %d: %.120s",
                 line, col, msg);
    else
        snprintf(err->message, sizeof err->message, "%s", msg);
    return PENDULAR_EINVAL;
}

/* read_tree: every member of the object obj into *in. */
static pendular_status read_tree(json_t *obj, pendular_input *in, pendular_error *err,
                                 char *field_buf)
{
    const char *key;
    json_t *v;
    json_object_foreach(obj, key, v) {
        int i = pendular_input_field(in, key, strlen(key), err);
        if (i < 0) {
            if (err->field == NULL) { /* unknown: name the key */
                snprintf(field_buf, 64, "%s", key);
                err->field = field_buf;
            }
            return PENDULAR_EINVAL;
        }
        pendular_status st;
        if (json_is_number(v))
            st = pendular_input_set_number(in, i, json_number_value(v), json_is_integer(v),
                                           json_is_integer(v) ? (long long)json_integer_value(v) : 0,
                                           err);
        else if (json_is_string(v))
            st = pendular_input_set_string(in, i, json_string_value(v), json_string_length(v), err);
        else
            st = pendular_input_wrong_type(in, i, err);
        if (st) return st;
    }
    return PENDULAR_OK;
}

/* start: *in := *preset, or an empty input for endpoint. */
static void start(pendular_input *in, unsigned endpoint, const pendular_input *preset)
{
    if (preset) *in = *preset;
    else pendular_input_init(in, endpoint);
}

/* pd_read_json_slow: see input.h. */
pendular_status pd_read_json_slow(const char *s, size_t n, unsigned endpoint,
                                  const pendular_input *preset, pendular_input *in,
                                  pendular_error *err, char *field_buf)
{
    json_error_t jerr;
    start(in, endpoint, preset);
    json_t *root = json_loadb(s ? s : "", n, JSON_REJECT_DUPLICATES, &jerr);
    if (!root) return invalid_json(err, jerr.text, jerr.line, jerr.column);
    pendular_status st = json_is_object(root)
                             ? read_tree(root, in, err, field_buf)
                             : invalid_json(err, "the input must be a JSON object", 0, 0);
    json_decref(root);
    return st ? st : pendular_input_finish(in, err);
}

/* pd_read_json: see input.h. */
pendular_status pd_read_json(const char *s, size_t n, unsigned endpoint,
                             const pendular_input *preset, pendular_input *in,
                             pendular_error *err, char *field_buf, int *fast)
{
    start(in, endpoint, preset);
    if (fast) *fast = 0;
    if (fast_read(s, n, in)) {
        pendular_status st = pendular_input_finish(in, err);
        if (st == PENDULAR_OK) {
            if (fast) *fast = 1;
            return st;
        }
    }
    return pd_read_json_slow(s, n, endpoint, preset, in, err, field_buf);
}

/* pd_parse_input: see input.h. */
int pd_parse_input(const pd_request *req, pd_endpoint_kind kind, pendular_input *in,
                   pd_reply *err)
{
    pendular_error e;
    char field[64];
    if (!pd_content_type_is_json(req->content_type)) {
        pendular_input_init(in, kind == PD_CURVE ? PENDULAR_FOR_CURVE : PENDULAR_FOR_FORCE);
        pd_reply_error(err, 415, PD_E_MEDIA_TYPE, NULL,
                       "Content-Type must be application/json (got %s)",
                       req->content_type ? req->content_type : "none");
        return -1;
    }
    if (pd_read_json(req->body, req->body_len,
                     kind == PD_CURVE ? PENDULAR_FOR_CURVE : PENDULAR_FOR_FORCE, NULL, in, &e,
                     field, NULL) == PENDULAR_OK)
        return pd_budget_apply(&in->o, err); /* the daemon's cap of the budget */
    pd_reply_lib_error(err, &e, NULL);
    return -1;
}

/* same_double: a and b have the same bits (so -0 differs from +0). */
static int same_double(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* pd_input_same: see input.h. */
int pd_input_same(const pendular_input *a, const pendular_input *b)
{
    const pendular_dynamics *da = &a->d, *db = &b->d;
    const pendular_options *oa = &a->o, *ob = &b->o;
    return memcmp(&a->c, &b->c, sizeof a->c) == 0 &&
           memcmp(&a->range, &b->range, sizeof a->range) == 0 && a->present == b->present &&
           oa->model == ob->model && oa->rupture == ob->rupture &&
           same_double(oa->tolerance, ob->tolerance) && oa->increments == ob->increments &&
           oa->max_iterations == ob->max_iterations && same_double(oa->budget, ob->budget) &&
           same_double(oa->max_error, ob->max_error) &&
           same_double(da->contact_angle_receding_a, db->contact_angle_receding_a) &&
           same_double(da->contact_angle_receding_b, db->contact_angle_receding_b) &&
           da->motion == db->motion && same_double(da->viscosity, db->viscosity) &&
           same_double(da->relative_velocity, db->relative_velocity) &&
           same_double(da->min_gap, db->min_gap) && da->bridge == db->bridge;
}
