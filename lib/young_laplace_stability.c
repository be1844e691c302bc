/*
 * young_laplace_stability.c — continuation along the family of bridges of
 * fixed volume (model "young-laplace", see young_laplace.c): the curve
 * {V = V_t, g = 0} in (psi, P, s) walked by pseudo-arclength steps towards
 * rising separation, to a target separation or to the first loss of
 * stability (det3 = 0: a fold, or a symmetry-breaking branch point).
 */
#include <math.h>

#include "dense.h"
#include "roots.h"
#include "young_laplace.h"

/* The curve of fixed volume {V = V_t, g = 0} in (psi, P, s), walked in the
 * scaled coordinates (psi/ps, P/pp, s/ss). */
typedef struct {
    int mon;           /* the quantity walked: 0 = d (at fixed V), 1 = V (at
                          fixed d); the other one and g are held */
    double sc[3];      /* scales of psi, P, s */
    double zb[3];      /* base point (unscaled) */
    double t[3];       /* unit tangent there (scaled), oriented so that d
                          rises along it on the stable branch */
} yl_chart;

/* yl_grad: row i of the shot's Jacobian in the chart's scaled coordinates. */
static void yl_grad(const yl_chart *ch, const yl_shot *s, int i, double *g)
{
    for (int k = 0; k < 3; k++) g[k] = s->J[i][k] * ch->sc[k];
}

/* yl_mon: the walked quantity of shot s (d or V) for chart mon. */
static double yl_mon(int mon, const yl_shot *s)
{
    return mon == 0 ? s->d : s->V;
}

/* yl_mon_target: c's target of the walked quantity. */
static double yl_mon_target(int mon, const yl_ctx *c)
{
    return mon == 0 ? c->dt : c->vt;
}

/* yl_chart_at: set chart ch at the shot s: walking d, tangent
 * -(grad V x grad g)/norm in scaled coordinates, so that dd/dtau = -det3 *
 * (product of the scales) / norm: positive on the stable branch, zero at
 * the fold; walking V, +(grad d x grad g)/norm, so that dV/dtau is the same
 * expression.  Returns 0, or -1 if the two gradients are parallel. */
static int yl_chart_at(yl_chart *ch, const yl_shot *s)
{
    double a[3], b[3], t[3], sg = ch->mon == 0 ? -1.0 : 1.0;
    yl_grad(ch, s, 1 - ch->mon, a);
    yl_grad(ch, s, 2, b);
    t[0] = sg * (a[1] * b[2] - a[2] * b[1]);
    t[1] = sg * (a[2] * b[0] - a[0] * b[2]);
    t[2] = sg * (a[0] * b[1] - a[1] * b[0]);
    double m = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    if (!(m > 0) || !isfinite(m)) return -1;
    ch->zb[0] = s->psi;
    ch->zb[1] = s->P;
    ch->zb[2] = s->s;
    for (int k = 0; k < 3; k++) ch->t[k] = t[k] / m;
    return 0;
}

/* yl_chart_point: the point of the chart's curve whose tangent coordinate
 * in the chart is tau (pseudo-arclength: Newton on V = V_t (or d = d_t when
 * walking V), g = 0 and t.(z - zb) = tau).  *s receives its shot.  Returns 0, or -1 if
 * shots fail, it does not converge, or the offset normal to the tangent
 * grows beyond half the tangent step (the step was too long for the
 * curve's bending). */
static int yl_chart_point(yl_ctx *c, const yl_chart *ch, double tau, yl_shot *s)
{
    double w[3], prev = INFINITY;
    for (int k = 0; k < 3; k++) w[k] = tau * ch->t[k];
    /* at most 40 corrector iterations, and never more than max_iterations */
    int cap = c->maxit < 40 ? c->maxit : 40;
    for (int it = 0; it < cap; it++) {
        double z[3];
        for (int k = 0; k < 3; k++) z[k] = ch->zb[k] + w[k] * ch->sc[k];
        if (yl_integrate(c, z[0], z[1], z[2], s) != 0) return -1;
        double A[3][3], rhs[3], dw[3];
        yl_grad(ch, s, 1 - ch->mon, A[0]);
        yl_grad(ch, s, 2, A[1]);
        for (int k = 0; k < 3; k++) A[2][k] = ch->t[k];
        rhs[0] = ch->mon == 0 ? -(s->V - c->vt) : -(s->d - c->dt);
        rhs[1] = -s->g;
        rhs[2] = tau - (w[0] * ch->t[0] + w[1] * ch->t[1] + w[2] * ch->t[2]);
        if (dense_solve(3, &A[0][0], rhs, dw) != 0) return -1;
        double step = fmax(fabs(dw[0]), fmax(fabs(dw[1]), fabs(dw[2])));
        /* done at tol/50, or at the integrator's noise floor */
        if (step <= 0.02 * c->tol || (step <= c->tol && step >= 0.5 * prev)) return 0;
        prev = step;
        for (int k = 0; k < 3; k++) w[k] += dw[k];
        double off = 0, along = w[0] * ch->t[0] + w[1] * ch->t[1] + w[2] * ch->t[2];
        for (int k = 0; k < 3; k++) off = fmax(off, fabs(w[k] - along * ch->t[k]));
        if (off > 0.5 * fabs(tau) + 1e-3) return -1;
    }
    return -1;
}

/* A 1-D search along one chart (the root finder's context): the fixed
 * data, and what the evaluations found. */
typedef struct {
    yl_ctx *c;
    const yl_chart *ch;
    yl_shot sa;      /* fold search: the stable point of largest tau; target
                        search: the point of smallest |d - target| */
    double a, fa;    /* its tau and function value */
    double b;        /* fold search: the smallest tau at or past the fold */
    int b_failed;    /* ... and whether that point's chart point failed */
    double *dmax;    /* fold search: the largest stable d, raised as found */
} yl_search;

/* yl_fold_fn: det3 at the chart point tau (root finder callback), +HUGE_VAL
 * where the chart point fails (taken as beyond the fold); records the
 * stable point of largest tau and raises *dmax. */
static double yl_fold_fn(double tau, void *ctx)
{
    yl_search *q = ctx;
    yl_shot t;
    int ok = yl_chart_point(q->c, q->ch, tau, &t) == 0;
    double f = ok ? yl_det3(&t) : HUGE_VAL;
    if (f < 0) {
        if (yl_mon(q->ch->mon, &t) > *q->dmax) *q->dmax = yl_mon(q->ch->mon, &t);
        if (tau > q->a) { q->a = tau; q->fa = f; q->sa = t; }
    } else if (tau < q->b) {
        q->b = tau;
        q->b_failed = !ok;
    }
    return f;
}

/* yl_target_fn: d - target at the chart point tau (root finder callback),
 * NaN where the chart point fails; records the point closest to the
 * target. */
static double yl_target_fn(double tau, void *ctx)
{
    yl_search *q = ctx;
    yl_shot t;
    if (yl_chart_point(q->c, q->ch, tau, &t) != 0) return NAN;
    double f = yl_mon(q->ch->mon, &t) - yl_mon_target(q->ch->mon, q->c);
    if (fabs(f) < fabs(q->fa)) { q->a = tau; q->fa = f; q->sa = t; }
    return f;
}

/* yl_walk_on: pseudo-arclength continuation along the curve {V = V_t,
 * g = 0} (mon = 0: walking d) or {d = d_t, g = 0} (mon = 1: walking V) in
 * (psi, P, s), from the stable shot *s (with the walked quantity below its
 * target, which may be +INFINITY) in the direction in which it rises.
 * Stops at the first point where it reaches the target (then 0, with *s that
 * bridge) or where det3 turns non-negative (a fold or a symmetry-breaking
 * branch point: the stability limit).  *dmax receives the largest stable
 * value found — at that zero of det3, located by the bracketing root finder
 * on det3 (roots.h; and, where chart points near a branch point fail, by a
 * secant extrapolation of det3).  No event is picked along the way, so the
 * walk goes on through places where the placement of b turns tangential.
 * Returns 0, PENDULAR_ENOBRIDGE (the fold comes first), or -1 if the walk
 * failed. */
static int yl_walk_on(yl_ctx *c, yl_shot *s, int mon, double *dmax)
{
    yl_chart ch;
    yl_shot t;
    double h = 0.05, target = yl_mon_target(mon, c);
    ch.mon = mon;
    *dmax = yl_mon(mon, s);
    for (int step = 0; step < 600; step++) {
        ch.sc[0] = s->psi;
        ch.sc[1] = fmax(fabs(s->P), 1.0 / sin(s->psi));
        ch.sc[2] = s->s;
        if (yl_chart_at(&ch, s) != 0) return -1;
        double gd[3];
        yl_grad(&ch, s, mon, gd);
        double slope = gd[0] * ch.t[0] + gd[1] * ch.t[1] + gd[2] * ch.t[2];
        double tau = h;
        if (isfinite(target) && slope > 0 && (target - yl_mon(mon, s)) / slope < h)
            tau = 1.05 * (target - yl_mon(mon, s)) / slope; /* aim just past the target */
        if (yl_chart_point(c, &ch, tau, &t) != 0) {
            h *= 0.5;
            if (h < 1e-7) return -1;
            continue;
        }
        int past_fold = !yl_stable(&t);
        int past_target = yl_mon(mon, &t) >= target;
        if (!past_fold && !past_target) {
            *s = t;
            if (yl_mon(mon, &t) > *dmax) *dmax = yl_mon(mon, &t);
            h = fmin(1.5 * h, 0.1);
            continue;
        }
        /* the event lies in (0, tau] of this chart; a = stable side */
        double a = 0, b = tau;
        yl_shot sa = *s, sb = t;
        if (past_fold) {
            /* the zero of det3 on [0, tau] (xtol 1e-7 tau) */
            yl_search q = {c, &ch, sa, 0, yl_det3(&sa), tau, 0, dmax};
            pendular_root_opts ro = {1e-7 * tau, 0, 100};
            pendular_root_result rr;
            pendular_root_brent(yl_fold_fn, &q, 0, q.fa, tau, yl_det3(&sb), &ro, &rr);
            a = q.a;
            sa = q.sa;
            double fa = q.fa;
            int assumed = q.b_failed; /* b's det3 >= 0 is a failed point's */
            if (yl_mon(mon, &sa) > *dmax) *dmax = yl_mon(mon, &sa);
            /* At a symmetry-breaking branch point (equal spheres and angles:
             * the placement of b turns tangential there) two curves of fixed
             * volume cross, so chart points within ~(noise/tol) of it have a
             * nearly singular system and fail; the bracket then closes on a
             * failed point short of the zero of det3, and since d is not
             * stationary there (unlike at a fold) that gap shows in d.  Then
             * the zero is taken from the secant of det3 through a and a
             * converged point a - h behind it, and d is continued to it
             * along the same secant.  Used only when that zero lies just
             * beyond a (within 1e-3 tau), and it can only raise *dmax. */
            if (assumed && a > 0) {
                double hb = fmin(1e-3 * tau, 0.5 * a);
                yl_shot sh;
                if (yl_chart_point(c, &ch, a - hb, &sh) == 0) {
                    double fh = yl_det3(&sh);
                    if (fh < fa && fh < 0) {
                        double dtc = hb * fa / (fh - fa); /* tc - a, >= 0 */
                        double dd = (yl_mon(mon, &sa) - yl_mon(mon, &sh)) / hb * dtc;
                        if (dtc > 0 && dtc < 1e-3 * tau && isfinite(dd) && dd > 0)
                            *dmax = fmax(*dmax, yl_mon(mon, &sa) + dd);
                    }
                }
            }
            if (!(*dmax >= target)) return PENDULAR_ENOBRIDGE;
            /* the target lies on the stable part [0, a] of this chart */
            b = a;
            sb = sa;
            a = 0;
            sa = *s;
            if (!(yl_mon(mon, &sb) >= target)) { *s = sb; return 0; } /* within rounding of the fold */
        }
        /* d(tau) = target on [a, b], d rising; done within dtol in d */
        double dtol = 0.02 * c->tol * (mon == 0 ? sin(s->psi) : c->vt);
        double fa = yl_mon(mon, &sa) - target, fb = yl_mon(mon, &sb) - target;
        yl_search q = {c, &ch, fabs(fa) <= fabs(fb) ? sa : sb, fabs(fa) <= fabs(fb) ? a : b,
                       fabs(fa) <= fabs(fb) ? fa : fb, 0, 0, dmax};
        if (fabs(q.fa) <= dtol) { *s = q.sa; return 0; }
        pendular_root_opts ro = {1e-15 * tau, dtol, 100};
        pendular_root_result rr;
        if (pendular_root_brent(yl_target_fn, &q, a, fa, b, fb, &ro, &rr) != PENDULAR_ROOT_OK &&
            !(fabs(q.fa) <= dtol))
            return -1;
        *s = q.sa;
        return 0;
    }
    return -1;
}

/* yl_walk: see young_laplace.h (yl_walk_on walking d). */
int yl_walk(yl_ctx *c, yl_shot *s, double *dmax)
{
    return yl_walk_on(c, s, 0, dmax);
}

/* yl_walk_v: see young_laplace.h (yl_walk_on walking V). */
int yl_walk_v(yl_ctx *c, yl_shot *s, double *vmax)
{
    return yl_walk_on(c, s, 1, vmax);
}
