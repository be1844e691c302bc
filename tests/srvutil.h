/*
 * srvutil.h — what the pendulard integration tests share: start the real
 * build/pendulard on an ephemeral loopback port (reading the port from its
 * "listening" line), talk to it with libcurl, stop it with a signal, and a
 * few JSON helpers.  Include after testutil.h.
 */
#ifndef PENDULAR_SRVUTIL_H
#define PENDULAR_SRVUTIL_H

#include <curl/curl.h>
#include <errno.h>
#include <jansson.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

typedef struct {
    pid_t pid;
    unsigned port;
    char base[64];     /* "http://127.0.0.1:PORT" */
    char log[256];     /* the daemon's stderr, a file */
    char banner[256];  /* its listening line */
} srv_t;

/* srv_sleep_ms: sleep ms milliseconds. */
static inline void srv_sleep_ms(long ms)
{
    struct timespec t = {ms / 1000, (ms % 1000) * 1000000L};
    nanosleep(&t, NULL);
}

/* srv_start: run $PENDULAR_BUILD/pendulard --port 0 ARGS... (a NULL-ended
 * list) with stderr to a temporary log; wait (at most 5 s) for its banner.
 * Returns 0, or -1 if it did not start. */
static inline int srv_start(srv_t *s, const char *const *args)
{
    const char *b = getenv("PENDULAR_BUILD");
    char exe[256];
    const char *argv[32];
    int fds[2], n = 0;
    snprintf(exe, sizeof exe, "%s/pendulard", b ? b : "build");
    static int serial = 0;
    snprintf(s->log, sizeof s->log, "/tmp/pendulard-test-%d-%d.log", (int)getpid(), serial++);
    argv[n++] = exe;
    argv[n++] = "--port";
    argv[n++] = "0";
    for (int i = 0; args && args[i] && n < 30; i++) argv[n++] = args[i];
    argv[n] = NULL;
    if (pipe(fds)) return -1;
    s->pid = fork();
    if (s->pid < 0) return -1;
    if (s->pid == 0) {
        FILE *lf = fopen(s->log, "w");
        dup2(fds[1], 1);
        if (lf) dup2(fileno(lf), 2);
        close(fds[0]);
        execv(exe, (char *const *)(uintptr_t)argv);
        _exit(127);
    }
    close(fds[1]);
    FILE *f = fdopen(fds[0], "r");
    s->banner[0] = '\0';
    if (!f || !fgets(s->banner, sizeof s->banner, f)) {
        if (f) fclose(f);
        return -1;
    }
    fclose(f); /* the daemon prints nothing more on stdout */
    const char *p = strstr(s->banner, " port ");
    if (!p) return -1;
    s->port = (unsigned)strtoul(p + 6, NULL, 10);
    snprintf(s->base, sizeof s->base, "http://127.0.0.1:%u", s->port);
    return 0;
}

/* srv_stop: send sig and wait (at most 15 s) for exit.  Returns the exit
 * status (0..255), 128+signal if killed, or -1 on timeout (then SIGKILLed). */
static inline int srv_stop(srv_t *s, int sig)
{
    int st;
    kill(s->pid, sig);
    for (int i = 0; i < 1500; i++) {
        pid_t r = waitpid(s->pid, &st, WNOHANG);
        if (r == s->pid) return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        srv_sleep_ms(10);
    }
    kill(s->pid, SIGKILL);
    waitpid(s->pid, &st, 0);
    return -1;
}

/* srv_read_log: the daemon's stderr so far (malloc'd, caller frees). */
static inline char *srv_read_log(const srv_t *s)
{
    FILE *f = fopen(s->log, "r");
    char *buf = calloc(1, 1 << 20);
    if (f && buf) {
        size_t n = fread(buf, 1, (1 << 20) - 1, f);
        buf[n] = '\0';
    }
    if (f) fclose(f);
    return buf;
}

typedef struct {
    long status;
    char *body;  /* malloc'd, NUL-terminated */
    size_t len;
    char headers[2048];
    size_t hlen;
} http_resp;

/* srv_write_cb / srv_header_cb: libcurl sinks into an http_resp. */
static inline size_t srv_write_cb(char *p, size_t sz, size_t n, void *ud)
{
    http_resp *r = ud;
    size_t k = sz * n;
    char *nb = realloc(r->body, r->len + k + 1);
    if (!nb) return 0;
    memcpy(nb + r->len, p, k);
    r->body = nb;
    r->len += k;
    r->body[r->len] = '\0';
    return k;
}
static inline size_t srv_header_cb(char *p, size_t sz, size_t n, void *ud)
{
    http_resp *r = ud;
    size_t k = sz * n;
    if (r->hlen + k < sizeof r->headers) {
        memcpy(r->headers + r->hlen, p, k);
        r->hlen += k;
        r->headers[r->hlen] = '\0';
    }
    return k;
}

/* srv_request_with: one request on an existing easy handle (reused, so
 * connections are kept alive).  body NULL: no body; ctype NULL: JSON; accept
 * may be NULL; hdrs: extra header lines (NULL-ended) or NULL; enc not NULL:
 * an Accept-Encoding that libcurl also decodes ("" = every coding it knows).
 * Returns 0, or a CURLcode on a transport error. */
static inline int srv_request_with(CURL *c, const srv_t *s, const char *method,
                                   const char *path, const char *body, size_t blen,
                                   const char *ctype, const char *accept,
                                   const char *const *hdrs, const char *enc, http_resp *r)
{
    char url[256], ct[128], ac[128];
    struct curl_slist *h = NULL;
    memset(r, 0, sizeof *r);
    snprintf(url, sizeof url, "%s%s", s->base, path);
    curl_easy_reset(c);
    curl_easy_setopt(c, CURLOPT_URL, url);
    curl_easy_setopt(c, CURLOPT_CUSTOMREQUEST, method);
    curl_easy_setopt(c, CURLOPT_TIMEOUT, 20L);
    curl_easy_setopt(c, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(c, CURLOPT_WRITEFUNCTION, srv_write_cb);
    curl_easy_setopt(c, CURLOPT_WRITEDATA, r);
    curl_easy_setopt(c, CURLOPT_HEADERFUNCTION, srv_header_cb);
    curl_easy_setopt(c, CURLOPT_HEADERDATA, r);
    if (strcmp(method, "HEAD") == 0) curl_easy_setopt(c, CURLOPT_NOBODY, 1L);
    if (body) {
        snprintf(ct, sizeof ct, "Content-Type: %s", ctype ? ctype : "application/json");
        h = curl_slist_append(h, ct);
        h = curl_slist_append(h, "Expect:");
        curl_easy_setopt(c, CURLOPT_POSTFIELDS, body);
        curl_easy_setopt(c, CURLOPT_POSTFIELDSIZE, (long)blen);
    }
    if (accept) {
        snprintf(ac, sizeof ac, "Accept: %s", accept);
        h = curl_slist_append(h, ac);
    }
    if (enc) curl_easy_setopt(c, CURLOPT_ACCEPT_ENCODING, enc);
    for (int i = 0; hdrs && hdrs[i]; i++) h = curl_slist_append(h, hdrs[i]);
    if (h) curl_easy_setopt(c, CURLOPT_HTTPHEADER, h);
    CURLcode rc = curl_easy_perform(c);
    curl_easy_getinfo(c, CURLINFO_RESPONSE_CODE, &r->status);
    curl_slist_free_all(h);
    if (!r->body) r->body = calloc(1, 1);
    return (int)rc;
}

/* srv_request_on: srv_request_with without extra headers or encoding. */
static inline int srv_request_on(CURL *c, const srv_t *s, const char *method,
                                 const char *path, const char *body, size_t blen,
                                 const char *ctype, const char *accept, http_resp *r)
{
    return srv_request_with(c, s, method, path, body, blen, ctype, accept, NULL, NULL, r);
}

/* srv_request: the same on a fresh handle. */
static inline int srv_request(const srv_t *s, const char *method, const char *path,
                              const char *body, const char *ctype, const char *accept,
                              http_resp *r)
{
    CURL *c = curl_easy_init();
    int rc = srv_request_on(c, s, method, path, body, body ? strlen(body) : 0, ctype, accept, r);
    curl_easy_cleanup(c);
    return rc;
}

/* srv_post_json: POST a JSON body; returns the parsed reply (caller
 * decrefs) and the status in *status.  Fails the test on a transport error
 * or a body that is not JSON. */
static inline json_t *srv_post_json(const srv_t *s, const char *path, const char *body,
                                    long *status)
{
    http_resp r;
    json_error_t e;
    int rc = srv_request(s, "POST", path, body, NULL, NULL, &r);
    if (rc) fail_msg("POST %s: curl error %d", path, rc);
    json_t *j = json_loads(r.body, 0, &e);
    if (!j) fail_msg("POST %s: reply is not JSON: %s", path, r.body);
    *status = r.status;
    free(r.body);
    return j;
}

/* jnum: obj[key] as a double (fails the test if absent or not a number). */
static inline double jnum(json_t *obj, const char *key)
{
    json_t *v = json_object_get(obj, key);
    if (!json_is_number(v)) fail_msg("field %s missing or not a number", key);
    return json_number_value(v);
}

/* bits_equal: 1 if a and b have the same bit pattern. */
static inline int bits_equal(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* err_code / err_field: the error object's code and field ("" if none). */
static inline const char *err_code(json_t *j)
{
    const char *s = json_string_value(json_object_get(json_object_get(j, "error"), "code"));
    return s ? s : "";
}
static inline const char *err_field(json_t *j)
{
    const char *s = json_string_value(json_object_get(json_object_get(j, "error"), "field"));
    return s ? s : "";
}

#endif
