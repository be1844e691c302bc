/*
 * auto.h — the error bounds of the models and model "auto" (auto.c), shared
 * with the generated data (auto_bounds.c), its generator
 * (tests/bench/bounds.c) and the daemon's GET /models.  Internal.
 *
 * REGIONS.  The bounds are measured where young-laplace, the reference, is
 * affordable: r in [0.01, 1], V* / r^3 in [1e-8, 1] and both angles below
 * 170 deg.  A case outside that has region AUTO_OUTSIDE, where no model has
 * a bound (auto then asks young-laplace).  Inside, the CORE domain (r >=
 * 0.1, V* / r^3 <= 0.098, both angles below 90 deg) has AUTO_NCORE regions,
 *   box   1 if the case lies in the box of the limit table below (both
 *         angles <= 80 deg),
 *   tmax  max(theta_a, theta_b) in [0,30), [30,60), [60,90);
 *   tdif  |theta_a - theta_b| below 15 deg or not;
 *   vol   V* / r^3 below 1e-4 or not;
 *   sep   s = d / D in [0,0.2), [0.2,0.4), [0.4,0.6), [0.6,0.75), [0.75,0.9),
 *         [0.9, ...), where D is the young-laplace stability limit as
 *         tabulated (inside the box) or Lian's rupture distance (outside);
 *         in the last bin only young-laplace has a bound (auto.c);
 * and the rest, the WIDE domain, AUTO_NWIDE regions after them, by
 *   tmax  max(theta_a, theta_b) in [0,90), [90,130), [130,170);
 *   tdif  |theta_a - theta_b| below 60 deg or not (a wetting sphere facing
 *         a non-wetting one: the limit is much nearer than Lian's);
 *   rad   r below 0.1 or not;
 *   vol   V* / r^3 below 1e-4, up to 0.098, above;
 *   sep   as above, D Lian's rupture distance.
 * A model's bound in a region is the largest relative error in F against
 * young-laplace (tolerance 1e-10) seen on the random cases of that region
 * (tests/autocases.h), times AUTO_MARGIN; a case where young-laplace has no
 * stable bridge but the model gives a force makes the region's bound
 * infinite.  Regions with fewer than AUTO_MIN_CASES cases, or where more
 * than AUTO_MAX_DROPPED of the cases had no young-laplace reference (it did
 * not converge: the sample there is not the region), have no bound (< 0).
 *
 * THE LIMIT TABLE.  The tabulated stability limit that places a case of the
 * box costs one multilinear interpolation on the young-laplace-table's grid
 * (yl_table.h, with logarithms and general strides); the regions read it
 * instead from pendular_auto_limit_q, one value per cell of a coarser grid
 * in cheaper coordinates (r, theta_a, theta_b and w = (V* / r^3)^(1/4),
 * AUTO_QR x AUTO_QA x AUTO_QA x AUTO_QW nodes): the least of ylt_limit_of's
 * q = D_YL / D_Lian at the cell's 16 corners (0 where it failed at one; the
 * least, so that a case near the limit is placed nearer to it, not
 * farther).  A case is in the box where its cell holds a value.  The table
 * is generated with the bounds (the same table places the cases they are
 * fitted on), and test_auto checks that it is the one ylt_limit_of gives
 * today.
 */
#ifndef PENDULAR_AUTO_H
#define PENDULAR_AUTO_H

#include "pendular.h"

#define AUTO_NCORE (2 * 3 * 2 * 2 * 6)
#define AUTO_NWIDE (3 * 2 * 2 * 3 * 6)
#define AUTO_OUTSIDE (AUTO_NCORE + AUTO_NWIDE)
#define AUTO_NREGION (AUTO_OUTSIDE + 1)
#define AUTO_NMODEL 6
#define AUTO_MARGIN 2.0
#define AUTO_MIN_CASES 8
#define AUTO_MAX_DROPPED 0.02

/* The limit table's grid: r = 0.1 .. 1, theta = 0 .. 80 deg (each sphere),
 * w = (V* / r^3)^(1/4) = 0.01 .. 0.56, uniform nodes; one value per cell,
 * the last index fastest. */
#define AUTO_QR 10
#define AUTO_QA 9
#define AUTO_QW 12
#define AUTO_NQ ((AUTO_QR - 1) * (AUTO_QA - 1) * (AUTO_QA - 1) * (AUTO_QW - 1))

/* The models with bounds, in the order of the tables below; auto tries
 * them cheapest first, skipping toroidal-newton (toroidal's equations at a
 * higher cost). */
extern const char *const pendular_auto_models[AUTO_NMODEL];

/* Figures of one model from the run that produced the bounds. */
typedef struct {
    double time_ns_median; /* median time per pendular_solve, ns */
    double err_median;     /* median relative error in F */
    double err_max;        /* largest finite relative error in F */
    int cases;             /* cases where both it and young-laplace answered */
} pendular_model_figures;

/* Generated (auto_bounds.c). bound < 0: none established; HUGE_VAL:
 * unbounded (it answers where no stable bridge exists). */
extern const double pendular_auto_bounds[AUTO_NMODEL][AUTO_NREGION];
extern const pendular_model_figures pendular_auto_figures[AUTO_NMODEL];
extern const double pendular_auto_default_max_error; /* toroidal's largest finite bound
                                                        (auto's default where toroidal
                                                        has no bound of its own) */
extern const char pendular_auto_provenance[];        /* how the data was made */
extern const float pendular_auto_limit_q[AUTO_NQ];   /* the limit table (REGIONS) */

/* pendular_auto_region: the region of nc (0 .. AUTO_OUTSIDE). */
int pendular_auto_region(const pendular_ncase *nc);

/* pendular_auto_region_q: the region of nc placed by the limit table q
 * (AUTO_NQ values; pendular_auto_region uses pendular_auto_limit_q). */
int pendular_auto_region_q(const pendular_ncase *nc, const float *q);

/* pendular_auto_sample_q: the limit table as ylt_limit_of gives it now,
 * into q[AUTO_NQ] (what `make bounds` ships). */
void pendular_auto_sample_q(float *q);

/* pendular_auto_bound: the bound auto uses for model i (an index into
 * pendular_auto_models) in region g: the table's, but young-laplace's largest
 * anywhere, and none but young-laplace's in the last separation bin. */
double pendular_auto_bound(int i, int g);

/* pendular_auto_index: the index of model name in pendular_auto_models, or
 * -1. */
int pendular_auto_index(const char *name);

/* pendular_answer: the model that answers nc under options o (for "auto"
 * the one it chooses; NULL o: defaults) and in *bound its error bound for
 * nc (-1 if none is established).  NULL only for "auto" when no model is
 * known to reach max_error there (err filled). */
const char *pendular_answer(const pendular_ncase *nc, const pendular_options *o, double *bound,
                            pendular_error *err);

/* pendular_model_domain: a one-line description of what model name covers
 * (static; "" for an unknown name). */
const char *pendular_model_domain(const char *name);

/* pendular_auto_candidate: 1 if "auto" may choose model name, else 0. */
int pendular_auto_candidate(const char *name);

#endif
