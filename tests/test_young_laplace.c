/*
 * test_young_laplace.c — the exact meniscus model "young-laplace" against
 * third-party numbers (issue 4 and PHYSICS.md: r = 1, theta = 0 bridges at
 * contact and apart, the zero-pressure catenoid, the P = -1 bridge, the
 * r = 0.667, theta = 20 deg case), and its own invariants: the first integral
 * agrees at the neck and both contact lines, the default tolerance delivers
 * it, warm starts change only the work, the small-volume Derjaguin limit,
 * exchange of the contact angles, the stability limit (rupture "model") and
 * no-bridge beyond it (also at theta = 60 deg), hard corners of the domain
 * (angles near 90 deg, r = 0.05) and the physical API end to end.
 */
#include "testutil.h"

#include "model.h"

#define YL pendular_model_young_laplace

/* solve_n: the model's solve on (r, d, V, ta, tb) at tolerance tol (0 = the
 * default) into *out; fails the test unless it succeeds. */
static void solve_n(double r, double d, double V, double ta, double tb, double tol,
                    const pendular_nresult *warm, pendular_nresult *out)
{
    pendular_ncase nc = {r, d, V, ta, tb};
    pendular_error e = {0};
    memset(out, 0, sizeof *out);
    pendular_status st = YL.solve(&nc, NULL, tol > 0 ? tol : YL.default_tolerance, warm, out, &e);
    if (st != PENDULAR_OK)
        fail_msg("young-laplace r=%g d=%g V=%g ta=%g tb=%g: status %d: %s", r, d, V, ta, tb,
                 st, e.message);
}

/* Oracle: r = 1, theta = 0, d = 0, V = 1.00754e-3 (five-digit reference). */
static void test_contact_oracle(void **state)
{
    (void)state;
    pendular_nresult o;
    solve_n(1, 0, 1.00754e-3, 0, 0, 0, NULL, &o);
    assert_rel(o.force / 2, 0.93603, 1e-5);       /* F/(2 pi R sigma) */
    assert_rel(o.filling_angle_a, 9.720, 5e-5);
    assert_rel(o.filling_angle_b, 9.720, 5e-5);
    assert_rel(o.pressure, -63.678, 1e-5);
}

/* Oracle: the same volume at d = 0.042. */
static void test_apart_oracle(void **state)
{
    (void)state;
    pendular_nresult o;
    solve_n(1, 0.042, 1.00754e-3, 0, 0, 0, NULL, &o);
    /* the reference has five digits and six-digit inputs; here F is steep in
     * d and V, and we get 0.1650546 */
    assert_rel(o.force / 2, 0.16506, 5e-5);
    assert_rel(o.filling_angle_a, 6.000, 5e-5);
    assert_rel(o.pressure, -28.212, 2e-5);
}

/* Oracle: the catenoid (P = 0), filling angle 30 deg: F/(2 pi R sigma) = 1/4
 * exactly; the inputs carry six digits, so agreement is to ~1e-6. */
static void test_catenoid(void **state)
{
    (void)state;
    pendular_nresult o;
    solve_n(1, 0.390530, 0.126948, 0, 0, 0, NULL, &o);
    assert_rel(o.force / 2, 0.25, 5e-6);
    assert_rel(o.filling_angle_a, 30.0, 5e-6);
    assert_true(fabs(o.pressure) < 1e-4);
    /* a catenoid's neck: y_n = cosh-parameter, F = 2 y_n (no pressure part) */
    assert_rel(o.force_tension, 0.5, 5e-6);
}

/* Oracle: theta = 0, d = 0.1, suction 1: V = 0.223091, F/(sigma R) = 3.979361. */
static void test_unit_suction(void **state)
{
    (void)state;
    pendular_nresult o;
    solve_n(1, 0.1, 0.223091, 0, 0, 0, NULL, &o);
    assert_rel(o.force * 3.14159265358979323846, 3.979361, 2e-6);
    assert_rel(o.pressure, -1.0, 1e-5);
}

/* PHYSICS.md: r = 0.667, theta = 20 deg, d = 0.01, V = 1e-3: F* = 0.966313. */
static void test_unequal_oracle(void **state)
{
    (void)state;
    pendular_nresult o;
    solve_n(0.667, 0.01, 1e-3, 20, 20, 0, NULL, &o);
    assert_rel(o.force, 0.966313, 1e-6);
    assert_true(o.filling_angle_b > o.filling_angle_a); /* the smaller sphere wets more */
}

/* The first integral 2 y cos(phi) - P y^2 is the same at the neck and at both
 * contact lines (residual = their largest relative spread), and the neck's
 * tension + pressure parts sum to the force. */
static void test_first_integral_agrees(void **state)
{
    (void)state;
    static const double cases[][5] = {
        {1, 0, 1.00754e-3, 0, 0},  {0.667, 0.01, 1e-3, 20, 20}, {0.3, 0.02, 1e-4, 35, 10},
        {0.1, 0.003, 2e-6, 50, 0}, {0.85, 0.05, 5e-3, 5, 45},  {1, 0.2, 0.01, 60, 60},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const double *c = cases[i];
        pendular_nresult o;
        solve_n(c[0], c[1], c[2], c[3], c[4], 1e-10, NULL, &o);
        if (!(o.residual < 1e-9))
            fail_msg("case %zu: first integral spread %g", i, o.residual);
        assert_rel(o.force_tension + o.force_pressure, o.force, 1e-9);
        assert_true(o.neck_radius > 0 && o.neck_radius <= sin(o.filling_angle_a * PENDULAR_DEG));
    }
}

/* The default tolerance (1e-8) delivers 1e-8 in F against a 1e-12 solve. */
static void test_tolerance_delivered(void **state)
{
    (void)state;
    static const double cases[][5] = {
        {1, 0, 1e-6, 0, 0},        {0.5, 0.01, 1e-4, 30, 30}, {0.2, 0.001, 1e-5, 60, 60},
        {0.75, 0.08, 3e-3, 15, 40}, {1, 0.15, 1e-2, 45, 45},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const double *c = cases[i];
        pendular_nresult lo, hi;
        solve_n(c[0], c[1], c[2], c[3], c[4], 0, NULL, &lo);
        solve_n(c[0], c[1], c[2], c[3], c[4], 1e-12, NULL, &hi);
        assert_rel(lo.force, hi.force, 1e-8);
    }
}

/* A warm start (the previous point of a curve) gives the same force to the
 * tolerance, with no more work than a cold solve. */
static void test_warm_start(void **state)
{
    (void)state;
    pendular_nresult prev, cold, warm;
    solve_n(0.6, 0.010, 1e-3, 25, 25, 0, NULL, &prev);
    solve_n(0.6, 0.012, 1e-3, 25, 25, 0, NULL, &cold);
    solve_n(0.6, 0.012, 1e-3, 25, 25, 0, &prev, &warm);
    assert_rel(warm.force, cold.force, 1e-8);
    assert_true(warm.iterations <= cold.iterations);
}

/* Small bridges at contact tend to Derjaguin's 4 r cos(theta)/(1 + r), the
 * gap closing like V^(1/4): a hundredfold smaller volume, sqrt(10) closer. */
static void test_derjaguin_limit(void **state)
{
    (void)state;
    double lim = 4 * 0.5 * cos(30 * PENDULAR_DEG) / 1.5;
    pendular_nresult a, b;
    solve_n(0.5, 0, 1e-12, 30, 30, 1e-10, NULL, &a);
    solve_n(0.5, 0, 1e-14, 30, 30, 1e-10, NULL, &b);
    assert_rel(b.force, lim, 3e-4);
    assert_true(a.force < b.force && b.force < lim);
    assert_rel((lim - a.force) / (lim - b.force), sqrt(10.0), 0.03);
}

/* Exchanging the contact angles on equal spheres mirrors the bridge: the
 * force is unchanged and the filling angles swap. */
static void test_angle_exchange(void **state)
{
    (void)state;
    pendular_nresult a, b;
    solve_n(1, 0.02, 2e-3, 10, 40, 1e-10, NULL, &a);
    solve_n(1, 0.02, 2e-3, 40, 10, 1e-10, NULL, &b);
    assert_rel(a.force, b.force, 1e-9);
    assert_rel(a.filling_angle_a, b.filling_angle_b, 1e-8);
}

/* The stability limit: close to Lian's (1 + theta/2) V^(1/3) at theta = 0
 * (their criterion was fitted to the exact meniscus), a bridge just inside it,
 * none just beyond. */
static void test_stability_limit(void **state)
{
    (void)state;
    pendular_ncase nc = {1, 0, 1e-3, 0, 0};
    double d = 0;
    pendular_error e = {0};
    assert_int_equal(YL.limit(&nc, NULL, 1e-8, &d, &e), PENDULAR_OK);
    assert_rel(d, cbrt(1e-3), 0.03);
    pendular_nresult o;
    solve_n(1, 0.995 * d, 1e-3, 0, 0, 0, NULL, &o);
    assert_true(o.force > 0);
    nc.separation = 1.005 * d;
    assert_int_equal(YL.solve(&nc, NULL, 1e-8, NULL, &o, &e), PENDULAR_ENOBRIDGE);
    assert_non_null(e.field);
    assert_string_equal(e.field, "separation");
}

/* Hard corners of the domain that once failed to converge: contact angles
 * near 90 deg on both spheres (the meniscus leaves the contact line almost
 * along the gap), very unequal spheres, bridges comparable to the small
 * sphere.  Each must solve, with the first integral agreeing along the
 * profile. */
static void test_hard_cases(void **state)
{
    (void)state;
    static const double cases[][5] = {
        {0.05, 0, 1e-9, 89, 89},        {0.05, 0, 2.15443e-4, 89, 89}, {0.05, 0, 2.15443e-4, 0, 0},
        {1, 0, 4.64159e-7, 89, 89},     {1, 0.0319526, 2.15443e-4, 89, 89},
        {0.3, 0, 0.1, 89, 89},          {0.667, 0, 0.1, 0, 89},        {1, 0, 1e-9, 89, 89},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const double *c = cases[i];
        pendular_nresult o;
        solve_n(c[0], c[1], c[2], c[3], c[4], 0, NULL, &o);
        if (!(o.residual < 1e-7)) fail_msg("case %zu: first integral spread %g", i, o.residual);
        assert_true(isfinite(o.force) && o.filling_angle_a > 0 && o.filling_angle_b > 0);
    }
}

/* The stability limit at large contact angles, against an independent
 * computation (a standalone check, not this library: symmetric bridges
 * parametrised by the neck radius y_n, profile integrated outward from the
 * mid-plane by fixed-step RK4 to an arclength s, Newton on (P, s) for the
 * unit sphere's placement at angle theta and V = V*, the family traced in
 * y_n).  For equal spheres and angles the first loss of stability along the
 * fixed-volume family is either its fold (largest d) or, at large angles,
 * the symmetry-breaking branch point where the placement of a sphere turns
 * tangential (dg/ds = 0; the antisymmetric block of the two-contact
 * Jacobian); there the asymmetric bridges branch off towards smaller d
 * (subcritical), so no stable bridge lies beyond it, although d keeps
 * rising along the (now unstable) symmetric family to its fold: 0.162942 at
 * theta = 60, V* = 1e-3.  Independent values: theta = 30: fold 0.124460093
 * (before the branch point, 0.124445507); theta = 60: branch point
 * 0.143632845; theta = 80: branch point 0.147287946; theta = 60,
 * V* = 1e-2: branch point 0.313424566.  Lian's (1 + theta/2) V^(1/3) gives
 * 0.1262, 0.1524, 0.1698 and 0.3283: it overestimates at large angles.  A
 * bridge solves at 0.999 of the limit (with P > 0) and none at 1.001. */
static void test_stability_limit_large_angle(void **state)
{
    (void)state;
    /* theta, V*, independent limit, tolerance: at theta = 30 the fold and
     * the branch point are 1.5e-5 apart in d and the library's lies 3.8e-7
     * (relative) below the independent fold */
    static const double cases[][4] = {
        {30, 1e-3, 0.124460093, 1e-6}, {60, 1e-3, 0.143632845, 1e-7},
        {80, 1e-3, 0.147287946, 1e-7}, {60, 1e-2, 0.313424566, 1e-7},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double th = cases[i][0], V = cases[i][1];
        pendular_ncase nc = {1, 0, V, th, th};
        double d = 0;
        pendular_error e = {0};
        assert_int_equal(YL.limit(&nc, NULL, 1e-10, &d, &e), PENDULAR_OK);
        assert_rel(d, cases[i][2], cases[i][3]);
        if (th < 60) continue;
        pendular_nresult o;
        solve_n(1, 0.999 * d, V, th, th, 0, NULL, &o);
        assert_true(o.pressure > 0);
        nc.separation = 1.001 * d;
        assert_int_equal(YL.solve(&nc, NULL, 1e-8, NULL, &o, &e), PENDULAR_ENOBRIDGE);
    }
}

/* End to end through pendular_force: rupture "model" uses the stability
 * limit; labels may come in either order. */
static void test_physical_api(void **state)
{
    (void)state;
    pendular_options o = pendular_options_default();
    o.model = "young-laplace";
    o.rupture = "model";
    pendular_case c = {19e-6, 35e-6, 0.1e-6, 0.2e-18, 10.0, 10.0, 27.5e-3};
    pendular_result a, b;
    assert_int_equal(pendular_force(&c, &o, &a), PENDULAR_OK);
    double t = c.radius_a;
    c.radius_a = c.radius_b;
    c.radius_b = t;
    assert_int_equal(pendular_force(&c, &o, &b), PENDULAR_OK);
    assert_rel(a.force, b.force, 1e-12);
    assert_true(a.force > 0 && a.rupture_distance > c.separation);
    assert_string_equal(a.model, "young-laplace");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_contact_oracle),      cmocka_unit_test(test_apart_oracle),
        cmocka_unit_test(test_catenoid),            cmocka_unit_test(test_unit_suction),
        cmocka_unit_test(test_unequal_oracle),      cmocka_unit_test(test_first_integral_agrees),
        cmocka_unit_test(test_tolerance_delivered), cmocka_unit_test(test_warm_start),
        cmocka_unit_test(test_derjaguin_limit),     cmocka_unit_test(test_angle_exchange),
        cmocka_unit_test(test_stability_limit),     cmocka_unit_test(test_physical_api),
        cmocka_unit_test(test_hard_cases),          cmocka_unit_test(test_stability_limit_large_angle),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
