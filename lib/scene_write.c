/*
 * scene_write.c — the JSON and CSV of a solved scene, shared by POST /scene
 * and `pendular scene`, so both print the same bytes.  Numbers are "%.17g"
 * (every double round-trips); the effects are listed by name, and the fields
 * of an effect that was not computed are absent (no force_viscous without
 * the viscous effect).  Written straight into one growing buffer (text.h's
 * builder and its fast "%.17g"): a scene's body can be tens of megabytes,
 * far beyond what a jansson tree is for.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pendular_scene.h"
#include "text.h"

/* The writer's appends: text.h's builder ("%.17g" numbers). */
typedef pendular_sbuf text;
#define str(t, s) pendular_sb_str((t), (s))
#define integer(t, v) pendular_sb_int((t), (v))

/* num: append x as "%.17g" (a non-finite x, which the library never
 * produces, fails the writer rather than write invalid JSON). */
static void num(text *t, double x)
{
    if (!isfinite(x)) t->failed = 1;
    else pendular_sb_g17(t, x);
}

/* vec: append F * n as a JSON array [x,y,z]. */
static void vec(text *t, double F, const double n[3])
{
    str(t, "[");
    for (int k = 0; k < 3; k++) {
        if (k) str(t, ",");
        num(t, F * n[k]);
    }
    str(t, "]");
}

/* per_bridge_model: 1 if the bridges name their model (the scene's model is
 * "auto": the choice is per bridge). */
static int per_bridge_model(const pendular_scene *s)
{
    return s->options.model && strcmp(s->options.model, "auto") == 0;
}

/* bound: append p's error_bound, or none (JSON: null; CSV: empty) where
 * none is established. */
static void bound(text *t, const pendular_scene_pair *p, const char *none)
{
    if (p->error_bound >= 0.0 && isfinite(p->error_bound)) num(t, p->error_bound);
    else str(t, none);
}

/* done: the buffer as the result (NULL after a failure). */
static char *done(text *t, size_t *len)
{
    if (t->failed || !t->buf) {
        free(t->buf);
        *len = 0;
        return NULL;
    }
    *len = t->len;
    return t->buf;
}

/* pendular_scene_write_json: see pendular_scene.h. */
char *pendular_scene_write_json(const pendular_scene *s, const pendular_scene_result *r,
                                double seconds, size_t *len)
{
    text t = {NULL, 0, 0, 0, 0};
    int visc = (r->effects & PENDULAR_EFFECT_VISCOUS) != 0, models = per_bridge_model(s);
    str(&t, "{\"bridges\":[");
    for (size_t k = 0; k < r->n_pairs; k++) {
        const pendular_scene_pair *p = &r->pairs[k];
        str(&t, k ? ",{\"a\":" : "{\"a\":");
        integer(&t, s->particles[p->a].id);
        str(&t, ",\"b\":");
        integer(&t, s->particles[p->b].id);
        str(&t, ",\"separation\":");
        num(&t, p->separation);
        str(&t, p->contact ? ",\"contact\":true" : ",\"contact\":false");
        str(&t, ",\"force\":");
        vec(&t, p->force, p->normal);
        if (visc) {
            str(&t, ",\"force_viscous\":");
            vec(&t, p->force_viscous, p->normal);
            str(&t, ",\"force_total\":");
            vec(&t, p->force + p->force_viscous, p->normal);
        }
        if (models) {
            str(&t, ",\"model\":\"");
            str(&t, p->model ? p->model : "auto");
            str(&t, "\",\"error_bound\":");
            bound(&t, p, "null");
        }
        str(&t, p->ruptured ? ",\"ruptured\":true}" : ",\"ruptured\":false}");
    }
    str(&t, "],\"particles\":[");
    for (size_t i = 0; i < s->n_particles; i++) {
        str(&t, i ? ",{\"id\":" : "{\"id\":");
        integer(&t, s->particles[i].id);
        str(&t, ",\"force\":[");
        for (int q = 0; q < 3; q++) {
            if (q) str(&t, ",");
            num(&t, r->net ? r->net[i][q] : 0.0);
        }
        str(&t, "]}");
    }
    str(&t, "],\"counts\":{\"particles\":");
    integer(&t, (long long)s->n_particles);
    str(&t, ",\"pairs_examined\":");
    integer(&t, (long long)r->pairs_examined);
    str(&t, ",\"bridges\":");
    integer(&t, (long long)r->n_pairs);
    str(&t, ",\"bridges_solved\":");
    integer(&t, (long long)r->bridges_solved);
    str(&t, ",\"cache_hits\":");
    integer(&t, (long long)r->cache_hits);
    str(&t, "},\"effects\":[");
    int first = 1;
    for (size_t i = 0; i < PENDULAR_EFFECT_COUNT; i++)
        if (r->effects & (1u << i)) {
            str(&t, first ? "\"" : ",\"");
            str(&t, pendular_effect_name(i));
            str(&t, "\"");
            first = 0;
        }
    str(&t, "],\"model\":\"");
    str(&t, s->options.model ? s->options.model : pendular_model_name(0));
    str(&t, "\",\"rupture_criterion\":\"");
    str(&t, s->options.rupture ? s->options.rupture : "lian");
    str(&t, "\",\"time_seconds\":");
    num(&t, seconds);
    str(&t, "}");
    return done(&t, len);
}

/* pendular_scene_write_csv: see pendular_scene.h. */
char *pendular_scene_write_csv(const pendular_scene *s, const pendular_scene_result *r,
                               size_t *len)
{
    text t = {NULL, 0, 0, 0, 0};
    int visc = (r->effects & PENDULAR_EFFECT_VISCOUS) != 0, models = per_bridge_model(s);
    str(&t, "a,b,separation,contact,force_x,force_y,force_z");
    str(&t, visc ? ",force_viscous_x,force_viscous_y,force_viscous_z" : "");
    str(&t, models ? ",model,error_bound,ruptured\n" : ",ruptured\n");
    for (size_t k = 0; k < r->n_pairs; k++) {
        const pendular_scene_pair *p = &r->pairs[k];
        integer(&t, s->particles[p->a].id);
        str(&t, ",");
        integer(&t, s->particles[p->b].id);
        str(&t, ",");
        num(&t, p->separation);
        str(&t, p->contact ? ",true" : ",false");
        for (int q = 0; q < 3; q++) {
            str(&t, ",");
            num(&t, p->force * p->normal[q]);
        }
        for (int q = 0; visc && q < 3; q++) {
            str(&t, ",");
            num(&t, p->force_viscous * p->normal[q]);
        }
        if (models) {
            str(&t, ",");
            str(&t, p->model ? p->model : "auto");
            str(&t, ",");
            bound(&t, p, "");
        }
        str(&t, p->ruptured ? ",true\n" : ",false\n");
    }
    return done(&t, len);
}
