/*
 * pendular_scene.h — effects beyond the static capillary bridge, and whole
 * assemblies of spheres ("scenes").  Read pendular.h first: units, labels,
 * signs and errors are the same here (SI, degrees, attractive-positive
 * forces, a status plus a named field, never NaN or Inf).
 *
 * EFFECTS.  A scene (and a request) names no switches: the effects follow
 * from the inputs that are present.
 *   capillary   always: the capillary bridge force (pendular_force).
 *   rupture     always: the rupture criterion, by name (options.rupture).
 *   wetting     some contact angle in use is non-zero (theta = 0 everywhere
 *               is the perfectly wettable case).
 *   hysteresis  a receding contact angle is given and the motion is known
 *               (particle velocities, or the scene's motion): an
 *               approaching pair uses the advancing angle (contact_angle),
 *               a separating one the receding angle.
 *   viscous     a viscosity is given and the particles have velocities:
 *               the normal viscous force of the bridge (viscous.c).
 *
 * MEMORY.  Unlike pendular.h, the scene functions allocate (the pairs and
 * the net forces of a scene of any size): pendular_scene_free releases them.
 * Running out of memory is PENDULAR_EINVAL with field NULL and a message
 * saying so, never a crash.
 */
#ifndef PENDULAR_SCENE_H
#define PENDULAR_SCENE_H

#include <stddef.h>

#include "pendular.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- scenes */

/* One sphere of a scene.  id is the caller's name for it (unique in the
 * scene).  The angle flags say whether the particle gives its own angle;
 * otherwise the scene's default is used. */
typedef struct {
    long long id;
    double position[3];            /* m, centre */
    double radius;                 /* m */
    double velocity[3];            /* m/s; read only when the scene has_velocities */
    double contact_angle;          /* degrees, advancing (and static) */
    double contact_angle_receding; /* degrees */
    unsigned char has_contact_angle, has_contact_angle_receding;
} pendular_particle;

/* An explicit bridge: particles by INDEX into the scene's array, and its
 * liquid volume (m^3). */
typedef struct {
    size_t a, b;
    double volume;
} pendular_scene_bridge;

/* A scene.  Either bridges (n_bridges > 0: exactly those are solved, a
 * ruptured one is reported as ruptured) or volume_per_bridge (> 0: every
 * pair within the rupture distance of a bridge of that volume gets one;
 * pairs beyond it have none and are not reported).  Overlapping particles
 * (negative gap) are in contact and solved at separation 0. */
typedef struct {
    const pendular_particle *particles;
    size_t n_particles;
    const pendular_scene_bridge *bridges;
    size_t n_bridges;
    double volume_per_bridge;      /* m^3, used when n_bridges == 0 */
    double surface_tension;        /* N/m */
    double contact_angle;          /* degrees, default for particles without one */
    double contact_angle_receding; /* degrees, default receding angle */
    int has_contact_angle_receding;
    int has_velocities;            /* particles' velocity fields are set */
    pendular_motion motion;        /* used when !has_velocities */
    int has_viscosity;
    double viscosity;              /* Pa s */
    double min_gap;                /* m, viscous gap floor; 0 = R* / 100 per pair */
    pendular_options options;      /* model, rupture, tolerance, ... */
} pendular_scene;

/* One bridge of a solved scene. */
typedef struct {
    size_t a, b;             /* particle indices, a < b for found pairs */
    double separation;       /* m, surface gap (negative: overlap) */
    double normal[3];        /* unit vector from a's centre to b's */
    double volume;           /* m^3 */
    double radius_a, radius_b; /* m, particles a's and b's (for the solve) */
    double relative_velocity;/* m/s, gap growth rate (0 without velocities) */
    int motion;              /* a pendular_motion: how the bridge's angles were chosen */
    double contact_angle_a, contact_angle_b; /* degrees, the angles solved */
    double force;            /* N, capillary, attractive positive */
    double force_viscous;    /* N, attractive positive (0 unless viscous) */
    int contact;             /* 1: overlapping, solved at separation 0 */
    int ruptured;            /* 1: beyond the rupture distance, no force */
    int cached;              /* 1: the solver reported a cache hit */
    const char *model;       /* the model that answered (static; under
                                "auto" the one chosen for this bridge) */
    double error_bound;      /* under "auto": that model's relative error
                                bound in F for this bridge (-1: none
                                established); otherwise -1 (not computed:
                                GET /models lists the bounds) */
    unsigned effects;        /* PENDULAR_EFFECT_* computed for this bridge */
    pendular_status status;  /* PENDULAR_OK unless this bridge failed */
} pendular_scene_pair;

/* A solved scene.  net[i] is the net force on particle i (N): the sum over
 * its bridges of (force + force_viscous) * normal, +normal on a, -normal on b. */
typedef struct {
    pendular_scene_pair *pairs;
    size_t n_pairs;
    double (*net)[3];
    size_t pairs_examined;   /* candidate pairs whose distance was measured */
    size_t bridges_solved;   /* bridges with a force (not ruptured) */
    size_t cache_hits;
    unsigned effects;        /* PENDULAR_EFFECT_* bits */
    pendular_error error;    /* status and message of a failure */
    char field[64];          /* error.field points here when it names an
                                element ("particles[17].position") */
} pendular_scene_result;

/* The solve of one bridge, as the caller provides it (the daemon routes it
 * through its cache).  Must behave as pendular_force_moving(c, d, o, out) —
 * the same result for the same inputs — and may set *cached to 1.  Called
 * from as many threads as the caller runs pendular_scene_solve on. */
typedef pendular_status (*pendular_bridge_solver)(void *ctx, const pendular_case *c,
                                                  const pendular_dynamics *d,
                                                  const pendular_options *o,
                                                  pendular_result *out, int *cached);

/* pendular_scene_pairs: validate s and find its bridges into *out (pairs to
 * solve, not yet solved).  With volume_per_bridge the candidates come from a
 * uniform cell grid (cell = twice the largest radius plus the largest
 * rupture distance of the scene), hashed, so the search is O(N) for any
 * extent.  Every criterion works: the largest distance is an upper bound of
 * the criterion's distance over the scene's pairs (closed forms for "lian"
 * and "willett"; for "model" the model's limit between two of the smallest
 * spheres at the largest angle in use, scene.c's reach_of); each bridge is
 * then decided by its own distance.  "model" with a model that has no limit
 * of its own (or none for that pair) is PENDULAR_ENOTSUP naming "rupture".
 * On failure *out
 * holds the error (field such as "particles[17].position") and no pairs.
 * Always call pendular_scene_free(out) afterwards. */
pendular_status pendular_scene_pairs(const pendular_scene *s, pendular_scene_result *out);

/* pendular_scene_solve: solve pairs [begin, end) of out with solve (NULL:
 * the library's own, equal to pendular_force_moving bit for bit but without
 * its per-call work: the scene's options and dynamics are checked once per
 * call, then each bridge's own inputs and the model's solve; no allocation,
 * no lock).  Disjoint ranges may run on different threads at once.  Fills
 * each pair's force, force_viscous, ruptured, cached, model, error_bound
 * and status.  A bridge the model says cannot exist at its gap
 * (PENDULAR_ENOBRIDGE: its own limit, such as young-laplace's stability
 * limit chosen by "auto", is nearer than the criterion's distance) is
 * ruptured. */
void pendular_scene_solve(const pendular_scene *s, pendular_scene_result *out, size_t begin,
                          size_t end, pendular_bridge_solver solve, void *ctx);

/* pendular_scene_solve_all: pendular_scene_solve of every pair of out on
 * threads threads at once (0: one per online core; the calling thread is
 * one of them), each taking blocks of 256 pairs.  Returns the number of
 * threads that ran (fewer when the pairs are few or a thread cannot start). */
int pendular_scene_solve_all(const pendular_scene *s, pendular_scene_result *out, int threads,
                             pendular_bridge_solver solve, void *ctx);

/* pendular_scene_solve_blocks: pendular_scene_solve_all's threads and
 * blocks of 256 pairs, each block [begin, end) handed to block(ctx, begin,
 * end), which solves it (with pendular_scene_solve; the daemon first looks
 * the whole block up in its cache).  Returns the threads that ran. */
typedef void (*pendular_scene_block_fn)(void *ctx, size_t begin, size_t end);
int pendular_scene_solve_blocks(pendular_scene_result *out, int threads,
                                pendular_scene_block_fn block, void *ctx);

/* pendular_scene_finish: after every pair is solved, drop pairs that did not
 * form a bridge (volume_per_bridge beyond rupture), sum the net forces and
 * the counts, and set effects.  Returns the first failed bridge's status
 * (its error in out->error, the field naming the bridge: solve, ctx — the
 * solver used — solve it again for the message), or PENDULAR_OK. */
pendular_status pendular_scene_finish(const pendular_scene *s, pendular_scene_result *out,
                                      pendular_bridge_solver solve, void *ctx);

/* The default particle limit of the scene readers (CLI and daemon). */
#define PENDULAR_SCENE_MAX_PARTICLES 200000u

/* A particle's id and index, for looking particles up by id. */
typedef struct {
    long long id;
    size_t index;
} pendular_scene_id;

/* pendular_scene_ids: the n particles' (id, index) sorted by id, then index
 * (malloc'd; the caller frees it), or NULL when out of memory. */
pendular_scene_id *pendular_scene_ids(const pendular_particle *p, size_t n);

/* pendular_scene_find_id: the index of the (first) particle with id in the
 * sorted ids, or -1. */
long long pendular_scene_find_id(const pendular_scene_id *ids, size_t n, long long id);

/* pendular_scene_run: pairs, solve (on every online core:
 * pendular_scene_solve_all, so solve is called from several threads) and
 * finish. */
pendular_status pendular_scene_run(const pendular_scene *s, pendular_bridge_solver solve,
                                   void *ctx, pendular_scene_result *out);

/* pendular_scene_free: release what a scene result holds (it may be zeroed
 * or failed); leaves it empty. */
void pendular_scene_free(pendular_scene_result *out);

/* ------------------------------------------------------- scenes as JSON */

/* A scene read from JSON (scene_json.c), owning its arrays; scene points
 * into them. */
typedef struct {
    pendular_scene scene;
    pendular_particle *particles;
    pendular_scene_bridge *bridges;
    char model[64], rupture[32]; /* the options' names point here */
    const char *code;            /* on failure: "invalid_json", "unknown_field",
                                    "missing_field", "wrong_type" or
                                    "invalid_input" (static) */
    char field[80];              /* the failing field, e.g. "particles[17].radius" */
} pendular_scene_input;

/* pendular_scene_read_json: read the JSON document json[0..len) into *in:
 *   {"particles": [{"id": int, "position": [x, y, z], "radius": r,
 *                   "contact_angle"?, "contact_angle_receding"?,
 *                   "velocity"?: [vx, vy, vz]}, ...],
 *    "bridges"?: [{"a": id, "b": id, "volume": v}, ...] | "volume_per_bridge"?: v,
 *    "surface_tension": s, "contact_angle"?, "contact_angle_receding"?,
 *    "motion"?: "none" | "approach" | "retract", "viscosity"?, "min_gap"?,
 *    "model"?, "rupture"?, "tolerance"?, "increments"?, "max_iterations"?,
 *    "max_error"? (model "auto")}
 * (SI units, degrees).  A particle without a velocity, in a scene where some
 * have one, is at rest.  Checks shape and types only, and that the scene has
 * at most max_particles particles; bounds are pendular_scene_pairs'.
 * Returns 0, or -1 with *err (status EINVAL, field naming the element) and
 * in->code.  Always call pendular_scene_input_free(in) afterwards. */
int pendular_scene_read_json(const char *json, size_t len, size_t max_particles,
                             pendular_scene_input *in, pendular_error *err);

/* pendular_scene_input_free: release what *in owns. */
void pendular_scene_input_free(pendular_scene_input *in);

/* pendular_scene_write_json: the JSON of a solved scene (scene_write.c):
 *   {"bridges": [{"a": id, "b": id, "separation": m, "contact": bool,
 *                 "force": [x, y, z] (N, capillary, on particle a),
 *                 "force_viscous"?: [..], "force_total"?: [..] (viscous only),
 *                 "model"?: name, "error_bound"?: number | null (model "auto"
 *                 only: the model chosen for this bridge and its bound),
 *                 "ruptured": bool}, ...],
 *    "particles": [{"id": id, "force": [x, y, z]} (net, N), ...],
 *    "counts": {"particles", "pairs_examined", "bridges", "bridges_solved",
 *               "cache_hits"},
 *    "effects": ["capillary", ...], "model": name, "rupture_criterion": name,
 *    "time_seconds": seconds}
 * Returns malloc'd NUL-terminated text (length in *len), or NULL when out of
 * memory. */
char *pendular_scene_write_json(const pendular_scene *s, const pendular_scene_result *r,
                                double seconds, size_t *len);

/* pendular_scene_write_csv: the bridges as CSV with a header row (a, b,
 * separation, contact, force_x..z[, force_viscous_x..z][, model,
 * error_bound (model "auto"; an empty bound: none)], ruptured).
 * Returns malloc'd text, or NULL. */
char *pendular_scene_write_csv(const pendular_scene *s, const pendular_scene_result *r,
                               size_t *len);

#ifdef __cplusplus
}
#endif
#endif /* PENDULAR_SCENE_H */
