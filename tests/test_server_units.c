/*
 * test_server_units.c — the daemon's pieces without a socket: the
 * 12-significant-digit canonicalisation and cache keys (rescaled copies
 * share a key, −0.0 is +0.0, distinct parameters never share one), the
 * bit-exact encodings, the status table (nothing a client sends is a 5xx),
 * the route table, the cache module itself (put visible at once, reopen,
 * flush), and that api/openapi.yaml is exactly what the YAML emitter makes
 * of api/openapi.json.
 */
#include "testutil.h"

#include <unistd.h>

#include "cache.h"
#include "canon.h"
#include "errors.h"
#include "routes.h"
#include "yaml.h"

/* test_round12: rounding is to 12 digits, idempotent, sign-clean. */
static void test_round12(void **state)
{
    (void)state;
    assert_true(pd_round12(0.1234567890123456) == 0.123456789012);
    assert_true(pd_round12(2.385e-300) == 2.385e-300);
    double z = pd_round12(-0.0);
    assert_false(signbit(z));
    double x = 0.6669466610667; /* 13 digits */
    assert_true(pd_round12(pd_round12(x)) == pd_round12(x));
    assert_true(pd_round12(1.0) == 1.0);
}

/* test_keys_scale: the normalised case of a rescaled copy differs in the
 * last bits but canonicalises to the same key. */
static void test_keys_scale(void **state)
{
    (void)state;
    pendular_options o = pendular_options_default();
    o.model = "toroidal";
    o.rupture = "lian";
    int hits = 0, total = 0, differed = 0;
    for (int i = 0; i < 200; i++) {
        double k = 1.0 + i * 0.0731, s = 0.37 + i * 0.01;
        pendular_case c1 = {2.381e-3, 1.588e-3 + i * 1e-7, 2.385e-5, 1.32e-11, 23.7, 31.3, 0.0206};
        pendular_case c2 = {c1.radius_a * k, c1.radius_b * k, c1.separation * k,
                            c1.volume * k * k * k, 23.7, 31.3, c1.surface_tension * s};
        pendular_ncase n1, n2;
        int sw1, sw2;
        char k1[PD_KEY_MAX], k2[PD_KEY_MAX];
        assert_int_equal(pendular_normalise(&c1, &n1, &sw1, NULL), 0);
        assert_int_equal(pendular_normalise(&c2, &n2, &sw2, NULL), 0);
        if (memcmp(&n1, &n2, sizeof n1) != 0) differed++;
        pd_canon_ncase(&n1);
        pd_canon_ncase(&n2);
        assert_true(pd_force_key(k1, &n1, &o) > 0);
        assert_true(pd_force_key(k2, &n2, &o) > 0);
        hits += strcmp(k1, k2) == 0;
        total++;
    }
    print_message("rescaled copies: %d/%d normalised cases differed in bits, %d/%d keys equal\n",
                  differed, total, hits, total);
    assert_true(differed > 0);   /* the problem is real */
    assert_int_equal(hits, total); /* and solved (no case near a rounding boundary here) */
}

/* test_keys_distinct: any change of a parameter, model, criterion,
 * tolerance or increments changes the key. */
static void test_keys_distinct(void **state)
{
    (void)state;
    pendular_ncase n = {0.5, 0.01, 1e-3, 20, 30};
    pendular_options o = pendular_options_default();
    o.model = "toroidal";
    o.rupture = "lian";
    char base[PD_KEY_MAX], k[PD_KEY_MAX];
    pd_force_key(base, &n, &o);
    pendular_ncase v[5] = {n, n, n, n, n};
    v[0].radius_ratio = 0.500000000001;
    v[1].separation = 0.0100000000001;
    v[2].volume = 1.00000000001e-3;
    v[3].contact_angle_a = 30;
    v[3].contact_angle_b = 20;
    v[4].separation = 0.0;
    for (int i = 0; i < 5; i++) {
        pd_force_key(k, &v[i], &o);
        assert_string_not_equal(k, base);
    }
    pendular_options o2 = o;
    o2.model = "toroidal-newton";
    pd_force_key(k, &n, &o2);
    assert_string_not_equal(k, base);
    o2 = o;
    o2.rupture = "model";
    pd_force_key(k, &n, &o2);
    assert_string_not_equal(k, base);
    o2 = o;
    o2.tolerance = 1e-10;
    pd_force_key(k, &n, &o2);
    assert_string_not_equal(k, base);
    o2 = o;
    o2.increments = 9;
    pd_force_key(k, &n, &o2);
    assert_string_not_equal(k, base);
    char c1[PD_KEY_MAX], c2[PD_KEY_MAX];
    pd_curve_key(c1, &n, &o, 0, -1, 101, PENDULAR_LINEAR);
    pd_curve_key(c2, &n, &o, 0, -1, 101, PENDULAR_LOG);
    assert_string_not_equal(c1, c2);
    assert_string_not_equal(c1, base);
}

/* test_encoding: nresult and curve blobs decode to the very same bits. */
static void test_encoding(void **state)
{
    (void)state;
    pendular_nresult r, d;
    memset(&r, 0, sizeof r);
    r.force = 1.2345678901234567;
    r.force_tension = -0.0;
    r.pressure = -2.385e-7;
    r.filling_angle_a = 12.75;
    r.rupture_distance = 0.1;
    r.ruptured = 1;
    r.iterations = 37;
    r.residual = 4.9e-324;
    r.state[5] = 3.0;
    unsigned char blob[PD_NRESULT_BLOB];
    pd_encode_nresult(&r, blob);
    assert_int_equal(pd_decode_nresult(blob, sizeof blob, &d), 0);
    assert_memory_equal(&r.force, &d.force, sizeof(double) * 12);
    assert_true(signbit(d.force_tension));
    assert_int_equal(d.ruptured, 1);
    assert_int_equal(d.iterations, 37);
    assert_true(d.state[5] == 3.0);
    assert_int_equal(pd_decode_nresult(blob, sizeof blob - 1, &d), -1);
    pendular_npoint p[3] = {{0, 1.5, 0, PENDULAR_OK}, {0.1, 0, 1, PENDULAR_OK},
                            {0.2, 0, 0, PENDULAR_ENOBRIDGE}}, q[3];
    unsigned char cb[16 + 24 * 3];
    double dr;
    assert_int_equal(pd_curve_blob_size(3), sizeof cb);
    pd_encode_curve(0.15, p, 3, cb);
    assert_int_equal(pd_decode_curve(cb, sizeof cb, 3, q, &dr), 0);
    assert_true(dr == 0.15);
    for (int i = 0; i < 3; i++) {
        assert_true(q[i].separation == p[i].separation && q[i].force == p[i].force);
        assert_int_equal(q[i].ruptured, p[i].ruptured);
        assert_int_equal(q[i].status, p[i].status);
    }
    assert_int_equal(pd_decode_curve(cb, sizeof cb, 2, q, &dr), -1);
}

/* test_status_table: OK is 200, invalid input 400, everything else a
 * client can provoke 422, with the documented codes; never 5xx. */
static void test_status_table(void **state)
{
    (void)state;
    assert_int_equal(pd_status_http(PENDULAR_OK), 200);
    assert_int_equal(pd_status_http(PENDULAR_EINVAL), 400);
    assert_int_equal(pd_status_http(PENDULAR_ENOBRIDGE), 422);
    assert_int_equal(pd_status_http(PENDULAR_EMAXITER), 422);
    assert_int_equal(pd_status_http(PENDULAR_EBADFUNC), 422);
    assert_int_equal(pd_status_http(PENDULAR_ENOTSUP), 422);
    assert_int_equal(pd_status_http((pendular_status)99), 422);
    assert_string_equal(pd_status_code(PENDULAR_EINVAL), "invalid_input");
    assert_string_equal(pd_status_code(PENDULAR_ENOBRIDGE), "no_bridge");
    assert_string_equal(pd_status_code(PENDULAR_EMAXITER), "not_converged");
    assert_string_equal(pd_status_code(PENDULAR_EBADFUNC), "not_converged");
    assert_string_equal(pd_status_code(PENDULAR_ENOTSUP), "not_supported");
}

/* test_routes: lookup, 405 with Allow, 404. */
static void test_routes(void **state)
{
    (void)state;
    const char *allow;
    assert_non_null(pd_route_find("POST", "/force", &allow));
    assert_non_null(pd_route_find("HEAD", "/health", &allow));
    assert_null(pd_route_find("GET", "/force", &allow));
    assert_string_equal(allow, "POST");
    assert_null(pd_route_find("PUT", "/metrics", &allow));
    assert_string_equal(allow, "GET, HEAD");
    assert_null(pd_route_find("GET", "/forces", &allow));
    assert_null(allow);
    assert_int_equal(pd_route_count(), 5);
}

/* test_cache_module: a put is visible at once (before its commit), survives
 * a flush and a reopen; a miss is a miss. */
static void test_cache_module(void **state)
{
    (void)state;
    char path[128];
    snprintf(path, sizeof path, "/tmp/pendulard-unit-%d.sqlite", (int)getpid());
    remove(path);
    pd_cache *c = pd_cache_open(path, 2);
    assert_non_null(c);
    void *b;
    size_t n;
    assert_int_equal(pd_cache_get(c, "k1", &b, &n), 0);
    pd_cache_put(c, "k1", "value-1", 7);
    assert_int_equal(pd_cache_get(c, "k1", &b, &n), 1);
    assert_int_equal(n, 7);
    assert_memory_equal(b, "value-1", 7);
    free(b);
    assert_int_equal(pd_cache_flush(c, 5000), 0);
    pd_cache_stats s;
    pd_cache_get_stats(c, &s);
    assert_int_equal(s.stored, 1);
    assert_int_equal(s.hits, 1);
    assert_int_equal(s.misses, 1);
    pd_cache_close(c);
    c = pd_cache_open(path, 1);
    assert_non_null(c);
    assert_int_equal(pd_cache_get(c, "k1", &b, &n), 1);
    assert_memory_equal(b, "value-1", 7);
    free(b);
    pd_cache_close(c);
    char p2[160];
    remove(path);
    snprintf(p2, sizeof p2, "%s-wal", path);
    remove(p2);
    snprintf(p2, sizeof p2, "%s-shm", path);
    remove(p2);
}

/* read_all: a whole file (malloc'd, NUL-terminated), or NULL. */
static char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    char *buf = malloc(1 << 20);
    size_t n = buf ? fread(buf, 1, (1 << 20) - 1, f) : 0;
    fclose(f);
    if (buf) buf[n] = '\0';
    *len = n;
    return buf;
}

/* test_spec_yaml_in_sync: api/openapi.yaml == emit(api/openapi.json). */
static void test_spec_yaml_in_sync(void **state)
{
    (void)state;
    json_error_t e;
    json_t *spec = json_load_file("api/openapi.json", JSON_REJECT_DUPLICATES, &e);
    if (!spec) fail_msg("api/openapi.json: line %d: %s", e.line, e.text);
    char *mem = NULL;
    size_t mlen = 0;
    FILE *f = open_memstream(&mem, &mlen);
    assert_int_equal(pd_yaml_emit(spec, f), 0);
    fclose(f);
    size_t ylen = 0;
    char *yaml = read_all("api/openapi.yaml", &ylen);
    assert_non_null(yaml);
    if (ylen != mlen || memcmp(yaml, mem, mlen) != 0)
        fail_msg("api/openapi.yaml is stale: run  build/pendulard --openapi-yaml > "
                 "api/openapi.yaml");
    assert_string_equal(json_string_value(json_object_get(json_object_get(spec, "info"),
                                                          "version")),
                        PENDULAR_VERSION);
    free(yaml);
    free(mem);
    json_decref(spec);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round12),      cmocka_unit_test(test_keys_scale),
        cmocka_unit_test(test_keys_distinct), cmocka_unit_test(test_encoding),
        cmocka_unit_test(test_status_table), cmocka_unit_test(test_routes),
        cmocka_unit_test(test_cache_module), cmocka_unit_test(test_spec_yaml_in_sync),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
