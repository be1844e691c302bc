/*
 * test_fields.c — the one contract of a case (lib/fields.c and its users),
 * every check walking the field table rather than a list kept by hand:
 *  - the table itself: names unique, members inside their structs, each
 *    default accepted, each bound accepted exactly when inclusive, messages
 *    naming the field and quoting value and bound; V/R^3 = 1e-15 computed
 *    from a physical case is accepted (issue 13);
 *  - api/openapi.json's request schemas list exactly the table's fields with
 *    its types, bounds, defaults, enums and required fields;
 *  - the cache key: changing any field marked as changing results changes
 *    the key, changing any other leaves it; rescaled and relabelled copies
 *    share it; the versioned result blobs round-trip bit for bit;
 *  - the CLI and HTTP agree: the same bad value gives the same error bytes
 *    from `pendular force` flags, a `pendular batch` JSONL line, a CSV row
 *    and POST /force; the same good case gives the same JSON bytes from
 *    `pendular force` and POST /force (without "cached") and the same CSV,
 *    and the same curve JSON and CSV from `pendular curve` and POST /curve.
 */
#include "testutil.h"

#include <jansson.h>

#include "input.h"
#include "metrics.h"
#include "pendulard.h"
#include "text.h"

#define CLI "\"${PENDULAR_BUILD:-build}\"/pendular"

/* base_of: the struct of in that holds f. */
static void *base_of(pendular_input *in, const pendular_field *f)
{
    return f->home == PENDULAR_IN_CASE      ? (void *)&in->c
           : f->home == PENDULAR_IN_OPTIONS ? (void *)&in->o
           : f->home == PENDULAR_IN_DYNAMICS ? (void *)&in->d
                                            : (void *)&in->range;
}

/* size_of_home: the size of f's home struct. */
static size_t size_of_home(const pendular_field *f)
{
    return f->home == PENDULAR_IN_CASE      ? sizeof(pendular_case)
           : f->home == PENDULAR_IN_OPTIONS ? sizeof(pendular_options)
           : f->home == PENDULAR_IN_DYNAMICS ? sizeof(pendular_dynamics)
                                            : sizeof(pendular_range);
}

/* check_at: pendular_field_check of the NUMBER/INTEGER field f holding v. */
static pendular_status check_at(const pendular_field *f, double v, pendular_error *e)
{
    pendular_input in;
    pendular_input_init(&in, PENDULAR_FOR_FORCE);
    char *p = (char *)base_of(&in, f) + f->offset;
    if (f->kind == PENDULAR_NUMBER) memcpy(p, &v, sizeof v);
    else {
        int k = (int)v;
        memcpy(p, &k, sizeof k);
    }
    return pendular_field_check(f, base_of(&in, f), e);
}

/* test_table: the table is well formed and its checks do what its bounds
 * say, exactly at the bounds. */
static void test_table(void **state)
{
    (void)state;
    size_t n = pendular_field_count();
    assert_true(n >= 17);
    for (size_t i = 0; i < n; i++) {
        const pendular_field *f = pendular_field_at(i);
        pendular_error e;
        assert_non_null(f->doc);
        assert_true(strlen(f->doc) > 10);
        assert_ptr_equal(pendular_field_find(f->name, strlen(f->name)), f);
        assert_true(f->offset < size_of_home(f));
        if (f->alias[0]) {
            assert_non_null(pendular_field_find(f->alias[0], strlen(f->alias[0])));
            assert_non_null(pendular_field_find(f->alias[1], strlen(f->alias[1])));
        }
        if (f->kind == PENDULAR_ENUM) {
            assert_non_null(f->choice);
            assert_non_null(f->choice(0));
            continue;
        }
        /* the default is accepted unless the field is required */
        if (!(f->flags & PENDULAR_F_REQUIRED) && !f->alias[0])
            assert_int_equal(check_at(f, f->def, &e), PENDULAR_OK);
        /* each finite bound: accepted iff inclusive; beyond it refused with
           a message naming the field and quoting the bounds */
        const double b[2] = {f->min, f->max};
        for (int k = 0; k < 2; k++) {
            if (!isfinite(b[k])) continue;
            int open = (f->flags & (k ? PENDULAR_F_MAX_OPEN : PENDULAR_F_MIN_OPEN)) != 0;
            int is_sentinel = (f->flags & PENDULAR_F_SENTINEL) && b[k] == f->def;
            if (!is_sentinel)
                assert_int_equal(check_at(f, b[k], &e), open ? PENDULAR_EINVAL : PENDULAR_OK);
            double beyond = f->kind == PENDULAR_INTEGER ? b[k] + (k ? 1 : -1)
                                                        : b[k] + (k ? 1 : -1) * fmax(1.0, fabs(b[k]));
            if ((f->flags & PENDULAR_F_SENTINEL) && beyond == f->def) beyond -= 1.0;
            memset(&e, 0, sizeof e);
            assert_int_equal(check_at(f, beyond, &e), PENDULAR_EINVAL);
            assert_string_equal(e.field, f->name);
            char bounds[128];
            pendular_field_bounds(f, bounds, sizeof bounds);
            if (!strstr(e.message, f->name) || !strstr(e.message, bounds))
                fail_msg("%s: message \"%s\" does not quote the bounds %s", f->name, e.message,
                         bounds);
        }
        pendular_error en;
        assert_int_equal(check_at(f, NAN, &en), PENDULAR_EINVAL);
    }
}

/* test_volume_bound: a volume of exactly V* = 1e-15 (or 1) in units of a
 * radius whose cube rounds is accepted and solved at the bound (issue 13);
 * clearly outside is refused naming the volume. */
static void test_volume_bound(void **state)
{
    (void)state;
    int rounded_out = 0;
    for (int i = 0; i <= 200; i++) {
        /* two radii known to round V/R^3 below 1e-15, then a sweep */
        double R = i == 0 ? 0.002407536057549969 : i == 1 ? 0.0023855787612557444
                                                          : 1e-3 * (1.0 + 0.0137 * i);
        pendular_case c = {R, 0.5 * R, 0.0, 1e-15 * (R * R * R), 20, 20, 0.07};
        if (c.volume / (R * R * R) < 1e-15) rounded_out++;
        pendular_result r;
        if (pendular_force(&c, NULL, &r) != PENDULAR_OK)
            fail_msg("R = %.17g: %s", R, r.error.message);
        assert_true(r.normalised.volume >= PENDULAR_MIN_VOLUME);
        c.volume = 1.0 * (R * R * R);
        pendular_validate(&c, NULL, &r.error);
        assert_int_equal(pendular_validate(&c, NULL, &r.error), PENDULAR_OK);
    }
    assert_true(rounded_out > 0); /* the bug's condition occurs in this sample */
    pendular_case c = {1, 0.5, 0, 0.999e-15, 20, 20, 0.07};
    pendular_error e;
    assert_int_equal(pendular_validate(&c, NULL, &e), PENDULAR_EINVAL);
    assert_string_equal(e.field, "volume");
    assert_non_null(strstr(e.message, "1e-15"));
}

/* spec_request: the properties of a request schema of api/openapi.json. */
static void check_schema(json_t *schema, unsigned ep)
{
    json_t *props = json_object_get(schema, "properties"), *req = json_object_get(schema, "required");
    assert_non_null(props);
    size_t nread = 0;
    for (size_t i = 0; i < pendular_field_count(); i++) {
        const pendular_field *f = pendular_field_at(i);
        json_t *p = json_object_get(props, f->name);
        if (!(f->endpoints & ep)) {
            if (p) fail_msg("the spec lists %s, which the table does not read here", f->name);
            continue;
        }
        nread++;
        if (!p) fail_msg("api/openapi.json lacks %s", f->name);
        const char *type = json_string_value(json_object_get(p, "type"));
        static const char *const types[] = {"number", "integer", "string"};
        if (!type || strcmp(type, types[f->kind]) != 0)
            fail_msg("%s: spec type %s, table %s", f->name, type ? type : "none", types[f->kind]);
        if (f->kind == PENDULAR_ENUM) {
            json_t *en = json_object_get(p, "enum");
            if (en) { /* model's names depend on the build: no enum there */
                size_t k = 0;
                for (; f->choice(k); k++)
                    assert_string_equal(json_string_value(json_array_get(en, k)), f->choice(k));
                assert_int_equal(json_array_size(en), k);
            }
            assert_string_equal(json_string_value(json_object_get(p, "default")), f->choice(0));
            continue;
        }
        const char *lo = f->flags & PENDULAR_F_MIN_OPEN ? "exclusiveMinimum" : "minimum";
        const char *hi = f->flags & PENDULAR_F_MAX_OPEN ? "exclusiveMaximum" : "maximum";
        const char *others[] = {f->flags & PENDULAR_F_MIN_OPEN ? "minimum" : "exclusiveMinimum",
                                f->flags & PENDULAR_F_MAX_OPEN ? "maximum" : "exclusiveMaximum"};
        for (int k = 0; k < 2; k++) assert_null(json_object_get(p, others[k]));
        if (isfinite(f->min)) {
            json_t *m = json_object_get(p, lo);
            if (!json_is_number(m) || json_number_value(m) != f->min)
                fail_msg("%s: spec %s is not %g", f->name, lo, f->min);
        } else {
            assert_null(json_object_get(p, lo));
        }
        if (isfinite(f->max)) {
            json_t *m = json_object_get(p, hi);
            if (!json_is_number(m) || json_number_value(m) != f->max)
                fail_msg("%s: spec %s is not %g", f->name, hi, f->max);
        } else {
            assert_null(json_object_get(p, hi));
        }
        json_t *d = json_object_get(p, "default");
        if ((f->flags & (PENDULAR_F_REQUIRED | PENDULAR_F_SENTINEL)) || f->alias[0]) {
            if (d) fail_msg("%s: the spec gives a default, the table none", f->name);
        } else if (!json_is_number(d) || json_number_value(d) != f->def) {
            fail_msg("%s: spec default is not %g", f->name, f->def);
        }
    }
    assert_int_equal(json_object_size(props), nread);
    /* required: the required fields that no alias covers (the angles are
       the schema's oneOf) */
    size_t nreq = 0;
    for (size_t i = 0; i < pendular_field_count(); i++) {
        const pendular_field *f = pendular_field_at(i);
        if (!(f->endpoints & ep) || !(f->flags & PENDULAR_F_REQUIRED)) continue;
        if (strncmp(f->name, "contact_angle_", 14) == 0) continue;
        int found = 0;
        for (size_t k = 0; k < json_array_size(req); k++)
            found |= strcmp(json_string_value(json_array_get(req, k)), f->name) == 0;
        if (!found) fail_msg("the spec does not require %s", f->name);
        nreq++;
    }
    assert_int_equal(json_array_size(req), nreq);
}

/* test_openapi_matches_table: see the top of the file. */
static void test_openapi_matches_table(void **state)
{
    (void)state;
    json_error_t e;
    json_t *spec = json_load_file("api/openapi.json", 0, &e);
    if (!spec) fail_msg("api/openapi.json: %s", e.text);
    json_t *s = json_object_get(json_object_get(spec, "components"), "schemas");
    check_schema(json_object_get(s, "ForceRequest"), PENDULAR_FOR_FORCE);
    check_schema(json_object_get(s, "CurveRequest"), PENDULAR_FOR_CURVE);
    json_decref(spec);
}

/* good_input: a good request of each endpoint, read from JSON. */
static void good_input(pendular_input *in, unsigned ep)
{
    const char *body = ep == PENDULAR_FOR_FORCE
                           ? "{\"radius_a\":2.381e-3,\"radius_b\":1.588e-3,\"separation\":2.385e-5,"
                             "\"volume\":1.32e-11,\"contact_angle_a\":23.7,\"contact_angle_b\":31.3,"
                             "\"surface_tension\":0.0206}"
                           : "{\"radius_a\":2.381e-3,\"radius_b\":1.588e-3,\"volume\":1.32e-11,"
                             "\"contact_angle_a\":23.7,\"contact_angle_b\":31.3,"
                             "\"surface_tension\":0.0206,\"separation_min\":1e-6}";
    pendular_error e;
    char field[64];
    assert_int_equal(pd_read_json(body, strlen(body), ep, NULL, in, &e, field, NULL), PENDULAR_OK);
}

/* key_of: the canonical key of in into buf; the status. */
static pendular_status key_of(const pendular_input *in, char *buf)
{
    pendular_ncase nc;
    double d0, d1;
    int sw;
    pendular_error e;
    pendular_status st = pendular_canonical(in, &nc, &d0, &d1, &sw, &e);
    if (st) return st;
    assert_true(pendular_key(buf, PENDULAR_KEY_MAX, in, &nc, d0, d1) > 0);
    return PENDULAR_OK;
}

/* other_value: set field f of in to a valid value other than its current
 * one; 0, or -1 if f cannot be set alone (an alias). */
static int other_value(pendular_input *in, const pendular_field *f)
{
    char *p = (char *)base_of(in, f) + f->offset;
    if (f->alias[0]) return -1;
    if (f->kind == PENDULAR_ENUM) {
        if (f->flags & PENDULAR_F_INDEX) {
            int k = 1;
            memcpy(p, &k, sizeof k);
        } else {
            const char *s = f->choice(1);
            memcpy(p, &s, sizeof s);
        }
        return 0;
    }
    double v;
    if (f->kind == PENDULAR_INTEGER) {
        int k;
        memcpy(&k, p, sizeof k);
        k = (f->flags & PENDULAR_F_SENTINEL) && k == (int)f->def ? (int)(f->min + f->max) / 2 : k + 1;
        memcpy(p, &k, sizeof k);
        return 0;
    }
    memcpy(&v, p, sizeof v);
    if ((f->flags & PENDULAR_F_SENTINEL) && v == f->def) v = f->max / 2;
    else if (v == 0.0) v = 1e-6;
    else v *= 1.01;
    memcpy(p, &v, sizeof v);
    return 0;
}

/* key_with: the key of the good /force input plus the JSON members extra. */
static void key_with(const char *extra, char *key)
{
    char body[512];
    snprintf(body, sizeof body,
             "{\"radius_a\":2.381e-3,\"radius_b\":1.588e-3,\"separation\":2.385e-5,"
             "\"volume\":1.32e-11,\"contact_angle_a\":23.7,\"contact_angle_b\":31.3,"
             "\"surface_tension\":0.0206%s}",
             extra);
    pendular_input in;
    pendular_error e;
    char field[64];
    if (pd_read_json(body, strlen(body), PENDULAR_FOR_FORCE, NULL, &in, &e, field, NULL))
        fail_msg("%s: %s", body, e.message);
    assert_int_equal(key_of(&in, key), PENDULAR_OK);
}

/* test_key_hysteresis: the angles the motion selects are keyed: retract with
 * a receding angle is the key of the plain case at that angle; approach,
 * or retract without one, the plain case's; the viscous inputs never change
 * the key (a change of velocity is a cache hit for the capillary part). */
static void test_key_hysteresis(void **state)
{
    (void)state;
    char plain[PENDULAR_KEY_MAX], k[PENDULAR_KEY_MAX], k2[PENDULAR_KEY_MAX];
    key_with("", plain);
    key_with(",\"motion\":\"approach\",\"contact_angle_receding\":10", k);
    assert_string_equal(k, plain);
    key_with(",\"motion\":\"retract\"", k);
    assert_string_equal(k, plain);
    key_with(",\"motion\":\"retract\",\"contact_angle_receding_a\":10", k);
    assert_string_not_equal(k, plain);
    char body[512];
    snprintf(body, sizeof body,
             "{\"radius_a\":2.381e-3,\"radius_b\":1.588e-3,\"separation\":2.385e-5,"
             "\"volume\":1.32e-11,\"contact_angle_a\":10,\"contact_angle_b\":31.3,"
             "\"surface_tension\":0.0206}");
    pendular_input in;
    pendular_error e;
    char field[64];
    assert_int_equal(pd_read_json(body, strlen(body), PENDULAR_FOR_FORCE, NULL, &in, &e, field, NULL),
                     PENDULAR_OK);
    assert_int_equal(key_of(&in, k2), PENDULAR_OK);
    assert_string_equal(k, k2);
    key_with(",\"viscosity\":0.01,\"relative_velocity\":1e-3", k);
    assert_string_equal(k, plain);
    key_with(",\"viscosity\":0.02,\"relative_velocity\":-5e-3,\"min_gap\":1e-8", k2);
    assert_string_equal(k2, plain);
}

/* test_key_walks_table: for each endpoint and each field it reads (and the
 * library-only ones), a changed value changes the key iff the table says
 * the field changes results; every KEY field is in the key by name. */
static void test_key_walks_table(void **state)
{
    (void)state;
    for (unsigned ep = PENDULAR_FOR_FORCE; ep <= PENDULAR_FOR_CURVE; ep++) {
        pendular_input in;
        char base[PENDULAR_KEY_MAX], k[PENDULAR_KEY_MAX];
        good_input(&in, ep);
        assert_int_equal(key_of(&in, base), PENDULAR_OK);
        int changed = 0, same = 0;
        for (size_t i = 0; i < pendular_field_count(); i++) {
            const pendular_field *f = pendular_field_at(i);
            if (f->endpoints && !(f->endpoints & ep)) continue;
            /* the hysteresis inputs change the normalised angles only
               together (motion retract with a receding angle):
               test_key_hysteresis */
            if (f->home == PENDULAR_IN_DYNAMICS && (f->flags & PENDULAR_F_NORMALISED)) continue;
            pendular_input alt = in;
            if (other_value(&alt, f)) continue;
            pendular_error e;
            if (pendular_input_finish(&alt, &e)) fail_msg("%s: %s", f->name, e.message);
            assert_int_equal(key_of(&alt, k), PENDULAR_OK);
            int keyed = (f->flags & (PENDULAR_F_KEY | PENDULAR_F_NORMALISED)) != 0;
            if (keyed != (strcmp(k, base) != 0))
                fail_msg("%s (%s): the key %s but the table says it %s results", f->name,
                         ep == PENDULAR_FOR_FORCE ? "force" : "curve",
                         keyed ? "did not change" : "changed", keyed ? "changes" : "does not change");
            if (f->flags & PENDULAR_F_KEY) {
                char tag[80];
                snprintf(tag, sizeof tag, "|%s=", f->name);
                assert_non_null(strstr(base, tag));
            }
            keyed ? changed++ : same++;
        }
        assert_true(changed >= 8 && same >= 1);
        /* a rescaled copy with a and b exchanged: the same key */
        pendular_input alt = in;
        double s = 3.7;
        alt.c.radius_a = in.c.radius_b * s;
        alt.c.radius_b = in.c.radius_a * s;
        alt.c.separation = in.c.separation * s;
        alt.c.volume = in.c.volume * s * s * s;
        alt.c.contact_angle_a = in.c.contact_angle_b;
        alt.c.contact_angle_b = in.c.contact_angle_a;
        alt.c.surface_tension = 0.072;
        alt.range.separation_min = in.range.separation_min * s;
        assert_int_equal(key_of(&alt, k), PENDULAR_OK);
        assert_string_equal(k, base);
    }
}

/* test_blobs: the versioned serialisers give back the very same bits and
 * refuse a wrong length or version. */
static void test_blobs(void **state)
{
    (void)state;
    pendular_nresult r, d;
    memset(&r, 0, sizeof r);
    r.force = 1.2345678901234567;
    r.force_tension = -0.0;
    r.pressure = -2.385e-7;
    r.rupture_distance = 0.1;
    r.ruptured = 1;
    r.iterations = 37;
    r.residual = 4.9e-324;
    r.state[5] = 3.0;
    unsigned char blob[PENDULAR_NRESULT_BLOB];
    pendular_nresult_encode(&r, blob);
    assert_int_equal(pendular_nresult_decode(blob, sizeof blob, &d), 0);
    assert_memory_equal(&r, &d, sizeof r);
    assert_int_equal(pendular_nresult_decode(blob, sizeof blob - 1, &d), -1);
    blob[0] ^= 1; /* another version */
    assert_int_equal(pendular_nresult_decode(blob, sizeof blob, &d), -1);
    pendular_npoint p[3] = {{0, 1.5, 0, PENDULAR_OK}, {0.1, 0, 1, PENDULAR_OK},
                            {0.2, 0, 0, PENDULAR_ENOBRIDGE}}, q[3];
    unsigned char cb[24 + 24 * 3];
    double dr;
    assert_int_equal(pendular_curve_blob_size(3), sizeof cb);
    pendular_curve_encode(0.15, p, 3, cb);
    assert_int_equal(pendular_curve_decode(cb, sizeof cb, 3, q, &dr), 0);
    assert_true(dr == 0.15);
    assert_memory_equal(p, q, sizeof p);
    assert_int_equal(pendular_curve_decode(cb, sizeof cb, 2, q, &dr), -1);
}

/* handler: the reply body of an in-process POST (no cache) of body to
 * /force or /curve (accept: the Accept header); *status the HTTP status. */
static char *handler(int curve, const char *body, const char *accept, unsigned *status)
{
    static pd_metrics metrics;
    pd_context ctx;
    memset(&ctx, 0, sizeof ctx);
    ctx.metrics = &metrics;
    pd_request req = {"POST", curve ? "/curve" : "/force", "application/json", accept, body,
                      strlen(body)};
    pd_reply out;
    memset(&out, 0, sizeof out);
    (curve ? pd_handle_curve : pd_handle_force)(&ctx, &req, &out);
    *status = out.status;
    return out.body;
}

/* flags_of: the CLI flags of a flat JSON object (values as given). */
static void flags_of(const char *body, char *out, size_t n)
{
    json_t *j = json_loads(body, 0, NULL);
    const char *key;
    json_t *v;
    size_t len = 0;
    out[0] = '\0';
    json_object_foreach(j, key, v) {
        char flag[64], *val = json_is_string(v) ? strdup(json_string_value(v))
                                                : json_dumps(v, JSON_ENCODE_ANY | JSON_REAL_PRECISION(17));
        snprintf(flag, sizeof flag, "%s", key);
        for (char *p = flag; *p; p++)
            if (*p == '_') *p = '-';
        len += (size_t)snprintf(out + len, n - len, " --%s '%s'", flag, val);
        free(val);
    }
    json_decref(j);
}

/* without_cached: body with its trailing ,"cached":false removed. */
static void without_cached(char *body)
{
    char *c = strstr(body, ",\"cached\":false}");
    assert_non_null(c);
    memmove(c, c + strlen(",\"cached\":false"), strlen(c + strlen(",\"cached\":false")) + 1);
}

/* test_same_errors: each bad request gives the same error bytes from HTTP,
 * the CLI's flags and a batch JSONL line; and the same code, field and
 * message in a batch CSV row. */
static void test_same_errors(void **state)
{
    (void)state;
    static const char *const bad[] = {
        "{\"radius_a\":35e-6,\"radius_b\":19e-6,\"separation\":1e-7,\"volume\":-1,\"contact_angle\":10,\"surface_tension\":0.0275}",
        "{\"radius_a\":35e-6,\"radius_b\":19e-6,\"separation\":1e-7,\"volume\":1.2e-18,\"contact_angle\":195,\"surface_tension\":0.0275}",
        "{\"radius_a\":35e-6,\"radius_b\":19e-6,\"separation\":1e-7,\"volume\":1.2e-18,\"contact_angle\":10,\"surface_tension\":0.0275,\"tolerance\":0.1}",
        "{\"radius_a\":35e-6,\"radius_b\":19e-6,\"separation\":1e-7,\"volume\":1.2e-18,\"contact_angle\":10,\"surface_tension\":0.0275,\"tolerance\":1.5}",
        "{\"radius_a\":35e-6,\"radius_b\":19e-6,\"separation\":1e-7,\"volume\":1.2e-18,\"contact_angle\":10,\"surface_tension\":0.0275,\"increments\":5000}",
        "{\"radius_a\":35e-6,\"radius_b\":19e-6,\"separation\":1e-7,\"volume\":1.2e-18,\"contact_angle\":10,\"surface_tension\":0.0275,\"model\":\"toroidl\"}",
        "{\"radius_a\":35e-6,\"radius_b\":19e-6,\"separation\":1e-7,\"volume\":1.2e-18,\"contact_angle\":20,\"contact_angle_a\":10,\"surface_tension\":0.0275}",
        "{\"radius_a\":35e-6,\"radius_b\":19e-6,\"separation\":1e-7,\"volume\":1.2e-18,\"contact_angle\":10,\"surface_tension\":0.0275,\"colour\":7}",
        "{\"radius_a\":35e-6,\"separation\":1e-7,\"volume\":1.2e-18,\"contact_angle\":10,\"surface_tension\":0.0275}",
        "{\"radius_a\":35e-6,\"radius_b\":19e-6,\"separation\":1e-7,\"volume\":1e-40,\"contact_angle\":10,\"surface_tension\":0.0275}",
        "{\"radius_a\":35e-6,\"radius_b\":19e-9,\"separation\":1e-7,\"volume\":1.2e-18,\"contact_angle\":10,\"surface_tension\":0.0275}",
        "{\"radius_a\":35e-6,\"radius_b\":19e-6,\"separation\":1e-7,\"volume\":\"big\",\"contact_angle\":10,\"surface_tension\":0.0275}",
        "{\"radius_a\":35e-6,\"radius_b\":19e-6,\"separation\":1e-7,\"volume\":1.2e-18,\"contact_angle\":10,\"surface_tension\":0.0275,\"contact_angle_receding\":5,\"motion\":\"cycle\"}",
    };
    static char out[1 << 14], cmd[4096];
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        unsigned st;
        char *http = handler(0, bad[i], NULL, &st);
        assert_int_equal(st, 400);
        char flags[2048];
        flags_of(bad[i], flags, sizeof flags);
        snprintf(cmd, sizeof cmd, CLI " force%s", flags);
        assert_int_equal(run_shell(cmd, out, sizeof out), 1);
        out[strcspn(out, "\n")] = '\0';
        if (strcmp(out, http) != 0) fail_msg("flags%s:\n  CLI  %s\n  HTTP %s", flags, out, http);
        snprintf(cmd, sizeof cmd, "printf '%%s\\n' '%s' | " CLI " batch", bad[i]);
        assert_int_equal(run_shell(cmd, out, sizeof out), 1);
        out[strcspn(out, "\n")] = '\0';
        assert_string_equal(out, http);
        /* CSV: the header of the body's names, one row of its values */
        json_t *j = json_loads(bad[i], 0, NULL), *hj = json_loads(http, 0, NULL);
        json_t *e = json_object_get(hj, "error");
        char hdr[512] = "", row[512] = "";
        const char *key;
        json_t *v;
        json_object_foreach(j, key, v) {
            char *val = json_is_string(v) ? strdup(json_string_value(v))
                                          : json_dumps(v, JSON_ENCODE_ANY | JSON_REAL_PRECISION(17));
            snprintf(hdr + strlen(hdr), sizeof hdr - strlen(hdr), "%s%s", hdr[0] ? "," : "", key);
            snprintf(row + strlen(row), sizeof row - strlen(row), "%s%s", row[0] ? "," : "", val);
            free(val);
        }
        snprintf(cmd, sizeof cmd, "printf '%s\\n%s\\n' | " CLI " batch --format csv", hdr, row);
        assert_int_equal(run_shell(cmd, out, sizeof out), 1);
        char want[1024];
        pendular_sbuf w = {want, 0, sizeof want, 0, 1};
        pendular_sb_str(&w, ",,,,,,,error,");
        pendular_sb_str(&w, json_string_value(json_object_get(e, "code")));
        pendular_sb_str(&w, ",");
        pendular_sb_csv(&w, json_string_value(json_object_get(e, "field")) ? json_string_value(json_object_get(e, "field")) : "");
        pendular_sb_str(&w, ",");
        pendular_sb_csv(&w, json_string_value(json_object_get(e, "message")));
        if (!strstr(out, want)) fail_msg("CSV:\n%s\nwant the row %s", out, want);
        json_decref(hj);
        json_decref(j);
        free(http);
    }
}

/* test_same_bytes: a good case (values the key's rounding leaves as they
 * are), in both label orders: `pendular force` prints POST /force's body
 * without "cached"; `pendular curve` (JSON and CSV) prints POST /curve's. */
static void test_same_bytes(void **state)
{
    (void)state;
    static const char *const good[] = {
        "{\"radius_a\":1,\"radius_b\":0.5,\"separation\":0.01,\"volume\":0.001,\"contact_angle_a\":10,\"contact_angle_b\":20,\"surface_tension\":0.07}",
        "{\"radius_a\":0.5,\"radius_b\":1,\"separation\":0.01,\"volume\":0.001,\"contact_angle_a\":10,\"contact_angle_b\":20,\"surface_tension\":0.07,\"model\":\"toroidal-newton\"}",
        "{\"radius_a\":1,\"radius_b\":1,\"separation\":2,\"volume\":0.001,\"contact_angle\":0,\"surface_tension\":0.07}",
    };
    static char out[1 << 16], cmd[4096];
    for (size_t i = 0; i < sizeof good / sizeof good[0]; i++) {
        unsigned st;
        char *http = handler(0, good[i], NULL, &st), flags[2048];
        assert_int_equal(st, 200);
        without_cached(http);
        flags_of(good[i], flags, sizeof flags);
        snprintf(cmd, sizeof cmd, CLI " force%s", flags);
        assert_int_equal(run_shell(cmd, out, sizeof out), 0);
        out[strcspn(out, "\n")] = '\0';
        if (strcmp(out, http) != 0) fail_msg("\n  CLI  %s\n  HTTP %s", out, http);
        free(http);
        http = handler(0, good[i], "text/csv", &st); /* and the CSV */
        assert_int_equal(st, 200);
        snprintf(cmd, sizeof cmd, CLI " force%s --format csv", flags);
        assert_int_equal(run_shell(cmd, out, sizeof out), 0);
        assert_string_equal(out, http);
        free(http);
    }
    const char *curve = "{\"radius_a\":0.5,\"radius_b\":1,\"volume\":0.001,\"contact_angle\":15,"
                        "\"surface_tension\":0.07,\"points\":7,\"spacing\":\"log\"}";
    unsigned st;
    char flags[2048];
    flags_of(curve, flags, sizeof flags);
    char *http = handler(1, curve, NULL, &st);
    assert_int_equal(st, 200);
    without_cached(http);
    snprintf(cmd, sizeof cmd, CLI " curve%s", flags);
    assert_int_equal(run_shell(cmd, out, sizeof out), 0);
    out[strcspn(out, "\n")] = '\0';
    assert_string_equal(out, http);
    free(http);
    http = handler(1, curve, "text/csv", &st);
    snprintf(cmd, sizeof cmd, CLI " curve%s --format csv", flags);
    assert_int_equal(run_shell(cmd, out, sizeof out), 0);
    assert_string_equal(out, http);
    free(http);
    /* a hysteresis cycle, model auto (a model per point), and the cycle's
       error without a receding angle */
    static const char *const curves[] = {
        "{\"radius_a\":0.5,\"radius_b\":1,\"volume\":0.001,\"contact_angle\":30,"
        "\"contact_angle_receding_a\":10,\"surface_tension\":0.07,\"points\":5,\"motion\":\"cycle\"}",
        "{\"radius_a\":0.5,\"radius_b\":1,\"volume\":0.001,\"contact_angle\":30,"
        "\"surface_tension\":0.07,\"points\":5,\"separation_max\":0.08,\"model\":\"auto\",\"max_error\":0.05}",
        "{\"radius_a\":0.5,\"radius_b\":1,\"volume\":0.001,\"contact_angle\":30,"
        "\"surface_tension\":0.07,\"points\":5,\"motion\":\"cycle\",\"bridge\":\"exists\"}",
    };
    for (size_t i = 0; i < sizeof curves / sizeof curves[0]; i++) {
        int bad = i == 2;
        flags_of(curves[i], flags, sizeof flags);
        http = handler(1, curves[i], NULL, &st);
        assert_int_equal(st, bad ? 400 : 200);
        if (!bad) without_cached(http);
        snprintf(cmd, sizeof cmd, CLI " curve%s", flags);
        assert_int_equal(run_shell(cmd, out, sizeof out), bad);
        out[strcspn(out, "\n")] = '\0';
        if (strcmp(out, http) != 0) fail_msg("\n  CLI  %s\n  HTTP %s", out, http);
        free(http);
        if (bad) continue;
        http = handler(1, curves[i], "text/csv", &st);
        snprintf(cmd, sizeof cmd, CLI " curve%s --format csv", flags);
        assert_int_equal(run_shell(cmd, out, sizeof out), 0);
        assert_string_equal(out, http);
        free(http);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table),
        cmocka_unit_test(test_volume_bound),
        cmocka_unit_test(test_openapi_matches_table),
        cmocka_unit_test(test_key_hysteresis),
        cmocka_unit_test(test_key_walks_table),
        cmocka_unit_test(test_blobs),
        cmocka_unit_test(test_same_errors),
        cmocka_unit_test(test_same_bytes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
