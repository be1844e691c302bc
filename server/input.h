/*
 * input.h — strict reading of a /force or /curve request body.
 *
 * The body must be a JSON object (duplicate keys rejected) whose every key is
 * a known field of the endpoint; numbers may be JSON integers or reals,
 * counts must be integers.  Angles: either "contact_angle" (both spheres) or
 * both "contact_angle_a" and "contact_angle_b".  Range checks of the physics
 * are the library's (pendular_validate); this layer checks presence, type,
 * the model name and the server's own bounds (points, increments).
 */
#ifndef PD_INPUT_H
#define PD_INPUT_H

#include <jansson.h>

#include "pendulard.h"

typedef enum { PD_FORCE = 0, PD_CURVE = 1 } pd_endpoint_kind;

#define PD_MAX_POINTS 10001
#define PD_MAX_INCREMENTS 1000

#define PD_INPUT_TEXTS 3 /* string fields of one request: model, rupture, spacing */

typedef struct {
    json_t *root;       /* the parsed body when jansson parsed it (owned; option
                         * strings point in it), or NULL */
    char text[PD_INPUT_TEXTS][48]; /* string values read by the fast path */
    pendular_case c;    /* separation is 0 for a curve */
    pendular_options o; /* model/rupture never NULL after parsing */
    /* curve only */
    double sep_min;       /* m, default 0 */
    double sep_max;       /* m, < 0 when not given (the rupture distance) */
    size_t points;        /* default 101 */
    pendular_spacing spacing;
} pd_input;

/* pd_content_type_is_json: 1 if ct is application/json (any case, optional
 * parameters such as "; charset=utf-8"), else 0.  NULL is not JSON. */
int pd_content_type_is_json(const char *ct);

/* pd_parse_input: parse req's body for the endpoint kind into *in.
 * Returns 0 on success (free with pd_input_free), or -1 with an error reply
 * in *err (400 invalid_json / unknown_field / missing_field / wrong_type /
 * invalid_input; 415 for a wrong content type); *in then needs no freeing. */
int pd_parse_input(const pd_request *req, pd_endpoint_kind kind, pd_input *in, pd_reply *err);

/* pd_input_free: release what pd_parse_input took. */
void pd_input_free(pd_input *in);

/* pd_input_normalise: validate in's case and options with the library,
 * normalise (larger sphere first; *swapped = 1 if the caller's b is larger)
 * and canonicalise *nc (canon.h: 12 significant digits), then check the
 * rounded case again.  Returns 0, or -1 with the error reply in *err. */
int pd_input_normalise(const pd_input *in, pendular_ncase *nc, int *swapped, pd_reply *err);
#endif
