/*
 * yl_domain.c — how much of the pendular domain the exact model
 * "young-laplace" covers (`make bench`): every case of a fixed grid — r = 1,
 * 0.1, 0.01, 0.001; theta_a, theta_b in {0, 45, 90, 135, 170} deg; V* / r^3
 * = 1e-6, 1e-4, 1e-2, 1, 10, 100, 1000 (V* <= 1: 625 cases) — at d = 0 and
 * at 0.3 and 0.7 of Lian's distance, solved at the default tolerance.
 * Prints, per gap, how many solved, how many answered no_bridge naming the
 * volume (engulfing, or beyond the largest stable volume) or the separation
 * (beyond the stability limit), how many did not converge (each listed),
 * and the median and largest CPU time per case (the machine is shared:
 * wall time would count the other sessions).  The fast slice of this grid is asserted in
 * tests/test_young_laplace.c (test_domain_grid).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "benchutil.h"
#include "model.h"

/* cpu_ms: this process's CPU time in milliseconds. */
static double cpu_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

#define NCASES 700

int main(void)
{
    static const double rs[] = {1, 0.1, 0.01, 0.001}, th[] = {0, 45, 90, 135, 170};
    static const double vs[] = {1e-6, 1e-4, 1e-2, 1, 10, 100, 1000}, dl[] = {0, 0.3, 0.7};
    static double times[NCASES];
    pendular_options po = pendular_options_default();
    po.max_iterations = 100;
    printf("young-laplace over the domain grid (r 1..1e-3, angles 0..170 deg, V*/r^3 "
           "1e-6..1000)\n");
    printf("%-12s %6s %7s %10s %10s %10s %7s %11s %11s\n", "d/D_Lian", "cases", "solved",
           "engulfing", "V>V_max", "d>limit", "failed", "median ms", "max ms (CPU)");
    for (size_t q = 0; q < sizeof dl / sizeof dl[0]; q++) {
        int n = 0, ok = 0, eng = 0, vmax = 0, sep = 0, bad = 0;
        for (size_t i = 0; i < 4; i++)
            for (size_t a = 0; a < 5; a++)
                for (size_t b = 0; b < 5; b++)
                    for (size_t k = 0; k < 7; k++) {
                        double r = rs[i], V = vs[k] * r * r * r;
                        if (V > 1) continue;
                        pendular_ncase nc = {r, 0, V, th[a], th[b]};
                        nc.separation = dl[q] * pendular_lian_distance(&nc);
                        pendular_nresult o;
                        pendular_error e;
                        memset(&o, 0, sizeof o);
                        memset(&e, 0, sizeof e);
                        double t0 = cpu_ms();
                        pendular_status st = pendular_model_young_laplace.solve(
                            &nc, &po, pendular_model_young_laplace.default_tolerance, NULL, &o,
                            &e);
                        times[n++] = cpu_ms() - t0;
                        if (st == PENDULAR_OK) ok++;
                        else if (st == PENDULAR_ENOBRIDGE && e.field &&
                                 strcmp(e.field, "separation") == 0)
                            sep++;
                        else if (st == PENDULAR_ENOBRIDGE && strstr(e.message, "engulfs"))
                            eng++;
                        else if (st == PENDULAR_ENOBRIDGE)
                            vmax++;
                        else {
                            bad++;
                            printf("  failed: r=%g theta=%g/%g V*/r^3=%g d=%g: %s\n", r, th[a],
                                   th[b], vs[k], nc.separation, e.message);
                        }
                    }
        double tmax = 0;
        for (int j = 0; j < n; j++) tmax = times[j] > tmax ? times[j] : tmax;
        qsort(times, (size_t)n, sizeof times[0], cmp_double);
        printf("%-12g %6d %7d %10d %10d %10d %7d %11.3f %11.1f\n", dl[q], n, ok, eng, vmax, sep,
               bad, times[n / 2], tmax);
    }
    return 0;
}
