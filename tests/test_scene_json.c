/*
 * test_scene_json.c — scenes as JSON (lib/scene_json.c, lib/scene_write.c):
 * a document read into the scene it describes (ids of bridges mapped to
 * particle indices, defaults, velocities, options); every malformed part
 * named (unknown, missing, mistyped fields, the particle limit, both or
 * neither of bridges and volume_per_bridge, a bridge naming no particle);
 * and the written JSON: it parses, holds what was solved, lists the effects,
 * leaves the fields of effects not computed out, and its numbers round-trip.
 */
#include <jansson.h>

#include "testutil.h"

#include "pendular_scene.h"

static const char *const scene3 =
    "{\"surface_tension\":0.072,\"contact_angle\":20,\"contact_angle_receding\":8,"
    " \"viscosity\":0.01,\"model\":\"willett\",\"min_gap\":1e-7,"
    " \"particles\":[{\"id\":10,\"position\":[0,0,0],\"radius\":1e-3},"
    "  {\"id\":20,\"position\":[2.02e-3,0,0],\"radius\":1e-3,\"velocity\":[1e-3,0,0]},"
    "  {\"id\":30,\"position\":[0,2.01e-3,0],\"radius\":1e-3,\"contact_angle\":35}],"
    " \"bridges\":[{\"a\":10,\"b\":20,\"volume\":1e-10},{\"a\":30,\"b\":10,\"volume\":2e-10}]}";

/* read_ok: read text; fails the test unless it succeeds. */
static void read_ok(const char *text, pendular_scene_input *in)
{
    pendular_error e;
    if (pendular_scene_read_json(text, strlen(text), 400, in, &e))
        fail_msg("read failed: %s %s", in->code, e.message);
}

/* A document becomes the scene it describes. */
static void test_read(void **state)
{
    (void)state;
    pendular_scene_input in;
    read_ok(scene3, &in);
    const pendular_scene *s = &in.scene;
    assert_int_equal(s->n_particles, 3);
    assert_int_equal(s->n_bridges, 2);
    assert_int_equal(s->bridges[1].a, 2); /* id 30 */
    assert_int_equal(s->bridges[1].b, 0); /* id 10 */
    assert_true(s->bridges[1].volume == 2e-10);
    assert_true(s->particles[1].position[0] == 2.02e-3);
    assert_true(s->particles[1].velocity[0] == 1e-3);
    assert_true(s->particles[2].has_contact_angle && s->particles[2].contact_angle == 35);
    assert_false(s->particles[0].has_contact_angle);
    assert_true(s->has_velocities && s->has_viscosity && s->viscosity == 0.01);
    assert_true(s->has_contact_angle_receding && s->contact_angle_receding == 8);
    assert_string_equal(s->options.model, "willett");
    assert_true(s->min_gap == 1e-7 && s->contact_angle == 20 && s->surface_tension == 0.072);
    pendular_scene_input_free(&in);
}

/* expect: reading text fails with code and field. */
static void expect(const char *text, size_t limit, const char *code, const char *field)
{
    pendular_scene_input in;
    pendular_error e;
    int rc = pendular_scene_read_json(text, strlen(text), limit, &in, &e);
    if (rc == 0) fail_msg("accepted: %s", text);
    assert_int_equal(e.status, PENDULAR_EINVAL);
    if (strcmp(in.code, code) != 0) fail_msg("code %s, want %s (%s)", in.code, code, e.message);
    if (field == NULL) {
        if (e.field) fail_msg("field %s, want none (%s)", e.field, e.message);
    } else if (!e.field || strcmp(e.field, field) != 0) {
        fail_msg("field %s, want %s (%s)", e.field ? e.field : "(none)", field, e.message);
    }
    pendular_scene_input_free(&in);
}

#define P2 "\"particles\":[{\"id\":1,\"position\":[0,0,0],\"radius\":1e-3}," \
           "{\"id\":2,\"position\":[2.1e-3,0,0],\"radius\":1e-3}]"

/* Malformed documents: each names its fault. */
static void test_bad_documents(void **state)
{
    (void)state;
    expect("{", 400, "invalid_json", NULL);
    expect("[1]", 400, "invalid_json", NULL);
    expect("{\"surface_tension\":1,\"volume_per_bridge\":1}", 400, "missing_field", "particles");
    expect("{" P2 ",\"volume_per_bridge\":1e-12}", 400, "missing_field", "surface_tension");
    expect("{" P2 ",\"surface_tension\":0.07}", 400, "missing_field", "volume_per_bridge");
    expect("{" P2 ",\"surface_tension\":0.07,\"volume_per_bridge\":1e-12,\"bridges\":[]}", 400,
           "invalid_input", "volume_per_bridge");
    expect("{" P2 ",\"surface_tension\":0.07,\"volume_per_bridge\":1e-12,\"colour\":1}", 400,
           "unknown_field", "colour");
    expect("{" P2 ",\"surface_tension\":\"x\",\"volume_per_bridge\":1e-12}", 400, "wrong_type",
           "surface_tension");
    expect("{" P2 ",\"surface_tension\":0.07,\"volume_per_bridge\":1e-12,\"motion\":\"up\"}", 400,
           "invalid_input", "motion");
    expect("{" P2 ",\"surface_tension\":0.07,\"volume_per_bridge\":1e-12}", 1, "invalid_input",
           "particles");
    expect("{\"particles\":{},\"surface_tension\":0.07,\"volume_per_bridge\":1e-12}", 400,
           "wrong_type", "particles");
    const char *bad_particles[][3] = {
        {"{\"id\":1,\"position\":[0,0],\"radius\":1}", "wrong_type", "particles[1].position"},
        {"{\"id\":1,\"position\":[0,0,\"0\"],\"radius\":1}", "wrong_type", "particles[1].position"},
        {"{\"id\":1.5,\"position\":[0,0,0],\"radius\":1}", "wrong_type", "particles[1].id"},
        {"{\"id\":1,\"position\":[0,0,0]}", "missing_field", "particles[1].radius"},
        {"{\"position\":[0,0,0],\"radius\":1}", "missing_field", "particles[1].id"},
        {"{\"id\":1,\"position\":[0,0,0],\"radius\":1,\"mass\":2}", "unknown_field",
         "particles[1].mass"},
        {"{\"id\":1,\"position\":[0,0,0],\"radius\":1,\"velocity\":3}", "wrong_type",
         "particles[1].velocity"},
        {"7", "wrong_type", "particles[1]"},
    };
    for (size_t i = 0; i < sizeof bad_particles / sizeof bad_particles[0]; i++) {
        char doc[512];
        snprintf(doc, sizeof doc,
                 "{\"particles\":[{\"id\":0,\"position\":[0,0,0],\"radius\":1},%s],"
                 "\"surface_tension\":0.07,\"volume_per_bridge\":1e-12}",
                 bad_particles[i][0]);
        expect(doc, 400, bad_particles[i][1], bad_particles[i][2]);
    }
    expect("{" P2 ",\"surface_tension\":0.07,\"bridges\":[{\"a\":1,\"b\":3,\"volume\":1e-12}]}",
           400, "invalid_input", "bridges[0].b");
    expect("{" P2 ",\"surface_tension\":0.07,\"bridges\":[{\"a\":1,\"volume\":1e-12}]}", 400,
           "missing_field", "bridges[0].b");
    expect("{" P2 ",\"surface_tension\":0.07,\"bridges\":[{\"a\":\"1\",\"b\":2,\"volume\":1}]}",
           400, "wrong_type", "bridges[0].a");
    /* a number beyond the double range is jansson's parse error */
    expect("{\"particles\":[{\"id\":1,\"position\":[1e999,0,0],\"radius\":1}],"
           "\"surface_tension\":0.07,\"volume_per_bridge\":1e-12}",
           400, "invalid_json", NULL);
}

/* number_at: obj[key] as a number (fails the test unless it is one). */
static double number_at(json_t *obj, const char *key)
{
    json_t *v = json_object_get(obj, key);
    if (!json_is_number(v)) fail_msg("%s is not a number", key);
    return json_number_value(v);
}

/* The written JSON: parses, holds the solved numbers exactly, lists the
 * effects, and has force_viscous only with the viscous effect. */
static void test_write(void **state)
{
    (void)state;
    pendular_scene_input in;
    read_ok(scene3, &in);
    pendular_scene_result r;
    assert_int_equal(pendular_scene_run(&in.scene, NULL, NULL, &r), PENDULAR_OK);
    size_t len;
    char *body = pendular_scene_write_json(&in.scene, &r, 0.25, &len);
    assert_non_null(body);
    assert_int_equal(strlen(body), len);
    json_error_t je;
    json_t *doc = json_loads(body, 0, &je);
    if (!doc) fail_msg("written JSON does not parse: %s", je.text);
    json_t *br = json_object_get(doc, "bridges"), *pa = json_object_get(doc, "particles");
    assert_int_equal(json_array_size(br), 2);
    assert_int_equal(json_array_size(pa), 3);
    json_t *b0 = json_array_get(br, 0);
    assert_int_equal(json_integer_value(json_object_get(b0, "a")), 10);
    assert_int_equal(json_integer_value(json_object_get(b0, "b")), 20);
    assert_true(number_at(b0, "separation") == r.pairs[0].separation);
    assert_true(json_real_value(json_array_get(json_object_get(b0, "force"), 0)) ==
                r.pairs[0].force * r.pairs[0].normal[0]);
    assert_non_null(json_object_get(b0, "force_viscous"));
    assert_non_null(json_object_get(b0, "force_total"));
    json_t *p1 = json_array_get(pa, 1);
    assert_int_equal(json_integer_value(json_object_get(p1, "id")), 20);
    assert_true(json_real_value(json_array_get(json_object_get(p1, "force"), 0)) == r.net[1][0]);
    json_t *fx = json_object_get(doc, "effects");
    const char *want[] = {"capillary", "wetting", "hysteresis", "viscous", "rupture"};
    assert_int_equal(json_array_size(fx), 5);
    for (size_t i = 0; i < 5; i++)
        assert_string_equal(json_string_value(json_array_get(fx, i)), want[i]);
    json_t *counts = json_object_get(doc, "counts");
    assert_int_equal(json_integer_value(json_object_get(counts, "particles")), 3);
    assert_int_equal(json_integer_value(json_object_get(counts, "bridges_solved")), 2);
    assert_true(number_at(doc, "time_seconds") == 0.25);
    assert_string_equal(json_string_value(json_object_get(doc, "model")), "willett");
    json_decref(doc);
    free(body);
    char *csv = pendular_scene_write_csv(&in.scene, &r, &len);
    assert_non_null(csv);
    const char *h1 = "a,b,separation,contact,force_x,force_y,force_z,force_viscous_x,";
    assert_true(strncmp(csv, h1, strlen(h1)) == 0);
    assert_non_null(strstr(csv, "\n10,20,"));
    assert_non_null(strstr(csv, "\n30,10,"));
    free(csv);
    pendular_scene_free(&r);
    /* without velocities: no viscous fields, no hysteresis */
    for (size_t i = 0; i < 3; i++) memset(in.particles[i].velocity, 0, sizeof in.particles[i].velocity);
    in.scene.has_velocities = 0;
    assert_int_equal(pendular_scene_run(&in.scene, NULL, NULL, &r), PENDULAR_OK);
    body = pendular_scene_write_json(&in.scene, &r, 0, &len);
    assert_null(strstr(body, "force_viscous"));
    assert_null(strstr(body, "force_total"));
    assert_non_null(strstr(body, "\"effects\":[\"capillary\",\"wetting\",\"rupture\"]"));
    free(body);
    csv = pendular_scene_write_csv(&in.scene, &r, &len);
    const char *h2 = "a,b,separation,contact,force_x,force_y,force_z,ruptured\n";
    assert_true(strncmp(csv, h2, strlen(h2)) == 0);
    free(csv);
    pendular_scene_free(&r);
    pendular_scene_input_free(&in);
}

/* Under model auto each bridge names its model and error_bound, in the
 * JSON and in two more CSV columns; by name, neither. */
static void test_write_auto(void **state)
{
    (void)state;
    pendular_scene_input in;
    read_ok(scene3, &in);
    in.scene.options.model = "auto";
    /* max_error is read (a top-level field) */
    char text[1024];
    snprintf(text, sizeof text, "{\"max_error\":0.05,%s", scene3 + 1);
    pendular_scene_input in2;
    read_ok(text, &in2);
    assert_true(in2.scene.options.max_error == 0.05);
    pendular_scene_input_free(&in2);
    pendular_scene_result r;
    assert_int_equal(pendular_scene_run(&in.scene, NULL, NULL, &r), PENDULAR_OK);
    size_t len;
    char *body = pendular_scene_write_json(&in.scene, &r, 0, &len);
    json_t *doc = json_loads(body, 0, NULL);
    assert_non_null(doc);
    json_t *br = json_object_get(doc, "bridges");
    assert_int_equal(json_array_size(br), 2);
    for (size_t k = 0; k < 2; k++) {
        json_t *b = json_array_get(br, k);
        assert_string_equal(json_string_value(json_object_get(b, "model")), r.pairs[k].model);
        assert_true(r.pairs[k].error_bound > 0);
        assert_true(number_at(b, "error_bound") == r.pairs[k].error_bound);
    }
    assert_string_equal(json_string_value(json_object_get(doc, "model")), "auto");
    json_decref(doc);
    free(body);
    char *csv = pendular_scene_write_csv(&in.scene, &r, &len);
    const char *h = "a,b,separation,contact,force_x,force_y,force_z,force_viscous_x,"
                    "force_viscous_y,force_viscous_z,model,error_bound,ruptured\n";
    assert_true(strncmp(csv, h, strlen(h)) == 0);
    char want[128];
    snprintf(want, sizeof want, ",%s,%.17g,false\n", r.pairs[0].model, r.pairs[0].error_bound);
    assert_non_null(strstr(csv, want));
    free(csv);
    pendular_scene_free(&r);
    in.scene.options.model = "toroidal";
    assert_int_equal(pendular_scene_run(&in.scene, NULL, NULL, &r), PENDULAR_OK);
    body = pendular_scene_write_json(&in.scene, &r, 0, &len);
    assert_null(strstr(body, "error_bound"));
    free(body);
    pendular_scene_free(&r);
    pendular_scene_input_free(&in);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_read),
        cmocka_unit_test(test_bad_documents),
        cmocka_unit_test(test_write),
        cmocka_unit_test(test_write_auto),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
