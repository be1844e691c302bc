/*
 * torus.h — the geometry of the toroidal bridge, shared by the two toroidal
 * methods ("toroidal" and "toroidal-newton").
 *
 * Normalised frame of the seed paper: sphere A radius 1 at the origin, sphere B
 * radius r at (L, 0), L = 1 + d + r.  The meridian is the lower arc of a
 * circle of centre (xi, eta) and radius rho: y(x) = eta - sqrt(rho^2 - (x-xi)^2).
 *
 * The law of cosines in the triangle (A's centre, contact point, circle
 * centre) gives |Omega|^2 = 1 + rho^2 + 2 rho cos(theta_a), and likewise from
 * B, so rho alone fixes the whole bridge (torus_geometry).  All quantities
 * that vanish for small bridges (eta^2 near the pinch, cap heights, contact
 * points relative to the centre) are computed without cancellation: see
 * torus.c.
 */
#ifndef PENDULAR_TORUS_H
#define PENDULAR_TORUS_H

#include "pendular.h"

/* What depends on the case only, not on rho. */
typedef struct {
    double r, d, L;         /* radius ratio, gap, centre distance */
    double ca, sa, cb, sb;  /* cos/sin of theta_a, theta_b */
    double ta, tb;          /* theta_a, theta_b in radians */
    double xi0, m;          /* xi = xi0 + rho m / L */
    double A0, B0, C0;      /* eta^2 - rho^2 = -A0 + 2 B0 rho - C0 rho^2 */
    double rho1;            /* torus_rho_min(), or -1 if no bridge exists */
} torus_setup;

/* The bridge for one rho. */
typedef struct {
    double rho, xi, eta;
    double xA, yA, xB, yB; /* contact points */
    double uA, wA, uB, wB; /* contact points relative to the centre:
                              u = x - xi, w = eta - y (>= 0 on the lower arc) */
    double cpsi, spsi;     /* cos/sin of the filling angle psi on A */
    double cchi, schi;     /* cos/sin of chi on B */
    double hA, hB;         /* cap heights */
    double neck;           /* eta - rho, computed without cancellation */
    double volume;         /* V* of the bridge */
} torus_geom;

/* torus_setup_init: fill s for the normalised case nc (angles in degrees). */
/* torus_family_init: only what the family in psi needs (r, d, L, the
 * angles, their cosines and sines); torus_setup_init adds the rho family's
 * constants. */
void torus_family_init(torus_setup *s, const pendular_ncase *nc);
void torus_setup_init(torus_setup *s, const pendular_ncase *nc);

/* torus_rho_min: the smallest rho with eta >= rho (the neck pinches there),
 * 0 when d == 0; returns -1 if eta < rho for every rho (no toroidal bridge
 * at this gap). */
double torus_rho_min(const torus_setup *s);

/* torus_geometry: the bridge of meridian radius rho = s->rho1 + delta
 * (delta > 0; s->rho1 >= 0) into *g.  Parametrising by the distance delta
 * from the pinch keeps the neck radius exact near it.  Returns 0 if it is a
 * valid bridge (contact points on the lower arc, above the axis, in the gap
 * side of each sphere, finite volume), -1 otherwise (g partially filled). */
int torus_geometry(const torus_setup *s, double delta, torus_geom *g);

/* torus_newton_system: the paper's five equations f(X) (eqs. 7-10, 14; f3,
 * f4 derived from the contact condition for unequal angles, see
 * toroidal_newton.c) and their analytic Jacobian J[a][b] = d f_a / d X_b at
 * X = (x_A, x_B, xi, eta, rho), for volume V.  Returns 0, or -1 if X is
 * outside the domain where f is defined (|x_A| >= 1, |L - x_B| >= r,
 * rho <= 0, |x - xi| >= rho).  J may be NULL. */
int torus_newton_system(const torus_setup *s, double V, const double X[5], double f[5],
                        double J[5][5]);

/* torus_volume_from: V* of the bridge of *g whose xi, eta, rho, neck and
 * contact points (x, y, u, w, cos/sin of the filling angles) are already set;
 * sets g->hA, g->hB and g->volume.  Used by torus_geometry and by the
 * Newton method, whose unknowns give the points directly. */
double torus_volume_from(const torus_setup *s, torus_geom *g);

/* torus_y2_integral: int_{uA}^{uB} y(u)^2 du for the lower arc of radius rho
 * whose lowest point (u = 0) has height n, the ends given relative to the
 * centre (u = x - xi, w = sqrt(rho^2 - u^2) >= 0).  Cancellation-free. */
double torus_y2_integral(double n, double rho, double uA, double wA, double uB, double wB);

/* ---- the whole family, parametrised by the filling angle psi on A ------
 *
 * Given psi, the contact point P_A = (cos psi, sin psi) and the unit vector
 * m_A = (cos beta_A, sin beta_A), beta_A = psi + theta_a, are known; the
 * meridian leaves P_A along (sin beta_A, -cos beta_A) and turns with the
 * signed curvature kappa = 1/rho (> 0 concave, 0 flat, < 0 convex), its
 * centre at P_A + rho m_A.  The law of cosines at B with a signed rho gives
 * kappa linearly (lib/PHYSICS.md, "The whole toroidal family"), and B's
 * outward normal n_B = (-cos chi, sin chi) from the 2x2 system
 * (kappa r I + Rot(-theta_b)) n_B = m_A + kappa (P_A - O_B), so nothing
 * divides by kappa and the flat meniscus is an ordinary point.  The meridian
 * turns by Delta = pi - psi - chi - theta_a - theta_b from A to B (the sign
 * of kappa).  Volume: the solid of the chord P_A P_B (a frustum), minus the
 * circular segment between chord and arc by Pappus (area c^2 G(Delta/2),
 * centroid E(Delta/2) c from the chord), minus the caps; with dV/dpsi. */
typedef struct {
    double psi, cpsi, spsi, hA; /* filling angle on A, cos, sin, 1 - cos */
    double cba, sba;            /* cos, sin of beta_A = psi + theta_a */
    double kappa;               /* signed meridian curvature 1/rho */
    double cchi, schi, hB;      /* chi on B, and hB = r (1 - cos chi) */
    double turn;                /* Delta, the meridian's turning from A to B */
    double half0, chalf, shalf; /* the half-turning as atan2(shalf, chalf)
                                   gives it (their ratio is what counts),
                                   before its wrap onto the branch (torus.c:
                                   a solve's next point follows it) */
    double volume, dvolume;     /* V*(psi) and its derivative in psi */
} torus_bridge;

/* torus_bridge_at: the bridge of filling angle psi on A for setup s (its
 * angles may be 0 .. 180 deg) into *b.  Returns 0 for a pendular bridge;
 * -1 where none exists because psi is too small for this gap (the
 * meridian reaches the axis: the neck pinches, or the contact line on A
 * shrinks to its pole), +1 where psi is too large (the liquid engulfs a
 * sphere: psi or chi reaches 180 deg, or a convex meridian reaches the
 * axis behind a contact line).  The volume's derivative is computed only
 * when want_dv. */
int torus_bridge_at(const torus_setup *s, double psi, int want_dv, torus_bridge *b);

/* torus_bridge_solve: the bridge of volume V for setup s: safeguarded
 * Newton / inverse Hermite steps in ln psi on ln V*(psi) = ln V (the
 * safeguards of lib/roots.h's pendular_root_newton, written out in torus.c),
 * the bracket psi in (0, pi) whose ends' signs are known (pinch /
 * engulfing), from psi_guess (> 0), or 0 for the thin-gap estimate.  tol is
 * the relative tolerance on psi, maxit the cap on evaluations (*evals counts
 * them all, the last usually without the derivative; b->dvolume is then 0).
 * Returns PENDULAR_OK with *b and *evals, PENDULAR_ENOBRIDGE naming the volume when
 * the bracket closes on an end of the family (V below the pinched bridge,
 * or above the engulfing one), PENDULAR_EMAXITER at the cap. */
pendular_status torus_bridge_solve(const torus_setup *s, double V, double tol, int maxit,
                                   double psi_guess, torus_bridge *b, int *evals,
                                   pendular_error *err);

/* torus_force_section: the force of the bridge b (its psi, cos/sin psi,
 * hA, beta_A's cos/sin, kappa, cos/sin chi, hB and turn are used) into out
 * (force, its parts, pressure, filling angles, neck = the section's radius,
 * meridian radius and centre; the latter two 0 when kappa == 0).
 * On every toroidal section the first integral is F* = y (kappa y_A +
 * sin beta_A) with P = sin(beta)/y - kappa; the section is the one where
 * the meridian is parallel to the axis (phi = 0: the gorge of a concave
 * meniscus, the belly of a convex one) when it lies on the bridge.
 * Otherwise: concave, the nearer contact line (the narrowest section);
 * convex, the section at arc length S (S/s0)^2 from A when the belly lies
 * at s0 > S beyond B (S the bridge's arc length; mirrored when it lies
 * behind A): it moves from that contact line (belly at it) to the far one
 * as the belly recedes, i.e. as the meniscus flattens, and reaches the
 * section the concave rule uses at kappa = 0+ (the narrower end of the flat
 * cone) quadratically in kappa.  So F* is continuous, and smooth, through
 * kappa = 0, and continuous (with a kink, as for the gorge) wherever the
 * gorge or belly crosses a contact line. */
void torus_force_section(const torus_setup *s, const torus_bridge *b, pendular_nresult *out);

/* torus_existence_limit: the largest gap d* at which a toroidal bridge of
 * nc's volume and angles exists (its neck pinches there, eta = rho); nc's
 * separation is ignored.  tol is the relative tolerance on d*.  The same
 * for both toroidal methods: a property of the geometry, not of a solver. */
pendular_status torus_existence_limit(const pendular_ncase *nc, double tol, double *d_rup,
                                      pendular_error *err);

#endif
