/*
 * bounds.c — measures every model's error against young-laplace on fresh
 * random cases (fixed seed, on no grid) and writes the error bounds per
 * region (auto.h), the limit table that places the cases in the regions and
 * the per-model figures as a C file: `make bounds` writes lib/auto_bounds.c
 * with it; `make bench` runs it into the bench directory and says whether
 * the shipped bounds still held on this run; `make autorefs` writes the
 * reference file of tests/test_auto.c with it (REFCSV).
 *
 * THE CASES: tests/autocases.h (seed 1 fits the shipped bounds).
 * Reference: young-laplace at tolerance 1e-10 (rupture "lian"); a case where
 * the reference does not converge is dropped (counted, per region).  Per
 * model and case: error |F/F_ref - 1| when both answer; infinite when the
 * model gives a force where young-laplace has no stable bridge, or fails
 * (other than not_supported) where young-laplace has one.  The solves run
 * on BOUNDS_THREADS threads (default 2).
 *
 * TIMING: afterwards, on one thread, on the first 400 cases each model
 * answers, pendular_solve is timed as in accuracy.c (repeated for >= 20 us,
 * at most 2000 calls).
 *
 * REFCSV: one line per case: the normalised case, then the status and
 * force of young-laplace at 1e-10 (the reference) and at its default
 * tolerance (as auto runs it), each number printed to round-trip (%.17g).
 *
 * Usage: bounds OUTFILE [CASES] [SEED] [REFCSV]   (defaults 6000, 1; OUTFILE
 * "-": none)
 */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "auto.h"
#include "autocases.h"
#include "benchutil.h"
#include "model.h"

#define NTIME 400

/* One case and what every model answered. */
typedef struct {
    pendular_ncase nc;
    pendular_status sr, sm[AUTO_NMODEL];
    int rr, rm[AUTO_NMODEL]; /* ruptured */
    double fr, fm[AUTO_NMODEL];
} run_case;

typedef struct {
    run_case *cs;
    int n, next;
    pthread_mutex_t lock;
    double t0;
} work;

/* solve_case: the reference and every model on c. */
static void solve_case(run_case *c)
{
    pendular_options ref = pendular_options_default();
    pendular_nresult out;
    pendular_error e;
    ref.model = "young-laplace";
    ref.tolerance = 1e-10;
    c->sr = pendular_solve(&c->nc, &ref, NULL, &out, &e);
    c->fr = out.force;
    c->rr = out.ruptured;
    for (int m = 0; m < AUTO_NMODEL; m++) {
        pendular_options o = pendular_options_default();
        o.model = pendular_auto_models[m];
        c->sm[m] = c->sr == PENDULAR_OK || c->sr == PENDULAR_ENOBRIDGE
                       ? pendular_solve(&c->nc, &o, NULL, &out, &e)
                       : PENDULAR_ENOTSUP;
        c->fm[m] = out.force;
        c->rm[m] = out.ruptured;
    }
}

/* worker: solve the cases of w, the next unsolved one at a time. */
static void *worker(void *arg)
{
    work *w = arg;
    for (;;) {
        pthread_mutex_lock(&w->lock);
        int i = w->next++;
        pthread_mutex_unlock(&w->lock);
        if (i >= w->n) return NULL;
        solve_case(&w->cs[i]);
        if (i % 1000 == 999)
            fprintf(stderr, "bounds: %d cases, %.0f s\n", i + 1, (now_ns() - w->t0) * 1e-9);
    }
}

/* time_solve: mean ns per pendular_solve of nc under o. */
static double time_solve(const pendular_ncase *nc, const pendular_options *o)
{
    pendular_nresult out;
    pendular_error e;
    double t0 = now_ns();
    pendular_solve(nc, o, NULL, &out, &e);
    double t1 = now_ns();
    int reps = (int)fmin(2000.0, fmax(1.0, 20000.0 / fmax(t1 - t0, 1.0)));
    t0 = now_ns();
    for (int i = 0; i < reps; i++) pendular_solve(nc, o, NULL, &out, &e);
    return (now_ns() - t0) / reps;
}

/* error_of: model m's error on c (see the file comment), or -1 when it
 * does not count (not supported, or both have no answer). */
static double error_of(const run_case *c, int m)
{
    pendular_status sm = c->sm[m], sr = c->sr;
    if (sm == PENDULAR_ENOTSUP || (sm != PENDULAR_OK && sr != PENDULAR_OK)) return -1.0;
    if (sm != PENDULAR_OK || sr != PENDULAR_OK) return HUGE_VAL;
    if (c->rr || c->rm[m]) return c->rr == c->rm[m] ? 0.0 : HUGE_VAL;
    return fabs(c->fm[m] / c->fr - 1.0);
}

/* write_refs: the REFCSV file of the n cases (seed, the command). */
static int write_refs(const char *path, const run_case *cs, int n, unsigned long long seed)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        return 1;
    }
    fprintf(f, "# young-laplace references for tests/test_auto.c: %d fresh random cases of\n"
               "# tests/autocases.h, seed %llu; written by tests/bench/bounds.c (make autorefs:\n"
               "# build/bench/bounds - %d %llu tests/data/auto_refs.csv).  Status: pendular_status\n"
               "# (0 ok, 2 no_bridge, 3 no convergence); ref = young-laplace at tolerance 1e-10,\n"
               "# yl = young-laplace at its default tolerance (as auto runs it).\n",
            n, seed, n, seed);
    fprintf(f, "radius_ratio,separation,volume,contact_angle_a,contact_angle_b,ref_status,"
               "ref_force,yl_status,yl_force\n");
    for (int i = 0; i < n; i++) {
        const run_case *c = &cs[i];
        const int y = AUTO_NMODEL - 1;
        fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%d,%.17g\n", c->nc.radius_ratio,
                c->nc.separation, c->nc.volume, c->nc.contact_angle_a, c->nc.contact_angle_b,
                (int)c->sr, c->rr ? 0.0 : c->fr, (int)c->sm[y], c->rm[y] ? 0.0 : c->fm[y]);
    }
    return fclose(f) != 0;
}

static double worst[AUTO_NMODEL][AUTO_NREGION];
static int count[AUTO_NMODEL][AUTO_NREGION], drops[AUTO_NREGION], seen[AUTO_NREGION];
static float qtab[AUTO_NQ];

/* bound_of: model m's bound in region g from this run (auto.h). */
static double bound_of(int m, int g)
{
    if (count[m][g] < AUTO_MIN_CASES || drops[g] > AUTO_MAX_DROPPED * seen[g]) return -1.0;
    return AUTO_MARGIN * worst[m][g];
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bounds OUTFILE [CASES] [SEED] [REFCSV]\n");
        return 2;
    }
    int n = argc > 2 ? atoi(argv[2]) : 6000;
    unsigned long long seed = argc > 3 ? strtoull(argv[3], NULL, 0) : 1;
    unsigned long long s = autocase_seed(seed);
    const char *th = getenv("BOUNDS_THREADS");
    int nth = th ? atoi(th) : 2;
    if (n < 1 || nth < 1 || nth > 64) {
        fprintf(stderr, "bounds: bad CASES or BOUNDS_THREADS\n");
        return 2;
    }
    static double errs[AUTO_NMODEL][100000], times[AUTO_NMODEL][NTIME];
    int nerr[AUTO_NMODEL] = {0}, ntime[AUTO_NMODEL] = {0}, dropped = 0, held = 1;
    work w = {calloc((size_t)n, sizeof(run_case)), n, 0, PTHREAD_MUTEX_INITIALIZER, now_ns()};
    if (!w.cs) return 1;
    for (int i = 0; i < n; i++) w.cs[i].nc = autocase_draw(&s);
    pthread_t tid[64];
    for (int t = 0; t < nth; t++) pthread_create(&tid[t], NULL, worker, &w);
    for (int t = 0; t < nth; t++) pthread_join(tid[t], NULL);
    double secs = (now_ns() - w.t0) * 1e-9;
    if (argc > 4 && write_refs(argv[4], w.cs, n, seed)) return 1;
    pendular_auto_sample_q(qtab);
    for (int i = 0; i < n; i++) {
        const run_case *c = &w.cs[i];
        int g = pendular_auto_region_q(&c->nc, qtab), gs = pendular_auto_region(&c->nc);
        seen[g]++;
        if (c->sr != PENDULAR_OK && c->sr != PENDULAR_ENOBRIDGE) {
            dropped++;
            drops[g]++;
            continue;
        }
        for (int m = 0; m < AUTO_NMODEL; m++) {
            double err = error_of(c, m), b = pendular_auto_bound(m, gs);
            if (err < 0.0) continue;
            if (b >= 0.0 && !(err <= b)) {
                held = 0;
                fprintf(stderr,
                        "bounds: %s region %d: error %g > bound %g (ref %d, model %d) r=%g d=%g "
                        "V=%g ta=%g tb=%g\n",
                        pendular_auto_models[m], gs, err, b, c->sr, c->sm[m], c->nc.radius_ratio,
                        c->nc.separation, c->nc.volume, c->nc.contact_angle_a,
                        c->nc.contact_angle_b);
            }
            worst[m][g] = fmax(worst[m][g], err);
            count[m][g]++;
            if (isfinite(err) && nerr[m] < 100000) errs[m][nerr[m]++] = err;
            if (c->sm[m] == PENDULAR_OK && ntime[m] < NTIME) {
                pendular_options o = pendular_options_default();
                o.model = pendular_auto_models[m];
                times[m][ntime[m]++] = time_solve(&c->nc, &o);
            }
        }
    }
    FILE *f = strcmp(argv[1], "-") == 0 ? fopen("/dev/null", "w") : fopen(argv[1], "w");
    if (!f) {
        perror(argv[1]);
        return 1;
    }
    fprintf(f, "/*\n * auto_bounds.c — GENERATED by tests/bench/bounds.c (`make bounds`); do not edit.\n"
               " * %d fresh random cases (seed %llu; the distribution: tests/autocases.h), %d dropped\n"
               " * (the young-laplace reference did not converge), %.0f s on %d threads here.\n"
               " * Bound = %g x the largest relative error in F against young-laplace at 1e-10\n"
               " * seen in the region (auto.h), where it had >= %d cases and <= %g of them\n"
               " * dropped; -1: none.\n */\n",
            n, seed, dropped, secs, nth, AUTO_MARGIN, AUTO_MIN_CASES, AUTO_MAX_DROPPED);
    fprintf(f, "#include <math.h>\n\n#include \"auto.h\"\n\n");
    fprintf(f, "const char pendular_auto_provenance[] = \"tests/bench/bounds.c: %d random cases, seed "
               "%llu, %d dropped\";\n\n",
            n, seed, dropped);
    double tor = 0.0;
    fprintf(f, "const double pendular_auto_bounds[AUTO_NMODEL][AUTO_NREGION] = {\n");
    for (int m = 0; m < AUTO_NMODEL; m++) {
        fprintf(f, "    /* %s */\n    {", pendular_auto_models[m]);
        for (int g = 0; g < AUTO_NREGION; g++) {
            double b = bound_of(m, g);
            if (m == 2 && g < AUTO_NCORE && isfinite(b)) tor = fmax(tor, b);
            if (g % 6 == 0) fprintf(f, "\n        ");
            if (isinf(b)) fprintf(f, "HUGE_VAL, ");
            else fprintf(f, "%.3g, ", b);
        }
        fprintf(f, "\n    },\n");
    }
    fprintf(f, "};\n\n");
    printf("%-20s %10s %10s %10s %8s %8s\n", "model", "median ns", "err median", "err max",
           "cases", "regions");
    fprintf(f, "const pendular_model_figures pendular_auto_figures[AUTO_NMODEL] = {\n");
    for (int m = 0; m < AUTO_NMODEL; m++) {
        qsort(errs[m], (size_t)nerr[m], sizeof(double), cmp_double);
        qsort(times[m], (size_t)ntime[m], sizeof(double), cmp_double);
        double tm = ntime[m] ? times[m][ntime[m] / 2] : 0.0;
        double em = nerr[m] ? errs[m][nerr[m] / 2] : 0.0, ex = nerr[m] ? errs[m][nerr[m] - 1] : 0.0;
        int nb = 0;
        for (int g = 0; g < AUTO_NREGION; g++) nb += bound_of(m, g) >= 0.0 && isfinite(bound_of(m, g));
        fprintf(f, "    {%.0f, %.3g, %.3g, %d}, /* %s */\n", tm, em, ex, nerr[m],
                pendular_auto_models[m]);
        printf("%-20s %10.0f %10.2e %10.2e %8d %8d\n", pendular_auto_models[m], tm, em, ex,
               nerr[m], nb);
    }
    fprintf(f, "};\n\n/* the toroidal model's largest finite bound in the core domain */\n"
               "const double pendular_auto_default_max_error = %.3g;\n\n",
            tor);
    fprintf(f, "/* the limit table (auto.h): the least of ylt_limit_of's D_YL / D_Lian at each "
               "cell's corners */\n"
               "const float pendular_auto_limit_q[AUTO_NQ] = {");
    for (int k = 0; k < AUTO_NQ; k++) {
        if (k % 12 == 0) fprintf(f, "\n    ");
        char b[32];
        snprintf(b, sizeof b, "%.9g", (double)qtab[k]);
        fprintf(f, "%s%sf, ", b, strpbrk(b, ".e") ? "" : ".0");
    }
    fprintf(f, "\n};\n");
    fclose(f);
    int nreg = 0, thin = 0;
    for (int g = 0; g < AUTO_OUTSIDE; g++) {
        nreg += seen[g] > 0;
        thin += seen[g] > 0 && drops[g] > AUTO_MAX_DROPPED * seen[g];
    }
    printf("bounds: %d cases (%d dropped) in %.0f s on %d threads; %d regions sampled, %d of them "
           "without bounds (> %g dropped); %d cases outside; toroidal's largest bound (core) %.3g; wrote "
           "%s\n",
           n, dropped, secs, nth, nreg, thin, AUTO_MAX_DROPPED, seen[AUTO_OUTSIDE], tor, argv[1]);
    printf("bounds: the shipped bounds %s on every case of this run\n", held ? "held" : "did NOT hold");
    free(w.cs);
    return 0;
}
