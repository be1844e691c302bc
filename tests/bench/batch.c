/*
 * batch.c — what `pendular batch` costs per line around the solve (`make
 * bench`).  100 000 random valid cases (fixed seed; default model) are solved
 * in-process with pendular_force (the solve alone, best of 3), then written
 * as JSONL and as CSV into BUILD/bench/ and fed to BUILD/pendular batch
 * (stdout to /dev/null; best of 3 each).  Prints CPU microseconds per line
 * (CPU time: the machine is shared) and the ratio line / solve (the target
 * is <= 2).
 *
 * usage: batch BUILD
 */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "benchutil.h"
#include "pendular.h"

#define N 100000

/* children: the CPU time (user + system) of the waited-for children. */
static double children(void)
{
    struct rusage u;
    getrusage(RUSAGE_CHILDREN, &u);
    return (double)(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * (double)(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/* uniform: a deterministic number in [lo, hi). */
static double uniform(uint64_t *s, double lo, double hi)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;
}

/* best_of_3: the least CPU time of running cmd (the shell and the CLI;
 * exec sh costs ~1 ms, nothing beside 100 000 lines). */
static double best_of_3(const char *cmd)
{
    double best = 1e30;
    for (int k = 0; k < 3; k++) {
        double t0 = children();
        if (system(cmd) == -1) return -1.0;
        double t = children() - t0;
        if (t < best) best = t;
    }
    return best;
}

int main(int argc, char **argv)
{
    const char *B = argc > 1 ? argv[1] : "build";
    static pendular_case c[N];
    uint64_t s = 88172645463325252ull;
    for (int i = 0; i < N; i++) {
        double R = uniform(&s, 1e-4, 1e-3), r = uniform(&s, 0.3, 1.0);
        c[i].radius_a = R;
        c[i].radius_b = R * r;
        c[i].volume = uniform(&s, 1e-5, 1e-2) * R * R * R;
        c[i].separation = uniform(&s, 0.0, 0.05) * R;
        c[i].contact_angle_a = uniform(&s, 0.0, 60.0);
        c[i].contact_angle_b = uniform(&s, 0.0, 60.0);
        c[i].surface_tension = uniform(&s, 0.02, 0.08);
    }
    double solve = 1e30;
    int bad = 0;
    for (int k = 0; k < 3; k++) {
        pendular_result res;
        double t0 = cpu_s();
        for (int i = 0; i < N; i++) bad += pendular_force(&c[i], NULL, &res) != PENDULAR_OK;
        double t = cpu_s() - t0;
        if (t < solve) solve = t;
    }
    char jpath[512], cpath[512], cmd[1600];
    snprintf(jpath, sizeof jpath, "%s/bench/batch.jsonl", B);
    snprintf(cpath, sizeof cpath, "%s/bench/batch.csv", B);
    FILE *fj = fopen(jpath, "w"), *fc = fopen(cpath, "w");
    if (!fj || !fc) {
        fprintf(stderr, "batch: cannot write %s\n", jpath);
        return 1;
    }
    fputs("radius_a,radius_b,separation,volume,contact_angle_a,contact_angle_b,surface_tension\n", fc);
    for (int i = 0; i < N; i++) {
        fprintf(fj,
                "{\"radius_a\":%.17g,\"radius_b\":%.17g,\"separation\":%.17g,\"volume\":%.17g,"
                "\"contact_angle_a\":%.17g,\"contact_angle_b\":%.17g,\"surface_tension\":%.17g}\n",
                c[i].radius_a, c[i].radius_b, c[i].separation, c[i].volume, c[i].contact_angle_a,
                c[i].contact_angle_b, c[i].surface_tension);
        fprintf(fc, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", c[i].radius_a, c[i].radius_b,
                c[i].separation, c[i].volume, c[i].contact_angle_a, c[i].contact_angle_b,
                c[i].surface_tension);
    }
    fclose(fj);
    fclose(fc);
    snprintf(cmd, sizeof cmd, "'%s/pendular' batch < '%s' > /dev/null", B, jpath);
    double tj = best_of_3(cmd);
    snprintf(cmd, sizeof cmd, "'%s/pendular' batch --format csv < '%s' > /dev/null", B, cpath);
    double tc = best_of_3(cmd);
    double us = 1e6 / N;
    printf("pendular batch, %d random cases (toroidal; %d failed), best of 3, CPU time:\n", N, bad);
    printf("  solve alone (pendular_force)   %7.3f us/case\n", solve * us);
    printf("  batch JSONL                    %7.3f us/line  = %.2f x the solve (target <= 2)\n",
           tj * us, tj / solve);
    printf("  batch CSV                      %7.3f us/line  = %.2f x the solve (target <= 2)\n",
           tc * us, tc / solve);
    return 0;
}
