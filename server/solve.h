/*
 * solve.h — THE solve path of the daemon, written once for every endpoint:
 *
 *     canonical form (library: validate, normalise, round to 12 digits)
 *       -> key (library: pendular_key)
 *       -> cache lookup -> on a miss the solve of the ROUNDED normalised
 *          request and a write-behind store (versioned blobs: library)
 *       -> rescale into the caller's units and labels (library).
 *
 * A handler (force.c, curve.c, and any later one such as /scene) reads its
 * body into a pendular_input (input.h), calls one of these, and writes the
 * result with the library's writers (text.h).  Because the solve runs on the
 * canonical values and the rescale is pure arithmetic, a cached answer is
 * bit-identical to a fresh one.
 */
#ifndef PD_SOLVE_H
#define PD_SOLVE_H

#include "pendulard.h"

/* pd_solve_force: the physical result of a read /force request (in->endpoint
 * PENDULAR_FOR_FORCE) into *res, from the cache or a fresh solve; *cached
 * is 1 for a hit.  Returns 0, or -1 with the error reply in *err (400 for
 * invalid input, 422 when the model cannot do the case). */
int pd_solve_force(const pd_context *ctx, const pendular_input *in, pendular_result *res,
                   int *cached, pd_reply *err);

/* pd_solve_force_status: pd_solve_force with the library's error in *e
 * (for a caller that reports errors itself, such as a scene's bridges)
 * instead of a reply; returns the status.  On failure *res is zero apart
 * from its status and error.  Its store waits for room in the cache's
 * queue (pd_cache_put_wait) rather than dropping: a scene's bridges all get
 * stored, so its repeat is served from the cache. */
pendular_status pd_solve_force_status(const pd_context *ctx, const pendular_input *in,
                                      pendular_result *res, int *cached, pendular_error *e);

/* A batch of force requests whose cache lookups are made at once (a scene's
 * block of bridges): pd_batch_add each request (its canonical form and
 * key), pd_batch_lookup once (pd_cache_get_many: one read transaction),
 * then pd_batch_solve each request again in the same order.  The answers
 * are pd_solve_force_status's, bit for bit: a hit is the same decode and
 * rescale, a miss the same solve and store. */
typedef struct pd_force_batch pd_force_batch;

/* pd_batch_new: an empty batch of at most cap requests; NULL without
 * memory.  pd_batch_free frees it (NULL: no-op). */
pd_force_batch *pd_batch_new(size_t cap);
void pd_batch_free(pd_force_batch *b);

/* pd_batch_reset: empty b for the next block (frees the values found). */
void pd_batch_reset(pd_force_batch *b);

/* pd_batch_add: append request in (copied; ignored when b is full). */
void pd_batch_add(pd_force_batch *b, const pd_context *ctx, const pendular_input *in);

/* pd_batch_lookup: look every added request's key up in ctx's cache. */
void pd_batch_lookup(pd_force_batch *b, const pd_context *ctx);

/* pd_batch_solve: pd_solve_force_status of in, served from the next added
 * request's lookup when in is that request (byte for byte), else through
 * the whole path. */
pendular_status pd_batch_solve(pd_force_batch *b, const pd_context *ctx, const pendular_input *in,
                               pendular_result *res, int *cached, pendular_error *e);

/* pd_solve_nforce_status: one level down, for a caller that has its own
 * normalised case: the normalised result of the canonical nc under in's
 * options (in supplies the options and any keyed fields; its case is not
 * read), from the cache or a fresh solve.  nc must come from
 * pendular_canonical.  Returns the status, with the library's error in *e. */
pendular_status pd_solve_nforce_status(const pd_context *ctx, const pendular_input *in,
                                       const pendular_ncase *nc, pendular_nresult *nr,
                                       int *cached, pendular_error *e);

/* pd_solve_curve: the physical curve of a read /curve request:
 * in->range.points points into pts (the caller's array), *info, *cached.
 * Points the model cannot solve carry their status; returns 0, or -1 with
 * the error reply (a bad request or range, an unsupported criterion). */
int pd_solve_curve(const pd_context *ctx, const pendular_input *in, pendular_point *pts,
                   pendular_curve_info *info, int *cached, pd_reply *err);

#endif
