/*
 * scene_json.c — a scene read from its JSON text (the body of POST /scene
 * and the input of `pendular scene`), parsed by jansson: the one reader of
 * scenes, so the CLI and the daemon accept the same documents and name the
 * same field on the same fault.  It checks the shape and types (unknown,
 * missing and mistyped fields, the particle limit, ids of bridges that name
 * no particle); every bound is the library's (pendular_scene_pairs).  The
 * only library file that needs jansson (-ljansson).
 */
#include <jansson.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pendular_scene.h"

/* fail: fill *err (status EINVAL) with code, field and a printf message;
 * returns -1. */
static int fail(pendular_scene_input *in, pendular_error *err, const char *code,
                const char *field, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

static int fail(pendular_scene_input *in, pendular_error *err, const char *code,
                const char *field, const char *fmt, ...)
{
    va_list ap;
    in->code = code;
    err->status = PENDULAR_EINVAL;
    err->field = NULL;
    if (field) {
        if (field != in->field) snprintf(in->field, sizeof in->field, "%s", field);
        err->field = in->field;
    }
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return -1;
}

/* at: the field name "array[i].member" (member NULL: "array[i]") in
 * in->field. */
static const char *at(pendular_scene_input *in, const char *array, size_t i, const char *member)
{
    snprintf(in->field, sizeof in->field, "%s[%zu]%s%s", array, i, member ? "." : "",
             member ? member : "");
    return in->field;
}

/* number: *x = v if it is a JSON number, else a wrong_type error. */
static int number(pendular_scene_input *in, pendular_error *err, json_t *v, const char *field,
                  double *x)
{
    if (!json_is_number(v))
        return fail(in, err, "wrong_type", field, "%s must be a number", field);
    *x = json_number_value(v);
    return 0;
}

/* text: copy the JSON string v into buf (n bytes) and point *dst at it. */
static int text(pendular_scene_input *in, pendular_error *err, json_t *v, const char *field,
                char *buf, size_t n, const char **dst)
{
    if (!json_is_string(v)) return fail(in, err, "wrong_type", field, "%s must be a string", field);
    snprintf(buf, n, "%s", json_string_value(v));
    *dst = buf;
    return 0;
}

/* get3: x[0..3) = v if it is an array of three numbers; 1 if it was. */
static int get3(json_t *v, double x[3])
{
    if (!json_is_array(v) || json_array_size(v) != 3) return 0;
    for (size_t k = 0; k < 3; k++) {
        json_t *c = json_array_get(v, k);
        if (!json_is_number(c)) return 0;
        x[k] = json_number_value(c);
    }
    return 1;
}

/* get1: *x = v if it is a number; 1 if it was. */
static int get1(json_t *v, double *x)
{
    if (!json_is_number(v)) return 0;
    *x = json_number_value(v);
    return 1;
}

/* read_particle: particles[i] from its JSON object.  The field's name is
 * only formatted for an error (this runs 10^5 times for a large scene). */
static int read_particle(pendular_scene_input *in, pendular_error *err, json_t *o, size_t i,
                         pendular_particle *p)
{
    const char *key;
    json_t *v;
    unsigned have = 0;
    if (!json_is_object(o))
        return fail(in, err, "wrong_type", at(in, "particles", i, NULL), "%s must be an object",
                    at(in, "particles", i, NULL));
    json_object_foreach(o, key, v) {
        int ok;
        const char *want = "a number";
        if (strcmp(key, "id") == 0) {
            ok = json_is_integer(v);
            if (ok) p->id = json_integer_value(v);
            want = "an integer";
            have |= 1;
        } else if (strcmp(key, "position") == 0) {
            ok = get3(v, p->position);
            want = "an array of 3 numbers";
            have |= 2;
        } else if (strcmp(key, "radius") == 0) {
            ok = get1(v, &p->radius);
            have |= 4;
        } else if (strcmp(key, "velocity") == 0) {
            ok = get3(v, p->velocity);
            want = "an array of 3 numbers";
            in->scene.has_velocities = 1;
        } else if (strcmp(key, "contact_angle") == 0) {
            ok = get1(v, &p->contact_angle);
            p->has_contact_angle = 1;
        } else if (strcmp(key, "contact_angle_receding") == 0) {
            ok = get1(v, &p->contact_angle_receding);
            p->has_contact_angle_receding = 1;
        } else {
            const char *f = at(in, "particles", i, key);
            return fail(in, err, "unknown_field", f, "unknown field \"%s\"", f);
        }
        if (!ok) {
            const char *f = at(in, "particles", i, key);
            return fail(in, err, "wrong_type", f, "%s must be %s", f, want);
        }
    }
    if (have != 7) {
        const char *f = at(in, "particles", i, !(have & 1) ? "id" : !(have & 2) ? "position" : "radius");
        return fail(in, err, "missing_field", f, "missing field \"%s\"", f);
    }
    return 0;
}

/* read_bridges: the explicit bridges, particle ids mapped to indices. */
static int read_bridges(pendular_scene_input *in, pendular_error *err, json_t *arr)
{
    size_t n = json_array_size(arr), np = in->scene.n_particles;
    if (n == 0) return fail(in, err, "invalid_input", "bridges", "bridges must not be empty");
    in->bridges = calloc(n, sizeof *in->bridges);
    pendular_scene_id *ids = pendular_scene_ids(in->particles, np);
    if (!in->bridges || !ids) {
        free(ids);
        return fail(in, err, "invalid_input", NULL, "out of memory for the scene");
    }
    int rc = 0;
    for (size_t k = 0; k < n && rc == 0; k++) {
        json_t *o = json_array_get(arr, k), *v;
        const char *key;
        int have = 0;
        if (!json_is_object(o)) {
            rc = fail(in, err, "wrong_type", at(in, "bridges", k, NULL), "%s must be an object",
                      at(in, "bridges", k, NULL));
            break;
        }
        json_object_foreach(o, key, v) {
            const char *f = at(in, "bridges", k, key);
            int end = strcmp(key, "a") == 0 ? 1 : strcmp(key, "b") == 0 ? 2 : 0;
            if (end) {
                long long idx = json_is_integer(v) ? pendular_scene_find_id(ids, np, json_integer_value(v)) : -1;
                if (!json_is_integer(v)) {
                    rc = fail(in, err, "wrong_type", f, "%s must be a particle id (an integer)", f);
                    break;
                }
                if (idx < 0) {
                    rc = fail(in, err, "invalid_input", f, "%s: no particle has the id %lld", f,
                              (long long)json_integer_value(v));
                    break;
                }
                *(end == 1 ? &in->bridges[k].a : &in->bridges[k].b) = (size_t)idx;
                have |= end;
            } else if (strcmp(key, "volume") == 0) {
                if ((rc = number(in, err, v, f, &in->bridges[k].volume))) break;
                have |= 4;
            } else {
                rc = fail(in, err, "unknown_field", f, "unknown field \"%s\"", f);
                break;
            }
        }
        if (rc == 0 && have != 7) {
            const char *f = at(in, "bridges", k, !(have & 1) ? "a" : !(have & 2) ? "b" : "volume");
            rc = fail(in, err, "missing_field", f, "missing field \"%s\"", f);
        }
    }
    free(ids);
    in->scene.bridges = in->bridges;
    in->scene.n_bridges = rc == 0 ? n : 0;
    return rc;
}

/* read_top: one top-level member other than particles and bridges. */
static int read_top(pendular_scene_input *in, pendular_error *err, const char *key, json_t *v)
{
    pendular_scene *s = &in->scene;
    if (strcmp(key, "volume_per_bridge") == 0) return number(in, err, v, key, &s->volume_per_bridge);
    if (strcmp(key, "surface_tension") == 0) return number(in, err, v, key, &s->surface_tension);
    if (strcmp(key, "contact_angle") == 0) return number(in, err, v, key, &s->contact_angle);
    if (strcmp(key, "contact_angle_receding") == 0) {
        s->has_contact_angle_receding = 1;
        return number(in, err, v, key, &s->contact_angle_receding);
    }
    if (strcmp(key, "viscosity") == 0) {
        s->has_viscosity = 1;
        return number(in, err, v, key, &s->viscosity);
    }
    if (strcmp(key, "min_gap") == 0) return number(in, err, v, key, &s->min_gap);
    if (strcmp(key, "tolerance") == 0) return number(in, err, v, key, &s->options.tolerance);
    if (strcmp(key, "max_error") == 0) return number(in, err, v, key, &s->options.max_error);
    if (strcmp(key, "increments") == 0 || strcmp(key, "max_iterations") == 0) {
        if (!json_is_integer(v) || json_integer_value(v) < -1000000000 ||
            json_integer_value(v) > 1000000000)
            return fail(in, err, "wrong_type", key, "%s must be an integer", key);
        *(key[0] == 'i' ? &s->options.increments : &s->options.max_iterations) =
            (int)json_integer_value(v);
        return 0;
    }
    if (strcmp(key, "model") == 0)
        return text(in, err, v, key, in->model, sizeof in->model, &s->options.model);
    if (strcmp(key, "rupture") == 0)
        return text(in, err, v, key, in->rupture, sizeof in->rupture, &s->options.rupture);
    if (strcmp(key, "motion") == 0) {
        static const char *const names[] = {"none", "approach", "retract"};
        if (!json_is_string(v)) return fail(in, err, "wrong_type", key, "motion must be a string");
        for (int m = 0; m < 3; m++)
            if (strcmp(json_string_value(v), names[m]) == 0) {
                s->motion = (pendular_motion)m;
                return 0;
            }
        return fail(in, err, "invalid_input", key,
                    "motion must be \"none\", \"approach\" or \"retract\"");
    }
    return fail(in, err, "unknown_field", key, "unknown field \"%s\"", key);
}

/* pendular_scene_read_json: see pendular_scene.h. */
int pendular_scene_read_json(const char *json, size_t len, size_t max_particles,
                             pendular_scene_input *in, pendular_error *err)
{
    json_error_t jerr;
    memset(in, 0, sizeof *in);
    memset(err, 0, sizeof *err);
    in->scene.options = pendular_options_default();
    json_t *root = json_loadb(json ? json : "", len, JSON_REJECT_DUPLICATES, &jerr);
    if (!root)
        return fail(in, err, "invalid_json", NULL, "malformed JSON at line %d column %d: %s",
                    jerr.line, jerr.column, jerr.text);
    int rc = 0;
    json_t *parts = json_object_get(root, "particles"), *bridges = json_object_get(root, "bridges");
    const char *key;
    json_t *v;
    if (!json_is_object(root)) {
        rc = fail(in, err, "invalid_json", NULL, "the scene must be a JSON object");
        goto done;
    }
    if (!parts) {
        rc = fail(in, err, "missing_field", "particles", "missing field \"particles\"");
        goto done;
    }
    if (!json_is_array(parts)) {
        rc = fail(in, err, "wrong_type", "particles", "particles must be an array");
        goto done;
    }
    size_t n = json_array_size(parts);
    if (n > max_particles) {
        rc = fail(in, err, "invalid_input", "particles",
                  "%zu particles are more than the limit of %zu", n, max_particles);
        goto done;
    }
    in->particles = calloc(n ? n : 1, sizeof *in->particles);
    if (!in->particles) {
        rc = fail(in, err, "invalid_input", NULL, "out of memory for the scene");
        goto done;
    }
    in->scene.particles = in->particles;
    in->scene.n_particles = n;
    for (size_t i = 0; i < n && rc == 0; i++)
        rc = read_particle(in, err, json_array_get(parts, i), i, &in->particles[i]);
    json_object_foreach(root, key, v) {
        if (rc || strcmp(key, "particles") == 0 || strcmp(key, "bridges") == 0) continue;
        rc = read_top(in, err, key, v);
    }
    if (rc) goto done;
    if (!json_object_get(root, "surface_tension")) {
        rc = fail(in, err, "missing_field", "surface_tension", "missing field \"surface_tension\"");
    } else if (bridges && json_object_get(root, "volume_per_bridge")) {
        rc = fail(in, err, "invalid_input", "volume_per_bridge",
                  "give bridges or volume_per_bridge, not both");
    } else if (bridges) {
        rc = json_is_array(bridges) ? read_bridges(in, err, bridges)
                                    : fail(in, err, "wrong_type", "bridges", "bridges must be an array");
    } else if (!json_object_get(root, "volume_per_bridge")) {
        rc = fail(in, err, "missing_field", "volume_per_bridge",
                  "missing field \"volume_per_bridge\" (or give bridges)");
    }
done:
    json_decref(root);
    return rc;
}

/* pendular_scene_input_free: see pendular_scene.h. */
void pendular_scene_input_free(pendular_scene_input *in)
{
    free(in->particles);
    free(in->bridges);
    in->particles = NULL;
    in->bridges = NULL;
}
