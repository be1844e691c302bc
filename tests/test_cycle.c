/*
 * test_cycle.c — the hysteresis cycle of a curve (motion "cycle",
 * pendular_curve_cycle) and model "auto" per curve point:
 *  - each branch is bit for bit the plain curve of its motion (approach:
 *    the contact angles; retract: the receding ones), under every rupture
 *    criterion; the approach before contact has no bridge unless bridge
 *    "exists";
 *  - the work of rupture against an independent trapezoid integration of a
 *    fine (10001-point) retraction curve from pendular_curve at the
 *    receding angles;
 *  - a cycle without a receding angle is an error naming it;
 *  - over HTTP: the branches are the bytes of the plain /curve replies, the
 *    CSV has a branch column, a repeated cycle is a cache hit;
 *  - under model auto every curve point names the model /force chooses at
 *    that separation, with its error bound (JSON and CSV).
 * (The CLI prints the same bytes as POST /curve: tests/test_fields.c.)
 */
#include <jansson.h>
#include <signal.h>
#include <unistd.h>

#include "testutil.h"
#include "srvutil.h"
#include "text.h"

#define N 21

/* cycle_input: a curve request of the case below, motion m, receding angle
 * 12 deg on both spheres (-1: none), criterion rupture, n points. */
static pendular_input cycle_input(int m, double receding, const char *rupture, size_t n)
{
    pendular_input in;
    pendular_input_init(&in, PENDULAR_FOR_CURVE);
    pendular_case c = {1e-3, 6e-4, 0.0, 1e-11, 35.0, 28.0, 0.072};
    in.c = c;
    in.d.motion = m;
    in.d.contact_angle_receding_a = in.d.contact_angle_receding_b = receding;
    in.o.rupture = rupture;
    in.range.points = (int)n;
    return in;
}

/* same_points: the n points of a and b are the same bits. */
static void same_points(const pendular_point *a, const pendular_point *b, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        assert_true(bits_equal(a[i].separation, b[i].separation));
        assert_true(bits_equal(a[i].force, b[i].force));
        assert_true(bits_equal(a[i].force_normalised, b[i].force_normalised));
        assert_int_equal(a[i].status, b[i].status);
        assert_int_equal(a[i].ruptured, b[i].ruptured);
    }
}

/* trapezoid: the trapezoid integral of F dd over the n points. */
static double trapezoid(const pendular_point *p, size_t n)
{
    double t = 0.0;
    for (size_t i = 1; i < n; i++)
        t += 0.5 * (p[i].force + p[i - 1].force) * (p[i].separation - p[i - 1].separation);
    return t;
}

/* test_branches: under each criterion, the branches are the plain curves
 * of their motions and the work of rupture is the trapezoid integral of
 * the fine retraction curve at the receding angles. */
static void test_branches(void **state)
{
    (void)state;
    static const char *const crit[] = {"lian", "willett", "model"};
    /* Simpson on 1001 points against a trapezoid on 10001 (error ~ h^2
       F'' d^3 / 12, ~1e-9 here): measured 3.8e-9, 4.0e-9 and 2.2e-8 (at
       the toroidal family's own limit the neck pinches and F falls to 0) */
    static const double tol[] = {1e-7, 1e-7, 1e-6};
    enum { FINE = 10001 };
    static pendular_point fine[FINE];
    for (size_t k = 0; k < 3; k++) {
        pendular_point ap[N], rt[N], plain[N];
        pendular_cycle_info info;
        pendular_curve_info pi;
        pendular_error e;
        pendular_input in = cycle_input(PENDULAR_MOTION_CYCLE, 12.0, crit[k], N);
        assert_int_equal(pendular_curve_cycle(&in, ap, rt, &info, &e), PENDULAR_OK);
        /* retract: the plain curve of motion retract */
        pendular_input r = cycle_input(PENDULAR_MOTION_RETRACT, 12.0, crit[k], N);
        assert_int_equal(pendular_curve_input(&r, plain, &pi, &e), PENDULAR_OK);
        same_points(rt, plain, N);
        assert_true(bits_equal(info.retract.rupture_distance, pi.rupture_distance));
        assert_true(info.retract.normalised.contact_angle_a == 12.0);
        /* approach: the plain curve of the contact angles at contact ... */
        pendular_input a = cycle_input(PENDULAR_MOTION_NONE, 12.0, crit[k], N);
        assert_int_equal(pendular_curve_input(&a, plain, &pi, &e), PENDULAR_OK);
        same_points(ap, plain, 1);
        assert_true(plain[0].separation == 0.0 && plain[0].force > 0.0);
        /* ... and no bridge before it */
        for (size_t i = 1; i < N; i++) {
            assert_true(ap[i].not_formed && ap[i].force == 0.0 && !ap[i].ruptured);
            assert_true(bits_equal(ap[i].separation, plain[i].separation));
        }
        /* with bridge "exists": the whole plain curve */
        in.d.bridge = PENDULAR_BRIDGE_EXISTS;
        assert_int_equal(pendular_curve_cycle(&in, ap, rt, &info, &e), PENDULAR_OK);
        same_points(ap, plain, N);
        for (size_t i = 0; i < N; i++) assert_false(ap[i].not_formed);
        assert_true(bits_equal(info.approach.rupture_distance, pi.rupture_distance));
        /* the work against an independent trapezoid of the receding curve */
        pendular_case c = in.c;
        c.contact_angle_a = c.contact_angle_b = 12.0;
        pendular_options o = pendular_options_default();
        o.rupture = crit[k];
        double drup;
        assert_int_equal(pendular_curve(&c, &o, 0, -1, FINE, PENDULAR_LINEAR, fine, &drup, &e),
                         PENDULAR_OK);
        assert_rel(drup, info.retract.rupture_distance, 1e-11); /* the key's rounding */
        assert_int_equal(info.work_status, PENDULAR_OK);
        assert_true(info.work_of_rupture > 0.0);
        assert_rel(info.work_of_rupture, trapezoid(fine, FINE), tol[k]);
        assert_int_equal(info.effects, PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_WETTING |
                                           PENDULAR_EFFECT_HYSTERESIS | PENDULAR_EFFECT_RUPTURE);
    }
}

/* test_work_scale: the work of the retraction of equal spheres at contact
 * in the thin-film limit: F = 2 pi R sigma cos(theta) at contact (the
 * Derjaguin limit, V* -> 0), so W / (F(0) D_rup) is of order 1/2 or less
 * (F falls with the gap); and W grows with the liquid volume. */
static void test_work_scale(void **state)
{
    (void)state;
    pendular_point ap[N], rt[N];
    pendular_cycle_info info, big;
    pendular_error e;
    pendular_input in = cycle_input(PENDULAR_MOTION_CYCLE, 12.0, "lian", N);
    in.c.radius_b = in.c.radius_a;
    in.c.volume = 1e-15; /* V* = 1e-6 */
    assert_int_equal(pendular_curve_cycle(&in, ap, rt, &info, &e), PENDULAR_OK);
    double f0 = 2.0 * M_PI * in.c.radius_a * in.c.surface_tension * cos(12.0 * M_PI / 180.0);
    assert_rel(rt[0].force, f0, 2e-2);
    double ratio = info.work_of_rupture / (rt[0].force * info.retract.rupture_distance);
    assert_true(ratio > 0.05 && ratio < 0.5);
    in.c.volume = 1e-13;
    assert_int_equal(pendular_curve_cycle(&in, ap, rt, &big, &e),
                     PENDULAR_OK);
    assert_true(big.work_of_rupture > info.work_of_rupture);
}

/* test_errors: a cycle without a receding angle names it; a force of motion
 * cycle names the motion; a work that cannot be computed is absent and
 * says why, the branches still stand. */
static void test_errors(void **state)
{
    (void)state;
    pendular_point ap[N], rt[N];
    pendular_cycle_info info;
    pendular_error e;
    pendular_input in = cycle_input(PENDULAR_MOTION_CYCLE, -1.0, "lian", N);
    assert_int_equal(pendular_curve_cycle(&in, ap, rt, &info, &e), PENDULAR_EINVAL);
    assert_string_equal(e.field, "contact_angle_receding");
    in.d.contact_angle_receding_b = 5.0; /* one sphere's is enough */
    assert_int_equal(pendular_curve_cycle(&in, ap, rt, &info, &e), PENDULAR_OK);
    assert_true(info.retract.normalised.contact_angle_b == 5.0 ||
                info.retract.normalised.contact_angle_a == 5.0);
    pendular_result r;
    pendular_case c = in.c;
    c.separation = 1e-5;
    assert_int_equal(pendular_force_moving(&c, &in.d, NULL, &r), PENDULAR_EINVAL);
    assert_string_equal(r.error.field, "motion");
    /* a plain curve call of a cycle request says what to use */
    pendular_curve_info ci;
    assert_int_equal(pendular_curve_input(&in, ap, &ci, &e), PENDULAR_EINVAL);
    assert_string_equal(e.field, "motion");
    /* young-laplace's bridge breaks before Lian's distance: the work curve
       reaches a separation without a bridge */
    in = cycle_input(PENDULAR_MOTION_CYCLE, 12.0, "lian", 3);
    in.o.model = "young-laplace";
    pendular_status st = pendular_curve_cycle(&in, ap, rt, &info, &e);
    assert_int_equal(st, PENDULAR_ENOBRIDGE);
    assert_true(pendular_curve_answered(st, &e)); /* the cycle is still shown */
    assert_int_equal(info.work_status, PENDULAR_ENOBRIDGE);
    assert_string_equal(info.work_error.field, "work_of_rupture");
    assert_true(info.work_of_rupture == 0.0);
    pendular_sbuf b = {NULL, 0, 0, 0, 0};
    pendular_write_cycle_json(&b, &info, ap, rt, 3, -1);
    assert_null(strstr(b.buf, "\"work_of_rupture\":"));
    assert_non_null(strstr(b.buf, "\"work_error\":{\"code\":\"no_bridge\""));
    free(b.buf);
}

/* body_of: the raw reply body (malloc'd) of POST path with JSON body
 * (accept: the Accept header, NULL: none); *st the HTTP status. */
static char *body_of(const srv_t *s, const char *path, const char *body, const char *accept,
                     long *st)
{
    http_resp r;
    assert_int_equal(srv_request(s, "POST", path, body, NULL, accept, &r), 0);
    *st = r.status;
    return r.body;
}

/* starts_with: 1 if s begins with prefix. */
static int starts_with(const char *s, const char *prefix)
{
    return strncmp(s, prefix, strlen(prefix)) == 0;
}

/* without_cached: body with its trailing ,"cached":.. removed. */
static void without_cached(char *body)
{
    char *c = strstr(body, ",\"cached\":");
    assert_non_null(c);
    strcpy(c, "}");
}

#define CASE_JSON                                                                   \
    "\"radius_a\":1e-3,\"radius_b\":6e-4,\"volume\":1e-11,\"contact_angle_a\":35,"   \
    "\"contact_angle_b\":28,\"surface_tension\":0.072,\"points\":9"

/* A curve where auto's choice changes (the table near contact,
 * young-laplace nearer rupture). */
#define AUTO_JSON                                                                  \
    "\"radius_a\":1e-3,\"radius_b\":5e-4,\"volume\":1e-12,\"contact_angle\":30,"     \
    "\"surface_tension\":0.072,\"points\":9,\"separation_max\":1e-4,\"model\":\"auto\"," \
    "\"max_error\":0.05"

/* test_http: over HTTP the branches are the plain replies' bytes, the CSV
 * has a branch column, a second cycle is a hit; model auto names a model per
 * point, the one /force chooses at that separation. */
static void test_http(void **state)
{
    (void)state;
    char cache[128];
    snprintf(cache, sizeof cache, "/tmp/pendular-cycle-%d.sqlite", (int)getpid());
    remove_sqlite(cache);
    srv_t s;
    const char *args[] = {"--cache", cache, "--quiet", NULL};
    curl_global_init(CURL_GLOBAL_DEFAULT);
    assert_int_equal(srv_start(&s, args), 0);
    long st;
    const char *cyc = "{" CASE_JSON ",\"contact_angle_receding\":12,\"motion\":\"cycle\","
                      "\"bridge\":\"exists\"}";
    char *c1 = body_of(&s, "/curve", cyc, NULL, &st);
    assert_int_equal(st, 200);
    char *ret = body_of(&s, "/curve", "{" CASE_JSON ",\"contact_angle_receding\":12,"
                                      "\"motion\":\"retract\"}", NULL, &st);
    char *app = body_of(&s, "/curve", "{" CASE_JSON "}", NULL, &st);
    without_cached(ret);
    without_cached(app);
    char want[1 << 14];
    snprintf(want, sizeof want, "{\"motion\":\"cycle\",\"bridge\":\"exists\",\"approach\":%s,"
                                "\"retract\":%s,\"work_of_rupture\":", app, ret);
    if (strncmp(c1, want, strlen(want)) != 0) fail_msg("\n  got  %s\n  want %s...", c1, want);
    json_t *j = json_loads(c1, 0, NULL);
    assert_non_null(j);
    assert_true(jnum(j, "work_of_rupture") > 0.0);
    assert_false(json_is_true(json_object_get(j, "cached")));
    json_t *eff = json_object_get(j, "effects");
    assert_int_equal(json_array_size(eff), 4);
    assert_string_equal(json_string_value(json_array_get(eff, 2)), "hysteresis");
    json_t *j2 = srv_post_json(&s, "/curve", cyc, &st); /* the three curves are cached */
    assert_true(json_is_true(json_object_get(j2, "cached")));
    assert_true(bits_equal(jnum(j, "work_of_rupture"), jnum(j2, "work_of_rupture")));
    json_decref(j2);
    /* the CSV: a branch column, approach rows then retract rows */
    char *csv = body_of(&s, "/curve", cyc, "text/csv", &st);
    assert_int_equal(st, 200);
    assert_true(starts_with(csv, "branch,separation,force,force_normalised,ruptured,status\n"
                                 "approach,0,"));
    assert_non_null(strstr(csv, "\nretract,0,"));
    json_t *r0 = json_array_get(json_object_get(json_object_get(j, "retract"), "points"), 0);
    char row[128];
    snprintf(row, sizeof row, "\nretract,0,%.17g,", jnum(r0, "force"));
    assert_non_null(strstr(csv, row));
    free(csv);
    json_decref(j);
    free(c1);
    free(ret);
    free(app);
    /* errors: no receding angle; a force of motion cycle */
    json_t *e1 = srv_post_json(&s, "/curve", "{" CASE_JSON ",\"motion\":\"cycle\"}", &st);
    assert_int_equal(st, 400);
    assert_string_equal(err_field(e1), "contact_angle_receding");
    json_decref(e1);
    e1 = srv_post_json(&s, "/force",
                       "{\"radius_a\":1e-3,\"radius_b\":6e-4,\"volume\":1e-11,\"separation\":0,"
                       "\"contact_angle\":30,\"surface_tension\":0.072,\"motion\":\"cycle\","
                       "\"contact_angle_receding\":10}",
                       &st);
    assert_int_equal(st, 400);
    assert_string_equal(err_field(e1), "motion");
    json_decref(e1);
    /* model auto: each point names its model and bound, those of /force at
       that separation */
    const char *au = "{" AUTO_JSON "}";
    json_t *cj = srv_post_json(&s, "/curve", au, &st);
    assert_int_equal(st, 200);
    json_t *pts = json_object_get(cj, "points");
    assert_int_equal(json_array_size(pts), 9);
    int models = 0;
    for (size_t i = 0; i < 9; i++) {
        json_t *p = json_array_get(pts, i);
        char fb[512];
        snprintf(fb, sizeof fb,
                 "{\"radius_a\":1e-3,\"radius_b\":5e-4,\"volume\":1e-12,\"contact_angle\":30,"
                 "\"surface_tension\":0.072,\"separation\":%.17g,\"model\":\"auto\","
                 "\"max_error\":0.05}",
                 jnum(p, "separation"));
        json_t *f = srv_post_json(&s, "/force", fb, &st);
        assert_int_equal(st, 200);
        assert_string_equal(json_string_value(json_object_get(p, "model")),
                            json_string_value(json_object_get(f, "model")));
        assert_true(bits_equal(jnum(p, "error_bound"), jnum(f, "error_bound")));
        assert_rel(jnum(p, "force"), jnum(f, "force"), 1e-9); /* the key's rounding of d* */
        assert_true(jnum(p, "error_bound") <= 0.05);
        models += i == 0 || strcmp(json_string_value(json_object_get(p, "model")),
                                   json_string_value(json_object_get(
                                       json_array_get(pts, i - 1), "model"))) != 0;
        json_decref(f);
    }
    assert_true(models >= 2); /* the choice does change along this curve */
    csv = body_of(&s, "/curve", au, "text/csv", &st);
    assert_true(starts_with(csv, "separation,force,force_normalised,ruptured,status,model,"
                                 "error_bound\n0,"));
    snprintf(row, sizeof row, ",ok,%s,%.17g\n",
             json_string_value(json_object_get(json_array_get(pts, 0), "model")),
             jnum(json_array_get(pts, 0), "error_bound"));
    assert_non_null(strstr(csv, row));
    free(csv);
    json_decref(cj);
    /* a model other than auto: the points are as they were, no model */
    cj = srv_post_json(&s, "/curve", "{" CASE_JSON "}", &st);
    assert_null(json_object_get(json_array_get(json_object_get(cj, "points"), 0), "model"));
    json_decref(cj);
    assert_int_equal(srv_stop(&s, SIGTERM), 0);
    remove_sqlite(cache);
    curl_global_cleanup();
}

/* test_auto_points_library: the library's auto curve point is, bit for bit,
 * pendular_solve with model auto at that normalised separation (auto solves
 * each point cold), and names pendular_force's model. */
static void test_auto_points_library(void **state)
{
    (void)state;
    pendular_input in = cycle_input(PENDULAR_MOTION_NONE, -1.0, "lian", N);
    pendular_case c0 = {1e-3, 5e-4, 0.0, 1e-12, 30.0, 30.0, 0.072}; /* AUTO_JSON's */
    in.c = c0;
    in.o.model = "auto";
    in.o.max_error = 0.05;
    in.range.separation_max = 1e-4;
    pendular_point p[N];
    pendular_curve_info info;
    pendular_error e;
    assert_int_equal(pendular_curve_input(&in, p, &info, &e), PENDULAR_OK);
    assert_string_equal(info.model, "auto");
    for (size_t i = 0; i < N; i++) {
        pendular_ncase nc = info.normalised;
        nc.separation = p[i].separation / 1e-3;
        pendular_nresult nr;
        assert_int_equal(pendular_solve(&nc, &in.o, NULL, &nr, &e), PENDULAR_OK);
        assert_true(bits_equal(nr.force, p[i].force_normalised));
        pendular_case c = in.c;
        c.separation = p[i].separation;
        pendular_result r;
        assert_int_equal(pendular_force(&c, &in.o, &r), PENDULAR_OK);
        assert_string_equal(r.model, p[i].model);
        assert_true(bits_equal(r.error_bound, p[i].error_bound));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_branches),
        cmocka_unit_test(test_work_scale),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_auto_points_library),
        cmocka_unit_test(test_http),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
