/*
 * test_scene.c — scenes of many spheres (lib/scene.c): the bridges found by
 * the cell grid equal a brute-force O(N^2) search with Lian's rupture
 * distance on random scenes (overlaps included); every bridge's force is
 * pendular_force's for the same pair, bit for bit; the net forces sum to
 * zero; the viscous force and the hysteresis angles per pair; the solver
 * callback; the default solver's fast path against pendular_force_moving;
 * model auto's choice per bridge; every rupture criterion against a
 * brute-force check of each pair's own distance, and the reach of "model"
 * on a grid; the effects; bad scenes naming the element at fault; and a
 * 10^4-particle scene, also solved on four threads (short enough for make
 * asan: `make asan TESTS="test_scene test_scene_json test_scene_http"`).
 */
#include "testutil.h"

#include "pendular_scene.h"

/* rnd: a uniform number in [0, 1) from a 64-bit LCG (fixed seeds). */
static double rnd(uint64_t *s)
{
    *s = *s * 6364136223846793005u + 1442695040888963407u;
    return (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

/* random_particles: n spheres of radius R0 (1 +- 0.5) in a cube holding
 * them at a volume fraction phi (random centres, so some overlap), each
 * with its own contact angle when angles is 1. */
static pendular_particle *random_particles(size_t n, double R0, double phi, int angles,
                                           uint64_t seed)
{
    pendular_particle *p = calloc(n, sizeof *p);
    double side = cbrt((double)n * 4.0 / 3.0 * M_PI * R0 * R0 * R0 / phi);
    for (size_t i = 0; i < n; i++) {
        p[i].id = (long long)(1000 + 7 * i);
        for (int k = 0; k < 3; k++) p[i].position[k] = side * rnd(&seed);
        p[i].radius = R0 * (0.5 + rnd(&seed));
        if (angles) {
            p[i].has_contact_angle = 1;
            p[i].contact_angle = 40.0 * rnd(&seed);
        }
    }
    return p;
}

/* base_scene: a volume_per_bridge scene of the given particles. */
static pendular_scene base_scene(const pendular_particle *p, size_t n, double V)
{
    pendular_scene s;
    memset(&s, 0, sizeof s);
    s.particles = p;
    s.n_particles = n;
    s.volume_per_bridge = V;
    s.surface_tension = 0.072;
    s.contact_angle = 10.0;
    s.options = pendular_options_default();
    return s;
}

/* angle_of: particle i's angle in the scene (its own or the default). */
static double angle_of(const pendular_scene *s, size_t i)
{
    return s->particles[i].has_contact_angle ? s->particles[i].contact_angle : s->contact_angle;
}

/* brute_bridges: the number of pairs with gap <= Lian's rupture distance
 * (1 + theta_mean/2) V^(1/3), by testing all N^2/2 pairs; marks[] (n*n
 * bytes, or NULL) gets 1 for each. */
static size_t brute_bridges(const pendular_scene *s, unsigned char *marks)
{
    size_t n = s->n_particles, count = 0;
    double reach_max = 2 * cbrt(s->volume_per_bridge); /* (1 + pi/4) < 2 */
    for (size_t i = 0; i < n; i++)
        for (size_t j = i + 1; j < n; j++) {
            const pendular_particle *a = &s->particles[i], *b = &s->particles[j];
            double d2 = 0, far = a->radius + b->radius + reach_max;
            for (int k = 0; k < 3; k++)
                d2 += (b->position[k] - a->position[k]) * (b->position[k] - a->position[k]);
            if (d2 > far * far) continue; /* beyond any rupture distance */
            double gap = sqrt(d2) - a->radius - b->radius;
            double tm = 0.5 * (angle_of(s, i) + angle_of(s, j)) * M_PI / 180.0;
            if (gap <= (1 + tm / 2) * cbrt(s->volume_per_bridge)) {
                count++;
                if (marks) marks[i * n + j] = 1;
            }
        }
    return count;
}

/* run: pendular_scene_run with the default solver; fails unless it succeeds. */
static void run(const pendular_scene *s, pendular_scene_result *r)
{
    pendular_status st = pendular_scene_run(s, NULL, NULL, r);
    if (st != PENDULAR_OK) fail_msg("scene: status %d: %s", st, r->error.message);
}

/* check_net_zero: the net forces sum to zero (to rounding of the sum). */
static void check_net_zero(const pendular_scene *s, const pendular_scene_result *r)
{
    double sum[3] = {0, 0, 0}, mag = 0;
    for (size_t i = 0; i < s->n_particles; i++)
        for (int k = 0; k < 3; k++) {
            sum[k] += r->net[i][k];
            mag += fabs(r->net[i][k]);
        }
    assert_true(mag > 0);
    for (int k = 0; k < 3; k++)
        if (!(fabs(sum[k]) <= 1e-12 * mag)) fail_msg("net sum %g vs scale %g", sum[k], mag);
}

/* Random scenes: the grid finds exactly the brute-force bridges, with their
 * separations; each force is pendular_force's; net forces sum to zero. */
static void test_against_brute_force(void **state)
{
    (void)state;
    for (uint64_t seed = 1; seed <= 6; seed++) {
        size_t n = 150 + 50 * (size_t)seed;
        double R0 = 1e-4, V = 2e-15 * (double)seed;
        pendular_particle *p = random_particles(n, R0, 0.1 + 0.05 * (double)seed, seed % 2, seed);
        pendular_scene s = base_scene(p, n, V);
        unsigned char *marks = calloc(n * n, 1);
        size_t want = brute_bridges(&s, marks);
        pendular_scene_result r;
        run(&s, &r);
        assert_true(want > n / 4); /* the scene has plenty of bridges */
        assert_int_equal(r.n_pairs, want);
        assert_int_equal(r.bridges_solved, want);
        assert_true(r.pairs_examined >= want);
        assert_true(r.pairs_examined < n * (n - 1) / 2); /* not all pairs */
        size_t contacts = 0;
        for (size_t k = 0; k < r.n_pairs; k++) {
            const pendular_scene_pair *q = &r.pairs[k];
            assert_true(q->a < q->b);
            assert_int_equal(marks[q->a * n + q->b], 1);
            marks[q->a * n + q->b] = 2; /* found once */
            contacts += (size_t)q->contact;
            assert_int_equal(q->contact, q->separation < 0);
            /* the same pair through pendular_force */
            pendular_case c = {p[q->a].radius, p[q->b].radius, fmax(q->separation, 0), V,
                               angle_of(&s, q->a), angle_of(&s, q->b), 0.072};
            pendular_result one;
            assert_int_equal(pendular_force(&c, NULL, &one), PENDULAR_OK);
            assert_true(one.force == q->force);
            assert_true(q->force > 0);
            assert_false(q->ruptured);
        }
        assert_true(contacts > 0); /* overlaps were exercised */
        check_net_zero(&s, &r);
        assert_int_equal(r.effects, PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_RUPTURE |
                                        PENDULAR_EFFECT_WETTING);
        pendular_scene_free(&r);
        free(marks);
        free(p);
    }
}

/* Hydrophobic particles (contact angles to 180, as /force takes them): a
 * pair at 100/150 degrees is the toroidal model's force for that pair, bit
 * for bit, and repulsive at contact (90/90 at contact: F* = -2 tan(psi/2));
 * 180 is refused naming the particle's field. */
static void test_hydrophobic(void **state)
{
    (void)state;
    pendular_particle p[2] = {
        {.id = 1, .position = {0, 0, 0}, .radius = 1e-3, .has_contact_angle = 1,
         .contact_angle = 100},
        {.id = 2, .position = {2e-3, 0, 0}, .radius = 1e-3, .has_contact_angle = 1,
         .contact_angle = 150}};
    pendular_scene_bridge b[1] = {{0, 1, 1e-10}};
    pendular_scene s = base_scene(p, 2, 0);
    s.bridges = b;
    s.n_bridges = 1;
    pendular_scene_result r;
    run(&s, &r);
    assert_int_equal(r.n_pairs, 1);
    pendular_case c = {1e-3, 1e-3, 0, 1e-10, 100, 150, s.surface_tension};
    pendular_result one;
    assert_int_equal(pendular_force(&c, NULL, &one), PENDULAR_OK);
    assert_true(r.pairs[0].force == one.force);
    assert_true(one.force < 0);
    pendular_scene_free(&r);
    p[1].contact_angle = 180;
    assert_int_equal(pendular_scene_run(&s, NULL, NULL, &r), PENDULAR_EINVAL);
    assert_string_equal(r.error.field, "particles[1].contact_angle");
    pendular_scene_free(&r);
}

/* The net force on a particle is the sum of its bridges' forces along the
 * centre lines: two bridges at right angles, computed by hand. */
static void test_net_by_hand(void **state)
{
    (void)state;
    pendular_particle p[3] = {{.id = 1, .position = {0, 0, 0}, .radius = 1e-3},
                              {.id = 2, .position = {2.01e-3, 0, 0}, .radius = 1e-3},
                              {.id = 3, .position = {0, 0, 2.02e-3}, .radius = 1e-3}};
    pendular_scene_bridge b[2] = {{0, 1, 1e-10}, {0, 2, 2e-10}};
    pendular_scene s = base_scene(p, 3, 0);
    s.bridges = b;
    s.n_bridges = 2;
    s.contact_angle = 0;
    pendular_scene_result r;
    run(&s, &r);
    assert_int_equal(r.n_pairs, 2);
    pendular_case c1 = {1e-3, 1e-3, 0.01e-3, 1e-10, 0, 0, 0.072};
    pendular_case c2 = {1e-3, 1e-3, 0.02e-3, 2e-10, 0, 0, 0.072};
    pendular_result f1, f2;
    assert_int_equal(pendular_force(&c1, NULL, &f1), PENDULAR_OK);
    assert_int_equal(pendular_force(&c2, NULL, &f2), PENDULAR_OK);
    assert_rel(r.pairs[0].separation, 0.01e-3, 1e-12);
    assert_rel(r.net[0][0], f1.force, 1e-15);
    assert_rel(r.net[0][2], f2.force, 1e-15);
    assert_rel(r.net[1][0], -f1.force, 1e-15);
    assert_rel(r.net[2][2], -f2.force, 1e-15);
    assert_true(r.net[0][1] == 0 && r.net[1][2] == 0);
    assert_int_equal(r.effects, PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_RUPTURE);
    pendular_scene_free(&r);
}

/* Velocities: the separating pair uses the receding angles and feels the
 * viscous force of its relative velocity (attractive), the approaching one
 * the advancing angles and a repulsive viscous force; a ruptured explicit
 * bridge is reported with no force. */
static void test_motion_viscous_hysteresis(void **state)
{
    (void)state;
    pendular_particle p[4] = {
        {.id = 1, .position = {0, 0, 0}, .radius = 1e-3, .velocity = {-1e-3, 0, 0}},
        {.id = 2, .position = {2.01e-3, 0, 0}, .radius = 1e-3, .velocity = {1e-3, 0, 0}},
        {.id = 3, .position = {0, 2.01e-3, 0}, .radius = 1e-3, .velocity = {0, -2e-3, 0},
         .has_contact_angle_receding = 1, .contact_angle_receding = 5},
        {.id = 4, .position = {0, 0, 3e-3}, .radius = 1e-3}};
    pendular_scene_bridge b[3] = {{0, 1, 1e-10}, {0, 2, 1e-10}, {0, 3, 1e-12}};
    pendular_scene s = base_scene(p, 4, 0);
    s.bridges = b;
    s.n_bridges = 3;
    s.contact_angle = 30;
    s.has_contact_angle_receding = 1;
    s.contact_angle_receding = 12;
    s.has_velocities = 1;
    s.has_viscosity = 1;
    s.viscosity = 0.05;
    pendular_scene_result r;
    run(&s, &r);
    assert_int_equal(r.n_pairs, 3);
    const pendular_scene_pair *sep = &r.pairs[0], *app = &r.pairs[1], *far = &r.pairs[2];
    assert_rel(sep->relative_velocity, 2e-3, 1e-15);
    assert_rel(app->relative_velocity, -2e-3, 1e-15);
    assert_true(sep->contact_angle_a == 12 && sep->contact_angle_b == 12);
    assert_true(app->contact_angle_a == 30 && app->contact_angle_b == 30);
    double fv;
    pendular_error e;
    assert_int_equal(pendular_viscous_force(1e-3, 1e-3, sep->separation, 1e-10, 0.05, 2e-3, 0,
                                            &fv, &e),
                     PENDULAR_OK);
    assert_true(fv > 0);
    assert_rel(sep->force_viscous, fv, 1e-15);
    assert_rel(app->force_viscous, -fv, 1e-12);
    pendular_case cs = {1e-3, 1e-3, sep->separation, 1e-10, 12, 12, 0.072};
    pendular_result one;
    assert_int_equal(pendular_force(&cs, NULL, &one), PENDULAR_OK);
    assert_true(sep->force == one.force);
    /* net on particle 1 (index 1) from the separating bridge only */
    assert_rel(r.net[1][0], -(one.force + fv), 1e-15);
    /* gap 1 mm is beyond Lian's distance for 1e-12 m^3: ruptured, no force */
    assert_true(far->ruptured);
    assert_true(far->force == 0 && far->force_viscous == 0);
    assert_int_equal(r.bridges_solved, 2);
    assert_int_equal(r.effects, PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_RUPTURE |
                                    PENDULAR_EFFECT_WETTING | PENDULAR_EFFECT_HYSTERESIS |
                                    PENDULAR_EFFECT_VISCOUS);
    pendular_scene_free(&r);
    /* without velocities: no viscous effect, no hysteresis, advancing angles */
    s.has_velocities = 0;
    run(&s, &r);
    assert_true(r.pairs[0].contact_angle_a == 30 && r.pairs[0].force_viscous == 0);
    assert_int_equal(r.effects, PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_RUPTURE |
                                    PENDULAR_EFFECT_WETTING);
    pendular_scene_free(&r);
    /* the scene's motion instead: retract uses the receding angles */
    s.motion = PENDULAR_MOTION_RETRACT;
    run(&s, &r);
    assert_true(r.pairs[0].contact_angle_a == 12 && r.pairs[1].contact_angle_b == 5);
    assert_true(r.effects & PENDULAR_EFFECT_HYSTERESIS);
    pendular_scene_free(&r);
}

/* The callback solves every bridge and its cache hits are counted. */
typedef struct {
    size_t calls;
} counting;

static pendular_status counting_solver(void *ctx, const pendular_case *c,
                                       const pendular_dynamics *d, const pendular_options *o,
                                       pendular_result *out, int *cached)
{
    counting *k = ctx;
    *cached = (k->calls++ % 2) == 1;
    return pendular_force_moving(c, d, o, out);
}

static void test_callback(void **state)
{
    (void)state;
    size_t n = 200;
    pendular_particle *p = random_particles(n, 1e-4, 0.3, 0, 42);
    pendular_scene s = base_scene(p, n, 1e-15);
    counting k = {0};
    pendular_scene_result r;
    assert_int_equal(pendular_scene_pairs(&s, &r), PENDULAR_OK);
    size_t candidates = r.n_pairs;
    /* two halves, as two threads would */
    pendular_scene_solve(&s, &r, 0, candidates / 2, counting_solver, &k);
    pendular_scene_solve(&s, &r, candidates / 2, candidates, counting_solver, &k);
    assert_int_equal(pendular_scene_finish(&s, &r, counting_solver, &k), PENDULAR_OK);
    assert_int_equal(k.calls, candidates);
    size_t hits = 0;
    for (size_t i = 0; i < r.n_pairs; i++) hits += (size_t)r.pairs[i].cached;
    assert_int_equal(r.cache_hits, hits);
    assert_true(hits > 0);
    assert_int_equal(r.n_pairs, brute_bridges(&s, NULL));
    pendular_scene_free(&r);
    free(p);
}

/* full_solver: pendular_force_moving as a callback: the scene's full path
 * (the default solver takes the fast one). */
static pendular_status full_solver(void *ctx, const pendular_case *c, const pendular_dynamics *d,
                                   const pendular_options *o, pendular_result *out, int *cached)
{
    (void)ctx;
    *cached = 0;
    return pendular_force_moving(c, d, o, out);
}

/* same_as_full_path: s solved by the default solver (the fast path) and by
 * pendular_force_moving bridge by bridge give the same status, and the same
 * bridges with the same bits; returns the number of bridges. */
static size_t same_as_full_path(const pendular_scene *s)
{
    pendular_scene_result fast, full;
    pendular_status a = pendular_scene_run(s, NULL, NULL, &fast);
    pendular_status b = pendular_scene_run(s, full_solver, NULL, &full);
    if (a != b) fail_msg("fast path status %d (%s), full path %d (%s)", a, fast.error.message, b,
                         full.error.message);
    if (getenv("SCENE_DEBUG")) fprintf(stderr, "status %d: %s\n", a, fast.error.message);
    if (a != PENDULAR_OK) {
        assert_string_equal(fast.error.message, full.error.message);
        assert_true(fast.error.field == full.error.field ||
                    strcmp(fast.error.field, full.error.field) == 0);
    }
    assert_int_equal(fast.n_pairs, full.n_pairs);
    for (size_t k = 0; k < fast.n_pairs; k++) {
        const pendular_scene_pair *p = &fast.pairs[k], *q = &full.pairs[k];
        assert_true(p->a == q->a && p->b == q->b);
        if (!(p->force == q->force && p->force_viscous == q->force_viscous))
            fail_msg("bridge %zu: fast %.17g + %.17g, full %.17g + %.17g", k, p->force,
                     p->force_viscous, q->force, q->force_viscous);
        assert_int_equal(p->ruptured, q->ruptured);
        assert_int_equal(p->effects, q->effects);
        assert_int_equal(p->status, q->status);
        assert_string_equal(p->model, q->model);
        assert_true(p->error_bound == q->error_bound);
    }
    for (size_t i = 0; a == PENDULAR_OK && i < s->n_particles; i++)
        for (int k = 0; k < 3; k++) assert_true(fast.net[i][k] == full.net[i][k]);
    assert_int_equal(fast.effects, full.effects);
    size_t n = fast.n_pairs;
    pendular_scene_free(&fast);
    pendular_scene_free(&full);
    return n;
}

/* The default solver's fast path is pendular_force_moving bit for bit:
 * every model, the effects, explicit bridges (ruptured ones too), and
 * bridges the library refuses (the same error). */
static void test_fast_path(void **state)
{
    (void)state;
    size_t n = 300;
    pendular_particle *p = random_particles(n, 1e-4, 0.3, 1, 11);
    for (size_t i = 0; i < n; i += 3) {
        p[i].velocity[0] = 1e-3 * (double)(i % 7) - 3e-3;
        p[i].has_contact_angle_receding = i % 2;
        p[i].contact_angle_receding = 0.5 * p[i].contact_angle;
    }
    pendular_scene s = base_scene(p, n, 4e-15);
    static const char *const models[] = {NULL, "toroidal", "willett", "rabinovich",
                                         "toroidal-newton", "auto"};
    for (size_t m = 0; m < sizeof models / sizeof models[0]; m++) {
        s.options.model = models[m];
        size_t got = same_as_full_path(&s);
        if (got <= n / 4) fail_msg("model %s: %zu bridges", models[m] ? models[m] : "default", got);
    }
    s.options.model = "auto";
    s.options.max_error = 0.2;
    assert_true(same_as_full_path(&s) > n / 4);
    s.options = pendular_options_default();
    s.options.tolerance = 1e-6;
    same_as_full_path(&s);
    s.options.tolerance = 0;
    /* the effects: velocities, viscosity, receding angles, motion */
    s.has_velocities = 1;
    s.has_viscosity = 1;
    s.viscosity = 0.01;
    s.has_contact_angle_receding = 1;
    s.contact_angle_receding = 3;
    assert_true(same_as_full_path(&s) > n / 4);
    s.has_velocities = 0;
    s.motion = PENDULAR_MOTION_RETRACT;
    assert_true(same_as_full_path(&s) > n / 4);
    s.motion = PENDULAR_MOTION_NONE;
    /* explicit bridges, some beyond rupture, one overlapping pair's too */
    pendular_scene_bridge b[40];
    for (size_t k = 0; k < 40; k++) b[k] = (pendular_scene_bridge){k, k + 40, 1e-14};
    p[1].position[0] = p[41].position[0] + 1e-5; /* 0 and 40 overlap */
    s.bridges = b;
    s.n_bridges = 40;
    assert_int_equal(same_as_full_path(&s), 40);
    /* a volume beyond V/R^3 = 1 for the pair: the same error both ways */
    b[7].volume = 1e-6;
    same_as_full_path(&s);
    /* a relative velocity beyond its bound (1e6 m/s) */
    b[7].volume = 1e-14;
    s.has_velocities = 1;
    p[b[3].a].velocity[1] = 3e6;
    same_as_full_path(&s);
    free(p);
}

/* Model auto chooses per bridge: each bridge names the model pendular_force
 * chooses for its pair (same_as_full_path), its force is that model's when
 * asked for by name, its bound is within max_error, and one scene holds
 * bridges of several models. */
static void test_auto_per_bridge(void **state)
{
    (void)state;
    size_t n = 120;
    pendular_particle *p = random_particles(n, 1e-4, 0.3, 1, 5);
    pendular_scene s = base_scene(p, n, 4e-15);
    s.options.model = "auto";
    s.options.max_error = 0.1;
    assert_true(same_as_full_path(&s) > n / 4);
    pendular_scene_result r;
    run(&s, &r);
    const char *seen[8] = {NULL};
    size_t kinds = 0;
    for (size_t k = 0; k < r.n_pairs; k++) {
        const pendular_scene_pair *q = &r.pairs[k];
        assert_true(q->error_bound >= 0 && q->error_bound <= 0.1);
        pendular_case c = {p[q->a].radius, p[q->b].radius, fmax(q->separation, 0), 4e-15,
                           angle_of(&s, q->a), angle_of(&s, q->b), 0.072};
        pendular_options o = pendular_options_default();
        o.model = q->model;
        pendular_result one;
        assert_int_equal(pendular_force(&c, &o, &one), PENDULAR_OK);
        if (!(one.force == q->force)) fail_msg("bridge %zu (%s): %.17g, by name %.17g", k, q->model,
                                               q->force, one.force);
        size_t j = 0;
        while (j < kinds && strcmp(seen[j], q->model) != 0) j++;
        if (j == kinds && kinds < 8) seen[kinds++] = q->model;
    }
    if (kinds < 2) fail_msg("auto chose only %s", kinds ? seen[0] : "nothing");
    pendular_scene_free(&r);
    /* a model by name: every bridge names it, no bound computed */
    s.options.model = "willett";
    run(&s, &r);
    for (size_t k = 0; k < r.n_pairs; k++) {
        assert_string_equal(r.pairs[k].model, "willett");
        assert_true(r.pairs[k].error_bound == -1);
    }
    pendular_scene_free(&r);
    free(p);
}

/* own_distance: pair (i, j)'s own rupture distance (m) under s's options,
 * from the library's pendular_rupture_distance on its normalised case. */
static double own_distance(const pendular_scene *s, size_t i, size_t j)
{
    const pendular_particle *a = &s->particles[i], *b = &s->particles[j];
    pendular_case c = {a->radius, b->radius, 0, s->volume_per_bridge, angle_of(s, i),
                       angle_of(s, j), s->surface_tension};
    pendular_ncase nc;
    pendular_error e;
    double d;
    assert_int_equal(pendular_normalise(&c, &nc, NULL, &e), PENDULAR_OK);
    if (pendular_rupture_distance(&nc, &s->options, &d, &e) != PENDULAR_OK)
        fail_msg("pair %zu-%zu: %s", i, j, e.message);
    return d * fmax(a->radius, b->radius);
}

/* brute_own: the pairs (marks[i*n+j] = 1) whose gap is within their own
 * rupture distance, testing every pair; their number. */
static size_t brute_own(const pendular_scene *s, unsigned char *marks)
{
    size_t n = s->n_particles, count = 0;
    for (size_t i = 0; i < n; i++)
        for (size_t j = i + 1; j < n; j++) {
            const pendular_particle *a = &s->particles[i], *b = &s->particles[j];
            double d2 = 0;
            for (int k = 0; k < 3; k++)
                d2 += (b->position[k] - a->position[k]) * (b->position[k] - a->position[k]);
            double gap = sqrt(d2) - a->radius - b->radius;
            if (fmax(gap, 0) / fmax(a->radius, b->radius) <=
                own_distance(s, i, j) / fmax(a->radius, b->radius)) {
                marks[i * n + j] = 1;
                count++;
            }
        }
    return count;
}

/* Every rupture criterion with volume_per_bridge: the grid finds exactly the
 * pairs within their own rupture distance (brute force over all pairs),
 * with radii spread by 3 (the willett and model distances depend on them)
 * and angles 0-40 deg. */
static void test_every_criterion(void **state)
{
    (void)state;
    static const struct {
        const char *model, *rupture;
        size_t n;
    } runs[] = {{NULL, "lian", 300},  {NULL, "willett", 300},          {NULL, "model", 150},
                {"willett", "willett", 300}, {"young-laplace", "model", 24}};
    for (size_t t = 0; t < sizeof runs / sizeof runs[0]; t++) {
        size_t n = runs[t].n;
        pendular_particle *p = random_particles(n, 1e-4, n < 100 ? 0.35 : 0.25, 1, 100 + t);
        pendular_scene s = base_scene(p, n, 5e-15);
        s.options.model = runs[t].model;
        s.options.rupture = runs[t].rupture;
        unsigned char *marks = calloc(n * n, 1);
        size_t want = brute_own(&s, marks);
        pendular_scene_result r;
        run(&s, &r);
        if (r.n_pairs != want)
            fail_msg("%s/%s: %zu bridges, brute force %zu", runs[t].model ? runs[t].model : "default",
                     runs[t].rupture, r.n_pairs, want);
        assert_true(want > n / 8);
        for (size_t k = 0; k < r.n_pairs; k++) {
            assert_int_equal(marks[r.pairs[k].a * n + r.pairs[k].b], 1);
            assert_false(r.pairs[k].ruptured);
        }
        pendular_scene_free(&r);
        free(marks);
        free(p);
    }
    /* the criteria differ here: lian, willett and the toroidal limit find
       different numbers of bridges in the same scene */
    size_t n = 300, found[3];
    pendular_particle *p = random_particles(n, 1e-4, 0.25, 1, 100);
    pendular_scene s = base_scene(p, n, 5e-15);
    const char *crit[3] = {"lian", "willett", "model"};
    for (int c = 0; c < 3; c++) {
        s.options.rupture = crit[c];
        pendular_scene_result r;
        run(&s, &r);
        found[c] = r.n_pairs;
        pendular_scene_free(&r);
    }
    assert_true(found[0] != found[1] && found[1] != found[2] && found[0] != found[2]);
    free(p);
}

/* The reach of rupture "model" (scene.c's reach_of) is the limit between two
 * spheres of the smallest radius at the larger angle on both: on a grid of
 * radii (ratios to 10), angle pairs and volumes, no pair's limit exceeds it,
 * for every model with a limit of its own. */
static void test_model_reach_bound(void **state)
{
    (void)state;
    static const char *const models[] = {"toroidal", "toroidal-newton", "young-laplace",
                                         "young-laplace-table"};
    for (size_t m = 0; m < sizeof models / sizeof models[0]; m++) {
        /* toroidal-newton's limit is toroidal's (the same equations), the
           young-laplace ones cost milliseconds: a coarser grid for them */
        int coarse = m >= 1;
        pendular_options o = pendular_options_default();
        o.model = models[m];
        o.rupture = "model";
        size_t checked = 0;
        for (double V = 1e-18; V <= 1e-13; V *= coarse ? 1e4 : 10)
            for (double ra = 20e-6; ra <= 200e-6; ra *= coarse ? 3.2 : 1.6)
                for (double rb = ra; rb <= 200e-6; rb *= coarse ? 3.2 : 1.6)
                    for (double ta = 0; ta < 89; ta += coarse ? 25 : 8.5)
                        for (double tb = 0; tb <= ta; tb += coarse ? 25 : 8.5) {
                            pendular_case c = {ra, rb, 0, V, ta, tb, 0.072};
                            pendular_case w = {ra, ra, 0, V, ta, ta, 0.072};
                            pendular_ncase nc, nw;
                            double d, dw;
                            if (pendular_normalise(&c, &nc, NULL, NULL) ||
                                pendular_normalise(&w, &nw, NULL, NULL) ||
                                pendular_rupture_distance(&nc, &o, &d, NULL) ||
                                pendular_rupture_distance(&nw, &o, &dw, NULL))
                                continue; /* outside the model's domain */
                            checked++;
                            if (!(d * rb <= dw * ra * (1 + 1e-6)))
                                fail_msg("%s: V %g radii %g %g angles %g %g: limit %.9g m above "
                                         "the bound %.9g m",
                                         models[m], V, ra, rb, ta, tb, d * rb, dw * ra);
                        }
        if (checked < (coarse ? 30u : 1000u)) fail_msg("%s: only %zu cases", models[m], checked);
    }
}

/* expect_error: the scene fails with status st naming field. */
static void expect_error(const pendular_scene *s, pendular_status st, const char *field)
{
    pendular_scene_result r;
    pendular_status got = pendular_scene_run(s, NULL, NULL, &r);
    if (got != st) fail_msg("want status %d for %s, got %d (%s)", st, field, got, r.error.message);
    if (!r.error.field || strcmp(r.error.field, field) != 0)
        fail_msg("want field %s, got %s (%s)", field, r.error.field ? r.error.field : "(none)",
                 r.error.message);
    assert_int_equal(r.n_pairs, 0);
    pendular_scene_free(&r);
}

/* Bad scenes: the element and field at fault are named. */
static void test_bad_scenes(void **state)
{
    (void)state;
    size_t n = 30;
    pendular_particle *p = random_particles(n, 1e-4, 0.3, 0, 7);
    pendular_scene s = base_scene(p, n, 1e-15);
    p[17].position[1] = NAN;
    expect_error(&s, PENDULAR_EINVAL, "particles[17].position");
    p[17].position[1] = 0;
    p[4].radius = -1;
    expect_error(&s, PENDULAR_EINVAL, "particles[4].radius");
    p[4].radius = 1e-4;
    p[9].id = p[3].id;
    expect_error(&s, PENDULAR_EINVAL, "particles[9].id");
    p[9].id = -5;
    p[2].has_contact_angle = 1;
    p[2].contact_angle = 180; /* [0, 180) */
    expect_error(&s, PENDULAR_EINVAL, "particles[2].contact_angle");
    p[2].contact_angle = 20;
    s.has_velocities = 1;
    p[5].velocity[2] = INFINITY;
    expect_error(&s, PENDULAR_EINVAL, "particles[5].velocity");
    p[5].velocity[2] = 0;
    s.surface_tension = 0;
    expect_error(&s, PENDULAR_EINVAL, "surface_tension");
    s.surface_tension = 0.072;
    s.volume_per_bridge = 0;
    expect_error(&s, PENDULAR_EINVAL, "volume_per_bridge");
    /* a volume the solver's domain does not take: named with the pair */
    s.volume_per_bridge = 1e-9; /* V / R^3 > 1 */
    expect_error(&s, PENDULAR_EINVAL, "volume_per_bridge");
    s.volume_per_bridge = 1e-15;
    s.options.rupture = "model"; /* a model without a limit of its own */
    s.options.model = "rabinovich";
    expect_error(&s, PENDULAR_ENOTSUP, "rupture");
    s.options.rupture = NULL;
    s.options.model = "nonesuch";
    expect_error(&s, PENDULAR_EINVAL, "model");
    s.options.model = NULL;
    pendular_scene_bridge b[2] = {{0, 1, 1e-15}, {3, 3, 1e-15}};
    s.bridges = b;
    s.n_bridges = 2;
    expect_error(&s, PENDULAR_EINVAL, "bridges[1].b");
    b[1].b = 99;
    expect_error(&s, PENDULAR_EINVAL, "bridges[1].b");
    b[1].b = 4;
    b[1].volume = -1;
    expect_error(&s, PENDULAR_EINVAL, "bridges[1].volume");
    b[1].volume = 1e-3;
    expect_error(&s, PENDULAR_EINVAL, "bridges[1].volume");
    /* the same pair twice, in either order: its force would count twice */
    pendular_scene_bridge twice[3] = {{0, 1, 1e-15}, {2, 5, 1e-15}, {1, 0, 2e-15}};
    s.bridges = twice;
    s.n_bridges = 3;
    expect_error(&s, PENDULAR_EINVAL, "bridges[2]");
    s.bridges = b;
    s.n_bridges = 2;
    p[4].position[0] = p[3].position[0];
    p[4].position[1] = p[3].position[1];
    p[4].position[2] = p[3].position[2];
    b[1].volume = 1e-15;
    expect_error(&s, PENDULAR_EINVAL, "bridges[1].b");
    s.n_bridges = 0;
    expect_error(&s, PENDULAR_EINVAL, "particles[4].position");
    free(p);
}

/* Scenes with no or one particle, or no bridge in reach, are empty. */
static void test_empty(void **state)
{
    (void)state;
    pendular_particle p[2] = {{.id = 1, .radius = 1e-3}, {.id = 2, .position = {1, 0, 0}, .radius = 1e-3}};
    for (size_t n = 0; n <= 2; n++) {
        pendular_scene s = base_scene(p, n, 1e-12);
        pendular_scene_result r;
        run(&s, &r);
        assert_int_equal(r.n_pairs, 0);
        assert_int_equal(r.bridges_solved, 0);
        assert_int_equal(r.effects, PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_RUPTURE);
        pendular_scene_free(&r);
    }
}

/* 10^4 particles: the grid against brute force, net forces zero; solved on
 * four threads at once, the same bits as on one. */
static void test_ten_thousand(void **state)
{
    (void)state;
    size_t n = 10000;
    pendular_particle *p = random_particles(n, 5e-5, 0.25, 1, 2026);
    pendular_scene s = base_scene(p, n, 2e-16);
    pendular_scene_result r, t;
    run(&s, &r);
    assert_int_equal(r.n_pairs, brute_bridges(&s, NULL));
    assert_true(r.n_pairs > n);
    assert_true(r.pairs_examined < 40 * n);
    check_net_zero(&s, &r);
    assert_int_equal(pendular_scene_pairs(&s, &t), PENDULAR_OK);
    assert_int_equal(pendular_scene_solve_all(&s, &t, 4, NULL, NULL), 4);
    assert_int_equal(pendular_scene_finish(&s, &t, NULL, NULL), PENDULAR_OK);
    assert_int_equal(t.n_pairs, r.n_pairs);
    for (size_t k = 0; k < r.n_pairs; k++) assert_true(t.pairs[k].force == r.pairs[k].force);
    pendular_scene_free(&t);
    pendular_scene_free(&r);
    free(p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_against_brute_force),
        cmocka_unit_test(test_net_by_hand),
        cmocka_unit_test(test_hydrophobic),
        cmocka_unit_test(test_motion_viscous_hysteresis),
        cmocka_unit_test(test_callback),
        cmocka_unit_test(test_fast_path),
        cmocka_unit_test(test_auto_per_bridge),
        cmocka_unit_test(test_every_criterion),
        cmocka_unit_test(test_model_reach_bound),
        cmocka_unit_test(test_bad_scenes),
        cmocka_unit_test(test_empty),
        cmocka_unit_test(test_ten_thousand),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
