/*
 * autocases.h — the random cases on which the error bounds of lib/auto_bounds.c
 * are fitted (tests/bench/bounds.c, seed 1) and checked (the bench, seed 2;
 * tests/data/auto_refs.csv for tests/test_auto.c, seed 3), drawn off any
 * grid.  Half the cases come from the core domain, half from the wider one
 * (auto.h, REGIONS), so that both are sampled densely:
 *   core   log10 r ~ U[-1, 0], theta_a, theta_b ~ U[0, 90),
 *          log10(V* / r^3) ~ U[log10 1e-8, log10 0.098];
 *   wide   log10 r ~ U[-2, 0], theta_a, theta_b ~ U[0, 170),
 *          log10(V* / r^3) ~ U[-8, 0];
 *   both   d ~ U[0, 1] x min(D_Lian, 1.1 D_YL) with D_YL the tabulated
 *          young-laplace stability limit where the table has it (so that
 *          about one case in ten lies beyond the limit, where young-laplace's
 *          "no bridge" costs a walk along the whole bridge family), else
 *          D_Lian.
 */
#ifndef PENDULAR_AUTOCASES_H
#define PENDULAR_AUTOCASES_H

#include <math.h>

#include "model.h"
#include "yl_table.h"

/* autocase_uniform: xorshift64, uniform in [0, 1). */
static inline double autocase_uniform(unsigned long long *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

/* autocase_seed: the generator state of seed k. */
static inline unsigned long long autocase_seed(unsigned long long k)
{
    return k * 0x9e3779b97f4a7c15ULL + 1;
}

/* autocase_draw: the next case of the distribution above. */
static inline pendular_ncase autocase_draw(unsigned long long *s)
{
    pendular_ncase nc;
    int wide = autocase_uniform(s) >= 0.5;
    double lr = wide ? 2.0 : 1.0, tmax = wide ? 170.0 : 90.0;
    double lo = log10(1e-8), hi = wide ? 0.0 : log10(0.098);
    nc.radius_ratio = pow(10.0, -lr * autocase_uniform(s));
    nc.contact_angle_a = tmax * autocase_uniform(s);
    nc.contact_angle_b = tmax * autocase_uniform(s);
    double r = nc.radius_ratio;
    nc.volume = pow(10.0, lo + (hi - lo) * autocase_uniform(s)) * r * r * r;
    nc.separation = 0.0;
    double D = pendular_lian_distance(&nc), Dy;
    if (ylt_limit_of(&nc, &Dy, NULL) == PENDULAR_OK) D = fmin(D, 1.1 * Dy);
    nc.separation = autocase_uniform(s) * D;
    return nc;
}

#endif
