/*
 * young_laplace.c — the exact axisymmetric liquid bridge (zero gravity):
 * model "young-laplace".
 *
 * The meridian of a constant-mean-curvature surface, in arclength s, obeys
 *     x' = cos phi,   y' = sin phi,   phi' = cos phi / y - P,
 * with P = (p_liquid - p_gas) R_max / sigma (PHYSICS.md).  We shoot from the
 * contact line on the larger sphere a — the point (cos psi, sin psi), leaving
 * at phi0 = psi + theta_a - pi/2 — with an adaptive Dormand–Prince 5(4)
 * integrator (Dormand & Prince, J. Comput. Appl. Math. 6 (1980) 19-26; the
 * coefficients are the published ones).  Sphere b is not a fixed obstacle that
 * the profile must hit: at every point (x, y, phi) there is exactly one
 * position of a sphere of radius r, centred on the axis, that the profile
 * meets at contact angle theta_b, namely where
 *     g = y - r cos(theta_b + phi) = 0,
 * with filling angle chi = pi/2 - theta_b - phi and centre x + r sin(theta_b +
 * phi).  The shot ends at the first crossing of g from negative to positive
 * (the earlier + to - crossing places b inside a); this stays transversal at
 * theta_b = 0, where intersecting a fixed sphere would be tangential.
 *
 * A shot maps (psi, P) to (separation, volume); the variational equations,
 * integrated alongside, give the exact 2x2 Jacobian, and Newton solves for the
 * requested (d, V).  The force is the first integral F* = 2 y cos phi - P y^2
 * (the same on every cross-section), reported from the contact line on a; it
 * is also evaluated at the neck and at b, and the largest relative spread of
 * the three is the result's `residual`.  Only the stable (physical) branch is
 * returned: along a family of fixed volume, d(psi) rises to a maximum — the
 * stability limit, which is this model's rupture distance (`limit`) — and the
 * stable bridges are those with dd/dpsi < 0.  When plain Newton misses that
 * branch, a bracketed search on psi (with P fixed by the volume) takes over.
 *
 * Everything lives on the stack; a solve does no heap allocation and has no
 * global mutable state.
 */
#include <math.h>
#include <stddef.h>

#include "model.h"

#define YL_PI 3.14159265358979323846
#define NS 12           /* x y phi v, d/dpsi of those, d/dP of those */
#define YL_MAX_STEPS 20000
#define YL_S_MAX 12.0   /* arclength past which a shot is abandoned */

/* A problem being solved: the fixed data of every shot. */
typedef struct {
    double r;          /* radius ratio */
    double ta, tb;     /* contact angles, radians */
    double dt, vt;     /* target separation and volume */
    double rk;         /* relative local tolerance of the integrator */
    double tol;        /* requested relative tolerance in F */
    int maxit;         /* Newton iteration cap */
    int shots;         /* shots fired so far (reported as iterations) */
} yl_ctx;

/* The outcome of one shot from (psi, P). */
typedef struct {
    double psi, P;
    double d, V;                 /* separation and bridge volume reached */
    double d_psi, d_P, V_psi, V_P; /* their derivatives */
    double chi;                  /* filling angle on b, radians */
    double yb, phib;             /* contact point on b: height and slope */
    int has_neck;                /* 1 if phi crossed 0 (a neck exists) */
    double xn, yn;               /* neck position (or the lowest end point) */
    double phin;                 /* slope there (0 at a true neck) */
} yl_shot;

/* yl_rhs: the meridian equations and their variational equations at state u
 * (layout: x y phi v | the same differentiated by psi | by P) into f.
 * Needs u[1] > 0.  The volume rate is pi y^2 cos phi (dV = pi y^2 dx). */
static void yl_rhs(const double *u, double P, double *f)
{
    double y = u[1], c = cos(u[2]), s = sin(u[2]);
    double iy = 1.0 / y;
    f[0] = c;
    f[1] = s;
    f[2] = c * iy - P;
    f[3] = YL_PI * y * y * c;
    for (int j = 4; j <= 8; j += 4) {
        double wy = u[j + 1], wp = u[j + 2];
        f[j + 0] = -s * wp;
        f[j + 1] = c * wp;
        f[j + 2] = -c * iy * iy * wy - s * iy * wp - (j == 8 ? 1.0 : 0.0);
        f[j + 3] = 2.0 * YL_PI * y * c * wy - YL_PI * y * y * s * wp;
    }
}

/* yl_step: one Dormand–Prince 5(4) step of length h from u (whose derivative
 * k1 is given) into un, with kn = f(un) (first-same-as-last).  Returns the
 * error estimate as a weighted max-norm over the four base components with
 * scales sc[] (<= 1 means acceptable), or a negative value if a stage left
 * the domain y > 0. */
static double yl_step(const double *u, const double *k1, double P, double h,
                      const double *sc, double *un, double *kn)
{
    /* Dormand & Prince (1980), Table 2 (the 5th-order solution propagates). */
    static const double a21 = 1.0 / 5.0;
    static const double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
    static const double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
    static const double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0,
                        a53 = 64448.0 / 6561.0, a54 = -212.0 / 729.0;
    static const double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0,
                        a63 = 46732.0 / 5247.0, a64 = 49.0 / 176.0,
                        a65 = -5103.0 / 18656.0;
    static const double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0,
                        b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
    /* e = b(5th) - b(4th) */
    static const double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0,
                        e4 = 71.0 / 1920.0, e5 = -17253.0 / 339200.0,
                        e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
    double k2[NS], k3[NS], k4[NS], k5[NS], k6[NS], t[NS];
    int i;
    for (i = 0; i < NS; i++) t[i] = u[i] + h * a21 * k1[i];
    if (!(t[1] > 0)) return -1;
    yl_rhs(t, P, k2);
    for (i = 0; i < NS; i++) t[i] = u[i] + h * (a31 * k1[i] + a32 * k2[i]);
    if (!(t[1] > 0)) return -1;
    yl_rhs(t, P, k3);
    for (i = 0; i < NS; i++) t[i] = u[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
    if (!(t[1] > 0)) return -1;
    yl_rhs(t, P, k4);
    for (i = 0; i < NS; i++)
        t[i] = u[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
    if (!(t[1] > 0)) return -1;
    yl_rhs(t, P, k5);
    for (i = 0; i < NS; i++)
        t[i] = u[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] +
                           a65 * k5[i]);
    if (!(t[1] > 0)) return -1;
    yl_rhs(t, P, k6);
    for (i = 0; i < NS; i++)
        un[i] = u[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
    if (!(un[1] > 0)) return -1;
    yl_rhs(un, P, kn);
    double err = 0;
    for (i = 0; i < 4; i++) {
        double e = h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] +
                        e7 * kn[i]);
        double w = fabs(e) / sc[i];
        if (w > err) err = w;
    }
    return isfinite(err) ? err : -1;
}

/* The two events a shot watches: 0 = the neck (phi = 0, rising),
 * 1 = the placement of sphere b (g = y - r cos(theta_b + phi) = 0, rising). */

/* yl_event: the value of event ev at state u. */
static double yl_event(const yl_ctx *c, int ev, const double *u)
{
    return ev == 0 ? u[2] : u[1] - c->r * cos(c->tb + u[2]);
}

/* yl_event_rate: d(event)/ds at state u with derivative f. */
static double yl_event_rate(const yl_ctx *c, int ev, const double *u, const double *f)
{
    return ev == 0 ? f[2] : f[1] + c->r * sin(c->tb + u[2]) * f[2];
}

/* yl_locate: the state where event ev crosses zero inside the accepted step
 * (u, k1) -> length h, with yl_event(u) < 0 <= yl_event(end).  Each trial is
 * a full Dormand–Prince step from u (not an interpolant), so the located
 * state is as accurate as the steps; Newton on the trial length, safeguarded
 * by bisection of the bracket [0, h].  Writes the state into ue and f(ue)
 * into fe.  Returns 0, or -1 if a trial step failed. */
static int yl_locate(const yl_ctx *c, int ev, const double *u, const double *k1,
                     double P, double h, const double *sc, double e0, double e1,
                     double *ue, double *fe)
{
    double lo = 0, hi = h, glo = e0, ghi = e1;
    double t = h * e0 / (e0 - e1); /* secant start */
    for (int it = 0; it < 40; it++) {
        if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
        if (yl_step(u, k1, P, t, sc, ue, fe) < 0) return -1;
        double g = yl_event(c, ev, ue);
        if (g < 0) { lo = t; glo = g; } else { hi = t; ghi = g; }
        double rate = yl_event_rate(c, ev, ue, fe);
        double dt = rate != 0 ? -g / rate : 0.5 * (hi - lo);
        if (fabs(dt) <= 1e-15 * h || g == 0 || hi - lo <= 1e-15 * h) return 0;
        t = t + dt;
    }
    (void)glo; (void)ghi;
    return 0; /* the last trial is within a few ulps of the event */
}

/* yl_cap: volume of a spherical cap of a sphere of radius R cut at polar
 * angle a (height h = R(1 - cos a), written without cancellation). */
static double yl_cap(double R, double a)
{
    double s = sin(0.5 * a);
    double h = 2.0 * R * s * s;
    return YL_PI * h * h * (3.0 * R - h) / 3.0;
}

/* yl_shoot: integrate the meridian from the contact line on a at filling
 * angle psi with pressure P, place sphere b where the profile first meets it
 * at theta_b, and fill *out (separation, volume, Jacobian, neck, end point).
 * Returns 0 on success, -1 if the profile never meets b (pinches, curls, or
 * runs past YL_S_MAX) or a non-finite value arose. */
static int yl_shoot(yl_ctx *c, double psi, double P, yl_shot *out)
{
    double u[NS] = {0}, k[NS], un[NS], kn[NS], ue[NS], fe[NS];
    double sp = sin(psi), cp = cos(psi);
    double ell = sp; /* length scale of the bridge */
    double sc[4];
    c->shots++;
    if (!(psi > 0 && psi < YL_PI && isfinite(P))) return -1;
    u[0] = cp;
    u[1] = sp;
    u[2] = psi + c->ta - 0.5 * YL_PI;
    u[3] = 0;
    u[4] = -sp; u[5] = cp; u[6] = 1; u[7] = 0; /* d/dpsi of the start */
    /* d/dP of the start is 0 */
    sc[0] = c->rk * ell;
    sc[1] = c->rk * ell;
    sc[2] = c->rk;
    sc[3] = c->rk * fmax(c->vt, ell * ell * ell);
    yl_rhs(u, P, k);
    out->psi = psi;
    out->P = P;
    out->has_neck = 0;
    double h = 0.02 * ell, s = 0;
    int armed = yl_event(c, 1, u) < 0;
    for (int n = 0; n < YL_MAX_STEPS; n++) {
        double err = yl_step(u, k, P, h, sc, un, kn);
        if (err < 0 || err > 1) { /* reject: shrink and retry */
            double f = err < 0 ? 0.25 : fmax(0.2, 0.9 * pow(err, -0.2));
            h *= f;
            if (h < 1e-14 * ell) return -1;
            continue;
        }
        /* accepted step u -> un */
        if (!out->has_neck && u[2] < 0 && un[2] >= 0) {
            if (yl_locate(c, 0, u, k, P, h, sc, u[2], un[2], ue, fe) != 0) return -1;
            out->has_neck = 1;
            out->xn = ue[0];
            out->yn = ue[1];
            out->phin = ue[2];
        }
        double gn = yl_event(c, 1, un);
        if (armed && gn >= 0) {
            double g0 = yl_event(c, 1, u);
            if (yl_locate(c, 1, u, k, P, h, sc, g0, gn, ue, fe) != 0) return -1;
            break;
        }
        if (gn < 0) armed = 1;
        for (int i = 0; i < NS; i++) { u[i] = un[i]; k[i] = kn[i]; }
        s += h;
        if (s > YL_S_MAX || u[2] > YL_PI || u[2] < -YL_PI || u[0] > 4.0 + 2.0 * c->r)
            return -1;
        h *= err > 0 ? fmin(5.0, 0.9 * pow(err, -0.2)) : 5.0;
        if (n == YL_MAX_STEPS - 1) return -1;
    }
    /* ue: the state on b; fe: its derivative */
    double r = c->r, tb = c->tb, phi = ue[2];
    double sb = sin(tb + phi), cb = cos(tb + phi);
    double chi = 0.5 * YL_PI - tb - phi;
    double grate = fe[1] + r * sb * fe[2];
    if (!(grate > 0) || !(chi > 0)) return -1;
    out->chi = chi;
    out->yb = ue[1];
    out->phib = phi;
    out->d = ue[0] + r * sb - 1.0 - r;
    out->V = ue[3] - yl_cap(1.0, psi) - yl_cap(r, chi);
    /* derivatives: the end point moves with the parameters, ds* = -dg/grate */
    double spsi3 = sp * sp * sp, schi = sin(chi);
    double dcapb = YL_PI * r * r * r * schi * schi * schi; /* d capB / d chi */
    for (int j = 4; j <= 8; j += 4) {
        double dsd = -(ue[j + 1] + r * sb * ue[j + 2]) / grate;
        double Dx = ue[j + 0] + fe[0] * dsd;
        double Dphi = ue[j + 2] + fe[2] * dsd;
        double Dv = ue[j + 3] + fe[3] * dsd;
        double Dd = Dx + r * cb * Dphi;
        double DV = Dv + dcapb * Dphi - (j == 4 ? YL_PI * spsi3 : 0.0);
        if (j == 4) { out->d_psi = Dd; out->V_psi = DV; }
        else { out->d_P = Dd; out->V_P = DV; }
    }
    if (!out->has_neck) { /* the thinnest section is an end point */
        if (sp <= ue[1]) { out->xn = cp; out->yn = sp; out->phin = psi + c->ta - 0.5 * YL_PI; }
        else { out->xn = ue[0]; out->yn = ue[1]; out->phin = phi; }
    }
    if (!(isfinite(out->d) && isfinite(out->V) && isfinite(out->d_psi) &&
          isfinite(out->d_P) && isfinite(out->V_psi) && isfinite(out->V_P)))
        return -1;
    return 0;
}

/* yl_det: the Jacobian determinant of (psi, P) -> (d, V) at a shot.  The
 * stable branch — the one through the bridge at contact — has det < 0; it
 * vanishes at the stability limit (the fold of the family of fixed volume,
 * where d is largest), and is positive on the unstable branch beyond. */
static double yl_det(const yl_shot *s)
{
    return s->d_psi * s->V_P - s->d_P * s->V_psi;
}

/* yl_stable: 1 if the shot lies on the stable branch (det < 0). */
static int yl_stable(const yl_shot *s)
{
    return yl_det(s) < 0;
}

/* yl_force_a: the first integral at the contact line on a — a function of
 * (psi, P) alone. */
static double yl_force_a(const yl_ctx *c, double psi, double P)
{
    double y = sin(psi);
    return 2.0 * y * cos(psi + c->ta - 0.5 * YL_PI) - P * y * y;
}

/* yl_newton: 2-D Newton on (psi, P) for the target (d, V), starting from *z
 * (psi, P).  Damped: a step whose shot fails is halved.  On success (0) *s is
 * the converged shot — the Newton step from it changes F by less than
 * tol/20 — and *z its parameters; -1 if it did not converge within
 * c->maxit iterations. */
static int yl_newton(yl_ctx *c, double *z, yl_shot *s)
{
    double psi = z[0], P = z[1];
    if (yl_shoot(c, psi, P, s) != 0) return -1;
    for (int it = 0; it < c->maxit; it++) {
        double det = s->d_psi * s->V_P - s->d_P * s->V_psi;
        if (!(det != 0) || !isfinite(det)) return -1;
        double rd = s->d - c->dt, rv = s->V - c->vt;
        double dpsi = -(s->V_P * rd - s->d_P * rv) / det;
        double dP = -(-s->V_psi * rd + s->d_psi * rv) / det;
        double y = sin(psi);
        double F = yl_force_a(c, psi, P);
        /* |dF| from the step, with dF/dpsi bounded by 2 + 2|P| y */
        double dF = fabs(dpsi) * (2.0 + 2.0 * fabs(P) * y) + fabs(dP) * y * y;
        if (dF <= 0.05 * c->tol * fabs(F)) {
            z[0] = psi;
            z[1] = P;
            return 0;
        }
        /* limit the filling-angle step to a factor of two */
        double lam = 1.0;
        if (psi + dpsi < 0.5 * psi) lam = -0.5 * psi / dpsi;
        if (psi + dpsi > 2.0 * psi) lam = psi / dpsi;
        yl_shot t;
        int ok = -1;
        for (int k = 0; k < 12; k++, lam *= 0.5) {
            if (yl_shoot(c, psi + lam * dpsi, P + lam * dP, &t) == 0) { ok = 0; break; }
        }
        if (ok != 0) return -1;
        psi += lam * dpsi;
        P += lam * dP;
        *s = t;
    }
    return -1;
}

/* The curve of fixed volume V(psi, P) = V_t, walked in the scaled
 * coordinates (psi/ps, P/pp). */
typedef struct {
    double ps, pp;   /* scales of psi and P */
    double zb[2];    /* base point (unscaled) */
    double t[2], n[2]; /* unit tangent and normal there (scaled) */
} yl_chart;

/* yl_chart_at: set chart ch at the shot s: tangent (-V_P pp, V_psi ps)/norm,
 * oriented so that d rises along it on the stable branch (dd/dtau = -det
 * ps pp / norm), normal along grad V. */
static void yl_chart_at(yl_chart *ch, const yl_shot *s)
{
    double g0 = s->V_psi * ch->ps, g1 = s->V_P * ch->pp;
    double m = hypot(g0, g1);
    ch->zb[0] = s->psi;
    ch->zb[1] = s->P;
    ch->n[0] = g0 / m;
    ch->n[1] = g1 / m;
    ch->t[0] = -ch->n[1];
    ch->t[1] = ch->n[0];
}

/* yl_chart_point: the point of the fixed-volume curve at tangent distance
 * tau from the chart's base, found by Newton along the normal.  *s receives
 * its shot.  Returns 0, or -1 if shots fail, it does not converge, or the
 * normal offset grows beyond half the tangent step (the step was too long for
 * the curve's bending). */
static int yl_chart_point(yl_ctx *c, const yl_chart *ch, double tau, yl_shot *s)
{
    double sg = 0, prev = INFINITY;
    for (int it = 0; it < 40; it++) {
        double psi = ch->zb[0] + (tau * ch->t[0] + sg * ch->n[0]) * ch->ps;
        double P = ch->zb[1] + (tau * ch->t[1] + sg * ch->n[1]) * ch->pp;
        if (yl_shoot(c, psi, P, s) != 0) return -1;
        double rv = s->V - c->vt;
        /* done at tol/50, or at the integrator's noise floor */
        if (fabs(rv) <= 0.02 * c->tol * c->vt ||
            (fabs(rv) <= c->tol * c->vt && fabs(rv) >= 0.5 * prev))
            return 0;
        prev = fabs(rv);
        double dv = s->V_psi * ch->ps * ch->n[0] + s->V_P * ch->pp * ch->n[1];
        if (!(dv != 0)) return -1;
        sg -= rv / dv;
        /* a far normal offset means the chart left the curve's neighbourhood */
        if (fabs(sg) > 0.5 * fabs(tau) + 1e-3) return -1;
    }
    return -1;
}

/* yl_walk: pseudo-arclength continuation along the curve of fixed volume,
 * from the stable shot *s (with s->d below the target c->dt, which may be
 * +INFINITY) in the direction of rising d.  Stops at the first point where d
 * reaches the target (then 0, with *s that bridge) or where det turns
 * non-negative (the fold: the stability limit).  *dmax receives the largest
 * d found — at the fold, the stability limit, located by Illinois regula
 * falsi on det — or at the edge where the shots stop meeting b (see below).
 * Returns 0, PENDULAR_ENOBRIDGE (the fold or edge comes first), or -1 if the
 * walk failed. */
static int yl_walk(yl_ctx *c, yl_shot *s, double *dmax)
{
    yl_chart ch;
    yl_shot t;
    ch.ps = s->psi;
    ch.pp = fmax(fabs(s->P), 1.0 / sin(s->psi));
    double h = 0.05;
    *dmax = s->d;
    for (int step = 0; step < 400; step++) {
        yl_chart_at(&ch, s);
        double slope = s->d_psi * ch.ps * ch.t[0] + s->d_P * ch.pp * ch.t[1];
        double tau = h;
        if (isfinite(c->dt) && slope > 0 && (c->dt - s->d) / slope < h)
            tau = 1.05 * (c->dt - s->d) / slope; /* aim just past the target */
        if (yl_chart_point(c, &ch, tau, &t) != 0) {
            h *= 0.5;
            /* The walk cannot go on: the family, with b placed at the
             * rising crossing of g, ends where g only touches zero (the two
             * placements of b merge; this happens at large contact angles
             * and P > 0).  Report that edge as the end of existence. */
            if (h < 1e-7) return *dmax >= c->dt ? -1 : PENDULAR_ENOBRIDGE;
            continue;
        }
        int past_fold = !yl_stable(&t);
        int past_target = t.d >= c->dt;
        if (!past_fold && !past_target) {
            *s = t;
            if (t.d > *dmax) *dmax = t.d;
            h = fmin(1.5 * h, 0.1);
            continue;
        }
        /* the event lies in (0, tau] of this chart; a = stable side */
        double a = 0, b = tau;
        yl_shot sa = *s, sb = t;
        if (past_fold) {
            double fa = yl_det(&sa), fb = yl_det(&sb);
            int side = 0;
            for (int it = 0; it < 100 && b - a > 1e-7 * tau; it++) {
                double m = (a * fb - b * fa) / (fb - fa);
                if (!(m > a && m < b)) m = 0.5 * (a + b);
                double fm;
                if (yl_chart_point(c, &ch, m, &t) != 0) fm = 1.0; /* as beyond */
                else fm = yl_det(&t);
                if (t.d > *dmax && fm < 0) *dmax = t.d;
                if (fm < 0) {
                    a = m; sa = t; fa = fm;
                    if (side == -1) fb *= 0.5;
                    side = -1;
                } else {
                    b = m; sb = t; fb = fm;
                    if (side == 1) fa *= 0.5;
                    side = 1;
                }
            }
            if (sa.d > *dmax) *dmax = sa.d;
            if (!(*dmax >= c->dt)) return PENDULAR_ENOBRIDGE;
            /* the target lies on the stable part [0, a] of this chart */
            b = a;
            sb = sa;
            a = 0;
            sa = *s;
            if (!(sb.d >= c->dt)) { *s = sb; return 0; } /* within rounding of the fold */
        }
        /* d(tau) = target on [a, b], d rising */
        double fa = sa.d - c->dt, fb = sb.d - c->dt;
        int side = 0;
        double dtol = 0.02 * c->tol * sin(s->psi);
        for (int it = 0; it < 100; it++) {
            if (fabs(fb) <= dtol) { *s = sb; return 0; }
            if (fabs(fa) <= dtol) { *s = sa; return 0; }
            double m = (a * fb - b * fa) / (fb - fa);
            if (!(m > a && m < b)) m = 0.5 * (a + b);
            if (yl_chart_point(c, &ch, m, &t) != 0) return -1;
            double fm = t.d - c->dt;
            if (fm < 0) {
                a = m; sa = t; fa = fm;
                if (side == -1) fb *= 0.5;
                side = -1;
            } else {
                b = m; sb = t; fb = fm;
                if (side == 1) fa *= 0.5;
                side = 1;
            }
            if (b - a <= 1e-15 * tau) { *s = fabs(fa) < fabs(fb) ? sa : sb; return 0; }
        }
        return -1;
    }
    return -1;
}

/* yl_guess: a cold start (psi, P).  The filling angle from the liquid in
 * the gap of two paraboloids (contact radius a with
 * a^2 = R d (sqrt(1 + 2V/(pi R d^2)) - 1), R = 2r/(1+r)), the pressure from a
 * circular meridian spanning the gap at the contact angles. */
static void yl_guess(const yl_ctx *c, double *z)
{
    double r = c->r, R = 2.0 * r / (1.0 + r), d = c->dt, V = c->vt;
    double a2 = d > 0 ? R * d * (sqrt(1.0 + 2.0 * V / (YL_PI * R * d * d)) - 1.0)
                      : sqrt(2.0 * V * R / YL_PI);
    double a = sqrt(a2);
    if (a > 0.9 * r) a = 0.9 * r;
    double psi = asin(a), chi = asin(a / r);
    double H = d + (1.0 - cos(psi)) + r * (1.0 - cos(chi));
    double den = cos(c->ta + psi) + cos(c->tb + chi);
    double rho = H / fmax(den, 0.1);
    double yn = a - rho * (1.0 - sin(c->ta + psi));
    if (yn < 0.3 * a) yn = 0.3 * a;
    z[0] = psi;
    z[1] = 1.0 / yn - 1.0 / rho;
}

/* yl_setup: fill the problem context of nc at tolerance tol. */
static void yl_setup(yl_ctx *c, const pendular_ncase *nc, const pendular_options *o,
                     double tol)
{
    c->r = nc->radius_ratio;
    c->ta = nc->contact_angle_a * PENDULAR_DEG;
    c->tb = nc->contact_angle_b * PENDULAR_DEG;
    c->dt = nc->separation;
    c->vt = nc->volume;
    c->tol = tol;
    /* local tolerance: two orders below the target, floored near roundoff */
    c->rk = fmax(1e-2 * tol, 2e-15);
    c->maxit = o && o->max_iterations > 0 ? o->max_iterations : 100;
    c->shots = 0;
}

/* yl_find: the stable bridge of c's target.  Tries Newton from the warm state
 * (a tangent predictor along d), then from the cold guess, keeping a result
 * only if it is on the stable branch; otherwise runs the bracketed search.
 * Returns 0 with *s and z, PENDULAR_ENOBRIDGE, or -1 (no convergence). */
static int yl_find(yl_ctx *c, const pendular_nresult *warm, double *z, yl_shot *s)
{
    if (warm && isfinite(warm->state[0]) && warm->state[0] > 0 && warm->state[0] < YL_PI &&
        isfinite(warm->state[1]) && warm->state[3] > 0 &&
        fabs(warm->state[3] - c->vt) <= 1e-6 * c->vt) {
        double dd = c->dt - warm->state[2];
        z[0] = warm->state[0] + warm->state[4] * dd;
        z[1] = warm->state[1] + warm->state[5] * dd;
        if (!(z[0] > 0.5 * warm->state[0])) { z[0] = warm->state[0]; z[1] = warm->state[1]; }
        if (yl_newton(c, z, s) == 0 && yl_stable(s)) return 0;
        z[0] = warm->state[0];
        z[1] = warm->state[1];
        if (yl_newton(c, z, s) == 0 && yl_stable(s)) return 0;
    }
    yl_guess(c, z);
    if (yl_newton(c, z, s) == 0 && yl_stable(s)) return 0;
    /* the robust path: the stable bridge at contact, then continuation in d
     * along the curve of fixed volume */
    if (c->dt == 0) return -1;
    double dt = c->dt, dmax;
    c->dt = 0;
    yl_guess(c, z);
    int rc = yl_newton(c, z, s) == 0 && yl_stable(s) ? 0 : -1;
    c->dt = dt;
    if (rc != 0) return -1;
    rc = yl_walk(c, s, &dmax);
    if (rc != 0) return rc;
    z[0] = s->psi;
    z[1] = s->P;
    /* polish with 2-D Newton (quadratic), keeping it only if still stable */
    double w[2] = {z[0], z[1]};
    yl_shot t;
    if (yl_newton(c, w, &t) == 0 && yl_stable(&t)) { z[0] = w[0]; z[1] = w[1]; *s = t; }
    return 0;
}

/* yl_solve: the model's solve (see model.h).  Fills every field of *out that
 * the exact meniscus gives meaning to:
 *   force           F* from the first integral at the contact line on a;
 *   force_tension   2 y cos phi at the neck (the thinnest section);
 *   force_pressure  -P y^2 there;
 *   neck_radius     y at the neck;
 *   meridian_radius the meridian's radius of curvature at the neck,
 *                   1/phi' (positive when concave; 0 if the meridian is
 *                   straight there);
 *   centre_x/_y     the centre of that osculating circle (xi, eta);
 *   residual        the largest relative spread between the first integral
 *                   at the neck, at a and at b (0 in exact arithmetic);
 *   state           psi, P, d, V, dpsi/dd and dP/dd at fixed V (warm starts). */
static pendular_status yl_solve(const pendular_ncase *nc, const pendular_options *o,
                                double tol, const pendular_nresult *warm,
                                pendular_nresult *out, pendular_error *err)
{
    yl_ctx c;
    yl_shot s;
    double z[2];
    yl_setup(&c, nc, o, tol);
    int rc = yl_find(&c, warm, z, &s);
    if (rc == PENDULAR_ENOBRIDGE)
        return pendular_fail(err, PENDULAR_ENOBRIDGE, "separation",
                             "No stable Young-Laplace bridge of volume %g exists at "
                             "separation %g: it is beyond the stability limit.",
                             nc->volume, nc->separation);
    if (rc != 0)
        return pendular_fail(err, PENDULAR_EMAXITER, NULL,
                             "The Young-Laplace solve did not converge "
                             "(%d shots).", c.shots);
    double psi = z[0], P = z[1];
    double Fa = yl_force_a(&c, psi, P);
    double Fb = 2.0 * s.yb * cos(s.phib) - P * s.yb * s.yb;
    double ft = 2.0 * s.yn * cos(s.phin), fp = -P * s.yn * s.yn;
    double Fn = ft + fp;
    double m = fmax(fabs(Fa), 1e-300);
    double res = fmax(fabs(Fa - Fb), fmax(fabs(Fa - Fn), fabs(Fb - Fn))) / m;
    double curv = cos(s.phin) / s.yn - P; /* phi' at the neck */
    double rho = fabs(curv) > 1e-12 ? 1.0 / curv : 0.0;
    out->force = Fa;
    out->force_tension = ft;
    out->force_pressure = fp;
    out->pressure = P;
    out->filling_angle_a = psi / PENDULAR_DEG;
    out->filling_angle_b = s.chi / PENDULAR_DEG;
    out->neck_radius = s.yn;
    out->meridian_radius = rho;
    out->centre_x = s.xn - rho * sin(s.phin);
    out->centre_y = s.yn + rho * cos(s.phin);
    out->iterations = c.shots;
    out->residual = res;
    double det = s.d_psi * s.V_P - s.d_P * s.V_psi;
    out->state[0] = psi;
    out->state[1] = P;
    out->state[2] = s.d;
    out->state[3] = nc->volume;
    out->state[4] = det != 0 ? s.V_P / det : 0;
    out->state[5] = det != 0 ? -s.V_psi / det : 0;
    for (int i = 4; i < 6; i++)
        if (!isfinite(out->state[i])) out->state[i] = 0;
    if (!(isfinite(Fa) && isfinite(res) && isfinite(out->centre_x) && isfinite(out->centre_y)))
        return pendular_fail(err, PENDULAR_EBADFUNC, NULL,
                             "A non-finite value arose in the Young-Laplace solve.");
    return PENDULAR_OK;
}

/* yl_limit: the model's rupture distance — the stability limit, the largest
 * separation at which a bridge of volume nc->volume exists: the fold of the
 * curve of fixed volume, found by walking it (yl_walk) from the stable bridge
 * at contact with an unreachable target.  d is stationary at the fold, so
 * its error is quadratic in the fold's location. */
static pendular_status yl_limit(const pendular_ncase *nc, const pendular_options *o,
                                double tol, double *d_rup, pendular_error *err)
{
    yl_ctx c;
    yl_shot s;
    double z[2], dmax = 0;
    pendular_ncase n0 = *nc;
    n0.separation = 0;
    yl_setup(&c, &n0, o, tol);
    if (yl_find(&c, NULL, z, &s) != 0)
        return pendular_fail(err, PENDULAR_EMAXITER, NULL,
                             "The Young-Laplace bridge at contact did not converge.");
    c.dt = INFINITY;
    int rc = yl_walk(&c, &s, &dmax);
    if (rc != PENDULAR_ENOBRIDGE)
        return pendular_fail(err, PENDULAR_EMAXITER, NULL,
                             "The Young-Laplace stability limit was not found.");
    *d_rup = dmax;
    return PENDULAR_OK;
}

/* The model table.  Default tolerance 1e-8 relative in F. */
const pendular_model_type pendular_model_young_laplace = {
    "young-laplace",
    1e-8,
    yl_solve,
    yl_limit,
};
