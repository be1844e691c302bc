/*
 * pendular.h — capillary (liquid-bridge) forces between two spheres in the
 * pendular regime, for non-perfectly wettable particles.
 *
 * This header is the library's manual.  Read it top to bottom and you can use
 * libpendular.  The physics is the toroidal approximation of the seed paper
 * (a circular meridian of radius rho and centre (xi, eta) meeting sphere A at
 * contact angle theta_a and sphere B at theta_b), plus the other models listed
 * under "Models" below.
 *
 * UNITS.  Everything at this API is SI: metres, cubic metres, newtons, N/m,
 * pascals, and DEGREES for angles.  Inside, lengths are normalised by the
 * larger radius R_max (the paper's R_A), volumes by R_max^3, forces by
 * pi * R_max * sigma (eqs. 5-6), pressures by sigma / R_max.
 *
 * LABELS.  The caller's "a" and "b" may be given in either order of size; every
 * physical output (pendular_result) keeps the caller's labels.  The normalised
 * structures (pendular_ncase, pendular_nresult) are always in the paper's
 * order: index "a" is the LARGER sphere (radius 1), "b" the smaller (radius r).
 *
 * SIGNS.  Force is attractive-positive.  pressure_difference is
 * p_liquid - p_gas: negative means suction (the usual pendular bridge).
 *
 * ERRORS.  Every function that can fail returns a pendular_status; 0 is
 * success.  Invalid input names the offending field.  No output is ever NaN or
 * Inf: on error the physical outputs are zero and the status/message say why
 * (pendular_solve keeps the rupture distance, when it was computed, and the
 * iteration count: the work done before the failure).
 * A solve that does not converge is an error, never a quiet result.
 *
 * THREADS.  The library has no global mutable state (beyond two memos of
 * the constant field table, written atomically on first use): every
 * function is re-entrant and may be called from any number of threads at
 * once.
 * No function allocates on the heap, except the growing string builder of
 * text.h when the caller asks for one.
 */
#ifndef PENDULAR_H
#define PENDULAR_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PENDULAR_VERSION "1.0.0"
/* Bumped whenever any model's numbers may change; caches key on it.
 * 2: a curve without a rupture distance is an error (version 1 caches held
 * such curves with a made-up distance 0). */
#define PENDULAR_SOLVER_VERSION 2

/* ---------------------------------------------------------------- status */

typedef enum {
    PENDULAR_OK = 0,        /* success */
    PENDULAR_EINVAL = 1,    /* invalid input: err.field names it */
    PENDULAR_ENOBRIDGE = 2, /* the model admits no bridge of this volume at
                               this separation (below its rupture distance) */
    PENDULAR_EMAXITER = 3,  /* the iteration cap was hit without convergence */
    PENDULAR_EBADFUNC = 4,  /* a non-finite value arose inside a solve */
    PENDULAR_ENOTSUP = 5,   /* the model does not offer what was asked
                               (e.g. a rupture criterion it lacks) */
    PENDULAR_EBUDGET = 6    /* stopped at options.deadline (or by
                               options.interrupt): err.field is "budget" */
} pendular_status;

/* pendular_strerror: a static, human-readable name for a status
 * ("ok", "invalid input", ...).  Never NULL. */
const char *pendular_strerror(pendular_status s);

/* pendular_status_code: a short machine-readable code for a status, for JSON
 * error objects: "ok", "invalid_input", "no_bridge", "not_converged",
 * "bad_function", "not_supported".  Never NULL. */
const char *pendular_status_code(pendular_status s);

/* An error report.  field is a static string naming the input at fault
 * (e.g. "volume"), or NULL when no single field is; message is a complete
 * sentence, NUL-terminated.  code, when not NULL, is a finer static code than
 * pendular_status_code(status) for an input that could not be read:
 * "unknown_field", "missing_field" or "wrong_type" (pendular_error_code). */
typedef struct {
    pendular_status status;
    const char *field;
    char message[192];
    const char *code;
} pendular_error;

/* pendular_error_code: err->code, or pendular_status_code(err->status). */
const char *pendular_error_code(const pendular_error *err);

/* ---------------------------------------------------------------- inputs */

/* One physical case, SI units, angles in degrees.  The bounds below are
 * those of the field table (fields.c), which validation uses; `pendular
 * force --help` prints them from it.
 *   radius_a, radius_b : sphere radii, m, > 0 (either may be the larger)
 *   separation         : surface-to-surface gap, m, >= 0
 *   volume             : liquid volume of the bridge, m^3, > 0
 *   contact_angle_a/_b : contact angle on each sphere, degrees, 0 <= t < 180
 *                        (models that cover less, e.g. the closed forms and
 *                        toroidal-newton below 90, answer PENDULAR_ENOTSUP)
 *   surface_tension    : N/m, > 0
 * Accepted magnitudes: radii and surface tension in [1e-12, 1e12]; the radius
 * ratio R_min/R_max >= PENDULAR_MIN_RADIUS_RATIO; the normalised volume
 * V/R_max^3 in [PENDULAR_MIN_VOLUME, PENDULAR_MAX_VOLUME]. */
typedef struct {
    double radius_a;
    double radius_b;
    double separation;
    double volume;
    double contact_angle_a;
    double contact_angle_b;
    double surface_tension;
} pendular_case;

/* How the pair moves: the contact angle a bridge meets the spheres at
 * (hysteresis).  APPROACH (and NONE) use the case's contact_angle_a/_b, the
 * advancing angles; RETRACT uses the receding angles of pendular_dynamics
 * (each one -1: that sphere's advancing angle).  CYCLE, for curves only
 * (pendular_curve_cycle), is both branches: it needs a receding angle. */
typedef enum {
    PENDULAR_MOTION_NONE = 0,
    PENDULAR_MOTION_APPROACH = 1,
    PENDULAR_MOTION_RETRACT = 2,
    PENDULAR_MOTION_CYCLE = 3
} pendular_motion;

/* When the bridge of a cycle's approach exists (pendular_dynamics.bridge):
 * AT_CONTACT (default) it forms when the spheres touch, so the approach
 * has no bridge (force 0) at any separation > 0; EXISTS: it is already
 * there (e.g. left from an earlier retraction), the whole approach curve. */
typedef enum { PENDULAR_BRIDGE_AT_CONTACT = 0, PENDULAR_BRIDGE_EXISTS = 1 } pendular_bridge;

/* The inputs of the effects beyond the static bridge (pendular_force_moving).
 * pendular_dynamics_default() computes none of them. */
typedef struct {
    double contact_angle_receding_a; /* degrees, [0, 180); -1: the advancing angle */
    double contact_angle_receding_b;
    int motion;                      /* a pendular_motion */
    double viscosity;                /* Pa s; 0: no viscous effect */
    double relative_velocity;        /* m/s, > 0 when the gap grows */
    double min_gap;                  /* m, the viscous gap floor; 0: R* / 100 */
    int bridge;                      /* a pendular_bridge (read by motion CYCLE only) */
} pendular_dynamics;

/* pendular_dynamics_default: no motion, no receding angles, no viscosity,
 * bridge AT_CONTACT. */
pendular_dynamics pendular_dynamics_default(void);

/* EFFECTS.  A case names no switches: the effects follow from its inputs,
 * and a result lists what was computed (pendular_result.effects):
 *   capillary   always.
 *   wetting     a contact angle in use is non-zero.
 *   hysteresis  motion is APPROACH or RETRACT (the angle is chosen by it).
 *   viscous     viscosity > 0: the normal viscous force of the bridge
 *               (pendular_viscous_force) at relative_velocity, added as
 *               force_viscous; force stays the capillary force and
 *               force_total is their sum.  Pure arithmetic on the bridge:
 *               neither viscosity nor velocity is part of the cache key.
 *   rupture     always: the rupture criterion by name. */
#define PENDULAR_EFFECT_CAPILLARY 1u
#define PENDULAR_EFFECT_WETTING 2u
#define PENDULAR_EFFECT_HYSTERESIS 4u
#define PENDULAR_EFFECT_VISCOUS 8u
#define PENDULAR_EFFECT_RUPTURE 16u
#define PENDULAR_EFFECT_COUNT 5

/* pendular_effect_name: the name of effect bit i (1u << i, i in [0,
 * PENDULAR_EFFECT_COUNT)): "capillary", "wetting", "hysteresis", "viscous",
 * "rupture"; NULL beyond.  Writers list the set bits in this order. */
const char *pendular_effect_name(size_t i);

/* pendular_moving_case: c with the contact angles its bridge meets the
 * spheres at under d's motion (the one rule of hysteresis); d NULL: c. */
pendular_case pendular_moving_case(const pendular_case *c, const pendular_dynamics *d);

/* The default floor of the gap in the viscous force, as a fraction of
 * R* = R_a R_b/(R_a + R_b) (viscous.c explains the choice). */
#define PENDULAR_MIN_GAP_RATIO 1e-2

/* pendular_viscous_force: the normal viscous force of a bridge of volume V
 * between spheres of radii R_a, R_b at gap `separation` (Pitois, Moucheront
 * & Chateau 2000):
 *   F_v = (3/2) pi mu R^2 (v/D) [1 - 1/sqrt(1 + 2V/(pi R D^2))]^2,
 *   R = 2 R_a R_b/(R_a + R_b),  D = max(separation, min_gap).
 * relative_velocity v (m/s) is positive when the gap grows; *force (N) is
 * attractive-positive, so it has the sign of v and always opposes the
 * relative motion.  viscosity mu in Pa s (>= 0); min_gap in m, 0 = the
 * default R* / 100.  Returns PENDULAR_OK, or PENDULAR_EINVAL naming the field
 * ("viscosity", "relative_velocity", "min_gap", ...) with *force = 0. */
pendular_status pendular_viscous_force(double radius_a, double radius_b, double separation,
                                       double volume, double viscosity,
                                       double relative_velocity, double min_gap, double *force,
                                       pendular_error *err);

#define PENDULAR_MIN_RADIUS_RATIO 1e-3
#define PENDULAR_MIN_VOLUME 1e-15
#define PENDULAR_MAX_VOLUME 1.0

/* The same case in the paper's normalised variables: sphere "a" is the larger
 * (radius 1, centre at the origin), sphere "b" has radius r <= 1 and centre at
 * L = 1 + d + r on the axis.  Angles in degrees. */
typedef struct {
    double radius_ratio;    /* r = R_min / R_max, in (0, 1] */
    double separation;      /* d* = separation / R_max, >= 0 */
    double volume;          /* V* = V / R_max^3 */
    double contact_angle_a; /* on the larger sphere, degrees */
    double contact_angle_b; /* on the smaller sphere, degrees */
} pendular_ncase;

/* ---------------------------------------------------------------- models */

/* Models are chosen by name (pendular_options.model).  Built in, in the
 * order pendular_model_name lists them (default tolerance in brackets):
 *   "toroidal"        (default) the paper's toroidal model over its whole
 *                     family (concave, flat and convex menisci, angles to
 *                     180 deg), reduced to one equation V*(psi) = V* in the
 *                     filling angle psi and solved by Newton safeguarded by
 *                     a bracket (torus.h).
 *   "toroidal-newton" the same equations solved as the paper does (concave
 *                     menisci and angles below 90 deg only): the
 *                     theta = 0 start, then Newton-Raphson on
 *                     X = (x_A, x_B, xi, eta, rho) over `increments`
 *                     contact-angle steps with the analytic Jacobian [1e-12].
 *   "young-laplace"   the exact axisymmetric bridge (zero gravity): the
 *                     Young-Laplace meridian shot from sphere a and Newton
 *                     on its end conditions; its own rupture limit is the
 *                     stability limit of the fixed-volume bridge [1e-8].
 *   "willett"         the closed-form fit of Willett et al. 2000 (force
 *                     only; no geometry, no limit of its own).
 *   "rabinovich"      the closed form of Rabinovich et al. 2005 (force
 *                     only; no limit of its own).
 *   "young-laplace-table"  the toroidal bridge's force (taken at the
 *                     contact line on the larger sphere) times a correction
 *                     to the exact one tabulated from young-laplace, within
 *                     1e-3 of it (r >= 0.1,
 *                     angles <= 80 deg, V* / r^3 in [1e-8, 0.098], d up to
 *                     about 0.85 of the exact stability limit; elsewhere
 *                     not_supported naming the input) [1e-13].
 *   "auto"            the cheapest of the above whose error bound for the
 *                     case is <= max_error; the result names the model
 *                     chosen and its error_bound (each model at its default
 *                     tolerance; a tolerance of its own is not_supported).
 * A model registers in models.c; pendular_model_count/pendular_model_name
 * enumerate them. */
size_t pendular_model_count(void);
/* pendular_model_name: the i-th model's name, or NULL if i is out of range. */
const char *pendular_model_name(size_t i);
/* pendular_model_known: 1 if name is a model of this build, else 0. */
int pendular_model_known(const char *name);

/* Rupture criteria (pendular_options.rupture):
 *   "lian"  (default) Lian et al. 1993: D_rup = (1 + theta_mean/2) V^(1/3),
 *           theta_mean the mean of the two angles in radians.
 *   "model" the model's own limit: for the toroidal models the largest gap at
 *           which a bridge of this volume exists (the meniscus reaches the
 *           axis); for young-laplace the stability limit.
 *   "willett" Willett et al. 2000, eq. 15: S_c = (1 + theta_mean/2)
 *           (v^(1/3) + 0.1 v^(2/3)) R, in units of the Derjaguin radius
 *           R = 2 R_a R_b/(R_a + R_b), v = V/R^3 (the form public DEM codes
 *           use for unequal spheres, e.g. YADE's ViscElCapPhys critDist).
 * Beyond the rupture distance the force is 0, ruptured is 1, no solve runs. */

typedef struct {
    const char *model;   /* model name; NULL means "toroidal" */
    const char *rupture; /* "lian", "model" or "willett"; NULL means "lian" */
    double tolerance;    /* relative tolerance of the solve, in (0, 1e-2];
                            0 = the model's default (see "Models") */
    int increments;      /* toroidal-newton: number of contact-angle steps,
                            1..1000; 0 = default (8) */
    int max_iterations;  /* cap per solve (per increment for Newton),
                            1..1000000; 0 = default (100) */
    /* The compute budget (none changes a result, so none is part of a cache
     * key).  A call that is still computing budget seconds after it began,
     * or at deadline, or whose interrupt returns nonzero, stops with
     * PENDULAR_EBUDGET.  Checked before every curve point and at every
     * Young-Laplace shot, in its solve and its rupture-limit search (the
     * closed-form and toroidal solves take microseconds), so a call ends
     * within one shot (~ms) of it. */
    double budget;       /* seconds, in (0, 86400]; 0 = none (a field) */
    double deadline;     /* pendular_clock() seconds; 0 = none */
    int (*interrupt)(void *ctx); /* NULL = none; called with interrupt_ctx */
    void *interrupt_ctx;
    double max_error;    /* model "auto": the largest relative error in F
                            (against the exact meniscus) allowed, in (0, 1];
                            0 = default, the toroidal model's bound
                            for the case */
} pendular_options;

/* pendular_clock: a monotonic clock, seconds (for options.deadline). */
double pendular_clock(void);

/* pendular_options_default: all defaults (equivalent to a zeroed struct). */
pendular_options pendular_options_default(void);

/* The range of a force-separation curve (pendular_curve's arguments, as one
 * struct for the readers below). */
typedef struct {
    double separation_min; /* m, >= 0; default 0 */
    double separation_max; /* m, > separation_min; -1 (default): the rupture
                              distance */
    int points;            /* 2 .. PENDULAR_MAX_POINTS; default 101 */
    int spacing;           /* a pendular_spacing; default PENDULAR_LINEAR */
} pendular_range;

#define PENDULAR_MAX_POINTS 10001

/* ----------------------------------------------------------------- fields */

/* THE FIELD TABLE (fields.c) describes every input once: of a case, of the
 * options and of a curve's range.  Validation (pendular_validate and the
 * curve functions), the readers below (the CLI's flags and batch lines, the
 * daemon's JSON), the CLI's --help, the cache key (pendular_key) and the
 * OpenAPI schema (tests/test_fields.c compares them) all walk it.  Adding an
 * input is one line there plus the model that uses it (README: "Adding an
 * input").
 *
 * A value is accepted when it equals the field's default (for a SENTINEL
 * default such as tolerance 0, "the model's choice") or lies within its
 * bounds, each inclusive or exclusive; an error names the field and quotes
 * the value and the bounds. */
typedef enum {
    PENDULAR_NUMBER = 0,  /* a double */
    PENDULAR_INTEGER = 1, /* an int */
    PENDULAR_ENUM = 2     /* one of a list of names: a const char * (NULL is
                             the default), or with PENDULAR_F_INDEX an int
                             index into the list */
} pendular_field_kind;

/* Where a field lives. */
typedef enum {
    PENDULAR_IN_CASE = 0,    /* pendular_case */
    PENDULAR_IN_OPTIONS = 1, /* pendular_options */
    PENDULAR_IN_RANGE = 2,   /* pendular_range */
    PENDULAR_IN_DYNAMICS = 3 /* pendular_dynamics */
} pendular_field_home;

/* Which requests read a field (0: the library's API only). */
#define PENDULAR_FOR_FORCE 1u
#define PENDULAR_FOR_CURVE 2u

/* Field flags. */
#define PENDULAR_F_REQUIRED 0x01u /* must be given (or set through its alias) */
#define PENDULAR_F_MIN_OPEN 0x02u /* the lower bound is exclusive */
#define PENDULAR_F_MAX_OPEN 0x04u /* the upper bound is exclusive */
#define PENDULAR_F_SENTINEL 0x08u /* the default is outside the bounds and
                                     means "the model's / library's choice" */
#define PENDULAR_F_KEY 0x10u      /* the value itself changes the result: it
                                     is part of the cache key */
#define PENDULAR_F_NORMALISED 0x20u /* changes the result through the
                                       normalised case or range (which are
                                       keyed whole) */
#define PENDULAR_F_INDEX 0x40u    /* ENUM stored as an int index */
/* A field with neither KEY nor NORMALISED only scales the result (the
 * surface tension): it is not in the cache key. */

typedef struct {
    const char *name; /* JSON key and CSV column; CLI flag --name with '-'
                         for '_' */
    const char *unit; /* SI unit ("m", "m^3", "deg", "N/m"); "" if none */
    pendular_field_kind kind;
    pendular_field_home home;
    size_t offset;      /* offsetof the member in its home struct */
    unsigned endpoints; /* PENDULAR_FOR_FORCE | PENDULAR_FOR_CURVE, or 0 */
    unsigned flags;     /* PENDULAR_F_* */
    double min, max;    /* NUMBER/INTEGER bounds; -/+HUGE_VAL: none */
    double def;         /* NUMBER/INTEGER default (the value when absent) */
    const char *(*choice)(size_t i); /* ENUM: the i-th allowed name, NULL
                                        past the end; choice(0) is the
                                        default */
    const char *alias[2]; /* non-NULL: this field is an alias setting both
                             of these fields to its value */
    const char *doc;      /* one line of documentation */
} pendular_field;

/* pendular_field_count / pendular_field_at: the table (i < count). */
size_t pendular_field_count(void);
const pendular_field *pendular_field_at(size_t i);

/* pendular_field_find: the field called name (n bytes, need not be
 * NUL-terminated), or NULL. */
const pendular_field *pendular_field_find(const char *name, size_t n);

/* pendular_field_check: validate the value of field f in the struct at base
 * (its home).  Returns PENDULAR_OK, or PENDULAR_EINVAL with err filled. */
pendular_status pendular_field_check(const pendular_field *f, const void *base,
                                     pendular_error *err);

/* pendular_field_bounds: the accepted values of f as text into buf (n bytes),
 * e.g. "[0, 90) deg" or "\"lian\", \"model\"" (for --help and messages). */
void pendular_field_bounds(const pendular_field *f, char *buf, size_t n);

/* READING AN INPUT.  One request (a case, its options and, for a curve, its
 * range) read field by field from any source (JSON, CSV, CLI flags):
 * pendular_input_init, then for every given key pendular_input_field and a
 * pendular_input_set_*, then pendular_input_finish, which reports missing
 * fields and checks every given value against the table.  The errors are
 * the same whatever the source: unknown_field, wrong_type, missing_field or
 * invalid_input, naming the field.  pendular_force / pendular_curve then
 * check what involves several fields (radius ratio, V/R_max^3). */
typedef struct {
    unsigned endpoint;  /* PENDULAR_FOR_FORCE or PENDULAR_FOR_CURVE */
    pendular_case c;    /* separation 0 for a curve */
    pendular_options o; /* model/rupture: static names, never NULL */
    pendular_dynamics d; /* motion, receding angles, viscous inputs */
    pendular_range range;
    unsigned long long present; /* bit i: pendular_field_at(i) was given */
    int wide_field;             /* first INTEGER field given a value outside
                                   int's range, or -1 ... */
    long long wide_value;       /* ... and that value */
    int bad_enum;               /* first ENUM field given an unknown name, or -1 */
    char bad_text[64];          /* that name (truncated) */
    unsigned hint;              /* where pendular_input_field looks first */
} pendular_input;

/* pendular_input_init: an empty input for endpoint, every field at its
 * default. */
void pendular_input_init(pendular_input *in, unsigned endpoint);

/* pendular_input_field: the index of the field called name (n bytes) that
 * in's endpoint reads; -1 with err filled (unknown_field) if there is none,
 * or (invalid_input) if it was already given. */
int pendular_input_field(pendular_input *in, const char *name, size_t n, pendular_error *err);

/* pendular_input_set_number: field i := a JSON number (is_integer: written
 * without fraction or exponent, value iv).  wrong_type unless the field is
 * a NUMBER, or an INTEGER and is_integer. */
pendular_status pendular_input_set_number(pendular_input *in, int i, double v, int is_integer,
                                          long long iv, pendular_error *err);

/* pendular_input_set_string: field i := a JSON string (n bytes); wrong_type
 * unless the field is an ENUM. */
pendular_status pendular_input_set_string(pendular_input *in, int i, const char *s, size_t n,
                                          pendular_error *err);

/* pendular_input_set_text: field i := text (n bytes) as typed in a CSV cell
 * or a CLI flag: a number for NUMBER/INTEGER fields (wrong_type if it is
 * not one), a name for ENUM fields. */
pendular_status pendular_input_set_text(pendular_input *in, int i, const char *s, size_t n,
                                        pendular_error *err);

/* pendular_input_wrong_type: fill err with field i's wrong_type error (for
 * a JSON value of another type: object, array, true, false, null). */
pendular_status pendular_input_wrong_type(const pendular_input *in, int i, pendular_error *err);

/* pendular_input_finish: after the last set: the alias rules, missing
 * required fields (missing_field), unknown names, every given value against
 * its bounds (invalid_input).  Returns PENDULAR_OK or PENDULAR_EINVAL. */
pendular_status pendular_input_finish(pendular_input *in, pendular_error *err);

/* --------------------------------------------------------------- results */

/* A normalised result, in the normalised (larger-sphere-first) order.
 * Forces are F* = F / (pi R_max sigma); lengths / R_max; pressure * R_max/sigma;
 * angles in degrees.  This is what a cache stores. */
typedef struct {
    double force;            /* F*, attractive positive */
    double force_tension;    /* the surface-tension part of eq. 3, F* units */
    double force_pressure;   /* the pressure part of eq. 3, F* units
                                (positive when the liquid is in suction) */
    double pressure;         /* (p_liquid - p_gas) R_max / sigma */
    double filling_angle_a;  /* psi, half-filling angle on the larger sphere */
    double filling_angle_b;  /* chi, on the smaller sphere */
    double neck_radius;      /* toroidal models: the radius of the section
                                where the force is taken (the gorge of a
                                concave meniscus, the belly of a convex one,
                                or a contact line, see torus.h) */
    double meridian_radius;  /* rho, signed: > 0 concave, < 0 convex (0 for
                                an exactly flat meniscus: no circle) */
    double centre_x;         /* xi, from the larger sphere's centre */
    double centre_y;         /* eta */
    double rupture_distance; /* d*_rup of the criterion in use */
    int ruptured;            /* 1 if separation > rupture_distance */
    int iterations;          /* solver iterations (all increments) */
    double residual;         /* final residual of the solve (model-specific,
                                relative) */
    double state[6];         /* model-private warm-start state; treat as
                                opaque */
} pendular_nresult;

/* The physical result, in the caller's a/b labels. */
typedef struct {
    double force;               /* N, attractive positive */
    double force_normalised;    /* F / (pi R_max sigma) */
    double force_tension;       /* N, tension part of eq. 3 */
    double force_pressure;      /* N, pressure part of eq. 3 */
    double pressure_difference; /* Pa, p_liquid - p_gas (negative: suction) */
    double filling_angle_a;     /* degrees, on the caller's sphere a */
    double filling_angle_b;     /* degrees, on the caller's sphere b */
    double neck_radius;         /* m */
    double meridian_radius;     /* m */
    double centre_x;            /* m, circle centre along the axis, measured
                                   from the centre of the caller's sphere a
                                   towards b */
    double centre_y;            /* m, circle centre's distance from the axis */
    int ruptured;               /* 1 if beyond the rupture distance */
    double rupture_distance;    /* m */
    const char *rupture_criterion; /* "lian", "model" or "willett" (static) */
    const char *model;          /* model name (static string); for "auto"
                                   the model it chose */
    double error_bound;         /* relative error bound in F of that model
                                   for this case (measured against the exact
                                   meniscus, per region of the domain: see
                                   GET /models); -1 if none is established */
    int iterations;
    double residual;
    unsigned effects;           /* PENDULAR_EFFECT_* bits computed */
    double force_viscous;       /* N, attractive positive (viscous only) */
    double force_total;         /* N, force + force_viscous (viscous only) */
    pendular_status status;     /* PENDULAR_OK, or the error */
    pendular_error error;       /* filled when status != PENDULAR_OK */
    pendular_ncase normalised;  /* the normalised inputs that were solved */
    int swapped;                /* 1 if the caller's b is the larger sphere
                                   (normalised index a) */
    pendular_nresult nresult;   /* the normalised outputs */
} pendular_result;

/* ------------------------------------------------------------- functions */

/* pendular_force: the capillary force for one physical case.
 * Validates c and o, normalises, applies the rupture criterion, solves, and
 * rescales into *out (always fully written).  Returns out->status.
 * c, o (NULL means defaults) and out must not alias. */
pendular_status pendular_force(const pendular_case *c, const pendular_options *o,
                               pendular_result *out);

/* pendular_apply_effects: add to a rescaled result out (of the case c) the
 * effects of d: hysteresis (the angles were chosen by pendular_moving_case)
 * and the viscous force (force_viscous, force_total; 0 for a ruptured
 * bridge).  A failed out is left alone; a viscous force that cannot be
 * computed makes out a failure. */
void pendular_apply_effects(const pendular_case *c, const pendular_dynamics *d,
                            pendular_result *out);

/* pendular_validate_dynamics: check d against the field table, and the
 * motion's own rules: CYCLE needs a receding angle (the error names
 * "contact_angle_receding"); bridge is AT_CONTACT or EXISTS ("bridge"). */
pendular_status pendular_validate_dynamics(const pendular_dynamics *d, pendular_error *err);

/* pendular_force_moving: pendular_force with the effects of d (NULL: none):
 * validates d, solves the moving case, applies the effects.  Motion CYCLE
 * is a curve's: PENDULAR_EINVAL naming "motion". */
pendular_status pendular_force_moving(const pendular_case *c, const pendular_dynamics *d,
                                      const pendular_options *o, pendular_result *out);

/* pendular_validate: check a physical case (every field, including the
 * separation) and the options; on failure fill *err and return its status.
 * err may be NULL. */
pendular_status pendular_validate(const pendular_case *c, const pendular_options *o,
                                  pendular_error *err);

/* pendular_normalise: the normalised form of a valid case (larger sphere
 * first).  Sets *swapped to 1 if the caller's b is the larger sphere (so the
 * caller's a is the normalised b).  Validates first; returns its status. */
pendular_status pendular_normalise(const pendular_case *c, pendular_ncase *nc,
                                   int *swapped, pendular_error *err);

/* pendular_validate_normalised: check a normalised case and options (the same
 * domain as pendular_validate, in normalised terms). err may be NULL. */
pendular_status pendular_validate_normalised(const pendular_ncase *nc,
                                             const pendular_options *o,
                                             pendular_error *err);

/* pendular_rupture_distance: d*_rup of the options' criterion for nc (the
 * separation field of nc is ignored).  Returns a status; on success *d_rup
 * is finite and >= 0. */
pendular_status pendular_rupture_distance(const pendular_ncase *nc,
                                          const pendular_options *o,
                                          double *d_rup, pendular_error *err);

/* pendular_solve: solve one normalised case.  warm, if not NULL, is an
 * earlier result of the SAME model for a nearby case, used as the start (a
 * warm start changes the iteration count, not the answer beyond the
 * tolerance).  *out is always fully written; on error its numbers are 0
 * except rupture_distance (when it was computed) and iterations. 
 * Beyond the rupture distance: out->ruptured = 1, force 0, no solve. */
pendular_status pendular_solve(const pendular_ncase *nc, const pendular_options *o,
                               const pendular_nresult *warm, pendular_nresult *out,
                               pendular_error *err);

/* pendular_rescale: the physical result of a normalised one.  c is the
 * caller's physical case (its labels, R_max and sigma); nc/nr its normalised
 * case and result (as from pendular_normalise/pendular_solve); model and
 * rupture name the options used (NULL: defaults).  Pure arithmetic: the same
 * inputs give the same bits.  status is set to PENDULAR_OK. */
void pendular_rescale(const pendular_case *c, const pendular_ncase *nc,
                      const pendular_nresult *nr, const pendular_options *o,
                      pendular_result *out);

/* ----------------------------------------------------------------- curves */

typedef enum { PENDULAR_LINEAR = 0, PENDULAR_LOG = 1 } pendular_spacing;

/* One point of a force-separation curve (normalised). */
typedef struct {
    double separation; /* d* */
    double force;      /* F* (0 when ruptured) */
    int ruptured;
    pendular_status status; /* PENDULAR_OK unless this point failed */
} pendular_npoint;

/* pendular_curve_normalised: F* against d* at n points (n >= 2) from d_min to
 * d_max (d_max < 0 means the rupture distance).  LOG spacing needs d_min > 0,
 * or, when d_min == 0, places the first point at 0 and spaces the remaining
 * n-1 logarithmically from d_max*1e-6 to d_max.  Each solve is warm-started
 * from the previous point.  pts must hold n entries.  *d_rup receives the
 * rupture distance.  Returns PENDULAR_OK if every point solved; otherwise the
 * first failing point's status (its message in err) — the other points are
 * still filled.  When the rupture distance itself cannot be computed the
 * curve fails as a whole: its status is returned with err->field "rupture"
 * (every point carries it; *d_rup is 0 and means nothing). */
pendular_status pendular_curve_normalised(const pendular_ncase *nc,
                                          const pendular_options *o, double d_min,
                                          double d_max, size_t n,
                                          pendular_spacing spacing,
                                          pendular_npoint *pts, double *d_rup,
                                          pendular_error *err);

/* pendular_curve_answered: 1 if a curve function's outcome (its status st
 * and error err) is an answer to show — every point solved, or some points
 * failed one by one and carry their status — or 0 if the curve failed as a
 * whole (invalid input, a criterion the model lacks, no rupture distance,
 * its compute budget spent):
 * then only err is to be shown.  The CLI and the daemon both decide so. */
int pendular_curve_answered(pendular_status st, const pendular_error *err);

/* One point of a physical force-separation curve. */
typedef struct {
    double separation;       /* m */
    double force;            /* N (0 when ruptured) */
    double force_normalised; /* F* */
    int ruptured;
    pendular_status status;
    const char *model;       /* model "auto" only (else NULL): the model that
                                answers this point, chosen per point as
                                pendular_force does ("auto" where none is
                                known to reach max_error) */
    double error_bound;      /* with model: its bound here, -1 if none */
    int not_formed;          /* a cycle's approach: 1 where its bridge has
                                not formed yet (force 0) */
} pendular_point;

/* pendular_validate_range: check a physical curve range against the field
 * table, and separation_max > separation_min when it is given (not -1). */
pendular_status pendular_validate_range(const pendular_range *r, pendular_error *err);

/* pendular_curve: the physical form of pendular_curve_normalised.  c's
 * separation field is ignored (it need not be valid); sep_min/sep_max in m
 * (sep_max = -1: the rupture distance).  *rupture_distance receives it in m.
 * Validation errors name "separation_min", "separation_max", "points" or
 * "spacing" (pendular_validate_range). */
pendular_status pendular_curve(const pendular_case *c, const pendular_options *o,
                               double sep_min, double sep_max, size_t n,
                               pendular_spacing spacing, pendular_point *pts,
                               double *rupture_distance, pendular_error *err);

/* pendular_work_of_rupture: the retraction branch of c's bridge (formed at
 * contact, pulled apart at d's receding angles — each -1: the contact
 * angle; d NULL: none) and its work of rupture *work = integral of F dd from
 * 0 to the rupture distance (J), by Simpson's rule on n points (odd, 3 ..
 * PENDULAR_MAX_POINTS; 0: 1001) of pendular_curve (hysteresis.c).  c's
 * separation is ignored; *rupture_distance in m.  Allocates the points. */
pendular_status pendular_work_of_rupture(const pendular_case *c, const pendular_dynamics *d,
                                         const pendular_options *o, size_t n, double *work,
                                         double *rupture_distance, pendular_error *err);

/* pendular_normalise_curve: validate a physical curve request (the case
 * without its separation, the options, the range) and normalise it: *nc
 * (separation 0), the range in units of R_max (*d_max = -1 when
 * r->separation_max is -1: the rupture distance), *swapped as for
 * pendular_normalise. */
pendular_status pendular_normalise_curve(const pendular_case *c, const pendular_options *o,
                                         const pendular_range *r, pendular_ncase *nc,
                                         double *d_min, double *d_max, int *swapped,
                                         pendular_error *err);

/* What a physical curve reports besides its points. */
typedef struct {
    double rupture_distance;            /* m */
    double rupture_distance_normalised; /* d*_rup */
    pendular_ncase normalised;          /* its separation is 0 */
    int swapped;
    const char *model, *rupture_criterion; /* static names */
} pendular_curve_info;

/* pendular_curve_input: the curve of a read request in (endpoint
 * PENDULAR_FOR_CURVE): its canonical form (pendular_canonical: the angles
 * of its motion, rounded as a cache key is), solved and rescaled into pts
 * (in->range.points) and *info: what pendulard answers, without a cache.
 * Returns as pendular_curve_normalised. */
pendular_status pendular_curve_input(const pendular_input *in, pendular_point *pts,
                                     pendular_curve_info *info, pendular_error *err);

/* pendular_rescale_curve: the physical points (n) of a normalised curve np
 * of the case c (nc its normalised form, o the options, d_rup the normalised
 * rupture distance), and *info.  Pure arithmetic, as pendular_rescale; for
 * model "auto" each point's model and error_bound are the choice at its
 * separation (pendular_force's for that case). */
void pendular_rescale_curve(const pendular_case *c, const pendular_ncase *nc,
                            const pendular_options *o, const pendular_npoint *np, size_t n,
                            double d_rup, pendular_point *pts, pendular_curve_info *info);

/* HYSTERESIS CYCLE (motion PENDULAR_MOTION_CYCLE).  A pair brought
 * together and pulled apart again: two curves of the same range, each
 * exactly the plain curve of its motion:
 *   approach  motion APPROACH, the contact angles (advancing); with bridge
 *             AT_CONTACT (default) every point at separation > 0 is
 *             not_formed (force 0, the spheres have not touched yet), the
 *             point at contact is the plain curve's;
 *   retract   motion RETRACT, the receding angles, from contact to the
 *             receding bridge's rupture;
 * and the work of rupture W = integral of F dd over the retraction branch
 * from contact to its rupture distance (J): Simpson's rule on its own
 * PENDULAR_WORK_POINTS linear points (as pendular_work_of_rupture), so it
 * does not depend on the range shown.  Points run in increasing separation
 * on both branches (the approach is travelled from the last to the first). */
#define PENDULAR_WORK_POINTS 1001

/* What a cycle reports besides its points. */
typedef struct {
    pendular_curve_info approach, retract; /* as a plain curve of each */
    double work_of_rupture;                /* J (0 unless work_status is OK) */
    pendular_status work_status;           /* PENDULAR_OK, or why there is no
                                              work of rupture (work_error) */
    pendular_error work_error;
    int bridge;                            /* a pendular_bridge */
    unsigned effects;                      /* PENDULAR_EFFECT_* */
} pendular_cycle_info;

/* pendular_cycle_inputs: the three curve requests of the cycle request in
 * (motion CYCLE): out[0] the approach, out[1] the retraction (in's range,
 * motion APPROACH and RETRACT, bridge AT_CONTACT), out[2] the work's (the
 * retraction from 0 to the rupture distance, PENDULAR_WORK_POINTS linear).
 * Solved like any curve (a cache may serve them), they are given to
 * pendular_cycle_finish.  A budget of in covers the three: their deadline
 * is set to the budget's end, counted from this call. */
void pendular_cycle_inputs(const pendular_input *in, pendular_input out[3]);

/* pendular_cycle_finish: the cycle of in from its solved curves: marks the
 * approach points (n, in place) not formed where in's bridge says so;
 * *info from the two branches' infos and the work curve (nw points, all
 * solved, the last at its rupture distance).  Returns info->work_status:
 * PENDULAR_OK, or (err and info->work_error filled, field
 * "work_of_rupture") why the work cannot be computed: a work point failed
 * (e.g. the model's bridge breaks before the criterion's distance); no
 * number is made up for it, the branches still stand. */
pendular_status pendular_cycle_finish(const pendular_input *in, pendular_point *approach,
                                      size_t n, const pendular_curve_info *approach_info,
                                      const pendular_curve_info *retract_info,
                                      const pendular_point *work, size_t nw,
                                      pendular_cycle_info *info, pendular_error *err);

/* pendular_curve_cycle: the cycle of a curve request in (motion CYCLE;
 * from a reader, or pendular_input_init(&in, PENDULAR_FOR_CURVE) and its
 * c, o, d and range set by hand): the three curves of
 * pendular_cycle_inputs by pendular_curve_input, then
 * pendular_cycle_finish.  approach and retract receive in->range.points
 * points each.  Returns as pendular_curve_input (points failing one by one
 * carry their status: see pendular_curve_answered), then the work's status
 * (a work of rupture that cannot be computed fails that one number: the
 * cycle is still an answer); a cycle without a receding angle is
 * PENDULAR_EINVAL naming "contact_angle_receding".
 * Allocates the work curve.  pendulard's POST /curve and `pendular curve`
 * answer the same (the daemon through its cache). */
pendular_status pendular_curve_cycle(const pendular_input *in, pendular_point *approach,
                                     pendular_point *retract, pendular_cycle_info *info,
                                     pendular_error *err);

/* ------------------------------------------------------------------ cache */

/* A cache (pendulard's) stores normalised results under a key of the
 * CANONICAL request: normalised by the library (larger sphere first, lengths
 * / R_max, volume / R_max^3), then r, d*, V*, theta_a, theta_b (and a curve's
 * normalised range) rounded to 12 significant digits (-0.0 taken as +0.0);
 * the solve runs on the rounded values, so a rescaled copy of a request (every
 * length x k, the volume x k^3, sigma x s) or one with a and b exchanged has
 * the same key and, bit for bit, the same answer.  The key text is
 * "F<key version>|s<solver version>|r..|v..|a..|b..|d.." (a curve: "C..",
 * no d, "|lo..|hi.." for the range) and then "|name=value" for every field
 * of the table marked PENDULAR_F_KEY that the request reads, in table order
 * (numbers "%.17g", integers "%d", names "length:name").  Fields marked
 * neither KEY nor NORMALISED (the surface tension) are left out. */
#define PENDULAR_KEY_VERSION 2  /* bumped whenever the key text changes */
#define PENDULAR_KEY_MAX 512
#define PENDULAR_BLOB_VERSION 2 /* the first word of every stored result */
#define PENDULAR_NRESULT_BLOB (21 * 8)

/* pendular_canonicalise: round every member of *nc to 12 significant
 * digits (pendular_round12). */
void pendular_canonicalise(pendular_ncase *nc);

/* pendular_canonical: the canonical form of a read request: validated (as
 * pendular_validate, or for a curve pendular_normalise_curve), normalised
 * and rounded (*nc; for a curve *d_min and *d_max, else 0 and -1), then
 * validated again (only an angle within 5e-13 of a bound can fail there;
 * the error names the caller's field).  The solve runs on these values. */
pendular_status pendular_canonical(const pendular_input *in, pendular_ncase *nc, double *d_min,
                                   double *d_max, int *swapped, pendular_error *err);

/* pendular_key: the key of a canonical request (see above) into buf (cap
 * bytes, PENDULAR_KEY_MAX is enough); returns its length, or -1 if it does
 * not fit. */
int pendular_key(char *buf, size_t cap, const pendular_input *in, const pendular_ncase *nc,
                 double d_min, double d_max);

/* pendular_nresult_encode: r as PENDULAR_NRESULT_BLOB bytes: the version
 * word, then every double's IEEE-754 bit pattern and every int as a
 * little-endian 8-byte word.  Decoding gives back the very same bits. */
void pendular_nresult_encode(const pendular_nresult *r, unsigned char *buf);
/* pendular_nresult_decode: the inverse; 0, or -1 (wrong length or version). */
int pendular_nresult_decode(const void *buf, size_t len, pendular_nresult *r);

/* pendular_curve_blob_size: the encoded size of a normalised curve of n
 * points; pendular_curve_encode writes it (d_rup and the points, versioned);
 * pendular_curve_decode reads exactly n points back (0, or -1). */
size_t pendular_curve_blob_size(size_t n);
void pendular_curve_encode(double d_rup, const pendular_npoint *pts, size_t n, unsigned char *buf);
int pendular_curve_decode(const void *buf, size_t len, size_t n, pendular_npoint *pts,
                          double *d_rup);

#ifdef __cplusplus
}
#endif
#endif /* PENDULAR_H */
