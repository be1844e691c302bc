/*
 * test_scene_http.c — POST /scene on a running pendulard: a bridge's force
 * equals POST /force for the same pair, bit for bit (one solve path); the
 * net forces sum to zero; a repeated scene is served from the cache (all of
 * a 10^3-sphere scene's ~2700 bridges, bit for bit); CSV
 * with Accept: text/csv; under model auto each bridge names /force's choice
 * of model and its error_bound (JSON and CSV); bad scenes name the element at fault (400); the
 * particle limit (400) and the body limit of its own (413); the viscous
 * fields only with the viscous effect.
 */
#include "testutil.h"

#include "srvutil.h"

static srv_t srv;
static char cache_file[128];

/* setup: a daemon with a cache, a 1 MiB scene body limit and 50 particles. */
static int setup(void **state)
{
    (void)state;
    snprintf(cache_file, sizeof cache_file, "/tmp/pendular-scene-http-%d.sqlite", (int)getpid());
    remove_sqlite(cache_file);
    const char *args[] = {"--cache", cache_file, "--quiet", "--scene-max-mib", "1",
                          "--scene-max-particles", "50", NULL};
    curl_global_init(CURL_GLOBAL_DEFAULT);
    return srv_start(&srv, args) ? -1 : 0;
}

static int teardown(void **state)
{
    (void)state;
    int rc = srv_stop(&srv, SIGTERM);
    remove_sqlite(cache_file);
    curl_global_cleanup();
    return rc;
}

/* A 3x3x2 block of spheres, some gaps bridged, one pair overlapping. */
static const char scene_body[] =
    "{\"surface_tension\":0.072,\"contact_angle\":15,\"volume_per_bridge\":2e-12,"
    "\"particles\":["
    "{\"id\":1,\"position\":[0,0,0],\"radius\":1e-3},"
    "{\"id\":2,\"position\":[2.03e-3,0,0],\"radius\":1e-3,\"contact_angle\":30},"
    "{\"id\":3,\"position\":[4.05e-3,0,0],\"radius\":1e-3},"
    "{\"id\":4,\"position\":[0,2.01e-3,0],\"radius\":1e-3},"
    "{\"id\":5,\"position\":[2.03e-3,2.04e-3,0],\"radius\":0.8e-3},"
    "{\"id\":6,\"position\":[4.05e-3,1.99e-3,0],\"radius\":1e-3},"
    "{\"id\":7,\"position\":[0,0,1.995e-3],\"radius\":1e-3}]}";

/* number_in: arr[i] as a number. */
static double number_in(json_t *arr, size_t i)
{
    json_t *v = json_array_get(arr, i);
    if (!json_is_number(v)) fail_msg("element %zu is not a number", i);
    return json_number_value(v);
}

/* particle: the particle object of id in the scene body. */
static json_t *particle(json_t *body, long long id)
{
    json_t *ps = json_object_get(body, "particles");
    for (size_t i = 0; i < json_array_size(ps); i++)
        if (json_integer_value(json_object_get(json_array_get(ps, i), "id")) == id)
            return json_array_get(ps, i);
    fail_msg("no particle %lld", id);
    return NULL;
}

/* pair_request: the /force request of bridge b of the scene in (its gap,
 * radii, angles; "model": model unless NULL) into body; the centre line in
 * d[] and its length in *dist; *contact its contact flag. */
static void pair_request(json_t *in, json_t *b, const char *model, char *body, size_t n,
                         double d[3], double *dist, int *contact)
{
    json_t *pa = particle(in, json_integer_value(json_object_get(b, "a")));
    json_t *pb = particle(in, json_integer_value(json_object_get(b, "b")));
    json_t *xa = json_object_get(pa, "position"), *xb = json_object_get(pb, "position");
    *dist = 0;
    for (size_t q = 0; q < 3; q++) {
        d[q] = number_in(xb, q) - number_in(xa, q);
        *dist += d[q] * d[q];
    }
    *dist = sqrt(*dist);
    double ra = jnum(pa, "radius"), rb = jnum(pb, "radius");
    double gap = *dist - ra - rb;
    assert_rel(jnum(b, "separation"), gap, 1e-12);
    *contact = json_is_true(json_object_get(b, "contact"));
    double ta = json_object_get(pa, "contact_angle") ? jnum(pa, "contact_angle") : 15;
    double tb = json_object_get(pb, "contact_angle") ? jnum(pb, "contact_angle") : 15;
    snprintf(body, n,
             "{\"radius_a\":%.17g,\"radius_b\":%.17g,\"separation\":%.17g,\"volume\":2e-12,"
             "\"contact_angle_a\":%.17g,\"contact_angle_b\":%.17g,\"surface_tension\":0.072%s%s%s}",
             ra, rb, gap > 0 ? gap : 0.0, ta, tb, model ? ",\"model\":\"" : "", model ? model : "",
             model ? "\"" : "");
}

/* Each bridge's force is /force's for the pair, along the centre line;
 * the net forces sum to zero; a repeat is all cache hits. */
static void test_scene_matches_force(void **state)
{
    (void)state;
    long st;
    json_t *in = json_loads(scene_body, 0, NULL);
    json_t *r = srv_post_json(&srv, "/scene", scene_body, &st);
    assert_int_equal(st, 200);
    json_t *br = json_object_get(r, "bridges");
    assert_true(json_array_size(br) >= 5);
    int contacts = 0;
    for (size_t k = 0; k < json_array_size(br); k++) {
        json_t *b = json_array_get(br, k);
        char body[512];
        double d[3], dist;
        int contact;
        pair_request(in, b, NULL, body, sizeof body, d, &dist, &contact);
        contacts += contact;
        json_t *f = srv_post_json(&srv, "/force", body, &st);
        assert_int_equal(st, 200);
        json_t *fv = json_object_get(b, "force");
        for (size_t q = 0; q < 3; q++)
            assert_true(bits_equal(number_in(fv, q), jnum(f, "force") * (d[q] / dist)));
        json_decref(f);
        assert_null(json_object_get(b, "force_viscous"));
        assert_null(json_object_get(b, "model")); /* a model by name: not per bridge */
    }
    assert_int_equal(contacts, 2); /* particles 1 and 7, 3 and 6 overlap */
    double sum[3] = {0, 0, 0}, mag = 0;
    json_t *ps = json_object_get(r, "particles");
    assert_int_equal(json_array_size(ps), 7);
    for (size_t i = 0; i < json_array_size(ps); i++)
        for (size_t q = 0; q < 3; q++) {
            double v = number_in(json_object_get(json_array_get(ps, i), "force"), q);
            sum[q] += v;
            mag += fabs(v);
        }
    for (size_t q = 0; q < 3; q++) assert_true(fabs(sum[q]) <= 1e-12 * mag);
    json_t *counts = json_object_get(r, "counts");
    size_t n = json_array_size(br);
    assert_int_equal(json_integer_value(json_object_get(counts, "bridges_solved")), (long long)n);
    json_t *fx = json_object_get(r, "effects");
    assert_string_equal(json_string_value(json_array_get(fx, 1)), "wetting");
    /* the same scene again: every bridge (and every pair examined within
       reach) comes from the cache */
    json_t *again = srv_post_json(&srv, "/scene", scene_body, &st);
    assert_int_equal(st, 200);
    assert_true(json_integer_value(json_object_get(json_object_get(again, "counts"), "cache_hits")) >=
                (long long)n);
    json_decref(again);
    json_decref(r);
    json_decref(in);
}

/* Under model auto each bridge names the model /force chooses for its pair
 * and that model's error_bound, and has its force; CSV has both columns. */
static void test_scene_auto(void **state)
{
    (void)state;
    long st;
    char doc[sizeof scene_body + 32];
    snprintf(doc, sizeof doc, "{\"model\":\"auto\",%s", scene_body + 1);
    json_t *in = json_loads(doc, 0, NULL);
    json_t *r = srv_post_json(&srv, "/scene", doc, &st);
    assert_int_equal(st, 200);
    json_t *br = json_object_get(r, "bridges");
    assert_true(json_array_size(br) >= 5);
    for (size_t k = 0; k < json_array_size(br); k++) {
        json_t *b = json_array_get(br, k);
        char body[512];
        double d[3], dist;
        int contact;
        pair_request(in, b, "auto", body, sizeof body, d, &dist, &contact);
        json_t *f = srv_post_json(&srv, "/force", body, &st);
        assert_int_equal(st, 200);
        assert_string_equal(json_string_value(json_object_get(b, "model")),
                            json_string_value(json_object_get(f, "model")));
        assert_true(bits_equal(jnum(b, "error_bound"), jnum(f, "error_bound")));
        json_t *fv = json_object_get(b, "force");
        for (size_t q = 0; q < 3; q++)
            assert_true(bits_equal(number_in(fv, q), jnum(f, "force") * (d[q] / dist)));
        json_decref(f);
    }
    assert_string_equal(json_string_value(json_object_get(r, "model")), "auto");
    json_decref(r);
    json_decref(in);
    http_resp h;
    assert_int_equal(srv_request(&srv, "POST", "/scene", doc, NULL, "text/csv", &h), 0);
    assert_int_equal(h.status, 200);
    const char *head = "a,b,separation,contact,force_x,force_y,force_z,model,error_bound,ruptured\n";
    assert_true(strncmp(h.body, head, strlen(head)) == 0);
    free(h.body);
}

/* Accept: text/csv gives the bridges as CSV. */
static void test_scene_csv(void **state)
{
    (void)state;
    http_resp r;
    assert_int_equal(srv_request(&srv, "POST", "/scene", scene_body, NULL, "text/csv", &r), 0);
    assert_int_equal(r.status, 200);
    assert_true(strncmp(r.body, "a,b,separation,contact,force_x,force_y,force_z,ruptured\n", 56) == 0);
    assert_non_null(strstr(r.body, "\n1,2,"));
    free(r.body);
}

/* expect_400: POST body to /scene gives status with code and field. */
static void expect_error(const char *body, long status, const char *code, const char *field)
{
    long st;
    json_t *r = srv_post_json(&srv, "/scene", body, &st);
    if (st != status) fail_msg("status %ld, want %ld: %s", st, status, body);
    assert_string_equal(err_code(r), code);
    assert_string_equal(err_field(r), field);
    json_decref(r);
}

/* Bad scenes are 4xx naming the element; the limits hold. */
static void test_bad_scenes(void **state)
{
    (void)state;
    char body[8192];
    int n = snprintf(body, sizeof body, "{\"surface_tension\":0.07,\"volume_per_bridge\":1e-12,"
                                        "\"particles\":[");
    for (int i = 0; i < 20; i++)
        n += snprintf(body + n, sizeof body - (size_t)n, "%s{\"id\":%d,\"position\":[%d,0,0],\"radius\":%s}",
                      i ? "," : "", i, 3 * i, i == 17 ? "-1" : "1e-3");
    snprintf(body + n, sizeof body - (size_t)n, "]}");
    expect_error(body, 400, "invalid_input", "particles[17].radius");
    expect_error("{\"surface_tension\":0.07,\"volume_per_bridge\":1e-12,\"particles\":["
                 "{\"id\":1,\"position\":[0,0,0],\"radius\":1e-3},"
                 "{\"id\":1,\"position\":[1,0,0],\"radius\":1e-3}]}",
                 400, "invalid_input", "particles[1].id");
    expect_error("{\"surface_tension\":0.07,\"volume_per_bridge\":1e-12,\"particles\":["
                 "{\"id\":1,\"position\":[0,\"x\",0],\"radius\":1e-3}]}",
                 400, "wrong_type", "particles[0].position");
    expect_error("{\"surface_tension\":0.07,\"volume_per_bridge\":1e-12,\"particles\":["
                 "{\"id\":1,\"position\":[0,0,0],\"radius\":1e-3,\"spin\":1}]}",
                 400, "unknown_field", "particles[0].spin");
    expect_error("{\"surface_tension\":0.07,\"particles\":["
                 "{\"id\":1,\"position\":[0,0,0],\"radius\":1e-3}],"
                 "\"bridges\":[{\"a\":1,\"b\":9,\"volume\":1e-12}]}",
                 400, "invalid_input", "bridges[0].b");
    /* more than the 50 particles this daemon takes */
    n = snprintf(body, sizeof body, "{\"surface_tension\":0.07,\"volume_per_bridge\":1e-12,"
                                    "\"particles\":[");
    for (int i = 0; i < 51; i++)
        n += snprintf(body + n, sizeof body - (size_t)n, "%s{\"id\":%d,\"position\":[%d,0,0],\"radius\":1e-3}",
                      i ? "," : "", i, i);
    snprintf(body + n, sizeof body - (size_t)n, "]}");
    expect_error(body, 400, "invalid_input", "particles");
    /* a body over this daemon's 1 MiB scene limit (but far below /force's
       drain limit): 413 */
    size_t big = (1u << 20) + 100;
    char *huge = malloc(big + 1);
    memset(huge, ' ', big);
    huge[0] = '{';
    huge[big - 1] = '}';
    huge[big] = '\0';
    http_resp r;
    assert_int_equal(srv_request(&srv, "POST", "/scene", huge, NULL, NULL, &r), 0);
    assert_int_equal(r.status, 413);
    assert_non_null(strstr(r.body, "payload_too_large"));
    free(r.body);
    free(huge);
    /* the daemon is still well */
    assert_int_equal(srv_request(&srv, "GET", "/health", NULL, NULL, NULL, &r), 0);
    assert_int_equal(r.status, 200);
    free(r.body);
}

/* Velocities and a viscosity: force_viscous and force_total on the bridges,
 * the viscous and hysteresis effects listed. */
static void test_scene_viscous(void **state)
{
    (void)state;
    long st;
    json_t *r = srv_post_json(
        &srv, "/scene",
        "{\"surface_tension\":0.072,\"contact_angle\":30,\"contact_angle_receding\":10,"
        "\"viscosity\":0.05,\"particles\":["
        "{\"id\":1,\"position\":[0,0,0],\"radius\":1e-3,\"velocity\":[-1e-3,0,0]},"
        "{\"id\":2,\"position\":[2.01e-3,0,0],\"radius\":1e-3,\"velocity\":[1e-3,0,0]}],"
        "\"bridges\":[{\"a\":1,\"b\":2,\"volume\":1e-10}]}",
        &st);
    assert_int_equal(st, 200);
    json_t *b = json_array_get(json_object_get(r, "bridges"), 0);
    json_t *fv = json_object_get(b, "force_viscous"), *ft = json_object_get(b, "force_total");
    assert_non_null(fv);
    assert_non_null(ft);
    assert_true(number_in(fv, 0) > 0); /* separating: pulled together, +x on a */
    assert_rel(number_in(ft, 0), number_in(json_object_get(b, "force"), 0) + number_in(fv, 0), 1e-15);
    json_t *fx = json_object_get(r, "effects");
    assert_int_equal(json_array_size(fx), 5);
    json_decref(r);
}

/* lattice_scene: 10^3 spheres on a jittered cubic lattice (fixed seed), so
 * that each neighbour pair along an axis is a bridge with its own gap and
 * radii (distinct cache keys), the diagonal ones beyond rupture.  malloc'd. */
static char *lattice_scene(void)
{
    size_t cap = 200000, n = 0;
    char *s = malloc(cap);
    assert_non_null(s);
    uint64_t seed = 12345;
    n += (size_t)snprintf(s + n, cap - n,
                          "{\"surface_tension\":0.072,\"contact_angle\":15,"
                          "\"volume_per_bridge\":2e-12,\"particles\":[");
    for (int i = 0; i < 1000; i++) {
        double u[4];
        for (int q = 0; q < 4; q++) {
            seed = seed * 6364136223846793005u + 1442695040888963407u;
            u[q] = (double)(seed >> 11) * (1.0 / 9007199254740992.0);
        }
        n += (size_t)snprintf(s + n, cap - n,
                              "%s{\"id\":%d,\"position\":[%.9g,%.9g,%.9g],\"radius\":%.9g}",
                              i ? "," : "", i, 2.06e-3 * (i % 10) + 5e-6 * u[0],
                              2.06e-3 * (i / 10 % 10) + 5e-6 * u[1],
                              2.06e-3 * (i / 100) + 5e-6 * u[2], 1e-3 + 1e-5 * u[3]);
        assert_true(n < cap);
    }
    n += (size_t)snprintf(s + n, cap - n, "]}");
    assert_true(n < cap);
    return s;
}

/* test_scene_repeat_all_hits: a scene of 10^3 spheres (~2700 bridges) on a
 * daemon of its own (default limits, a fresh cache): the first request has
 * no hit, its repeat is served wholly from the cache (cache_hits equals
 * bridges_solved) with every bridge's force bit for bit the first's. */
static void test_scene_repeat_all_hits(void **state)
{
    (void)state;
    char file[128];
    snprintf(file, sizeof file, "/tmp/pendular-scene-repeat-%d.sqlite", (int)getpid());
    remove_sqlite(file);
    const char *args[] = {"--cache", file, "--quiet", NULL};
    srv_t big;
    assert_int_equal(srv_start(&big, args), 0);
    char *body = lattice_scene();
    long st;
    json_t *r1 = srv_post_json(&big, "/scene", body, &st);
    assert_int_equal(st, 200);
    json_t *r2 = srv_post_json(&big, "/scene", body, &st);
    assert_int_equal(st, 200);
    json_t *c1 = json_object_get(r1, "counts"), *c2 = json_object_get(r2, "counts");
    long long solved = json_integer_value(json_object_get(c1, "bridges_solved"));
    assert_true(solved > 2000);
    assert_int_equal(json_integer_value(json_object_get(c1, "cache_hits")), 0);
    assert_int_equal(json_integer_value(json_object_get(c2, "bridges_solved")), solved);
    assert_int_equal(json_integer_value(json_object_get(c2, "cache_hits")), solved);
    json_t *b1 = json_object_get(r1, "bridges"), *b2 = json_object_get(r2, "bridges");
    assert_int_equal(json_array_size(b1), json_array_size(b2));
    for (size_t k = 0; k < json_array_size(b1); k++)
        for (size_t q = 0; q < 3; q++)
            assert_true(bits_equal(number_in(json_object_get(json_array_get(b1, k), "force"), q),
                                   number_in(json_object_get(json_array_get(b2, k), "force"), q)));
    json_decref(r1);
    json_decref(r2);
    free(body);
    assert_int_equal(srv_stop(&big, SIGTERM), 0);
    remove_sqlite(file);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scene_matches_force),
        cmocka_unit_test(test_scene_csv),
        cmocka_unit_test(test_scene_auto),
        cmocka_unit_test(test_bad_scenes),
        cmocka_unit_test(test_scene_viscous),
        cmocka_unit_test(test_scene_repeat_all_hits),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
