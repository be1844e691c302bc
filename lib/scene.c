/*
 * scene.c — assemblies of spheres (pendular_scene.h): validation of a scene
 * naming the element at fault, the pair search on a hashed uniform cell grid,
 * the choice of the contact angle per pair (hysteresis), the solve of each
 * bridge through a caller's callback plus the viscous force, and the net
 * force on every particle.  The physics of one bridge is pendular_force's
 * (or the callback's); nothing here knows a model's equations.
 */
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "auto.h"
#include "model.h"
#include "pendular_scene.h"

/* scene_fail: fill out->error with status, field (static, or out->field
 * from element(); NULL: none) and the message "field: msg". */
static pendular_status scene_fail(pendular_scene_result *out, pendular_status st,
                                  const char *field, const char *msg)
{
    out->error.status = st;
    out->error.field = field;
    char *m = out->error.message;
    size_t cap = sizeof out->error.message, n = 0, len = strlen(msg);
    if (field) n = (size_t)snprintf(m, cap, "%.63s: ", field);
    if (len > cap - 1 - n) len = cap - 1 - n; /* cut a long message */
    memcpy(m + n, msg, len);
    m[n + len] = '\0';
    return st;
}

/* element: the field name "array[i].member" (or "array[i]" when member is
 * NULL), kept in out->field. */
static const char *element(pendular_scene_result *out, const char *array, size_t i,
                           const char *member)
{
    snprintf(out->field, sizeof out->field, "%s[%zu]%s%s", array, i, member ? "." : "",
             member ? member : "");
    return out->field;
}

/* no_memory: the out-of-memory failure. */
static pendular_status no_memory(pendular_scene_result *out)
{
    return scene_fail(out, PENDULAR_EINVAL, NULL, "out of memory for the scene");
}

/* angle_ok: t within the field table's contact_angle bounds, [0, 180)
 * degrees (the same rule as /force; the models that cannot take an angle
 * answer not_supported per bridge). */
static int angle_ok(double t)
{
    static const char name[] = "contact_angle";
    const pendular_field *f = pendular_field_find(name, sizeof name - 1);
    return isfinite(t) && t >= f->min && t < f->max;
}

/* cmp_id: the order of pendular_scene_id by id, then index. */
static int cmp_id(const void *x, const void *y)
{
    const pendular_scene_id *a = x, *b = y;
    if (a->id != b->id) return a->id < b->id ? -1 : 1;
    return a->index < b->index ? -1 : a->index > b->index;
}

/* pendular_scene_ids: see pendular_scene.h. */
pendular_scene_id *pendular_scene_ids(const pendular_particle *p, size_t n)
{
    pendular_scene_id *ids = malloc((n ? n : 1) * sizeof *ids);
    if (!ids) return NULL;
    for (size_t i = 0; i < n; i++) ids[i] = (pendular_scene_id){p[i].id, i};
    qsort(ids, n, sizeof *ids, cmp_id);
    return ids;
}

/* pendular_scene_find_id: see pendular_scene.h. */
long long pendular_scene_find_id(const pendular_scene_id *ids, size_t n, long long id)
{
    size_t lo = 0, hi = n; /* the first slot with ids[k].id >= id */
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (ids[mid].id < id) lo = mid + 1;
        else hi = mid;
    }
    return lo < n && ids[lo].id == id ? (long long)ids[lo].index : -1;
}

/* validate_particles: every particle's fields, then unique ids. */
static pendular_status validate_particles(const pendular_scene *s, pendular_scene_result *out)
{
    for (size_t i = 0; i < s->n_particles; i++) {
        const pendular_particle *p = &s->particles[i];
        for (int k = 0; k < 3; k++)
            if (!isfinite(p->position[k]))
                return scene_fail(out, PENDULAR_EINVAL, element(out, "particles", i, "position"),
                                  "every coordinate must be a finite number of m");
        if (!isfinite(p->radius) || p->radius < 1e-12 || p->radius > 1e12)
            return scene_fail(out, PENDULAR_EINVAL, element(out, "particles", i, "radius"),
                              "the radius must be a finite number in [1e-12, 1e12] m");
        if (p->has_contact_angle && !angle_ok(p->contact_angle))
            return scene_fail(out, PENDULAR_EINVAL, element(out, "particles", i, "contact_angle"),
                              "the contact angle must be in [0, 180) degrees");
        if (p->has_contact_angle_receding && !angle_ok(p->contact_angle_receding))
            return scene_fail(out, PENDULAR_EINVAL, element(out, "particles", i, "contact_angle_receding"),
                              "the receding contact angle must be in [0, 180) degrees");
        if (s->has_velocities)
            for (int k = 0; k < 3; k++)
                if (!isfinite(p->velocity[k]))
                    return scene_fail(out, PENDULAR_EINVAL, element(out, "particles", i, "velocity"),
                                      "every component must be a finite number of m/s");
    }
    if (s->n_particles < 2) return PENDULAR_OK;
    pendular_scene_id *ids = pendular_scene_ids(s->particles, s->n_particles);
    if (!ids) return no_memory(out);
    pendular_status st = PENDULAR_OK;
    for (size_t i = 1; i < s->n_particles && st == PENDULAR_OK; i++)
        if (ids[i].id == ids[i - 1].id) {
            char msg[96];
            snprintf(msg, sizeof msg, "the id %lld is also the id of particles[%zu]", ids[i].id,
                     ids[i - 1].index);
            st = scene_fail(out, PENDULAR_EINVAL, element(out, "particles", ids[i].index, "id"), msg);
        }
    free(ids);
    return st;
}

/* A bridge's pair as one sortable key (smaller index first). */
typedef struct {
    size_t lo, hi, k;
} pair_key;

static int cmp_pair(const void *x, const void *y)
{
    const pair_key *a = x, *b = y;
    if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
    if (a->hi != b->hi) return a->hi < b->hi ? -1 : 1;
    return a->k < b->k ? -1 : a->k > b->k;
}

/* unique_bridges: no pair of particles has two explicit bridges (in either
 * order): its force would count twice.  O(B log B). */
static pendular_status unique_bridges(const pendular_scene *s, pendular_scene_result *out)
{
    size_t n = s->n_bridges;
    if (n < 2) return PENDULAR_OK;
    pair_key *keys = malloc(n * sizeof *keys);
    if (!keys) return no_memory(out);
    for (size_t k = 0; k < n; k++) {
        size_t a = s->bridges[k].a, b = s->bridges[k].b;
        keys[k] = (pair_key){a < b ? a : b, a < b ? b : a, k};
    }
    qsort(keys, n, sizeof *keys, cmp_pair);
    pendular_status st = PENDULAR_OK;
    for (size_t i = 1; i < n && st == PENDULAR_OK; i++)
        if (keys[i].lo == keys[i - 1].lo && keys[i].hi == keys[i - 1].hi) {
            char msg[96];
            snprintf(msg, sizeof msg, "the same two particles as bridges[%zu]", keys[i - 1].k);
            st = scene_fail(out, PENDULAR_EINVAL, element(out, "bridges", keys[i].k, NULL), msg);
        }
    free(keys);
    return st;
}

/* validate_scene: the scene's own fields, its particles and its bridges. */
static pendular_status validate_scene(const pendular_scene *s, pendular_scene_result *out)
{
    pendular_error e;
    pendular_case probe = {1, 1, 0, 1e-3, 0, 0, 1};
    if (s->n_particles > 0 && !s->particles)
        return scene_fail(out, PENDULAR_EINVAL, "particles", "no particle array");
    if (pendular_validate(&probe, &s->options, &e)) /* the options alone */
        return scene_fail(out, e.status, e.field, e.message);
    if (!isfinite(s->surface_tension) || s->surface_tension < 1e-12 || s->surface_tension > 1e12)
        return scene_fail(out, PENDULAR_EINVAL, "surface_tension",
                          "must be a finite number in [1e-12, 1e12] N/m");
    if (!angle_ok(s->contact_angle))
        return scene_fail(out, PENDULAR_EINVAL, "contact_angle",
                          "must be in [0, 180) degrees");
    if (s->has_contact_angle_receding && !angle_ok(s->contact_angle_receding))
        return scene_fail(out, PENDULAR_EINVAL, "contact_angle_receding",
                          "must be in [0, 180) degrees");
    if (s->motion != PENDULAR_MOTION_NONE && s->motion != PENDULAR_MOTION_APPROACH &&
        s->motion != PENDULAR_MOTION_RETRACT)
        return scene_fail(out, PENDULAR_EINVAL, "motion",
                          "must be none, approach or retract");
    if (s->has_viscosity && (!isfinite(s->viscosity) || s->viscosity < 0.0))
        return scene_fail(out, PENDULAR_EINVAL, "viscosity",
                          "must be a finite number >= 0 Pa s");
    if (!isfinite(s->min_gap) || s->min_gap < 0.0)
        return scene_fail(out, PENDULAR_EINVAL, "min_gap",
                          "must be 0 (default: R* / 100) or a finite number > 0 m");
    if (s->n_bridges == 0 && !(isfinite(s->volume_per_bridge) && s->volume_per_bridge > 0.0))
        return scene_fail(out, PENDULAR_EINVAL, "volume_per_bridge",
                          "give bridges, or a finite volume_per_bridge > 0 m^3");
    pendular_status st = validate_particles(s, out);
    if (st) return st;
    for (size_t k = 0; k < s->n_bridges; k++) {
        const pendular_scene_bridge *b = &s->bridges[k];
        if (b->a >= s->n_particles)
            return scene_fail(out, PENDULAR_EINVAL, element(out, "bridges", k, "a"), "no such particle");
        if (b->b >= s->n_particles || b->b == b->a)
            return scene_fail(out, PENDULAR_EINVAL, element(out, "bridges", k, "b"),
                              b->b == b->a ? "a bridge joins two different particles"
                                           : "no such particle");
        if (!isfinite(b->volume) || !(b->volume > 0.0))
            return scene_fail(out, PENDULAR_EINVAL, element(out, "bridges", k, "volume"),
                              "must be a finite number > 0 m^3");
    }
    return unique_bridges(s, out);
}

/* advancing / receding: particle i's angles: its own, else the scene's;
 * receding -1 when neither gives one. */
static double advancing(const pendular_scene *s, size_t i)
{
    const pendular_particle *p = &s->particles[i];
    return p->has_contact_angle ? p->contact_angle : s->contact_angle;
}

static double receding(const pendular_scene *s, size_t i)
{
    const pendular_particle *p = &s->particles[i];
    if (p->has_contact_angle_receding) return p->contact_angle_receding;
    return s->has_contact_angle_receding ? s->contact_angle_receding : -1.0;
}

/* pair_case: the physical case of pair p (solved at 0 when overlapping),
 * its advancing angles. */
static pendular_case pair_case(const pendular_scene *s, const pendular_scene_pair *p)
{
    pendular_case c = {p->radius_a, p->radius_b,
                       p->contact ? 0.0 : p->separation, p->volume,
                       advancing(s, p->a), advancing(s, p->b), s->surface_tension};
    return c;
}

/* pair_dynamics: the effects' inputs of pair p: its motion, receding angles
 * and, when the scene has a viscosity and velocities, the viscous inputs. */
static pendular_dynamics pair_dynamics(const pendular_scene *s, const pendular_scene_pair *p)
{
    pendular_dynamics d = pendular_dynamics_default();
    d.contact_angle_receding_a = receding(s, p->a);
    d.contact_angle_receding_b = receding(s, p->b);
    d.motion = p->motion;
    if (s->has_viscosity && s->has_velocities) {
        d.viscosity = s->viscosity;
        d.relative_velocity = p->relative_velocity;
        d.min_gap = s->min_gap;
    }
    return d;
}

/* fill_pair: the geometry, motion and angles of the pair (a, b) with
 * volume V.  A pair moves (approach or retract, by its relative velocity or
 * else the scene's motion) only when one of its particles has a receding
 * angle: without one there is no hysteresis to apply.  Returns 0, or -1
 * when the centres coincide. */
static int fill_pair(const pendular_scene *s, size_t a, size_t b, double V,
                     pendular_scene_pair *p)
{
    const pendular_particle *pa = &s->particles[a], *pb = &s->particles[b];
    double d[3], dist2 = 0.0;
    for (int k = 0; k < 3; k++) {
        d[k] = pb->position[k] - pa->position[k];
        dist2 += d[k] * d[k];
    }
    double dist = sqrt(dist2);
    if (!(dist > 0.0)) return -1;
    memset(p, 0, sizeof *p);
    p->a = a;
    p->b = b;
    p->volume = V;
    p->radius_a = pa->radius;
    p->radius_b = pb->radius;
    p->separation = dist - pa->radius - pb->radius;
    p->contact = p->separation < 0.0;
    double vn = 0.0;
    for (int k = 0; k < 3; k++) {
        p->normal[k] = d[k] / dist;
        if (s->has_velocities) vn += (pb->velocity[k] - pa->velocity[k]) * p->normal[k];
    }
    p->relative_velocity = vn;
    int m = s->motion;
    if (s->has_velocities && vn != 0.0) m = vn > 0.0 ? PENDULAR_MOTION_RETRACT : PENDULAR_MOTION_APPROACH;
    p->motion = receding(s, a) >= 0.0 || receding(s, b) >= 0.0 ? m : PENDULAR_MOTION_NONE;
    pendular_case c = pair_case(s, p);
    pendular_dynamics dy = pair_dynamics(s, p);
    pendular_case mc = pendular_moving_case(&c, &dy);
    p->contact_angle_a = mc.contact_angle_a;
    p->contact_angle_b = mc.contact_angle_b;
    return 0;
}

/* The growing array of pairs. */
typedef struct {
    pendular_scene_pair *v;
    size_t n, cap;
} pair_vec;

/* push: append a zeroed pair; NULL when out of memory. */
static pendular_scene_pair *push(pair_vec *pv)
{
    if (pv->n == pv->cap) {
        size_t cap = pv->cap ? 2 * pv->cap : 1024;
        pendular_scene_pair *v = realloc(pv->v, cap * sizeof *v);
        if (!v) return NULL;
        pv->v = v;
        pv->cap = cap;
    }
    return &pv->v[pv->n++];
}

/* reach_of: into *reach an upper bound on the rupture distance of every
 * bridge of volume V in the scene, for the pair search (pairs beyond it are
 * never examined; within it each bridge's own distance decides).  It is
 * the criterion's distance for the worst pair the scene could hold: the
 * largest angle in use (advancing or receding) on both spheres and, where
 * the distance depends on the radii, the smallest radius on both.
 *   lian     (1 + theta/2) V^(1/3): no radius.
 *   willett  (1 + theta/2)(V^(1/3) + 0.1 V^(2/3) / R), R = 2 R_a R_b/(R_a +
 *            R_b) >= min(R_a, R_b) >= the smallest radius: closed form.
 *   model    the model's own limit for two spheres of the smallest radius
 *            at the largest angle (pendular_rupture_distance), plus 1e-6 of
 *            it for the solver's tolerance.  The limits fall as either
 *            radius grows and are largest with both angles at the larger
 *            one; test_scene checks that on a grid over radii, angles and
 *            volumes (every model with a limit), and the search against a
 *            brute-force check of every pair's own limit.
 * Returns 0, or the failure (field "rupture") when the model has no limit
 * or none for that worst pair. */
static pendular_status reach_of(const pendular_scene *s, double V, double *reach,
                                pendular_scene_result *out)
{
    const char *rup = s->options.rupture ? s->options.rupture : "lian";
    double tmax = s->contact_angle, rmin = INFINITY;
    if (s->has_contact_angle_receding) tmax = fmax(tmax, s->contact_angle_receding);
    for (size_t i = 0; i < s->n_particles; i++) {
        const pendular_particle *p = &s->particles[i];
        if (p->has_contact_angle) tmax = fmax(tmax, p->contact_angle);
        if (p->has_contact_angle_receding) tmax = fmax(tmax, p->contact_angle_receding);
        rmin = fmin(rmin, p->radius);
    }
    double lian = (1.0 + 0.5 * tmax * PENDULAR_DEG) * cbrt(V);
    /* a relative margin for rounding: the solve decides rupture exactly */
    *reach = lian * (1.0 + 1e-9);
    if (strcmp(rup, "lian") == 0 || s->n_particles < 2) return PENDULAR_OK;
    if (strcmp(rup, "willett") == 0) {
        *reach = lian * (1.0 + 0.1 * cbrt(V) / rmin) * (1.0 + 1e-9);
        return PENDULAR_OK;
    }
    pendular_case worst = {rmin, rmin, 0.0, V, tmax, tmax, s->surface_tension};
    pendular_ncase nc;
    pendular_error e;
    double d;
    pendular_status st = pendular_normalise(&worst, &nc, NULL, &e);
    if (st == PENDULAR_OK) st = pendular_rupture_distance(&nc, &s->options, &d, &e);
    if (st != PENDULAR_OK) {
        char msg[320]; /* scene_fail cuts it to the message's size */
        snprintf(msg, sizeof msg,
                 "the reach of volume_per_bridge (the model's limit for two of the smallest "
                 "spheres at the largest angle): %.180s",
                 e.message);
        return scene_fail(out, st == PENDULAR_EINVAL ? PENDULAR_ENOTSUP : st, "rupture", msg);
    }
    *reach = d * rmin * (1.0 + 1e-6);
    return PENDULAR_OK;
}

/* cell_key: the bucket of cell (x, y, z) among mask + 1 buckets: its index
 * in the grid's x-fastest order (mx, my cells along x, y), wrapped.  When the
 * grid has no more cells than buckets no two cells share a bucket, and
 * neighbouring cells stay close in memory; a sparse scene's cells may
 * share buckets, which costs scanning, never correctness (every entry's own
 * cell is compared). */
static size_t cell_key(int64_t x, int64_t y, int64_t z, uint64_t mx, uint64_t my, size_t mask)
{
    return (size_t)((((uint64_t)z * my + (uint64_t)y) * mx + (uint64_t)x) & mask);
}

/* One particle as the pair search sees it, stored in bucket order so the
 * particles of a cell are contiguous. */
typedef struct {
    double x[3], r;
    int64_t c[3]; /* cell coordinates */
    size_t index; /* into the scene's particles */
} entry;

/* find_pairs: every pair with gap <= reach, by the hashed cell grid.  Each
 * particle is binned into the cell floor((x - min) / cell) and the cells
 * into 2N..4N buckets (cell_key: O(N) memory whatever the scene's extent);
 * the particles are copied, bucket by bucket, into one compact array, so
 * the search walks space in order and its memory stays in cache.  A pair within reach lies in the same or an adjacent cell;
 * visiting the 27 cells around each entry p and taking only entries q > p
 * of exactly that cell finds every such pair once. */
static pendular_status find_pairs(const pendular_scene *s, double reach, pair_vec *pv,
                                  pendular_scene_result *out)
{
    size_t n = s->n_particles;
    if (n < 2) return PENDULAR_OK;
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    double rmax = 0.0;
    for (size_t i = 0; i < n; i++) {
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], s->particles[i].position[k]);
            hi[k] = fmax(hi[k], s->particles[i].position[k]);
        }
        rmax = fmax(rmax, s->particles[i].radius);
    }
    double cell = 2.0 * rmax + reach;
    for (int k = 0; k < 3; k++)
        if (!((hi[k] - lo[k]) / cell < 1e15))
            return scene_fail(out, PENDULAR_EINVAL, "particles",
                              "the scene spans more than 1e15 cells of its bridges' reach");
    size_t nb = 16;
    while (nb < 2 * n) nb *= 2;
    size_t mask = nb - 1;
    /* cells along x and y (+2: the neighbours at -1 and +1 stay distinct) */
    uint64_t mx = (uint64_t)((hi[0] - lo[0]) / cell) + 3, my = (uint64_t)((hi[1] - lo[1]) / cell) + 3;
    size_t *start = calloc(nb + 1, sizeof *start), *bucket = malloc(n * sizeof *bucket);
    entry *e = malloc(n * sizeof *e);
    pendular_status st = PENDULAR_OK;
    if (!start || !bucket || !e) {
        st = no_memory(out);
        goto done;
    }
    for (size_t i = 0; i < n; i++) {
        int64_t c[3];
        for (int k = 0; k < 3; k++)
            c[k] = (int64_t)floor((s->particles[i].position[k] - lo[k]) / cell);
        bucket[i] = cell_key(c[0], c[1], c[2], mx, my, mask);
        start[bucket[i] + 1]++;
    }
    for (size_t b = 0; b < nb; b++) start[b + 1] += start[b];
    for (size_t i = 0; i < n; i++) { /* counting sort; start[b] ends at b's end */
        const pendular_particle *p = &s->particles[i];
        entry *d = &e[start[bucket[i]]++];
        for (int k = 0; k < 3; k++) {
            d->x[k] = p->position[k];
            d->c[k] = (int64_t)floor((p->position[k] - lo[k]) / cell);
        }
        d->r = p->radius;
        d->index = i;
    }
    for (size_t b = nb; b > 0; b--) start[b] = start[b - 1]; /* back to the starts */
    start[0] = 0;
    for (size_t pi = 0; pi < n; pi++) {
        const entry *a = &e[pi];
        for (int dx = -1; dx <= 1; dx++)
            for (int dy = -1; dy <= 1; dy++)
                for (int dz = -1; dz <= 1; dz++) {
                    int64_t x = a->c[0] + dx, y = a->c[1] + dy, z = a->c[2] + dz;
                    size_t b = cell_key(x, y, z, mx, my, mask);
                    size_t k = start[b] > pi + 1 ? start[b] : pi + 1;
                    for (; k < start[b + 1]; k++) {
                        const entry *q = &e[k];
                        if (q->c[0] != x || q->c[1] != y || q->c[2] != z) continue;
                        out->pairs_examined++;
                        double ex = q->x[0] - a->x[0], ey = q->x[1] - a->x[1],
                               ez = q->x[2] - a->x[2], lim = a->r + q->r + reach;
                        if (ex * ex + ey * ey + ez * ez > lim * lim) continue;
                        size_t i = a->index < q->index ? a->index : q->index;
                        size_t j = a->index < q->index ? q->index : a->index;
                        pendular_scene_pair *p = push(pv);
                        if (!p) {
                            st = no_memory(out);
                            goto done;
                        }
                        if (fill_pair(s, i, j, s->volume_per_bridge, p)) {
                            st = scene_fail(out, PENDULAR_EINVAL,
                                            element(out, "particles", j, "position"),
                                            "its centre coincides with another particle's");
                            goto done;
                        }
                    }
                }
    }
done:
    free(start);
    free(bucket);
    free(e);
    return st;
}

/* pendular_scene_pairs: see pendular_scene.h. */
pendular_status pendular_scene_pairs(const pendular_scene *s, pendular_scene_result *out)
{
    memset(out, 0, sizeof *out);
    pendular_status st = validate_scene(s, out);
    if (st) return st;
    pair_vec pv = {NULL, 0, 0};
    if (s->n_bridges > 0) {
        pv.v = malloc(s->n_bridges * sizeof *pv.v);
        if (!pv.v) return no_memory(out);
        for (size_t k = 0; k < s->n_bridges; k++) {
            const pendular_scene_bridge *b = &s->bridges[k];
            if (fill_pair(s, b->a, b->b, b->volume, &pv.v[k])) {
                free(pv.v);
                return scene_fail(out, PENDULAR_EINVAL, element(out, "bridges", k, "b"),
                                  "the two particles' centres coincide");
            }
        }
        pv.n = s->n_bridges;
        out->pairs_examined = s->n_bridges;
    } else {
        double reach = 0.0;
        if ((st = reach_of(s, s->volume_per_bridge, &reach, out)) ||
            (st = find_pairs(s, reach, &pv, out))) {
            free(pv.v);
            return st;
        }
    }
    out->pairs = pv.v;
    out->n_pairs = pv.n;
    return PENDULAR_OK;
}

/* direct_solver: the default bridge solver, pendular_force. */
static pendular_status direct_solver(void *ctx, const pendular_case *c,
                                     const pendular_dynamics *d, const pendular_options *o,
                                     pendular_result *out, int *cached)
{
    (void)ctx;
    *cached = 0;
    return pendular_force_moving(c, d, o, out);
}

/* is_auto: 1 if the scene's model is "auto" (the model is chosen per bridge). */
static int is_auto(const pendular_scene *s)
{
    return s->options.model && strcmp(s->options.model, "auto") == 0;
}

/* solve_pair: solve one pair through solve (which applies the effects:
 * pendular_force_moving); fills its outputs; the error, if any, into *err.
 * A bridge the model says cannot exist at its gap (PENDULAR_ENOBRIDGE: the
 * model's own limit, e.g. young-laplace's stability limit under "auto", is
 * nearer than the rupture criterion's distance) is ruptured: no bridge, no
 * force, as beyond the rupture distance. */
static void solve_pair(const pendular_scene *s, pendular_scene_pair *p,
                       pendular_bridge_solver solve, void *ctx, pendular_error *err)
{
    pendular_case c = pair_case(s, p);
    pendular_dynamics d = pair_dynamics(s, p);
    pendular_result r;
    int cached = 0;
    pendular_status st = solve(ctx, &c, &d, &s->options, &r, &cached);
    p->cached = cached;
    p->force = p->force_viscous = 0.0;
    p->ruptured = 0;
    p->model = r.model;
    p->error_bound = is_auto(s) ? r.error_bound : -1.0;
    if (st == PENDULAR_ENOBRIDGE) { /* the model's own limit is nearer: no bridge */
        pendular_case m = pendular_moving_case(&c, &d);
        pendular_ncase nc;
        double bound = -1.0;
        const char *name = pendular_normalise(&m, &nc, NULL, NULL) == PENDULAR_OK
                               ? pendular_answer(&nc, &s->options, &bound, NULL)
                               : NULL;
        if (name) p->model = pendular_model_find(name)->name; /* the model that said so */
        if (name && is_auto(s)) p->error_bound = bound;
        p->ruptured = 1;
        p->effects = PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_RUPTURE;
        p->status = PENDULAR_OK;
        return;
    }
    if (st != PENDULAR_OK) {
        p->status = st;
        if (err) *err = r.error;
        return;
    }
    p->force = r.force;
    p->force_viscous = r.force_viscous;
    p->ruptured = r.ruptured;
    p->effects = r.effects;
    p->status = PENDULAR_OK;
}

/* ------------------------------------------------ the direct solve's fast path
 *
 * With the default solver every bridge is pendular_force_moving(c, d, o): a
 * walk of the field table over the case, the options and the dynamics, the
 * normalisation, the rupture criterion, the model's solve and the rescale.
 * In a scene all but a few of those inputs are the scene's: the options,
 * the surface tension, the radii and angles of the particles and the
 * scene's dynamics are validated once (validate_scene, and the plan below),
 * so a bridge only needs the checks of what is its own (its separation,
 * its relative velocity, the radius ratio and V/R_max^3), then the model's
 * solve itself.  The steps are pendular_force's, in its order and with its
 * arithmetic, so the result is the same bit for bit (test_scene checks it
 * against pendular_force_moving); a pair that any check, the solve or the
 * effects refuse takes the full path, which gives the error its message.
 * (The one check left to the full path: the driver also fails a solve with
 * a non-finite output the scene does not use; here only the force is read.)
 */

/* The scene-wide part of the direct solve, resolved once per call. */
typedef struct {
    int fast;                       /* 0: every pair takes the full path */
    pendular_options e;             /* the options, the defaults filled in */
    const pendular_model_type *m;   /* the model (NULL under auto: per bridge) */
    double tol;                     /* its effective tolerance */
    int lian;                       /* the criterion is Lian's closed form */
    int viscous;                    /* the bridges have a viscous force */
    const pendular_field *separation, *relative_velocity; /* per-bridge checks */
} plan;

/* make_plan: the plan of the scene s (validated by pendular_scene_pairs). */
static plan make_plan(const pendular_scene *s)
{
    plan pl;
    memset(&pl, 0, sizeof pl);
    pl.e = pendular_effective_options(&s->options); /* a budget: not fast, below */
    pl.lian = strcmp(pl.e.rupture, "lian") == 0;
    pl.viscous = s->has_viscosity && s->has_velocities;
    pl.separation = pendular_field_find("separation", 10);
    pl.relative_velocity = pendular_field_find("relative_velocity", 17);
    int automatic = strcmp(pl.e.model, "auto") == 0;
    pl.m = automatic ? NULL : pendular_model_find(pl.e.model);
    if (pl.m) pl.tol = pl.e.tolerance > 0.0 ? pl.e.tolerance : pl.m->default_tolerance;
    /* the scene's dynamics, with a zero relative velocity (checked per pair) */
    pendular_dynamics d = pendular_dynamics_default();
    d.contact_angle_receding_a = d.contact_angle_receding_b =
        s->has_contact_angle_receding ? s->contact_angle_receding : -1.0;
    d.motion = s->motion;
    if (pl.viscous) {
        d.viscosity = s->viscosity;
        d.min_gap = s->min_gap;
    }
    /* a budget counts from each call (pendular_force), auto refuses a
       tolerance: both are left to the full path */
    pl.fast = (pl.m || automatic) && pl.separation && pl.relative_velocity &&
              !(s->options.budget > 0.0) && !(automatic && s->options.tolerance != 0.0) &&
              pendular_validate_dynamics(&d, NULL) == PENDULAR_OK;
    return pl;
}

/* fast_pair: solve pair p as pendular_force_moving would, through the plan;
 * 0, or -1 when the pair must take the full path (nothing written). */
static int fast_pair(const pendular_scene *s, const plan *pl, pendular_scene_pair *p)
{
    /* the case and dynamics from the pair alone (no particle is read: the
       moving angles are the pair's, and only the viscous force and the
       hysteresis flag read the dynamics here) */
    pendular_case c = {p->radius_a, p->radius_b, p->contact ? 0.0 : p->separation, p->volume,
                       p->contact_angle_a, p->contact_angle_b, s->surface_tension};
    pendular_dynamics d = pendular_dynamics_default();
    d.motion = p->motion;
    if (pl->viscous) {
        d.viscosity = s->viscosity;
        d.relative_velocity = p->relative_velocity;
        d.min_gap = s->min_gap;
    }
    if (pendular_field_check(pl->separation, &c, NULL) != PENDULAR_OK) return -1;
    if (pl->viscous && pendular_field_check(pl->relative_velocity, &d, NULL) != PENDULAR_OK)
        return -1;
    /* the moving case (fill_pair chose its angles), normalised; a ratio or
       volume beyond a bound takes the full path: the library decides */
    double R = fmax(c.radius_a, c.radius_b), v = c.volume / (R * R * R);
    if (!(fmin(c.radius_a, c.radius_b) / R >= PENDULAR_MIN_RADIUS_RATIO &&
          v >= PENDULAR_MIN_VOLUME && v <= PENDULAR_MAX_VOLUME))
        return -1;
    pendular_ncase nc;
    pendular_normalise_unchecked(&c, &nc, NULL);
    const pendular_model_type *m = pl->m;
    double tol = pl->tol, bound = -1.0;
    if (!m) { /* auto: the cheapest model within max_error, at its default tolerance */
        const char *name = pendular_answer(&nc, &pl->e, &bound, NULL);
        if (!name) return -1;
        m = pendular_model_find(name);
        tol = m->default_tolerance;
    }
    pendular_nresult nr;
    memset(&nr, 0, sizeof nr);
    double d_rup;
    if (pl->lian) d_rup = pendular_lian_distance(&nc);
    else if (pendular_rupture_distance(&nc, &s->options, &d_rup, NULL) != PENDULAR_OK) return -1;
    nr.rupture_distance = d_rup;
    if (nc.separation > d_rup) nr.ruptured = 1;
    else if (m->solve(&nc, &pl->e, tol, NULL, &nr, NULL) != PENDULAR_OK || !isfinite(nr.force))
        return -1; /* the full path names the failure (a non-finite force: EBADFUNC) */
    pendular_result r;
    r.force = M_PI * R * c.surface_tension * nr.force; /* pendular_rescale's */
    r.ruptured = nr.ruptured;
    r.effects = PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_RUPTURE;
    if (nc.contact_angle_a != 0.0 || nc.contact_angle_b != 0.0) r.effects |= PENDULAR_EFFECT_WETTING;
    r.force_viscous = 0.0;
    if (d.motion != PENDULAR_MOTION_NONE || d.viscosity > 0.0) {
        r.status = PENDULAR_OK;
        r.model = m->name;
        r.rupture_criterion = pl->e.rupture;
        pendular_apply_effects(&c, &d, &r);
        if (r.status != PENDULAR_OK) return -1;
    }
    p->cached = 0;
    p->force = r.force;
    p->force_viscous = r.force_viscous;
    p->ruptured = r.ruptured;
    p->effects = r.effects;
    p->model = m->name;
    p->error_bound = pl->m ? -1.0 : bound;
    p->status = PENDULAR_OK;
    return 0;
}

/* pendular_scene_solve: see pendular_scene.h. */
void pendular_scene_solve(const pendular_scene *s, pendular_scene_result *out, size_t begin,
                          size_t end, pendular_bridge_solver solve, void *ctx)
{
    if (end > out->n_pairs) end = out->n_pairs;
    if (solve) {
        for (size_t k = begin; k < end; k++) solve_pair(s, &out->pairs[k], solve, ctx, NULL);
        return;
    }
    plan pl = make_plan(s);
    for (size_t k = begin; k < end; k++)
        if (!pl.fast || fast_pair(s, &pl, &out->pairs[k]))
            solve_pair(s, &out->pairs[k], direct_solver, NULL, NULL);
}

/* The solve threads' shared state: the next block of pairs to take. */
#define SOLVE_BLOCK 256
#define SOLVE_MAX_THREADS 64
typedef struct {
    const pendular_scene *s;
    pendular_scene_result *out;
    pendular_scene_block_fn block;
    pendular_bridge_solver solve;
    void *ctx;
    atomic_size_t next;
} solve_work;

/* solve_blocks: run blocks of SOLVE_BLOCK pairs until none is left. */
static void *solve_blocks(void *arg)
{
    solve_work *w = arg;
    for (size_t b; (b = atomic_fetch_add(&w->next, SOLVE_BLOCK)) < w->out->n_pairs;) {
        size_t e = b + SOLVE_BLOCK < w->out->n_pairs ? b + SOLVE_BLOCK : w->out->n_pairs;
        if (w->block) w->block(w->ctx, b, e);
        else pendular_scene_solve(w->s, w->out, b, e, w->solve, w->ctx);
    }
    return NULL;
}

/* run_blocks: w's blocks on threads threads (see pendular_scene_solve_all). */
static int run_blocks(solve_work *w, int threads)
{
    pendular_scene_result *out = w->out;
    long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
    size_t want = out->n_pairs / SOLVE_BLOCK + 1;
    size_t n = threads > 0 ? (size_t)threads : ncpu > 1 ? (size_t)ncpu : 1;
    if (n > want) n = want;
    if (n > SOLVE_MAX_THREADS) n = SOLVE_MAX_THREADS;
    pthread_t th[SOLVE_MAX_THREADS];
    size_t started = 0;
    for (size_t i = 1; i < n; i++) /* a thread that cannot start leaves its share to us */
        if (pthread_create(&th[started], NULL, solve_blocks, w) == 0) started++;
    solve_blocks(w);
    for (size_t i = 0; i < started; i++) pthread_join(th[i], NULL);
    return (int)started + 1;
}

/* pendular_scene_solve_all: see pendular_scene.h. */
int pendular_scene_solve_all(const pendular_scene *s, pendular_scene_result *out, int threads,
                             pendular_bridge_solver solve, void *ctx)
{
    solve_work w = {s, out, NULL, solve, ctx, 0};
    return run_blocks(&w, threads);
}

/* pendular_scene_solve_blocks: see pendular_scene.h. */
int pendular_scene_solve_blocks(pendular_scene_result *out, int threads,
                                pendular_scene_block_fn block, void *ctx)
{
    solve_work w = {NULL, out, block, NULL, ctx, 0};
    return run_blocks(&w, threads);
}

/* pair_failure: out->error for the failed pair k (solved again, on this
 * thread, to recover its message), the field naming the scene's input. */
static pendular_status pair_failure(const pendular_scene *s, pendular_scene_result *out, size_t k,
                                    pendular_bridge_solver solve, void *ctx)
{
    pendular_scene_pair p = out->pairs[k];
    pendular_error e = {p.status, NULL, "the bridge's solve failed", NULL};
    solve_pair(s, &p, solve ? solve : direct_solver, ctx, &e);
    const char *f = e.field ? e.field : "";
    char msg[sizeof e.message];
    snprintf(msg, sizeof msg, "the bridge between particles[%zu] and particles[%zu]: %.110s", p.a, p.b,
             e.message);
    /* the case's fields, named as the scene's inputs */
    static const struct {
        const char *field, *member;
        int on_b;
    } map[] = {{"radius_a", "radius", 0},
               {"radius_b", "radius", 1},
               {"contact_angle_a", "contact_angle", 0},
               {"contact_angle_b", "contact_angle", 1}};
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (strcmp(f, map[i].field) == 0)
            return scene_fail(out, p.status,
                              element(out, "particles", map[i].on_b ? p.b : p.a, map[i].member),
                              msg);
    if (strcmp(f, "volume") == 0)
        return scene_fail(out, p.status,
                          s->n_bridges ? element(out, "bridges", k, "volume") : "volume_per_bridge",
                          msg);
    return scene_fail(out, p.status, e.field, msg);
}

/* finish: see pendular_scene_finish; solve/ctx recover a failure's message. */
static pendular_status finish(const pendular_scene *s, pendular_scene_result *out,
                              pendular_bridge_solver solve, void *ctx)
{
    size_t kept = 0;
    for (size_t k = 0; k < out->n_pairs; k++) {
        pendular_scene_pair *p = &out->pairs[k];
        if (p->status != PENDULAR_OK) {
            pendular_status st = pair_failure(s, out, k, solve, ctx);
            pendular_scene_free(out); /* a failed scene has no bridges */
            return st;
        }
        if (s->n_bridges == 0 && p->ruptured) continue; /* no bridge forms */
        out->pairs[kept++] = *p;
    }
    out->n_pairs = kept;
    free(out->net);
    out->net = calloc(s->n_particles ? s->n_particles : 1, sizeof *out->net);
    if (!out->net) return no_memory(out);
    unsigned fx = PENDULAR_EFFECT_CAPILLARY | PENDULAR_EFFECT_RUPTURE;
    for (size_t k = 0; k < kept; k++) {
        const pendular_scene_pair *p = &out->pairs[k];
        double F = p->force + p->force_viscous;
        for (int q = 0; q < 3; q++) {
            out->net[p->a][q] += F * p->normal[q];
            out->net[p->b][q] -= F * p->normal[q];
        }
        if (!p->ruptured) out->bridges_solved++;
        out->cache_hits += (size_t)p->cached;
        fx |= p->effects; /* what was computed for its bridge */
    }
    out->effects = fx;
    return PENDULAR_OK;
}

/* pendular_scene_finish: see pendular_scene.h. */
pendular_status pendular_scene_finish(const pendular_scene *s, pendular_scene_result *out,
                                      pendular_bridge_solver solve, void *ctx)
{
    return finish(s, out, solve, ctx);
}

/* pendular_scene_run: see pendular_scene.h. */
pendular_status pendular_scene_run(const pendular_scene *s, pendular_bridge_solver solve,
                                   void *ctx, pendular_scene_result *out)
{
    pendular_status st = pendular_scene_pairs(s, out);
    if (st) return st;
    pendular_scene_solve_all(s, out, 0, solve, ctx);
    return pendular_scene_finish(s, out, solve, ctx);
}

/* pendular_scene_free: see pendular_scene.h. */
void pendular_scene_free(pendular_scene_result *out)
{
    free(out->pairs);
    free(out->net);
    out->pairs = NULL;
    out->net = NULL;
    out->n_pairs = 0;
}
