/*
 * willett.c — the Willett et al. (2000) closed form: model "willett".
 *
 * Willett, Adams, Johnson & Seville, "Capillary bridges between two spherical
 * bodies", Langmuir 16 (2000) 9396-9405, give for the force of a bridge of
 * volume V at gap s the simplified fit
 *     F = 2 pi R sigma cos(theta) / (1 + 2.1 S + 10 S^2),  S = (s/2) sqrt(R/V),
 * exact at contact for small bridges (F -> 2 pi R sigma cos theta) and
 * decaying with the gap.  For unequal spheres R is the Derjaguin radius
 * R = 2 R_a R_b / (R_a + R_b) (as DEM codes use it; not R_a R_b/(R_a + R_b),
 * which halves the force).  Normalised by R_max: R* = 2r/(1+r), and
 * F* = F / (pi R_max sigma) = 2 R* cos(theta) / (1 + 2.1 S + 10 S^2).
 * With two contact angles, theta is their arithmetic mean (the mean angle,
 * not a product of cosines).
 *
 * Only the force has a meaning here: pressure, filling angles, neck, meridian
 * and centre, and the tension/pressure split are left 0 (the driver zeroes
 * the result).  The model has no
 * rupture law of its own in this library (limit = NULL, so rupture "model"
 * gives PENDULAR_ENOTSUP); use "lian".
 */
#include <math.h>

#include "model.h"

/* pendular_derjaguin_case: see model.h. */
pendular_status pendular_derjaguin_case(const pendular_ncase *nc, const char *name, double *R,
                                        double *theta, pendular_error *err)
{
    if (nc->contact_angle_a >= 90.0 || nc->contact_angle_b >= 90.0)
        return pendular_fail(err, PENDULAR_ENOTSUP,
                             nc->contact_angle_a >= 90.0 ? "contact_angle_a" : "contact_angle_b",
                             "The %s closed form is made for wetting bridges (contact angles "
                             "below 90 degrees); use model \"toroidal\".",
                             name);
    *R = 2.0 * nc->radius_ratio / (1.0 + nc->radius_ratio);
    *theta = 0.5 * (nc->contact_angle_a + nc->contact_angle_b) * PENDULAR_DEG;
    return PENDULAR_OK;
}

/* willett_solve: the closed form above (see model.h for the contract).
 * Never fails for a case the driver lets through. */
static pendular_status willett_solve(const pendular_ncase *nc, const pendular_options *o,
                                     double tol, const pendular_nresult *warm,
                                     pendular_nresult *out, pendular_error *err)
{
    (void)o;
    (void)tol;
    (void)warm;
    double R, th;
    pendular_status st = pendular_derjaguin_case(nc, "Willett", &R, &th, err);
    if (st != PENDULAR_OK) return st;
    double S = 0.5 * nc->separation * sqrt(R / nc->volume);
    double F = 2.0 * R * cos(th) / (1.0 + 2.1 * S + 10.0 * S * S);
    if (!isfinite(F))
        return pendular_fail(err, PENDULAR_EBADFUNC, NULL,
                             "The Willett closed form gave a non-finite force.");
    out->force = F;
    return PENDULAR_OK;
}

/* The model table: exact arithmetic, so the tolerance is unused. */
const pendular_model_type pendular_model_willett = {
    "willett",
    1e-15,
    willett_solve,
    NULL,
};
