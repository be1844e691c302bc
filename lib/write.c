/*
 * write.c — the result writers of text.h: JSON and CSV of a force result, of
 * a curve, and the error object, written directly into a pendular_sbuf (a
 * jansson tree and its serialiser cost several times the solve, and a
 * 10001-point curve would be 50 000 small allocations).
 */
#include <math.h>
#include <string.h>

#include "text.h"

/* pendular_write_error_json: see text.h. */
void pendular_write_error_json(pendular_sbuf *b, const char *code, const char *field,
                               const char *message)
{
    pendular_sb_str(b, "{\"error\":{\"code\":");
    pendular_sb_json(b, code);
    pendular_sb_str(b, ",\"message\":");
    pendular_sb_json(b, message);
    if (field) {
        pendular_sb_str(b, ",\"field\":");
        pendular_sb_json(b, field);
    }
    pendular_sb_str(b, "}}");
}

/* NAME_VALUE: the literal `"name":` text and the number x. */
#define NAME_VALUE(b, name, x) (PENDULAR_SB_LIT(b, name), pendular_sb_g17(b, x))

/* write_effects: `,"effects":[...]`, the names of the set bits in order. */
static void write_effects(pendular_sbuf *b, unsigned effects)
{
    PENDULAR_SB_LIT(b, ",\"effects\":[");
    for (size_t i = 0, n = 0; i < PENDULAR_EFFECT_COUNT; i++)
        if (effects & (1u << i)) {
            pendular_sb_str(b, n++ ? ",\"" : "\"");
            pendular_sb_str(b, pendular_effect_name(i));
            pendular_sb_str(b, "\"");
        }
    PENDULAR_SB_LIT(b, "]");
}

/* pendular_write_result_json: see text.h. */
int pendular_write_result_json(pendular_sbuf *b, const pendular_result *r, int cached)
{
    if (r->status != PENDULAR_OK) {
        pendular_write_error_json(b, pendular_error_code(&r->error), r->error.field,
                                  r->error.message[0] ? r->error.message
                                                      : pendular_strerror(r->status));
        return 0;
    }
    const pendular_ncase *nc = &r->normalised;
    const double all[] = {r->force, r->force_normalised, r->force_tension, r->force_pressure,
                          r->pressure_difference, r->rupture_distance, r->filling_angle_a,
                          r->filling_angle_b, r->neck_radius, r->meridian_radius, r->centre_x,
                          r->centre_y, nc->radius_ratio, nc->separation, nc->volume,
                          nc->contact_angle_a, nc->contact_angle_b, r->residual,
                          r->force_viscous, r->force_total};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if (!isfinite(all[i])) {
            b->failed = 1;
            return -1;
        }
    NAME_VALUE(b, "{\"force\":", r->force);
    NAME_VALUE(b, ",\"force_normalised\":", r->force_normalised);
    NAME_VALUE(b, ",\"force_tension\":", r->force_tension);
    NAME_VALUE(b, ",\"force_pressure\":", r->force_pressure);
    NAME_VALUE(b, ",\"pressure_difference\":", r->pressure_difference);
    if (r->effects & PENDULAR_EFFECT_VISCOUS) { /* absent without the effect */
        NAME_VALUE(b, ",\"force_viscous\":", r->force_viscous);
        NAME_VALUE(b, ",\"force_total\":", r->force_total);
    }
    write_effects(b, r->effects);
    if (r->ruptured) PENDULAR_SB_LIT(b, ",\"ruptured\":true,\"status\":\"ruptured\"");
    else PENDULAR_SB_LIT(b, ",\"ruptured\":false,\"status\":\"ok\"");
    NAME_VALUE(b, ",\"rupture_distance\":", r->rupture_distance);
    /* model and criterion are the library's static identifiers: plain text */
    PENDULAR_SB_LIT(b, ",\"rupture_criterion\":\"");
    pendular_sb_str(b, r->rupture_criterion ? r->rupture_criterion : "");
    NAME_VALUE(b, "\",\"filling_angle_a\":", r->filling_angle_a);
    NAME_VALUE(b, ",\"filling_angle_b\":", r->filling_angle_b);
    NAME_VALUE(b, ",\"neck_radius\":", r->neck_radius);
    NAME_VALUE(b, ",\"meridian_radius\":", r->meridian_radius);
    NAME_VALUE(b, ",\"centre_x\":", r->centre_x);
    NAME_VALUE(b, ",\"centre_y\":", r->centre_y);
    PENDULAR_SB_LIT(b, ",\"model\":\"");
    pendular_sb_str(b, r->model ? r->model : "");
    if (r->error_bound >= 0.0 && isfinite(r->error_bound))
        NAME_VALUE(b, "\",\"error_bound\":", r->error_bound);
    else
        PENDULAR_SB_LIT(b, "\",\"error_bound\":null");
    NAME_VALUE(b, ",\"normalised\":{\"radius_ratio\":", nc->radius_ratio);
    NAME_VALUE(b, ",\"separation\":", nc->separation);
    NAME_VALUE(b, ",\"volume\":", nc->volume);
    NAME_VALUE(b, ",\"contact_angle_a\":", nc->contact_angle_a);
    NAME_VALUE(b, ",\"contact_angle_b\":", nc->contact_angle_b);
    if (r->swapped) PENDULAR_SB_LIT(b, ",\"swapped\":true},\"solver\":{\"iterations\":");
    else PENDULAR_SB_LIT(b, ",\"swapped\":false},\"solver\":{\"iterations\":");
    pendular_sb_int(b, r->iterations);
    NAME_VALUE(b, ",\"residual\":", r->residual);
    if (cached < 0) PENDULAR_SB_LIT(b, "}}");
    else if (cached) PENDULAR_SB_LIT(b, "},\"cached\":true}");
    else PENDULAR_SB_LIT(b, "},\"cached\":false}");
    return b->failed ? -1 : 0;
}

/* pendular_write_result_csv_header: see text.h. */
void pendular_write_result_csv_header(pendular_sbuf *b)
{
    pendular_sb_str(b, "force,force_normalised,ruptured,rupture_distance,filling_angle_a,"
                       "filling_angle_b,neck_radius,status,error_code,error_field,"
                       "error_message\n");
}

/* pendular_write_result_csv: see text.h. */
void pendular_write_result_csv(pendular_sbuf *b, const pendular_result *r)
{
    const double v[] = {r->force, r->force_normalised, r->rupture_distance, r->filling_angle_a,
                        r->filling_angle_b, r->neck_radius};
    int finite = 1;
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) finite &= isfinite(v[i]);
    if (r->status != PENDULAR_OK || !finite) {
        pendular_sb_str(b, ",,,,,,,error,");
        pendular_sb_str(b, r->status != PENDULAR_OK ? pendular_error_code(&r->error)
                                                    : pendular_status_code(PENDULAR_EBADFUNC));
        pendular_sb_str(b, ",");
        pendular_sb_csv(b, r->error.field ? r->error.field : "");
        pendular_sb_str(b, ",");
        pendular_sb_csv(b, r->status != PENDULAR_OK ? r->error.message : "a non-finite result");
        pendular_sb_str(b, "\n");
        return;
    }
    pendular_sb_g17(b, v[0]);
    pendular_sb_str(b, ",");
    pendular_sb_g17(b, v[1]);
    pendular_sb_str(b, r->ruptured ? ",true," : ",false,");
    for (size_t i = 2; i < 6; i++) {
        pendular_sb_g17(b, v[i]);
        pendular_sb_str(b, ",");
    }
    pendular_sb_str(b, r->ruptured ? "ruptured,,,\n" : "ok,,,\n");
}

/* point_ok: 1 if point p solved and is finite. */
static int point_ok(const pendular_point *p)
{
    return p->status == PENDULAR_OK && isfinite(p->separation) && isfinite(p->force) &&
           isfinite(p->force_normalised);
}

/* point_status: the status word of a point. */
static const char *point_status(const pendular_point *p)
{
    if (p->status != PENDULAR_OK) return pendular_status_code(p->status);
    if (!point_ok(p)) return pendular_status_code(PENDULAR_EBADFUNC);
    if (p->not_formed) return "not_formed";
    return p->ruptured ? "ruptured" : "ok";
}

/* finite_or_0: x, or 0 if it is not finite. */
static double finite_or_0(double x)
{
    return isfinite(x) ? x : 0.0;
}

/* per_point_model: 1 if the points of a curve of info name their model
 * (model "auto" chooses per point). */
static int per_point_model(const pendular_curve_info *info)
{
    return info && info->model && strcmp(info->model, "auto") == 0;
}

/* has_bound: 1 if p names a model with an established error bound. */
static int has_bound(const pendular_point *p)
{
    return p->model && p->error_bound >= 0.0 && isfinite(p->error_bound);
}

/* write_points_json: `"points":[...]` of n points; with models, each
 * point's model and error_bound (null where there is none). */
static void write_points_json(pendular_sbuf *b, const pendular_point *pts, size_t n, int models)
{
    pendular_sb_str(b, "\"points\":[");
    for (size_t i = 0; i < n; i++) {
        const pendular_point *p = &pts[i];
        pendular_sb_str(b, i ? ",{\"separation\":" : "{\"separation\":");
        pendular_sb_g17(b, finite_or_0(p->separation));
        if (point_ok(p)) {
            NAME_VALUE(b, ",\"force\":", p->force);
            NAME_VALUE(b, ",\"force_normalised\":", p->force_normalised);
            pendular_sb_str(b, p->ruptured ? ",\"ruptured\":true" : ",\"ruptured\":false");
        } else {
            pendular_sb_str(b, ",\"force\":null,\"force_normalised\":null,\"ruptured\":false");
        }
        pendular_sb_str(b, ",\"status\":\"");
        pendular_sb_str(b, point_status(p));
        pendular_sb_str(b, "\"");
        if (models) {
            pendular_sb_str(b, ",\"model\":");
            if (p->model) pendular_sb_json(b, p->model);
            else pendular_sb_str(b, "null");
            if (has_bound(p)) NAME_VALUE(b, ",\"error_bound\":", p->error_bound);
            else pendular_sb_str(b, ",\"error_bound\":null");
        }
        pendular_sb_str(b, "}");
    }
    pendular_sb_str(b, "]");
}

/* write_curve_body: the curve object of info and its points, without its
 * closing brace. */
static void write_curve_body(pendular_sbuf *b, const pendular_curve_info *info,
                             const pendular_point *pts, size_t n)
{
    pendular_sb_str(b, "{");
    write_points_json(b, pts, n, per_point_model(info));
    const pendular_ncase *nc = &info->normalised;
    NAME_VALUE(b, ",\"rupture_distance\":", finite_or_0(info->rupture_distance));
    pendular_sb_str(b, ",\"rupture_criterion\":");
    pendular_sb_json(b, info->rupture_criterion ? info->rupture_criterion : "");
    pendular_sb_str(b, ",\"model\":");
    pendular_sb_json(b, info->model ? info->model : "");
    NAME_VALUE(b, ",\"normalised\":{\"radius_ratio\":", nc->radius_ratio);
    NAME_VALUE(b, ",\"volume\":", nc->volume);
    NAME_VALUE(b, ",\"contact_angle_a\":", nc->contact_angle_a);
    NAME_VALUE(b, ",\"contact_angle_b\":", nc->contact_angle_b);
    pendular_sb_str(b, info->swapped ? ",\"swapped\":true" : ",\"swapped\":false");
    NAME_VALUE(b, ",\"rupture_distance\":", finite_or_0(info->rupture_distance_normalised));
    pendular_sb_str(b, "}");
}

/* write_cached: the closing of a reply: `}`, or `,"cached":..}` (cached >= 0). */
static void write_cached(pendular_sbuf *b, int cached)
{
    pendular_sb_str(b, cached < 0 ? "}" : cached ? ",\"cached\":true}" : ",\"cached\":false}");
}

/* pendular_write_curve_json: see text.h. */
void pendular_write_curve_json(pendular_sbuf *b, const pendular_curve_info *info,
                               const pendular_point *pts, size_t n, int cached)
{
    write_curve_body(b, info, pts, n);
    write_cached(b, cached);
}

/* write_points_csv: a CSV row per point, each after the cell prefix (with
 * its comma; "" for none); with models, the model and error_bound cells. */
static void write_points_csv(pendular_sbuf *b, const char *prefix, const pendular_point *pts,
                             size_t n, int models)
{
    for (size_t i = 0; i < n; i++) {
        const pendular_point *p = &pts[i];
        pendular_sb_str(b, prefix);
        pendular_sb_g17(b, finite_or_0(p->separation));
        if (point_ok(p)) {
            NAME_VALUE(b, ",", p->force);
            NAME_VALUE(b, ",", p->force_normalised);
            pendular_sb_str(b, p->ruptured ? ",true," : ",false,");
        } else {
            pendular_sb_str(b, ",,,false,");
        }
        pendular_sb_str(b, point_status(p));
        if (models) {
            pendular_sb_str(b, ",");
            pendular_sb_str(b, p->model ? p->model : "");
            pendular_sb_str(b, ",");
            if (has_bound(p)) pendular_sb_g17(b, p->error_bound);
        }
        pendular_sb_str(b, "\n");
    }
}

#define CURVE_CSV_HEADER "separation,force,force_normalised,ruptured,status"
#define MODEL_CSV_COLUMNS ",model,error_bound"

/* pendular_write_curve_csv: see text.h. */
void pendular_write_curve_csv(pendular_sbuf *b, const pendular_curve_info *info,
                              const pendular_point *pts, size_t n)
{
    int models = per_point_model(info);
    pendular_sb_str(b, models ? CURVE_CSV_HEADER MODEL_CSV_COLUMNS "\n" : CURVE_CSV_HEADER "\n");
    write_points_csv(b, "", pts, n, models);
}

/* pendular_write_cycle_json: see text.h. */
void pendular_write_cycle_json(pendular_sbuf *b, const pendular_cycle_info *info,
                               const pendular_point *approach, const pendular_point *retract,
                               size_t n, int cached)
{
    pendular_sb_str(b, info->bridge == PENDULAR_BRIDGE_EXISTS
                           ? "{\"motion\":\"cycle\",\"bridge\":\"exists\",\"approach\":"
                           : "{\"motion\":\"cycle\",\"bridge\":\"at_contact\",\"approach\":");
    write_curve_body(b, &info->approach, approach, n);
    pendular_sb_str(b, "},\"retract\":");
    write_curve_body(b, &info->retract, retract, n);
    if (info->work_status == PENDULAR_OK) { /* absent when it was not computed */
        NAME_VALUE(b, "},\"work_of_rupture\":", finite_or_0(info->work_of_rupture));
    } else {
        const pendular_error *e = &info->work_error;
        pendular_sb_str(b, "},\"work_error\":{\"code\":");
        pendular_sb_json(b, pendular_error_code(e));
        pendular_sb_str(b, ",\"message\":");
        pendular_sb_json(b, e->message);
        pendular_sb_str(b, ",\"field\":\"work_of_rupture\"}");
    }
    write_effects(b, info->effects);
    write_cached(b, cached);
}

/* pendular_write_cycle_csv: see text.h. */
void pendular_write_cycle_csv(pendular_sbuf *b, const pendular_cycle_info *info,
                              const pendular_point *approach, const pendular_point *retract,
                              size_t n)
{
    int models = per_point_model(&info->approach);
    pendular_sb_str(b, models ? "branch," CURVE_CSV_HEADER MODEL_CSV_COLUMNS "\n"
                              : "branch," CURVE_CSV_HEADER "\n");
    write_points_csv(b, "approach,", approach, n, models);
    write_points_csv(b, "retract,", retract, n, models);
}
