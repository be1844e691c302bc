/*
 * test_auto.c — model "auto" and the error bounds (lib/auto_bounds.c): on
 * 10^4 fresh random cases (tests/data/auto_refs.csv: seed 3 of
 * tests/autocases.h, the bounds were fitted on seed 1) auto at max_error =
 * 0.1, 0.01, 1e-3 and 1e-6 is within max_error of young-laplace in every
 * case it answers, never gives a force where young-laplace has no stable
 * bridge, and answers most cases; the file's references where young-laplace
 * did not converge and a few others are recomputed (the file is current);
 * the chosen model is the same for the swapped and the rescaled case; the
 * option's bounds and auto's refusal of a tolerance; the shipped limit
 * table is ylt_limit_of's.
 */
#include "testutil.h"

#include "auto.h"
#include "autocases.h"
#include "datafile.h"
#include "model.h"

#define NREF 10000
#define NRECOMPUTE 6

/* One line of tests/data/auto_refs.csv (its header says what they are). */
typedef struct {
    pendular_ncase nc;
    int ref_status, yl_status;
    double ref_force, yl_force;
} ref_case;

/* read_refs: the reference file into cs (at most cap); the count, or -1. */
static int read_refs(ref_case *cs, int cap)
{
    char path[512], line[512];
    FILE *f = fopen(data_path("auto_refs.csv", path, sizeof path), "r");
    int n = 0;
    if (!f) {
        perror(path);
        return -1;
    }
    while (n < cap && fgets(line, sizeof line, f)) {
        ref_case *c = &cs[n];
        if (line[0] == '#' || line[0] == 'r') continue;
        if (sscanf(line, "%lf,%lf,%lf,%lf,%lf,%d,%lf,%d,%lf", &c->nc.radius_ratio,
                   &c->nc.separation, &c->nc.volume, &c->nc.contact_angle_a,
                   &c->nc.contact_angle_b, &c->ref_status, &c->ref_force, &c->yl_status,
                   &c->yl_force) != 9) {
            fprintf(stderr, "%s: bad line %d\n", path, n + 1);
            fclose(f);
            return -1;
        }
        n++;
    }
    fclose(f);
    return n;
}

/* solved: status and force (0 when ruptured) of nc under o. */
static int solved(const pendular_ncase *nc, const pendular_options *o, double *force)
{
    pendular_nresult out;
    pendular_error e;
    pendular_status st = pendular_solve(nc, o, NULL, &out, &e);
    *force = out.ruptured ? 0.0 : out.force;
    return (int)st;
}

/* recompute_matches: 1 if young-laplace gives today what line c of the file
 * says (the same status and the force to 1e-9, at 1e-10 and, where the
 * reference converged, at the default tolerance). */
static int recompute_matches(const ref_case *c)
{
    pendular_options ref = pendular_options_default(), yl = pendular_options_default();
    double fr, fy;
    ref.model = yl.model = "young-laplace";
    ref.tolerance = 1e-10;
    if (solved(&c->nc, &ref, &fr) != c->ref_status || !(rel_diff(fr, c->ref_force) <= 1e-9))
        return 0;
    if (c->ref_status != PENDULAR_OK && c->ref_status != PENDULAR_ENOBRIDGE) return 1;
    return solved(&c->nc, &yl, &fy) == c->yl_status && rel_diff(fy, c->yl_force) <= 1e-9;
}

/* The file is what young-laplace gives today: every line where the
 * reference did not converge (where work on young-laplace's robustness
 * shows first; they fail fast) and NRECOMPUTE / 2 lines of each other
 * status (a bridge, none), spread over the file, recomputed; and every
 * case is drawn again from tests/autocases.h. */
static void test_refs_current(void **state)
{
    (void)state;
    static ref_case cs[NREF];
    int n = read_refs(cs, NREF);
    assert_int_equal(n, NREF);
    unsigned long long seed = autocase_seed(3);
    for (int i = 0; i < NREF; i++) {
        pendular_ncase nc = autocase_draw(&seed);
        if (memcmp(&nc, &cs[i].nc, sizeof nc) != 0)
            fail_msg("tests/data/auto_refs.csv's case %d is not tests/autocases.h's draw today "
                     "(the distribution, or the young-laplace-table's limit it uses, changed): "
                     "regenerate it with make autorefs",
                     i);
    }
    int picked[2] = {0, 0}, failed = 0;
    for (int j = 0; j < NREF; j++) {
        int i = (j * 1777 + 13) % NREF, st = cs[i].ref_status;
        int k = st == PENDULAR_OK ? 0 : st == PENDULAR_ENOBRIDGE ? 1 : -1;
        if (k >= 0 && picked[k] >= NRECOMPUTE / 2) continue;
        if (k >= 0) picked[k]++;
        else failed++;
        if (!recompute_matches(&cs[i]))
            fail_msg("tests/data/auto_refs.csv is not what young-laplace gives today (its "
                     "case %d, reference status %d): regenerate it with make autorefs",
                     i, cs[i].ref_status);
    }
    print_message("recomputed %d lines with a reference and %d without (young-laplace did not "
                  "converge)\n", picked[0] + picked[1], failed);
}

/* On the NREF cases of the file, at each max_error: where auto answers it
 * is within max_error of young-laplace at 1e-10 and its reported bound is
 * <= max_error; it never gives a force where young-laplace has no stable
 * bridge, nor says "no bridge" where it has one; it answers most cases.
 * Where auto chooses young-laplace, its answer is the file's (young-laplace
 * at the default tolerance, recomputed in part by test_refs_current): 10^4
 * young-laplace solves would take a quarter of an hour. */
static void test_within_max_error(void **state)
{
    (void)state;
    static const double levels[] = {0.1, 0.01, 1e-3, 1e-6};
    enum { NL = 4 };
    static ref_case cs[NREF];
    int n = read_refs(cs, NREF);
    assert_int_equal(n, NREF);
    int answered[NL] = {0}, refused[NL] = {0}, skipped = 0, used[NL][AUTO_NMODEL] = {{0}};
    int yl_failed[NL] = {0}, self[NL] = {0}, bad = 0;
    double worst[NL] = {0};
    for (int i = 0; i < n; i++) {
        const ref_case *c = &cs[i];
        const pendular_ncase *nc = &c->nc;
        if (c->ref_status != PENDULAR_OK && c->ref_status != PENDULAR_ENOBRIDGE) {
            skipped++;
            continue;
        }
        int bridge = c->ref_status == PENDULAR_OK && c->ref_force != 0.0;
        for (int l = 0; l < NL; l++) {
            pendular_options o = pendular_options_default();
            o.model = "auto";
            o.max_error = levels[l];
            double bound, fa;
            const char *m = pendular_answer(nc, &o, &bound, NULL);
            int sa;
            if (m && strcmp(m, "young-laplace") == 0) {
                sa = c->yl_status;
                fa = c->yl_force;
            } else {
                sa = solved(nc, &o, &fa);
            }
            int yl = m && strcmp(m, "young-laplace") == 0;
            if (sa != PENDULAR_OK) {
                if (bridge && sa == PENDULAR_ENOBRIDGE) {
                    print_message("case %d: auto (%s) says no bridge where young-laplace at "
                                  "1e-10 has one\n", i, m ? m : "-");
                    if (yl) self[l]++;
                    else bad++;
                }
                if (!bridge && sa == PENDULAR_ENOBRIDGE) answered[l]++; /* agreed: none */
                else if (m) yl_failed[l]++; /* the chosen model did not converge */
                else refused[l]++;
                continue;
            }
            double err = bridge ? fabs(fa / c->ref_force - 1.0) : (fa == 0.0 ? 0.0 : HUGE_VAL);
            if (!(err <= levels[l])) {
                print_message("case %d, max_error %g: auto (%s, bound %g) is %.3g off "
                              "(reference %s): r=%.17g d=%.17g V=%.17g ta=%.17g tb=%.17g\n",
                              i, levels[l], m, bound, err, bridge ? "a bridge" : "no bridge",
                              nc->radius_ratio, nc->separation, nc->volume,
                              nc->contact_angle_a, nc->contact_angle_b);
                if (yl && (bridge != (fa != 0.0))) self[l]++;
                else bad++;
                continue;
            }
            assert_true(bound >= 0.0 && bound <= levels[l]);
            worst[l] = fmax(worst[l], err);
            used[l][pendular_auto_index(m)]++;
            answered[l]++;
        }
    }
    for (int l = 0; l < NL; l++) {
        print_message("max_error %g: %d answered (worst %.2e), %d refused, %d where the chosen "
                      "model failed; chose",
                      levels[l], answered[l], worst[l], refused[l], yl_failed[l]);
        for (int k = 0; k < AUTO_NMODEL; k++)
            if (used[l][k]) print_message(" %s %d", pendular_auto_models[k], used[l][k]);
        print_message("; young-laplace itself disagreeing with the reference on the bridge's "
                      "existence %d\n", self[l]);
        assert_true(answered[l] > (n - skipped) * 9 / 10);
        assert_true(self[l] <= 2);
    }
    print_message("%d of %d cases skipped (the reference did not converge)\n", skipped, n);
    assert_int_equal(bad, 0);
}

/* The same model and force for the caller's labels swapped and for the
 * case scaled by 1000 (regions are normalised; a case exactly on a region's
 * edge, such as V* / r^3 = 1e-4, may round to either side when rescaled, so
 * none is used here). */
static void test_swap_and_scale(void **state)
{
    (void)state;
    static const double levels[] = {0.1, 0.01, 1e-3, 1e-6};
    pendular_case cs[] = {
        {1e-3, 0.4e-3, 2e-5, 3e-12, 15, 40, 0.072},
        {1e-3, 1e-3, 1e-6, 2e-13, 0, 0, 0.072},
        {2e-3, 0.02e-3, 1e-7, 1e-17, 70, 20, 0.03},
        {1e-3, 0.03e-3, 1e-7, 2e-15, 120, 100, 0.072}, /* the wide domain (auto.h) */
        {1e-3, 0.5e-3, 1e-5, 5e-11, 100, 140, 0.072},
    };
    for (size_t i = 0; i < sizeof cs / sizeof cs[0]; i++)
        for (int l = 0; l < 4; l++) {
            pendular_options o = pendular_options_default();
            o.model = "auto";
            o.max_error = levels[l];
            pendular_case c = cs[i], s = c, k = c;
            s.radius_a = c.radius_b;
            s.radius_b = c.radius_a;
            s.contact_angle_a = c.contact_angle_b;
            s.contact_angle_b = c.contact_angle_a;
            k.radius_a *= 1e3;
            k.radius_b *= 1e3;
            k.separation *= 1e3;
            k.volume *= 1e9;
            pendular_result a, b, m;
            pendular_status sa = pendular_force(&c, &o, &a);
            assert_int_equal(pendular_force(&s, &o, &b), sa);
            assert_int_equal(pendular_force(&k, &o, &m), sa);
            if (sa != PENDULAR_OK) continue;
            assert_string_equal(a.model, b.model);
            assert_string_equal(a.model, m.model);
            assert_true(strcmp(a.model, "auto") != 0);
            assert_rel(a.force, b.force, 1e-12);
            assert_rel(m.force, 1e3 * a.force, 1e-9);
            assert_true(a.error_bound >= 0.0 && a.error_bound <= levels[l]);
            assert_true(a.error_bound == b.error_bound && a.error_bound == m.error_bound);
        }
}

/* max_error out of range is invalid input naming it; auto refuses a
 * tolerance; the default max_error is the toroidal model's largest bound, so
 * auto by default never picks a model slower than toroidal where toroidal
 * has a bound; every answer of a model with bounds reports one. */
static void test_options_and_default(void **state)
{
    (void)state;
    pendular_case c = {1e-3, 0.5e-3, 1e-5, 1e-12, 20, 30, 0.072};
    pendular_options o = pendular_options_default();
    pendular_result r;
    o.model = "auto";
    o.max_error = 1.5;
    assert_int_equal(pendular_force(&c, &o, &r), PENDULAR_EINVAL);
    assert_string_equal(r.error.field, "max_error");
    o.max_error = -1e-3;
    assert_int_equal(pendular_force(&c, &o, &r), PENDULAR_EINVAL);
    assert_string_equal(r.error.field, "max_error");
    o.max_error = 0.0;
    o.tolerance = 1e-6;
    assert_int_equal(pendular_force(&c, &o, &r), PENDULAR_ENOTSUP);
    assert_string_equal(r.error.field, "tolerance");
    o.tolerance = 0.0;
    assert_int_equal(pendular_force(&c, &o, &r), PENDULAR_OK);
    assert_true(pendular_auto_default_max_error > 0.0);
    pendular_ncase nc;
    int sw;
    assert_int_equal(pendular_normalise(&c, &nc, &sw, NULL), PENDULAR_OK);
    int g = pendular_auto_region(&nc), tor = pendular_auto_index("toroidal");
    if (pendular_auto_bound(tor, g) >= 0.0 && isfinite(pendular_auto_bound(tor, g)))
        assert_true(pendular_auto_index(r.model) <= tor);
    pendular_options t = pendular_options_default();
    assert_int_equal(pendular_force(&c, &t, &r), PENDULAR_OK);
    double b = pendular_auto_bound(tor, g);
    assert_true(r.error_bound == (isfinite(b) ? b : -1.0));
}

/* The limit table shipped in lib/auto_bounds.c is the one ylt_limit_of
 * gives today (else `make bounds` has not been run since the
 * young-laplace-table changed), and it holds values: the box is not empty. */
static void test_limit_table_current(void **state)
{
    (void)state;
    static float q[AUTO_NQ];
    int held = 0;
    pendular_auto_sample_q(q);
    for (int k = 0; k < AUTO_NQ; k++) {
        if (q[k] != pendular_auto_limit_q[k])
            fail_msg("lib/auto_bounds.c's limit table differs from ylt_limit_of at node %d "
                     "(%.9g, now %.9g): regenerate it with make bounds",
                     k, (double)pendular_auto_limit_q[k], (double)q[k]);
        held += q[k] > 0.0f;
    }
    assert_true(held > AUTO_NQ / 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_refs_current),
        cmocka_unit_test(test_within_max_error),
        cmocka_unit_test(test_limit_table_current),
        cmocka_unit_test(test_swap_and_scale),
        cmocka_unit_test(test_options_and_default),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
