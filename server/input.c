/*
 * input.c — the strict request reader of input.h.  One table lists the
 * fields of each endpoint; anything else is rejected by name, which catches
 * typos ("radius_A", "volumne") before they silently fall back to defaults.
 */
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "canon.h"
#include "errors.h"
#include "input.h"

enum { F_NUMBER, F_STRING, F_INTEGER };
#define FOR_FORCE 1
#define FOR_CURVE 2

static const struct {
    const char *name;
    int type;
    int endpoints; /* FOR_FORCE | FOR_CURVE */
} fields[] = {
    {"radius_a", F_NUMBER, FOR_FORCE | FOR_CURVE},
    {"radius_b", F_NUMBER, FOR_FORCE | FOR_CURVE},
    {"separation", F_NUMBER, FOR_FORCE},
    {"volume", F_NUMBER, FOR_FORCE | FOR_CURVE},
    {"contact_angle", F_NUMBER, FOR_FORCE | FOR_CURVE},
    {"contact_angle_a", F_NUMBER, FOR_FORCE | FOR_CURVE},
    {"contact_angle_b", F_NUMBER, FOR_FORCE | FOR_CURVE},
    {"surface_tension", F_NUMBER, FOR_FORCE | FOR_CURVE},
    {"model", F_STRING, FOR_FORCE | FOR_CURVE},
    {"rupture", F_STRING, FOR_FORCE | FOR_CURVE},
    {"tolerance", F_NUMBER, FOR_FORCE | FOR_CURVE},
    {"increments", F_INTEGER, FOR_FORCE | FOR_CURVE},
    {"separation_min", F_NUMBER, FOR_CURVE},
    {"separation_max", F_NUMBER, FOR_CURVE},
    {"points", F_INTEGER, FOR_CURVE},
    {"spacing", F_STRING, FOR_CURVE},
};

static const char *type_name[] = {"a number", "a string", "an integer"};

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

/* check_fields: every key of obj is a field of this endpoint, of its type.
 * Returns 0, or -1 with the error reply in *err. */
static int check_fields(json_t *obj, int endpoint, pd_reply *err)
{
    const char *key;
    json_t *v;
    json_object_foreach(obj, key, v) {
        size_t i, n = sizeof fields / sizeof fields[0];
        for (i = 0; i < n; i++)
            if ((fields[i].endpoints & endpoint) && strcmp(fields[i].name, key) == 0) break;
        if (i == n) {
            pd_reply_error(err, 400, PD_E_UNKNOWN_FIELD, key, "unknown field \"%s\"", key);
            return -1;
        }
        int ok = fields[i].type == F_NUMBER   ? json_is_number(v)
                 : fields[i].type == F_STRING ? json_is_string(v)
                                              : json_is_integer(v);
        if (!ok) {
            pd_reply_error(err, 400, PD_E_WRONG_TYPE, key, "field \"%s\" must be %s", key,
                           type_name[fields[i].type]);
            return -1;
        }
    }
    return 0;
}

/* need_number: *out = obj[name]; a missing field is an error. */
static int need_number(json_t *obj, const char *name, double *out, pd_reply *err)
{
    json_t *v = json_object_get(obj, name);
    if (!v) {
        pd_reply_error(err, 400, PD_E_MISSING_FIELD, name, "missing field \"%s\"", name);
        return -1;
    }
    *out = json_number_value(v);
    return 0;
}

/* read_angles: contact_angle, or both contact_angle_a and contact_angle_b. */
static int read_angles(json_t *obj, pendular_case *c, pd_reply *err)
{
    json_t *both = json_object_get(obj, "contact_angle");
    json_t *a = json_object_get(obj, "contact_angle_a");
    json_t *b = json_object_get(obj, "contact_angle_b");
    if (both && (a || b)) {
        pd_reply_error(err, 400, PD_E_INVALID_INPUT, "contact_angle",
                       "give either contact_angle or contact_angle_a and contact_angle_b, "
                       "not both");
        return -1;
    }
    if (both) {
        c->contact_angle_a = c->contact_angle_b = json_number_value(both);
        return 0;
    }
    if (!a && !b) {
        pd_reply_error(err, 400, PD_E_MISSING_FIELD, "contact_angle",
                       "missing field \"contact_angle\" (or contact_angle_a and "
                       "contact_angle_b)");
        return -1;
    }
    if (need_number(obj, "contact_angle_a", &c->contact_angle_a, err)) return -1;
    return need_number(obj, "contact_angle_b", &c->contact_angle_b, err);
}

/* read_options: model, rupture, tolerance, increments. */
static int read_options(json_t *obj, pendular_options *o, pd_reply *err)
{
    json_t *v;
    *o = pendular_options_default();
    o->model = "toroidal";
    o->rupture = "lian";
    if ((v = json_object_get(obj, "model"))) {
        o->model = json_string_value(v);
        if (!pendular_model_known(o->model)) {
            char list[256] = "";
            size_t len = 0;
            for (size_t i = 0; i < pendular_model_count() && len < sizeof list; i++) {
                int k = snprintf(list + len, sizeof list - len, "%s\"%s\"", i ? ", " : "",
                                 pendular_model_name(i));
                if (k < 0) break;
                len += (size_t)k;
            }
            pd_reply_error(err, 400, PD_E_INVALID_INPUT, "model",
                           "unknown model; this build has %s", list);
            return -1;
        }
    }
    if ((v = json_object_get(obj, "rupture"))) o->rupture = json_string_value(v);
    if ((v = json_object_get(obj, "tolerance"))) {
        o->tolerance = json_number_value(v);
        if (!(o->tolerance > 0.0 && o->tolerance < 1.0)) {
            pd_reply_error(err, 400, PD_E_INVALID_INPUT, "tolerance",
                           "tolerance must be in (0, 1)");
            return -1;
        }
    }
    if ((v = json_object_get(obj, "increments"))) {
        json_int_t n = json_integer_value(v);
        if (n < 1 || n > PD_MAX_INCREMENTS) {
            pd_reply_error(err, 400, PD_E_INVALID_INPUT, "increments",
                           "increments must be an integer from 1 to %d", PD_MAX_INCREMENTS);
            return -1;
        }
        o->increments = (int)n;
    }
    return 0;
}

/* read_curve: separation_min/max, points, spacing (curve only). */
static int read_curve(json_t *obj, pd_input *in, pd_reply *err)
{
    json_t *v;
    in->sep_min = 0.0;
    in->sep_max = -1.0;
    in->points = 101;
    in->spacing = PENDULAR_LINEAR;
    if ((v = json_object_get(obj, "separation_min"))) {
        in->sep_min = json_number_value(v);
        if (!(in->sep_min >= 0.0)) {
            pd_reply_error(err, 400, PD_E_INVALID_INPUT, "separation_min",
                           "separation_min must be >= 0 m");
            return -1;
        }
    }
    if ((v = json_object_get(obj, "separation_max"))) {
        in->sep_max = json_number_value(v);
        if (!(in->sep_max > in->sep_min)) {
            pd_reply_error(err, 400, PD_E_INVALID_INPUT, "separation_max",
                           "separation_max must be greater than separation_min");
            return -1;
        }
    }
    if ((v = json_object_get(obj, "points"))) {
        json_int_t n = json_integer_value(v);
        if (n < 2 || n > PD_MAX_POINTS) {
            pd_reply_error(err, 400, PD_E_INVALID_INPUT, "points",
                           "points must be an integer from 2 to %d", PD_MAX_POINTS);
            return -1;
        }
        in->points = (size_t)n;
    }
    if ((v = json_object_get(obj, "spacing"))) {
        const char *s = json_string_value(v);
        if (strcmp(s, "linear") == 0) {
            in->spacing = PENDULAR_LINEAR;
        } else if (strcmp(s, "log") == 0) {
            in->spacing = PENDULAR_LOG;
        } else {
            pd_reply_error(err, 400, PD_E_INVALID_INPUT, "spacing",
                           "spacing must be \"linear\" or \"log\"");
            return -1;
        }
    }
    return 0;
}

/* pd_parse_input: see input.h. */
int pd_parse_input(const pd_request *req, pd_endpoint_kind kind, pd_input *in, pd_reply *err)
{
    json_error_t jerr;
    memset(in, 0, sizeof *in);
    if (!pd_content_type_is_json(req->content_type)) {
        pd_reply_error(err, 415, PD_E_MEDIA_TYPE, NULL,
                       "Content-Type must be application/json (got %s)",
                       req->content_type ? req->content_type : "none");
        return -1;
    }
    json_t *root = json_loadb(req->body ? req->body : "", req->body_len,
                              JSON_REJECT_DUPLICATES, &jerr);
    if (!root) {
        pd_reply_error(err, 400, PD_E_INVALID_JSON, NULL, "malformed JSON at line %d column %d: %s",
                       jerr.line, jerr.column, jerr.text);
        return -1;
    }
    if (!json_is_object(root)) {
        pd_reply_error(err, 400, PD_E_INVALID_JSON, NULL, "the body must be a JSON object");
        goto err;
    }
    if (check_fields(root, kind == PD_CURVE ? FOR_CURVE : FOR_FORCE, err)) goto err;
    pendular_case *c = &in->c;
    if (need_number(root, "radius_a", &c->radius_a, err)) goto err;
    if (need_number(root, "radius_b", &c->radius_b, err)) goto err;
    if (kind == PD_FORCE && need_number(root, "separation", &c->separation, err)) goto err;
    if (need_number(root, "volume", &c->volume, err)) goto err;
    if (read_angles(root, c, err)) goto err;
    if (need_number(root, "surface_tension", &c->surface_tension, err)) goto err;
    if (read_options(root, &in->o, err)) goto err;
    if (kind == PD_CURVE && read_curve(root, in, err)) goto err;
    in->root = root;
    return 0;
err:
    json_decref(root);
    return -1;
}

/* pd_input_free: see input.h. */
void pd_input_free(pd_input *in)
{
    json_decref(in->root);
    in->root = NULL;
}

/* pd_input_normalise: see input.h.  The re-check after rounding catches the
 * only case rounding can push out of the domain (an angle within 5e-13 of
 * 90 degrees); its error names the caller's field. */
int pd_input_normalise(const pd_input *in, pendular_ncase *nc, int *swapped, pd_reply *err)
{
    pendular_error e;
    memset(&e, 0, sizeof e);
    if (pendular_validate(&in->c, &in->o, &e) != PENDULAR_OK ||
        pendular_normalise(&in->c, nc, swapped, &e) != PENDULAR_OK) {
        pd_reply_lib_error(err, &e, NULL);
        return -1;
    }
    pd_canon_ncase(nc);
    if (pendular_validate_normalised(nc, &in->o, &e) != PENDULAR_OK) {
        const char *f = e.field;
        if (f && strcmp(f, "contact_angle_a") == 0)
            f = *swapped ? "contact_angle_b" : "contact_angle_a";
        else if (f && strcmp(f, "contact_angle_b") == 0)
            f = *swapped ? "contact_angle_a" : "contact_angle_b";
        pd_reply_lib_error(err, &e, f);
        return -1;
    }
    return 0;
}
