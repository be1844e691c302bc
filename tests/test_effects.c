/*
 * test_effects.c — the effects of a request (pendular.h, "Effects"): each
 * effect on and off and `effects` listing exactly what was computed;
 * hysteresis (retract equals the plain request at the receding angle,
 * approach the one at the advancing angle); the viscous force (linear in
 * velocity and viscosity, equal to pendular_viscous_force, force_total the
 * sum, absent fields without the effect); and over HTTP, a change of
 * velocity or viscosity being a cache hit for the capillary part.
 */
#include "testutil.h"

#include "srvutil.h"
#include "text.h"

static const pendular_case base = {1e-3, 0.7e-3, 2e-5, 2e-11, 35, 30, 0.072};

/* moving: pendular_force_moving; fails the test unless it succeeds. */
static pendular_result moving(const pendular_case *c, const pendular_dynamics *d)
{
    pendular_result r;
    if (pendular_force_moving(c, d, NULL, &r) != PENDULAR_OK)
        fail_msg("status %d: %s", r.status, r.error.message);
    return r;
}

/* plain: pendular_force of c with its angles set to (ta, tb). */
static pendular_result plain(double ta, double tb)
{
    pendular_case c = base;
    c.contact_angle_a = ta;
    c.contact_angle_b = tb;
    pendular_result r;
    assert_int_equal(pendular_force(&c, NULL, &r), PENDULAR_OK);
    return r;
}

/* Hysteresis: retract is the plain request at the receding angles (each -1
 * keeps that sphere's advancing angle); approach the plain one. */
static void test_hysteresis(void **state)
{
    (void)state;
    pendular_dynamics d = pendular_dynamics_default();
    d.contact_angle_receding_a = 12;
    d.contact_angle_receding_b = 8;
    d.motion = PENDULAR_MOTION_RETRACT;
    pendular_result r = moving(&base, &d), p = plain(12, 8);
    assert_true(r.force == p.force);
    assert_true(r.rupture_distance == p.rupture_distance);
    assert_int_equal(r.effects, PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_WETTING |
                                    PENDULAR_EFFECT_HYSTERESIS | PENDULAR_EFFECT_RUPTURE);
    d.contact_angle_receding_b = -1;
    r = moving(&base, &d);
    assert_true(r.force == plain(12, 30).force);
    d.motion = PENDULAR_MOTION_APPROACH;
    r = moving(&base, &d);
    assert_true(r.force == plain(35, 30).force);
    assert_true(r.effects & PENDULAR_EFFECT_HYSTERESIS);
    /* a receding angle below the advancing one pulls harder (cos is larger) */
    d.motion = PENDULAR_MOTION_RETRACT;
    assert_true(moving(&base, &d).force > r.force);
    /* no motion: no hysteresis, the plain result */
    d.motion = PENDULAR_MOTION_NONE;
    r = moving(&base, &d);
    assert_true(r.force == plain(35, 30).force);
    assert_int_equal(r.effects, PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_WETTING |
                                    PENDULAR_EFFECT_RUPTURE);
    /* theta = 0 everywhere: no wetting effect */
    pendular_case z = base;
    z.contact_angle_a = z.contact_angle_b = 0;
    assert_int_equal(moving(&z, NULL).effects, PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_RUPTURE);
}

/* Viscous: pendular_viscous_force on the case, force unchanged, total the
 * sum; linear in velocity and viscosity; 0 for a ruptured bridge. */
static void test_viscous(void **state)
{
    (void)state;
    pendular_dynamics d = pendular_dynamics_default();
    d.viscosity = 0.05;
    d.relative_velocity = 2e-3;
    pendular_result r = moving(&base, &d), p = plain(35, 30);
    double fv;
    pendular_error e;
    assert_int_equal(pendular_viscous_force(base.radius_a, base.radius_b, base.separation,
                                            base.volume, 0.05, 2e-3, 0, &fv, &e),
                     PENDULAR_OK);
    assert_true(r.force == p.force);
    assert_true(r.force_viscous == fv && fv > 0);
    assert_true(r.force_total == r.force + fv);
    assert_true(r.effects & PENDULAR_EFFECT_VISCOUS);
    d.relative_velocity = -6e-3;
    assert_rel(moving(&base, &d).force_viscous, -3 * fv, 1e-15);
    d.viscosity = 0.2;
    assert_rel(moving(&base, &d).force_viscous, -12 * fv, 1e-15);
    /* beyond rupture: no bridge, no viscous force */
    pendular_case far = base;
    far.separation = 1e-3;
    r = moving(&far, &d);
    assert_true(r.ruptured && r.force_viscous == 0 && r.force_total == 0);
    /* bad viscous inputs are named */
    d.viscosity = -1;
    assert_int_equal(pendular_force_moving(&base, &d, NULL, &r), PENDULAR_EINVAL);
    assert_string_equal(r.error.field, "viscosity");
    d.viscosity = 0.1;
    d.contact_angle_receding_a = 180; /* [0, 180) */
    assert_int_equal(pendular_force_moving(&base, &d, NULL, &r), PENDULAR_EINVAL);
    assert_string_equal(r.error.field, "contact_angle_receding_a");
}

/* The work of rupture of the retraction branch against a trapezoid
 * integration of the retraction curve (pendular_curve at the receding
 * angles, 10001 points); larger for a smaller receding angle. */
static void test_work_of_rupture(void **state)
{
    (void)state;
    pendular_dynamics d = pendular_dynamics_default();
    d.contact_angle_receding_a = d.contact_angle_receding_b = 10;
    double W, drup;
    pendular_error e;
    assert_int_equal(pendular_work_of_rupture(&base, &d, NULL, 0, &W, &drup, &e), PENDULAR_OK);
    enum { N = 10001 };
    static pendular_point pts[N];
    pendular_case c = base;
    c.contact_angle_a = c.contact_angle_b = 10;
    double d2;
    assert_int_equal(pendular_curve(&c, NULL, 0, -1, N, PENDULAR_LINEAR, pts, &d2, &e), PENDULAR_OK);
    assert_true(d2 == drup);
    double T = 0;
    for (size_t i = 1; i < N; i++)
        T += 0.5 * (pts[i].force + pts[i - 1].force) * (pts[i].separation - pts[i - 1].separation);
    assert_true(W > 0);
    assert_rel(W, T, 1e-6);
    /* Lian's distance at the receding angle */
    assert_rel(drup, (1 + 0.5 * 10 * M_PI / 180) * cbrt(base.volume), 1e-12);
    double W35;
    d.contact_angle_receding_a = d.contact_angle_receding_b = -1; /* the contact angles */
    assert_int_equal(pendular_work_of_rupture(&base, &d, NULL, 0, &W35, &drup, &e), PENDULAR_OK);
    assert_true(W35 < W);
    assert_int_equal(pendular_work_of_rupture(&base, &d, NULL, 4, &W, &drup, &e), PENDULAR_EINVAL);
    assert_string_equal(e.field, "points");
}

/* The written JSON lists the effects and has force_viscous / force_total
 * only with the viscous effect. */
static void test_written(void **state)
{
    (void)state;
    pendular_dynamics d = pendular_dynamics_default();
    pendular_sbuf b = {NULL, 0, 0, 0, 0};
    pendular_result r = moving(&base, &d);
    assert_int_equal(pendular_write_result_json(&b, &r, -1), 0);
    assert_non_null(strstr(b.buf, "\"effects\":[\"capillary\",\"wetting\",\"rupture\"]"));
    assert_null(strstr(b.buf, "force_viscous"));
    assert_null(strstr(b.buf, "force_total"));
    free(b.buf);
    memset(&b, 0, sizeof b);
    d.viscosity = 1e-3;
    d.relative_velocity = 1e-2;
    d.motion = PENDULAR_MOTION_APPROACH;
    r = moving(&base, &d);
    assert_int_equal(pendular_write_result_json(&b, &r, -1), 0);
    assert_non_null(strstr(b.buf, "\"effects\":[\"capillary\",\"wetting\",\"hysteresis\","
                                  "\"viscous\",\"rupture\"]"));
    assert_non_null(strstr(b.buf, "\"force_viscous\":"));
    assert_non_null(strstr(b.buf, "\"force_total\":"));
    free(b.buf);
}

/* Over HTTP: the viscous inputs are not in the key, so a second request that
 * differs only in them is a cache hit with the same capillary force, and its
 * viscous force follows its own velocity. */
static void test_http_velocity_is_a_hit(void **state)
{
    (void)state;
    char cache[128];
    snprintf(cache, sizeof cache, "/tmp/pendular-effects-%d.sqlite", (int)getpid());
    remove_sqlite(cache);
    srv_t s;
    const char *args[] = {"--cache", cache, "--quiet", NULL};
    curl_global_init(CURL_GLOBAL_DEFAULT);
    assert_int_equal(srv_start(&s, args), 0);
    const char *body1 =
        "{\"radius_a\":1e-3,\"radius_b\":7e-4,\"separation\":2e-5,\"volume\":2e-11,"
        "\"contact_angle\":35,\"surface_tension\":0.072,\"viscosity\":0.05,"
        "\"relative_velocity\":2e-3}";
    const char *body2 =
        "{\"radius_a\":1e-3,\"radius_b\":7e-4,\"separation\":2e-5,\"volume\":2e-11,"
        "\"contact_angle\":35,\"surface_tension\":0.072,\"viscosity\":0.1,"
        "\"relative_velocity\":-4e-3}";
    long st;
    json_t *a = srv_post_json(&s, "/force", body1, &st);
    assert_int_equal(st, 200);
    assert_false(json_is_true(json_object_get(a, "cached")));
    json_t *b = srv_post_json(&s, "/force", body2, &st);
    assert_int_equal(st, 200);
    assert_true(json_is_true(json_object_get(b, "cached")));
    assert_true(bits_equal(jnum(a, "force"), jnum(b, "force")));
    assert_rel(jnum(b, "force_viscous"), -4 * jnum(a, "force_viscous"), 1e-15);
    pendular_case c = {1e-3, 7e-4, 2e-5, 2e-11, 35, 35, 0.072};
    pendular_dynamics d = pendular_dynamics_default();
    d.viscosity = 0.05;
    d.relative_velocity = 2e-3;
    pendular_result r = moving(&c, &d);
    assert_rel(jnum(a, "force_viscous"), r.force_viscous, 1e-15);
    assert_rel(jnum(a, "force"), r.force, 1e-11); /* the key rounds to 12 digits */
    json_decref(a);
    json_decref(b);
    assert_int_equal(srv_stop(&s, SIGTERM), 0);
    remove_sqlite(cache);
    curl_global_cleanup();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hysteresis),
        cmocka_unit_test(test_viscous),
        cmocka_unit_test(test_written),
        cmocka_unit_test(test_work_of_rupture),
        cmocka_unit_test(test_http_velocity_is_a_hit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
