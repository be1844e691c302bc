/*
 * input.c — the strict request reader of input.h.  One table lists the
 * fields of each endpoint; anything else is rejected by name, which catches
 * typos ("radius_A", "volumne") before they silently fall back to defaults.
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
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

/* The values given for the fields of one request: bit i of present says
 * fields[i] was given; num holds every number (an integer as a double, as
 * json_number_value gives it), ival an integer field's value, str a string
 * field's value (borrowed from the jansson tree or from pd_input.text). */
enum { NFIELDS = sizeof fields / sizeof fields[0] };
typedef struct {
    unsigned present;
    double num[NFIELDS];
    long long ival[NFIELDS];
    const char *str[NFIELDS];
} fvals;

enum {
    I_RADIUS_A, I_RADIUS_B, I_SEPARATION, I_VOLUME, I_ANGLE, I_ANGLE_A, I_ANGLE_B, I_TENSION,
    I_MODEL, I_RUPTURE, I_TOLERANCE, I_INCREMENTS, I_SEP_MIN, I_SEP_MAX, I_POINTS, I_SPACING
};

#define HAS(fv, i) (((fv)->present >> (i)) & 1u)

/* check_fields: every key of obj is a field of this endpoint, of its type;
 * their values go to *fv.  Returns 0, or -1 with the error reply in *err. */
static int check_fields(json_t *obj, int endpoint, fvals *fv, pd_reply *err)
{
    const char *key;
    json_t *v;
    fv->present = 0;
    json_object_foreach(obj, key, v) {
        size_t i, n = NFIELDS;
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
        fv->present |= 1u << i;
        if (fields[i].type == F_STRING) fv->str[i] = json_string_value(v);
        else fv->num[i] = json_number_value(v);
        if (fields[i].type == F_INTEGER) fv->ival[i] = (long long)json_integer_value(v);
    }
    return 0;
}

/* FAST PATH.  Almost every request is a flat object of known keys with
 * plain numbers and short plain strings; jansson spends ~29k instructions
 * building, hashing and freeing a tree for it (callgrind), more than the
 * whole HTTP exchange of /health.  fast_parse accepts only that subset
 * (ASCII [a-z_] keys, each a field of this endpoint given once, numbers in
 * strict JSON grammar, strings of printable ASCII without escapes, JSON
 * whitespace) and reads the numbers exactly as jansson does (integers with
 * strtoll, reals correctly rounded as by strtod); anything else, valid or
 * not, returns 0 and goes through jansson and the checks above, so every
 * error reply is the one jansson's path gives. */

/* is_ws: JSON whitespace. */
static int is_ws(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

static const double exact_pow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* fast_number: scan a JSON number at *pp (strict grammar), set *is_int (no
 * fraction, no exponent), *d its value and, for an integer, *iv.  Returns 1,
 * or 0 for anything jansson would reject or that we leave to it. */
static int fast_number(const char **pp, const char *end, int *is_int, double *d, long long *iv)
{
    const char *p = *pp, *t0 = p;
    uint64_t m = 0;
    int sig = 0, dexp = 0, neg = 0;
    if (p < end && *p == '-') neg = 1, p++;
    if (p == end) return 0;
    if (*p == '0') {
        p++;
        if (p < end && *p >= '0' && *p <= '9') return 0; /* leading zero */
    } else if (*p >= '1' && *p <= '9') {
        for (; p < end && *p >= '0' && *p <= '9'; p++)
            if (sig < 19) m = m * 10 + (uint64_t)(*p - '0'), sig++;
            else dexp++, sig++;
    } else {
        return 0;
    }
    *is_int = 1;
    if (p < end && *p == '.') {
        *is_int = 0;
        p++;
        if (p == end || *p < '0' || *p > '9') return 0;
        for (; p < end && *p >= '0' && *p <= '9'; p++) {
            if (m == 0 && *p == '0') {
                dexp--; /* leading zeros of the fraction */
                continue;
            }
            if (sig < 19) m = m * 10 + (uint64_t)(*p - '0'), sig++, dexp--;
            else sig++;
        }
    }
    if (p < end && (*p == 'e' || *p == 'E')) {
        *is_int = 0;
        p++;
        int eneg = 0, e = 0;
        if (p < end && (*p == '+' || *p == '-')) eneg = *p == '-', p++;
        if (p == end || *p < '0' || *p > '9') return 0;
        for (; p < end && *p >= '0' && *p <= '9'; p++)
            if (e < 100000) e = e * 10 + (*p - '0');
        dexp += eneg ? -e : e;
    }
    char buf[48];
    size_t len = (size_t)(p - t0);
    if (len >= sizeof buf) return 0;
    memcpy(buf, t0, len);
    buf[len] = '\0';
    *pp = p;
    if (*is_int) {
        errno = 0;
        *iv = strtoll(buf, NULL, 10);
        if (errno == ERANGE) return 0; /* jansson: "too big integer" */
        *d = (double)*iv;
        return 1;
    }
    /* Clinger's fast path: m < 10^15 < 2^53 and 10^|dexp| <= 10^22 are exact
     * doubles, so one IEEE operation gives the correctly rounded value. */
    if (sig <= 15 && dexp >= -22 && dexp <= 22) {
        double v = dexp < 0 ? (double)m / exact_pow10[-dexp] : (double)m * exact_pow10[dexp];
        *d = neg ? -v : v;
        return 1;
    }
    errno = 0;
    *d = strtod(buf, NULL);
    if (errno == ERANGE && (*d == HUGE_VAL || *d == -HUGE_VAL)) return 0; /* overflow */
    return 1;
}

/* fast_parse: see FAST PATH above.  Returns 1 with *fv filled (strings
 * copied into in->text), or 0. */
static int fast_parse(const char *s, size_t n, int endpoint, fvals *fv, pd_input *in)
{
    fv->present = 0;
    if (!s) return 0; /* (before s + n: no offset may be applied to NULL) */
    const char *p = s, *end = s + n;
    int ntext = 0;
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
            size_t kl = (size_t)(p - k), i;
            p++;
            for (i = 0; i < NFIELDS; i++)
                if ((fields[i].endpoints & endpoint) && strlen(fields[i].name) == kl &&
                    memcmp(fields[i].name, k, kl) == 0)
                    break;
            if (i == NFIELDS || HAS(fv, i)) return 0;
            while (p < end && is_ws(*p)) p++;
            if (p == end || *p != ':') return 0;
            p++;
            while (p < end && is_ws(*p)) p++;
            if (p == end) return 0;
            if (fields[i].type == F_STRING) {
                if (*p != '"') return 0;
                const char *v = ++p;
                while (p < end && *p != '"' && *p != '\\' && (unsigned char)*p >= 0x20 &&
                       (unsigned char)*p < 0x7f)
                    p++;
                if (p == end || *p != '"') return 0;
                size_t vl = (size_t)(p - v);
                p++;
                if (ntext >= PD_INPUT_TEXTS || vl >= sizeof in->text[0]) return 0;
                memcpy(in->text[ntext], v, vl);
                in->text[ntext][vl] = '\0';
                fv->str[i] = in->text[ntext++];
            } else {
                int is_int;
                if (!fast_number(&p, end, &is_int, &fv->num[i], &fv->ival[i])) return 0;
                if (fields[i].type == F_INTEGER && !is_int) return 0;
            }
            fv->present |= 1u << i;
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

/* need_number: *out = the value of field i; a missing field is an error. */
static int need_number(const fvals *fv, int i, double *out, pd_reply *err)
{
    if (!HAS(fv, i)) {
        pd_reply_error(err, 400, PD_E_MISSING_FIELD, fields[i].name, "missing field \"%s\"",
                       fields[i].name);
        return -1;
    }
    *out = fv->num[i];
    return 0;
}

/* read_angles: contact_angle, or both contact_angle_a and contact_angle_b. */
static int read_angles(const fvals *fv, pendular_case *c, pd_reply *err)
{
    int both = HAS(fv, I_ANGLE), a = HAS(fv, I_ANGLE_A), b = HAS(fv, I_ANGLE_B);
    if (both && (a || b)) {
        pd_reply_error(err, 400, PD_E_INVALID_INPUT, "contact_angle",
                       "give either contact_angle or contact_angle_a and contact_angle_b, "
                       "not both");
        return -1;
    }
    if (both) {
        c->contact_angle_a = c->contact_angle_b = fv->num[I_ANGLE];
        return 0;
    }
    if (!a && !b) {
        pd_reply_error(err, 400, PD_E_MISSING_FIELD, "contact_angle",
                       "missing field \"contact_angle\" (or contact_angle_a and "
                       "contact_angle_b)");
        return -1;
    }
    if (need_number(fv, I_ANGLE_A, &c->contact_angle_a, err)) return -1;
    return need_number(fv, I_ANGLE_B, &c->contact_angle_b, err);
}

/* read_options: model, rupture, tolerance, increments. */
static int read_options(const fvals *fv, pendular_options *o, pd_reply *err)
{
    *o = pendular_options_default();
    o->model = "toroidal";
    o->rupture = "lian";
    if (HAS(fv, I_MODEL)) {
        o->model = fv->str[I_MODEL];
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
    if (HAS(fv, I_RUPTURE)) o->rupture = fv->str[I_RUPTURE];
    if (HAS(fv, I_TOLERANCE)) {
        o->tolerance = fv->num[I_TOLERANCE];
        if (!(o->tolerance > 0.0 && o->tolerance < 1.0)) {
            pd_reply_error(err, 400, PD_E_INVALID_INPUT, "tolerance",
                           "tolerance must be in (0, 1)");
            return -1;
        }
    }
    if (HAS(fv, I_INCREMENTS)) {
        long long n = fv->ival[I_INCREMENTS];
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
static int read_curve(const fvals *fv, pd_input *in, pd_reply *err)
{
    in->sep_min = 0.0;
    in->sep_max = -1.0;
    in->points = 101;
    in->spacing = PENDULAR_LINEAR;
    if (HAS(fv, I_SEP_MIN)) {
        in->sep_min = fv->num[I_SEP_MIN];
        if (!(in->sep_min >= 0.0)) {
            pd_reply_error(err, 400, PD_E_INVALID_INPUT, "separation_min",
                           "separation_min must be >= 0 m");
            return -1;
        }
    }
    if (HAS(fv, I_SEP_MAX)) {
        in->sep_max = fv->num[I_SEP_MAX];
        if (!(in->sep_max > in->sep_min)) {
            pd_reply_error(err, 400, PD_E_INVALID_INPUT, "separation_max",
                           "separation_max must be greater than separation_min");
            return -1;
        }
    }
    if (HAS(fv, I_POINTS)) {
        long long n = fv->ival[I_POINTS];
        if (n < 2 || n > PD_MAX_POINTS) {
            pd_reply_error(err, 400, PD_E_INVALID_INPUT, "points",
                           "points must be an integer from 2 to %d", PD_MAX_POINTS);
            return -1;
        }
        in->points = (size_t)n;
    }
    if (HAS(fv, I_SPACING)) {
        const char *sp = fv->str[I_SPACING];
        if (strcmp(sp, "linear") == 0) {
            in->spacing = PENDULAR_LINEAR;
        } else if (strcmp(sp, "log") == 0) {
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
    fvals fv;
    int endpoint = kind == PD_CURVE ? FOR_CURVE : FOR_FORCE;
    memset(in, 0, sizeof *in);
    if (!pd_content_type_is_json(req->content_type)) {
        pd_reply_error(err, 415, PD_E_MEDIA_TYPE, NULL,
                       "Content-Type must be application/json (got %s)",
                       req->content_type ? req->content_type : "none");
        return -1;
    }
    if (!fast_parse(req->body, req->body_len, endpoint, &fv, in)) {
        json_t *root = json_loadb(req->body ? req->body : "", req->body_len,
                                  JSON_REJECT_DUPLICATES, &jerr);
        if (!root) {
            pd_reply_error(err, 400, PD_E_INVALID_JSON, NULL,
                           "malformed JSON at line %d column %d: %s", jerr.line, jerr.column,
                           jerr.text);
            return -1;
        }
        in->root = root; /* the strings of fv point into it */
        if (!json_is_object(root)) {
            pd_reply_error(err, 400, PD_E_INVALID_JSON, NULL, "the body must be a JSON object");
            goto err;
        }
        if (check_fields(root, endpoint, &fv, err)) goto err;
    }
    pendular_case *c = &in->c;
    if (need_number(&fv, I_RADIUS_A, &c->radius_a, err)) goto err;
    if (need_number(&fv, I_RADIUS_B, &c->radius_b, err)) goto err;
    if (kind == PD_FORCE && need_number(&fv, I_SEPARATION, &c->separation, err)) goto err;
    if (need_number(&fv, I_VOLUME, &c->volume, err)) goto err;
    if (read_angles(&fv, c, err)) goto err;
    if (need_number(&fv, I_TENSION, &c->surface_tension, err)) goto err;
    if (read_options(&fv, &in->o, err)) goto err;
    if (kind == PD_CURVE && read_curve(&fv, in, err)) goto err;
    return 0;
err:
    json_decref(in->root);
    in->root = NULL;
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
