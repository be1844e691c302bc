/*
 * scene.c — the scene benchmark (`make bench`): 10^5 spheres, every pair
 * within Lian's rupture distance of a bridge of volume_per_bridge.
 *
 * THE SCENE (generated here, fixed seed): radii uniform in [37.5, 62.5] um,
 * placed by random sequential addition (uniform random centres in a cube,
 * a candidate overlapping a placed sphere rejected) until the solid volume
 * fraction reaches 0.35: a random loose, non-overlapping packing.  Contact
 * angle 20 deg, surface tension 0.072 N/m, volume_per_bridge 1.25e-16 m^3
 * (V/R^3 = 1e-3 at the mean radius).  Written as the JSON document that
 * POST /scene and `pendular scene` take (not timed).
 *
 * TIMED, each between two CLOCK_MONOTONIC readings, best of 3 runs:
 *   parse   pendular_scene_read_json (jansson)
 *   search  pendular_scene_pairs (validation and the cell-grid pair search)
 *   solve   pendular_scene_solve_all on T threads (T = online cores; the
 *           threads that ran are the "thr" column), then
 *           pendular_scene_finish
 *   write   pendular_scene_write_json (the response body)
 * for each model, with its default settings ("auto" once: near rupture it
 * chooses young-laplace, ~1 ms a bridge; the models it chose are listed).
 * json% is parse plus write.  Bridges per second is the
 * number of candidate pairs solved (bridges plus pairs found beyond
 * rupture) over the solve's wall time; "cpu us/brid" its CPU time (all
 * threads) per pair, which a loaded machine inflates less.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "benchutil.h"
#include "pendular_scene.h"

#define N_PARTICLES 100000
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* rnd: uniform in [0, 1) from a 64-bit LCG. */
static double rnd(uint64_t *s)
{
    *s = *s * 6364136223846793005u + 1442695040888963407u;
    return (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

/* The placement grid of the generator: cell side 2 * R_max, heads and next
 * links of the spheres placed so far. */
typedef struct {
    double side, cell;
    int m;
    int *head, *next;
} grid;

/* overlaps: 1 if a sphere (x, r) overlaps one already placed. */
static int overlaps(const grid *g, const double (*pos)[3], const double *rad, const double x[3],
                    double r)
{
    int c[3];
    for (int k = 0; k < 3; k++) c[k] = (int)(x[k] / g->cell);
    for (int dx = -1; dx <= 1; dx++)
        for (int dy = -1; dy <= 1; dy++)
            for (int dz = -1; dz <= 1; dz++) {
                int i = c[0] + dx, j = c[1] + dy, k = c[2] + dz;
                if (i < 0 || j < 0 || k < 0 || i >= g->m || j >= g->m || k >= g->m) continue;
                for (int q = g->head[(i * g->m + j) * g->m + k]; q >= 0; q = g->next[q]) {
                    double d2 = 0;
                    for (int a = 0; a < 3; a++) d2 += (pos[q][a] - x[a]) * (pos[q][a] - x[a]);
                    if (d2 < (r + rad[q]) * (r + rad[q])) return 1;
                }
            }
    return 0;
}

/* make_scene_json: the scene document (malloc'd), its length in *len. */
static char *make_scene_json(size_t *len)
{
    const double R0 = 50e-6, phi = 0.35;
    double mean_vol = 4.0 / 3.0 * M_PI * R0 * R0 * R0 * 1.0625; /* E[r^3] for U[0.75,1.25] */
    grid g;
    g.side = cbrt(N_PARTICLES * mean_vol / phi);
    g.cell = 2 * 1.25 * R0;
    g.m = (int)(g.side / g.cell) + 1;
    g.head = malloc((size_t)g.m * g.m * g.m * sizeof *g.head);
    g.next = malloc(N_PARTICLES * sizeof *g.next);
    double (*pos)[3] = malloc(N_PARTICLES * sizeof *pos);
    double *rad = malloc(N_PARTICLES * sizeof *rad);
    for (size_t i = 0; i < (size_t)g.m * g.m * g.m; i++) g.head[i] = -1;
    uint64_t seed = 20261216;
    int n = 0;
    long tries = 0;
    while (n < N_PARTICLES) {
        double x[3], r = R0 * (0.75 + 0.5 * rnd(&seed));
        for (int k = 0; k < 3; k++) x[k] = g.side * rnd(&seed);
        tries++;
        if (overlaps(&g, (const double(*)[3])pos, rad, x, r)) continue;
        memcpy(pos[n], x, sizeof x);
        rad[n] = r;
        int c = ((int)(x[0] / g.cell) * g.m + (int)(x[1] / g.cell)) * g.m + (int)(x[2] / g.cell);
        g.next[n] = g.head[c];
        g.head[c] = n;
        n++;
    }
    size_t cap = (size_t)N_PARTICLES * 120 + 256;
    char *s = malloc(cap), *p = s;
    p += sprintf(p, "{\"surface_tension\":0.072,\"contact_angle\":20,"
                    "\"volume_per_bridge\":1.25e-16,\"particles\":[");
    for (int i = 0; i < n; i++)
        p += sprintf(p, "%s{\"id\":%d,\"position\":[%.9g,%.9g,%.9g],\"radius\":%.9g}",
                     i ? "," : "", i, pos[i][0], pos[i][1], pos[i][2], rad[i]);
    p += sprintf(p, "]}");
    *len = (size_t)(p - s);
    printf("scene: %d spheres by random sequential addition (%ld tries), cube side %.4g m, "
           "solid fraction %.2f, document %zu bytes\n",
           n, tries, g.side, phi, *len);
    free(g.head);
    free(g.next);
    free(pos);
    free(rad);
    return s;
}

/* One run's timings. */
typedef struct {
    double parse, search, solve, write, total;
    double solve_cpu; /* CPU seconds of the solve, all threads */
    int threads;      /* the solve threads that ran */
    size_t candidates, bridges, examined, bytes;
    const char *chosen[8]; /* the models that answered, and how many bridges each */
    size_t n_chosen[8];
} timing;

/* run_once: parse, search, solve on nthreads, write; 0 or -1. */
static int run_once(const char *doc, size_t len, const char *model, int nthreads, timing *t)
{
    pendular_scene_input in;
    pendular_error e;
    pendular_scene_result r;
    double t0 = 1e-9 * now_ns();
    if (pendular_scene_read_json(doc, len, N_PARTICLES, &in, &e)) {
        fprintf(stderr, "bench scene: %s\n", e.message);
        pendular_scene_input_free(&in);
        return -1;
    }
    in.scene.options.model = model;
    double t1 = 1e-9 * now_ns();
    if (pendular_scene_pairs(&in.scene, &r)) {
        fprintf(stderr, "bench scene: %s\n", r.error.message);
        pendular_scene_free(&r);
        pendular_scene_input_free(&in);
        return -1;
    }
    double t2 = 1e-9 * now_ns(), c2 = cpu_s();
    t->threads = pendular_scene_solve_all(&in.scene, &r, nthreads, NULL, NULL);
    t->candidates = r.n_pairs;
    pendular_status st = pendular_scene_finish(&in.scene, &r, NULL, NULL);
    double t3 = 1e-9 * now_ns();
    t->solve_cpu = cpu_s() - c2;
    if (st) fprintf(stderr, "bench scene: %s\n", r.error.message);
    t->bridges = r.bridges_solved;
    t->examined = r.pairs_examined;
    memset(t->chosen, 0, sizeof t->chosen);
    memset(t->n_chosen, 0, sizeof t->n_chosen);
    for (size_t k = 0; !st && k < r.n_pairs; k++) {
        size_t j = 0;
        while (j < 7 && t->chosen[j] && strcmp(t->chosen[j], r.pairs[k].model) != 0) j++;
        t->chosen[j] = r.pairs[k].model;
        t->n_chosen[j]++;
    }
    char *body = NULL;
    size_t blen = 0;
    if (!st) body = pendular_scene_write_json(&in.scene, &r, t3 - t0, &blen);
    double t4 = 1e-9 * now_ns();
    t->bytes = blen;
    free(body);
    pendular_scene_free(&r);
    pendular_scene_input_free(&in);
    t->parse = t1 - t0;
    t->search = t2 - t1;
    t->solve = t3 - t2;
    t->write = t4 - t3;
    t->total = t4 - t0;
    return st || !body ? -1 : 0;
}

/* write_doc: the scene document into path, then the library's run of it
 * (toroidal: parse, search, solve, write, as POST /scene does them; best of
 * 3) for run_bench_scene_http.sh to compare the daemon with.  0 or 1. */
static int write_doc(const char *path, const char *doc, size_t len, int nthreads)
{
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(doc, 1, len, f) != len || fclose(f) != 0) {
        fprintf(stderr, "bench scene: cannot write %s\n", path);
        return 1;
    }
    timing t, best = {0};
    for (int rep = 0; rep < 3; rep++) {
        if (run_once(doc, len, "toroidal", nthreads, &t)) return 1;
        if (rep == 0 || t.total < best.total) best = t;
    }
    t = best;
    printf("library (best of 3) %zu bridges, %d threads: total %.3f s (parse %.3f, search %.3f, "
           "solve %.3f, write %.3f)\n",
           t.bridges, t.threads, t.total, t.parse, t.search, t.solve, t.write);
    return 0;
}

/* main: the table below; with --write FILE, write_doc instead. */
int main(int argc, char **argv)
{
    static const char *const models[] = {"toroidal", "rabinovich", "willett", "auto"};
    long nc = sysconf(_SC_NPROCESSORS_ONLN);
    int nthreads = nc < 1 ? 1 : nc > 64 ? 64 : (int)nc;
    size_t len;
    char *doc = make_scene_json(&len);
    if (argc == 3 && strcmp(argv[1], "--write") == 0) {
        int wrc = write_doc(argv[2], doc, len, nthreads);
        free(doc);
        return wrc;
    }
    printf("solve threads: %d\n", nthreads);
    printf("%-12s %9s %9s %3s %8s %8s %8s %8s %8s %11s %11s %7s %7s %7s %7s %7s\n", "model",
           "examined", "bridges", "thr", "parse s", "search s", "solve s", "write s", "total s",
           "bridges/s", "cpu us/brid", "parse%", "search%", "solve%", "write%", "json%");
    int rc = 0;
    for (size_t m = 0; m < sizeof models / sizeof models[0]; m++) {
        timing best = {0}, t;
        int auto_model = strcmp(models[m], "auto") == 0; /* slow: young-laplace near rupture */
        for (int rep = 0; rep < (auto_model ? 1 : 3); rep++) {
            if (run_once(doc, len, models[m], nthreads, &t)) {
                rc = 1;
                break;
            }
            if (rep == 0 || t.total < best.total) best = t;
        }
        if (rc) break;
        printf("%-12s %9zu %9zu %3d %8.3f %8.3f %8.3f %8.3f %8.3f %11.4g %11.3f %6.1f%% %6.1f%% "
               "%6.1f%% %6.1f%% %6.1f%%\n",
               models[m], best.examined, best.bridges, best.threads, best.parse, best.search, best.solve,
               best.write, best.total, (double)best.candidates / best.solve,
               1e6 * best.solve_cpu / (double)best.candidates,
               100 * best.parse / best.total, 100 * best.search / best.total,
               100 * best.solve / best.total, 100 * best.write / best.total,
               100 * (best.parse + best.write) / best.total);
        if (auto_model)
            for (int j = 0; j < 8 && best.chosen[j]; j++)
                printf("  auto chose %-20s for %zu bridges\n", best.chosen[j], best.n_chosen[j]);
    }
    free(doc);
    return rc;
}
