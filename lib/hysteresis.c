/*
 * hysteresis.c — the retraction branch of a bridge, its work of rupture, and
 * the hysteresis cycle of a curve (pendular.h, "HYSTERESIS CYCLE").
 *
 * A bridge formed at contact and pulled apart meets the spheres at the
 * receding contact angle (pendular_moving_case with motion RETRACT); it
 * breaks at the rupture distance of that angle.  The work done on it from
 * contact to rupture is W = integral_0^{d_rup} F(d) dd (J), the energy a
 * granular assembly dissipates per bridge ruptured (e.g. Pitois et al. 2000,
 * Willett et al. 2000).  F is smooth on [0, d_rup] (it drops to 0 only past
 * rupture), so composite Simpson on the n points of a linear curve from 0 to
 * the rupture distance converges as h^4.
 *
 * On approach the bridge meets the spheres at the advancing angle; a pair
 * coated with liquid forms its bridge when the spheres touch (Lian et al.
 * 1993, Willett et al. 2000: the bridge forms at contact and ruptures at
 * D_rup), so by default the approach carries no force before contact.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"

/* pendular_motion_check: see model.h. */
pendular_status pendular_motion_check(const pendular_dynamics *d, unsigned endpoint,
                                      pendular_error *err)
{
    if (d->bridge != PENDULAR_BRIDGE_AT_CONTACT && d->bridge != PENDULAR_BRIDGE_EXISTS)
        return pendular_fail(err, PENDULAR_EINVAL, "bridge",
                             "bridge = %d is not a pendular_bridge (at_contact or exists)",
                             d->bridge);
    if (d->motion != PENDULAR_MOTION_CYCLE) return PENDULAR_OK; /* bridge: the cycle's */
    if (endpoint == PENDULAR_FOR_FORCE)
        return pendular_fail(err, PENDULAR_EINVAL, "motion",
                             "motion \"cycle\" is a curve's (both branches); a force takes "
                             "\"approach\" or \"retract\"");
    if (d->contact_angle_receding_a < 0.0 && d->contact_angle_receding_b < 0.0)
        return pendular_fail(err, PENDULAR_EINVAL, "contact_angle_receding",
                             "motion \"cycle\" needs a receding contact angle: give "
                             "contact_angle_receding (or contact_angle_receding_a/_b)");
    return PENDULAR_OK;
}

/* simpson: composite Simpson of the forces of the n (odd) points pts,
 * equally spaced from 0 to pts[n-1].separation (J for N and m). */
static double simpson(const pendular_point *pts, size_t n)
{
    /* h/3 (f0 + 4 f1 + 2 f2 + ... + 4 f_{n-2} + f_{n-1}); the last point is
       at the rupture distance itself, still a bridge */
    double h = pts[n - 1].separation / (double)(n - 1), s = pts[0].force + pts[n - 1].force;
    for (size_t i = 1; i + 1 < n; i++) s += (i % 2 ? 4.0 : 2.0) * pts[i].force;
    return h / 3.0 * s;
}

/* pendular_work_of_rupture: see pendular.h. */
pendular_status pendular_work_of_rupture(const pendular_case *c, const pendular_dynamics *d,
                                         const pendular_options *o, size_t n, double *work,
                                         double *rupture_distance, pendular_error *err)
{
    *work = 0.0;
    *rupture_distance = 0.0;
    if (n == 0) n = PENDULAR_WORK_POINTS;
    if (n < 3 || n % 2 == 0 || n > PENDULAR_MAX_POINTS)
        return pendular_fail(err, PENDULAR_EINVAL, "points",
                             "points must be odd and in [3, %d] for Simpson's rule, got %zu",
                             PENDULAR_MAX_POINTS, n);
    pendular_status st = pendular_validate_dynamics(d, err);
    if (st) return st;
    pendular_dynamics r = d ? *d : pendular_dynamics_default();
    r.motion = PENDULAR_MOTION_RETRACT;
    r.bridge = PENDULAR_BRIDGE_AT_CONTACT;
    pendular_case m = pendular_moving_case(c, &r);
    pendular_point *pts = malloc(n * sizeof *pts);
    if (!pts) return pendular_fail(err, PENDULAR_EINVAL, NULL, "out of memory for %zu points", n);
    double d_rup = 0.0;
    st = pendular_curve(&m, o, 0.0, -1.0, n, PENDULAR_LINEAR, pts, &d_rup, err);
    if (st == PENDULAR_OK) {
        *work = simpson(pts, n);
        *rupture_distance = d_rup;
        if (!isfinite(*work)) {
            *work = 0.0;
            st = pendular_fail(err, PENDULAR_EBADFUNC, NULL, "the work of rupture is not finite");
        }
    }
    free(pts);
    return st;
}

/* pendular_cycle_inputs: see pendular.h. */
void pendular_cycle_inputs(const pendular_input *in, pendular_input out[3])
{
    static const int motion[3] = {PENDULAR_MOTION_APPROACH, PENDULAR_MOTION_RETRACT,
                                  PENDULAR_MOTION_RETRACT};
    double deadline = in->o.deadline;
    if (in->o.budget > 0.0) { /* one budget for the three, from now */
        double d = pendular_clock() + in->o.budget;
        if (deadline <= 0.0 || d < deadline) deadline = d;
    }
    for (int k = 0; k < 3; k++) {
        out[k] = *in;
        out[k].o.deadline = deadline;
        out[k].d.motion = motion[k];
        out[k].d.bridge = PENDULAR_BRIDGE_AT_CONTACT;
    }
    out[2].range.separation_min = 0.0;
    out[2].range.separation_max = -1.0;
    out[2].range.points = PENDULAR_WORK_POINTS;
    out[2].range.spacing = PENDULAR_LINEAR;
}

/* angled: 1 if a contact angle of the normalised case nc is not 0. */
static int angled(const pendular_ncase *nc)
{
    return nc->contact_angle_a != 0.0 || nc->contact_angle_b != 0.0;
}

/* work_of: *w, the work of rupture of the work curve (nw points), or the
 * error (field "work_of_rupture") that keeps it from being computed. */
static pendular_status work_of(const pendular_point *work, size_t nw, double *w,
                               pendular_error *err)
{
    memset(err, 0, sizeof *err);
    *w = 0.0;
    if (nw < 3 || nw % 2 == 0)
        return pendular_fail(err, PENDULAR_EINVAL, "work_of_rupture",
                             "Simpson's rule needs an odd number (>= 3) of work points, got %zu",
                             nw);
    for (size_t i = 0; i < nw; i++)
        if (work[i].status != PENDULAR_OK || work[i].ruptured)
            return pendular_fail(err, work[i].status ? work[i].status : PENDULAR_ENOBRIDGE,
                                 "work_of_rupture",
                                 "the work of rupture cannot be computed: the retraction failed "
                                 "at separation %.6g m, before its rupture distance %.6g m (%s)",
                                 work[i].separation, work[nw - 1].separation,
                                 pendular_strerror(work[i].status ? work[i].status
                                                                  : PENDULAR_ENOBRIDGE));
    *w = simpson(work, nw);
    if (isfinite(*w)) return PENDULAR_OK;
    *w = 0.0;
    return pendular_fail(err, PENDULAR_EBADFUNC, "work_of_rupture",
                         "the work of rupture is not finite");
}

/* pendular_cycle_finish: see pendular.h. */
pendular_status pendular_cycle_finish(const pendular_input *in, pendular_point *approach,
                                      size_t n, const pendular_curve_info *approach_info,
                                      const pendular_curve_info *retract_info,
                                      const pendular_point *work, size_t nw,
                                      pendular_cycle_info *info, pendular_error *err)
{
    memset(info, 0, sizeof *info);
    info->approach = *approach_info;
    info->retract = *retract_info;
    info->bridge = in->d.bridge;
    info->effects = PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_HYSTERESIS | PENDULAR_EFFECT_RUPTURE;
    if (angled(&approach_info->normalised) || angled(&retract_info->normalised))
        info->effects |= PENDULAR_EFFECT_WETTING;
    for (size_t i = 0; in->d.bridge == PENDULAR_BRIDGE_AT_CONTACT && i < n; i++) {
        pendular_point *p = &approach[i];
        if (!(p->separation > 0.0)) continue; /* contact: the bridge forms */
        p->force = p->force_normalised = 0.0;
        p->ruptured = 0;
        p->status = PENDULAR_OK;
        p->model = NULL;
        p->error_bound = -1.0;
        p->not_formed = 1;
    }
    pendular_status st = work_of(work, nw, &info->work_of_rupture, &info->work_error);
    info->work_status = st;
    if (st && err) *err = info->work_error;
    return st;
}

/* pendular_curve_cycle: see pendular.h. */
pendular_status pendular_curve_cycle(const pendular_input *in, pendular_point *approach,
                                     pendular_point *retract, pendular_cycle_info *info,
                                     pendular_error *err)
{
    memset(info, 0, sizeof *info);
    if (in->d.motion != PENDULAR_MOTION_CYCLE)
        return pendular_fail(err, PENDULAR_EINVAL, "motion",
                             "a cycle is drawn for motion \"cycle\"");
    pendular_status st = pendular_validate_dynamics(&in->d, err);
    if (st) return st;
    pendular_input k[3];
    pendular_curve_info ci[3];
    pendular_error e[3];
    pendular_status s[3];
    pendular_cycle_inputs(in, k);
    pendular_point *work = malloc(PENDULAR_WORK_POINTS * sizeof *work);
    if (!work) return pendular_fail(err, PENDULAR_EINVAL, NULL, "out of memory");
    pendular_point *dst[3] = {approach, retract, work};
    for (int i = 0; i < 3; i++) {
        memset(&e[i], 0, sizeof e[i]);
        s[i] = pendular_curve_input(&k[i], dst[i], &ci[i], &e[i]);
        if (!pendular_curve_answered(s[i], &e[i])) {
            if (err) *err = e[i];
            free(work);
            return s[i];
        }
    }
    st = pendular_cycle_finish(in, approach, (size_t)in->range.points, &ci[0], &ci[1], work,
                               PENDULAR_WORK_POINTS, info, err);
    free(work);
    for (int i = 0; i < 2; i++)
        if (s[i] != PENDULAR_OK) {
            if (err) *err = e[i];
            return s[i];
        }
    return st;
}
