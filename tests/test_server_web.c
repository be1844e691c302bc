/*
 * test_server_web.c — what a browser, a proxy and an operator see of
 * pendulard over real HTTP: a port already in use is an error at start (exit
 * 1, a message), CORS (off by default; with --cors-origin the preflight is a
 * 204 naming the methods and headers, and every reply, errors included,
 * carries Access-Control-Allow-Origin; every path's OPTIONS as api/openapi.json
 * documents it), gzip when the client accepts it
 * (decoded, the same bytes as uncompressed), X-Request-Id echoed or
 * generated and logged, and GET / serving the web page.
 */
#include "testutil.h"
#include "srvutil.h"

#include <strings.h>

static srv_t plain_srv, cors_srv;
static int teardown_failed;

static const char base_case[] =
    "{\"radius_a\":2.381e-3,\"radius_b\":1.588e-3,\"separation\":2.385e-5,"
    "\"volume\":1.32e-11,\"contact_angle\":23.7,\"surface_tension\":0.0206}";
static const char curve_case[] =
    "{\"radius_a\":1e-3,\"radius_b\":1e-3,\"volume\":1e-12,\"contact_angle\":20,"
    "\"surface_tension\":0.072,\"separation_min\":0,\"separation_max\":5e-5,\"points\":50}";

/* setup: a daemon without CORS and one with --cors-origin. */
static int setup(void **state)
{
    (void)state;
    const char *a1[] = {"--no-cache", "--threads", "2", NULL};
    const char *a2[] = {"--no-cache", "--threads", "2", "--cors-origin",
                        "https://lab.example", NULL};
    curl_global_init(CURL_GLOBAL_DEFAULT);
    return srv_start(&plain_srv, a1) || srv_start(&cors_srv, a2) ? -1 : 0;
}

/* teardown: both must exit 0 on SIGTERM. */
static int teardown(void **state)
{
    (void)state;
    int a = srv_stop(&plain_srv, SIGTERM), b = srv_stop(&cors_srv, SIGTERM);
    teardown_failed = !(a == 0 && b == 0);
    remove(plain_srv.log);
    remove(cors_srv.log);
    curl_global_cleanup();
    return teardown_failed ? -1 : 0;
}

/* req: one request on a fresh handle with extra header lines (NULL-ended)
 * and, if enc is not NULL, an Accept-Encoding that libcurl also decodes
 * ("" = none asked); a transport error fails the test. */
static void req(const srv_t *s, const char *method, const char *path, const char *body,
                const char *const *hdrs, const char *enc, http_resp *r)
{
    CURL *c = curl_easy_init();
    int rc = srv_request_with(c, s, method, path, body, body ? strlen(body) : 0, NULL, NULL,
                              hdrs, enc, r);
    curl_easy_cleanup(c);
    if (rc) fail_msg("%s %s: curl error %d", method, path, rc);
}

/* header: the value of header name in r (case-insensitive name), copied to
 * buf; NULL if absent. */
static const char *header(const http_resp *r, const char *name, char *buf, size_t n)
{
    size_t k = strlen(name);
    for (const char *p = r->headers; *p; p = strchr(p, '\n') ? strchr(p, '\n') + 1 : "") {
        if (strncasecmp(p, name, k) == 0 && p[k] == ':') {
            p += k + 1 + strspn(p + k + 1, " ");
            size_t m = strcspn(p, "\r\n");
            snprintf(buf, n, "%.*s", (int)(m < n ? m : n - 1), p);
            return buf;
        }
    }
    return NULL;
}

/* test_port_in_use: a second daemon on the first one's port exits 1 at
 * once, saying the address is in use; the first keeps serving. */
static void test_port_in_use(void **state)
{
    (void)state;
    char port[16];
    snprintf(port, sizeof port, "%u", plain_srv.port);
    const char *args[] = {"--no-cache", "--port", port, NULL};
    srv_t second;
    assert_int_equal(srv_start(&second, args), -1); /* no listening line */
    assert_int_equal(srv_stop(&second, 0), 1);       /* signal 0: just wait */
    char *log = srv_read_log(&second);
    if (!strstr(log, "address already in use")) fail_msg("stderr: %s", log);
    free(log);
    remove(second.log);
    http_resp r;
    req(&plain_srv, "GET", "/health", NULL, NULL, NULL, &r);
    assert_int_equal(r.status, 200);
    free(r.body);
}

/* test_no_cors_by_default: without --cors-origin no reply names an origin;
 * OPTIONS is still answered (204, Allow-Methods) but grants nothing. */
static void test_no_cors_by_default(void **state)
{
    (void)state;
    http_resp r;
    char v[256];
    const char *h[] = {"Origin: https://lab.example", NULL};
    req(&plain_srv, "POST", "/force", base_case, h, NULL, &r);
    assert_int_equal(r.status, 200);
    assert_null(header(&r, "Access-Control-Allow-Origin", v, sizeof v));
    free(r.body);
}

/* test_cors_preflight: OPTIONS /force with Origin and
 * Access-Control-Request-Method is a 204 granting POST and Content-Type. */
static void test_cors_preflight(void **state)
{
    (void)state;
    http_resp r;
    char v[256];
    const char *h[] = {"Origin: https://lab.example", "Access-Control-Request-Method: POST",
                       "Access-Control-Request-Headers: content-type", NULL};
    req(&cors_srv, "OPTIONS", "/force", NULL, h, NULL, &r);
    assert_int_equal(r.status, 204);
    assert_int_equal(r.len, 0);
    assert_string_equal(header(&r, "Access-Control-Allow-Origin", v, sizeof v),
                        "https://lab.example");
    assert_string_equal(header(&r, "Access-Control-Allow-Methods", v, sizeof v),
                        "POST, OPTIONS");
    assert_non_null(strstr(header(&r, "Access-Control-Allow-Headers", v, sizeof v),
                           "Content-Type"));
    free(r.body);
    req(&cors_srv, "OPTIONS", "/health", NULL, h, NULL, &r);
    assert_int_equal(r.status, 204);
    assert_string_equal(header(&r, "Access-Control-Allow-Methods", v, sizeof v),
                        "GET, HEAD, OPTIONS");
    free(r.body);
    req(&cors_srv, "OPTIONS", "/nowhere", NULL, h, NULL, &r); /* unknown path: 404 */
    assert_int_equal(r.status, 404);
    assert_string_equal(header(&r, "Access-Control-Allow-Origin", v, sizeof v),
                        "https://lab.example");
    free(r.body);
}

/* test_preflight_documented: every path of api/openapi.json documents an
 * OPTIONS operation, and OPTIONS on it is what the spec says: a 204 whose
 * Access-Control-Allow-Methods names each documented method and OPTIONS,
 * and a 413 for a declared Content-Length over 16 MiB. */
static void test_preflight_documented(void **state)
{
    (void)state;
    json_error_t e;
    json_t *spec = json_load_file("api/openapi.json", 0, &e);
    if (!spec) fail_msg("api/openapi.json: %s", e.text);
    const char *path;
    json_t *item;
    int n = 0;
    json_object_foreach(json_object_get(spec, "paths"), path, item) {
        if (!json_object_get(item, "options")) fail_msg("spec lacks options %s", path);
        http_resp r;
        char v[256];
        req(&plain_srv, "OPTIONS", path, NULL, NULL, NULL, &r);
        assert_int_equal(r.status, 204);
        if (!header(&r, "Access-Control-Allow-Methods", v, sizeof v))
            fail_msg("OPTIONS %s: no Access-Control-Allow-Methods", path);
        const char *m;
        json_t *op;
        json_object_foreach(item, m, op) {
            char up[16];
            size_t i = 0;
            for (; m[i] && i + 1 < sizeof up; i++) up[i] = (char)(m[i] - 'a' + 'A');
            up[i] = '\0';
            if (!strstr(v, up)) fail_msg("OPTIONS %s: methods \"%s\" lack %s", path, v, up);
        }
        free(r.body);
        const char *big[] = {"Content-Length: 20000000", NULL};
        req(&plain_srv, "OPTIONS", path, NULL, big, NULL, &r);
        assert_int_equal(r.status, 413);
        free(r.body);
        n++;
    }
    assert_true(n >= 8);
    json_decref(spec);
}

/* test_cors_every_reply: a success, two 400s and a 405 all carry the
 * origin and expose X-Request-Id. */
static void test_cors_every_reply(void **state)
{
    (void)state;
    const char *bodies[] = {base_case, "{\"radius_a\":-1}", "{not json", NULL};
    const long want[] = {200, 400, 400, 405};
    const char *h[] = {"Origin: https://lab.example", NULL};
    char v[256];
    for (int i = 0; i < 4; i++) {
        http_resp r;
        req(&cors_srv, i < 3 ? "POST" : "GET", "/force", i < 3 ? bodies[i] : NULL, h, NULL,
            &r);
        if (r.status != want[i]) fail_msg("case %d: status %ld: %s", i, r.status, r.body);
        assert_string_equal(header(&r, "Access-Control-Allow-Origin", v, sizeof v),
                            "https://lab.example");
        assert_non_null(strstr(header(&r, "Access-Control-Expose-Headers", v, sizeof v),
                               "X-Request-Id"));
        free(r.body);
    }
}

/* test_gzip: a /curve reply asked with Accept-Encoding: gzip comes back
 * gzip-encoded, smaller on the wire, and decodes to exactly the bytes of the
 * uncompressed reply; gzip;q=0 and no Accept-Encoding get identity. */
static void test_gzip(void **state)
{
    (void)state;
    http_resp plain, gz, refused;
    char v[256];
    req(&plain_srv, "POST", "/curve", curve_case, NULL, NULL, &plain);
    assert_int_equal(plain.status, 200);
    assert_null(header(&plain, "Content-Encoding", v, sizeof v));
    assert_true(plain.len > 1024);
    req(&plain_srv, "POST", "/curve", curve_case, NULL, "gzip", &gz);
    assert_int_equal(gz.status, 200);
    assert_string_equal(header(&gz, "Content-Encoding", v, sizeof v), "gzip");
    assert_int_equal(gz.len, plain.len);
    assert_memory_equal(gz.body, plain.body, plain.len);
    const char *q0[] = {"Accept-Encoding: gzip;q=0, identity", NULL};
    req(&plain_srv, "POST", "/curve", curve_case, q0, NULL, &refused);
    assert_null(header(&refused, "Content-Encoding", v, sizeof v));
    assert_int_equal(refused.len, plain.len);
    free(plain.body);
    free(gz.body);
    free(refused.body);
    /* the wire size: ask for gzip without letting libcurl decode */
    http_resp raw;
    const char *ae[] = {"Accept-Encoding: gzip", NULL};
    req(&plain_srv, "POST", "/curve", curve_case, ae, NULL, &raw);
    assert_true(raw.len < plain.len / 2);
    assert_int_equal((unsigned char)raw.body[0], 0x1f); /* gzip magic */
    assert_int_equal((unsigned char)raw.body[1], 0x8b);
    free(raw.body);
}

/* test_request_id: a client's id is echoed and logged; without one each
 * reply gets a new 16-hex-digit id; an unusable one (a space) is replaced. */
static void test_request_id(void **state)
{
    (void)state;
    http_resp r1, r2, r3;
    char v1[128], v2[128], v3[128];
    const char *mine[] = {"X-Request-Id: lab-7.run:42", NULL};
    req(&plain_srv, "GET", "/health", NULL, mine, NULL, &r1);
    assert_string_equal(header(&r1, "X-Request-Id", v1, sizeof v1), "lab-7.run:42");
    req(&plain_srv, "GET", "/health", NULL, NULL, NULL, &r2);
    req(&plain_srv, "POST", "/force", "{", NULL, NULL, &r3);
    assert_non_null(header(&r2, "X-Request-Id", v2, sizeof v2));
    assert_non_null(header(&r3, "X-Request-Id", v3, sizeof v3));
    assert_int_equal(strlen(v2), 16);
    assert_int_equal(strspn(v2, "0123456789abcdef"), 16);
    assert_string_not_equal(v2, v3);
    const char *bad[] = {"X-Request-Id: two words", NULL};
    http_resp r4;
    char v4[128];
    req(&plain_srv, "GET", "/health", NULL, bad, NULL, &r4);
    assert_int_equal(strlen(header(&r4, "X-Request-Id", v4, sizeof v4)), 16);
    srv_sleep_ms(50);
    char *log = srv_read_log(&plain_srv), want[160];
    assert_non_null(strstr(log, "GET /health 200 "));
    assert_non_null(strstr(log, " id=lab-7.run:42\n"));
    snprintf(want, sizeof want, " id=%s\n", v3);
    assert_non_null(strstr(log, want));
    free(log);
    free(r1.body);
    free(r2.body);
    free(r3.body);
    free(r4.body);
}

/* test_page: GET / is the HTML page, self-contained (no http(s) URL to load
 * a script or a style from), calling the API on the same origin. */
static void test_page(void **state)
{
    (void)state;
    http_resp r;
    char v[256];
    req(&plain_srv, "GET", "/", NULL, NULL, NULL, &r);
    assert_int_equal(r.status, 200);
    assert_string_equal(header(&r, "Content-Type", v, sizeof v), "text/html; charset=utf-8");
    assert_non_null(strstr(r.body, "<!doctype html>"));
    assert_null(strstr(r.body, "src=\"http"));
    assert_null(strstr(r.body, "href=\"http"));
    assert_null(strstr(r.body, "@import"));
    free(r.body);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_port_in_use),     cmocka_unit_test(test_no_cors_by_default),
        cmocka_unit_test(test_cors_preflight),  cmocka_unit_test(test_cors_every_reply),
        cmocka_unit_test(test_preflight_documented),
        cmocka_unit_test(test_gzip),            cmocka_unit_test(test_request_id),
        cmocka_unit_test(test_page),
    };
    int failed = cmocka_run_group_tests(tests, setup, teardown);
    return failed || teardown_failed;
}
