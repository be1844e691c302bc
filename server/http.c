/*
 * http.c — libmicrohttpd glue.
 *
 * The daemon runs MHD's internal polling thread with a thread pool using
 * poll(), a connection timeout and a connection limit.  Not epoll: in
 * libmicrohttpd 0.9.75 MHD_quiesce_daemon removes the listening socket from
 * each worker's epoll set while a worker at its connection limit may remove
 * it too, and the loser aborts the process ("Failed to remove listen FD from
 * epoll set", seen once in about a dozen test_server_stress shutdowns).
 * Per-request state lives in *req_cls: allocated on the first callback
 * (headers only), the body appended on the upload calls under a hard cap
 * (PD_MAX_BODY; beyond it the rest is read and dropped, up to DISCARD_MAX,
 * then the connection is cut), the reply built and queued on the final call,
 * and the state logged, counted and freed in the completion callback, which
 * is the only place that also runs when a client aborts.
 *
 * Every reply carries an X-Request-Id (the client's, when it sent a usable
 * one, else a generated one; it is also in the log line), Vary:
 * Accept-Encoding, and, with --cors-origin, Access-Control-Allow-Origin
 * (errors included).  OPTIONS on a known path is a CORS preflight: 204 with
 * the path's methods and the headers a client may send.  A body of at least
 * GZIP_MIN bytes is gzip-compressed when the client's Accept-Encoding allows
 * gzip.  The listening socket is never shared: no SO_REUSEPORT, so a port
 * already in use is an error at start.
 *
 * Shutdown: MHD_quiesce_daemon closes the listening socket to new clients;
 * replies get "Connection: close"; we wait for the in-flight counter to reach
 * zero (at most the drain time), then cut the computations still running
 * (budget.h: they answer 503 with Retry-After), wait up to 1 s more for those
 * replies, and MHD_stop_daemon joins the workers.
 */
#include <arpa/inet.h>
#include <errno.h>
#include <microhttpd.h>
#include <netinet/in.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>
#include <zlib.h>

#include "budget.h"
#include "errors.h"
#include "http.h"
#include "metrics.h"
#include "routes.h"
#include "text.h"

#define DISCARD_MAX (16u * 1024u * 1024u) /* bytes read and dropped after 413 */
#define GZIP_MIN 512u                      /* smaller bodies are sent as they are */
#define REQ_ID_MAX 64                      /* longest X-Request-Id taken from a client */
#define SMALL_REPLY 16384u                 /* always sent, whatever the budget */
#ifndef POOL_BYTES
#define POOL_BYTES (64u * 1024u)
#endif

struct pd_http {
    pd_http_config cfg;
    struct MHD_Daemon *d;
    unsigned port;
    atomic_int in_flight;
    atomic_int closing;
    atomic_ullong next_id; /* request ids: a random start, then +1 */
    atomic_size_t held;    /* reply bytes queued and not yet sent (or aborted) */
    size_t held_max;       /* the budget of held */
};

typedef struct {
    pd_http *h;
    uint64_t t0;
    const pd_route *route;
    const char *allow;
    int endpoint;
    char *body;
    size_t len, cap;
    size_t dropped;   /* body bytes over the cap */
    unsigned status;  /* queued status (0: none yet) */
    int cache;        /* -1 none, 0 miss, 1 hit */
    char method[12];
    char path[96];
    char id[REQ_ID_MAX + 1]; /* X-Request-Id */
    size_t held;             /* bytes of the queued reply counted in h->held */
    int close;               /* 1: close the connection after the reply */
} req_state;

/* pd_now_ns: see pendulard.h. */
uint64_t pd_now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (uint64_t)t.tv_sec * 1000000000u + (uint64_t)t.tv_nsec;
}

/* accepts_gzip: 1 if an Accept-Encoding value lists gzip (or *) without
 * q=0.  A simple token scan: "gzip;q=0" and "gzip; q=0.0" refuse it. */
static int accepts_gzip(const char *ae)
{
    for (const char *p = ae; p && *p;) {
        p += strspn(p, " \t,");
        size_t n = strcspn(p, ",;");
        int named = (n == 4 && strncasecmp(p, "gzip", 4) == 0) || (n == 1 && *p == '*');
        const char *q = p + n;
        int zero = 0;
        if (*q == ';') {
            q += 1 + strspn(q + 1, " \t");
            if ((q[0] == 'q' || q[0] == 'Q') && q[1] == '=')
                zero = strtod(q + 2, NULL) == 0.0;
        }
        if (named) return !zero;
        p += strcspn(p, ",");
    }
    return 0;
}

/* gzip_body: replace rep's body by its gzip encoding.  Returns 0, or -1
 * (rep unchanged) if zlib fails or the result is not smaller. */
static int gzip_body(pd_reply *rep)
{
    z_stream z;
    memset(&z, 0, sizeof z);
    if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) !=
        Z_OK)
        return -1;
    uLong cap = deflateBound(&z, (uLong)rep->body_len);
    unsigned char *out = malloc(cap);
    int ok = 0;
    if (out) {
        z.next_in = (unsigned char *)rep->body;
        z.avail_in = (uInt)rep->body_len;
        z.next_out = out;
        z.avail_out = (uInt)cap;
        ok = deflate(&z, Z_FINISH) == Z_STREAM_END && z.total_out < rep->body_len;
    }
    size_t n = z.total_out;
    deflateEnd(&z);
    if (!ok) {
        free(out);
        return -1;
    }
    free(rep->body);
    rep->body = (char *)out;
    rep->body_len = n;
    return 0;
}

/* hold_reply: count rep's body against the memory budget of replies
 * waiting to be sent (released in completed_cb).  A body over SMALL_REPLY
 * bytes that does not fit is replaced by a 503 (Retry-After); a small one
 * (every error, every /force) is always let through, so the budget can be
 * passed by at most connection_limit * SMALL_REPLY bytes. */
static void hold_reply(pd_http *h, req_state *st, pd_reply *rep)
{
    size_t n = rep->body_len;
    size_t was = atomic_fetch_add(&h->held, n);
    if (n > SMALL_REPLY && was + n > h->held_max) {
        atomic_fetch_sub(&h->held, n);
        atomic_fetch_add(&h->cfg.ctx.metrics->reply_refused, 1);
        free(rep->body);
        rep->body = NULL;
        pd_reply_error(rep, 503, "busy", NULL,
                       "replies waiting to be sent would exceed this daemon's memory budget "
                       "(--reply-memory %zu MiB); retry, or read the replies you asked for",
                       h->held_max >> 20);
        n = rep->body_len;
        atomic_fetch_add(&h->held, n);
    }
    st->held += n;
}

/* queue_reply: hand rep to MHD (which takes the body) with its headers
 * (see the top of the file).  Returns MHD's verdict. */
static enum MHD_Result queue_reply(pd_http *h, struct MHD_Connection *conn, req_state *st,
                                   pd_reply *rep)
{
    hold_reply(h, st, rep);
    int gz = rep->body && rep->body_len >= GZIP_MIN &&
             accepts_gzip(MHD_lookup_connection_value(conn, MHD_HEADER_KIND,
                                                      MHD_HTTP_HEADER_ACCEPT_ENCODING)) &&
             gzip_body(rep) == 0;
    struct MHD_Response *r = MHD_create_response_from_buffer(
        rep->body_len, rep->body ? rep->body : (void *)"", rep->body ? MHD_RESPMEM_MUST_FREE
                                                                      : MHD_RESPMEM_PERSISTENT);
    if (!r) {
        free(rep->body);
        return MHD_NO;
    }
    if (rep->status != 204)
        MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_TYPE,
                                rep->content_type ? rep->content_type : "application/json");
    if (rep->allow) MHD_add_response_header(r, MHD_HTTP_HEADER_ALLOW, rep->allow);
    if (rep->cache >= 0) MHD_add_response_header(r, "X-Cache", rep->cache ? "hit" : "miss");
    if (gz) MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_ENCODING, "gzip");
    MHD_add_response_header(r, MHD_HTTP_HEADER_VARY, "Accept-Encoding");
    MHD_add_response_header(r, "X-Request-Id", st->id);
    if (h->cfg.cors_origin) {
        MHD_add_response_header(r, "Access-Control-Allow-Origin", h->cfg.cors_origin);
        MHD_add_response_header(r, "Access-Control-Expose-Headers", "X-Request-Id, X-Cache");
        if (strcmp(h->cfg.cors_origin, "*") != 0)
            MHD_add_response_header(r, MHD_HTTP_HEADER_VARY, "Origin");
    }
    if (rep->status == 204 && rep->allow) { /* a preflight */
        char methods[64];
        snprintf(methods, sizeof methods, "%s, OPTIONS", rep->allow);
        MHD_add_response_header(r, "Access-Control-Allow-Methods", methods);
        MHD_add_response_header(r, "Access-Control-Allow-Headers",
                                "Content-Type, Accept, X-Request-Id");
        MHD_add_response_header(r, "Access-Control-Max-Age", "600");
    }
    if (atomic_load(&h->closing) || st->close)
        MHD_add_response_header(r, MHD_HTTP_HEADER_CONNECTION, "close");
    if (rep->status == 503) MHD_add_response_header(r, MHD_HTTP_HEADER_RETRY_AFTER, "5");
    st->status = rep->status;
    st->cache = rep->cache;
    enum MHD_Result ret = MHD_queue_response(conn, rep->status, r);
    MHD_destroy_response(r);
    return ret;
}

/* error_reply: queue an error built with pd_reply_error. */
static enum MHD_Result error_reply(pd_http *h, struct MHD_Connection *conn, req_state *st,
                                   unsigned status, const char *code, const char *allow,
                                   const char *msg)
{
    pd_reply rep = {0, NULL, 0, NULL, allow, -1};
    pd_reply_error(&rep, status, code, NULL, "%s", msg);
    return queue_reply(h, conn, st, &rep);
}

/* set_request_id: st->id = the client's id if it is 1..REQ_ID_MAX
 * characters of [A-Za-z0-9._:-] (safe in a header and a log line), else a
 * new one: 16 hex digits, unique within this process. */
static void set_request_id(pd_http *h, req_state *st, const char *given)
{
    size_t n = given ? strlen(given) : 0;
    if (n && n <= REQ_ID_MAX &&
        strspn(given, "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._:-") ==
            n) {
        memcpy(st->id, given, n + 1);
        return;
    }
    static const char hex[] = "0123456789abcdef";
    unsigned long long v = atomic_fetch_add(&h->next_id, 1);
    for (int i = 15; i >= 0; i--, v >>= 4) st->id[i] = hex[v & 15u]; /* "%016llx" */
    st->id[16] = '\0';
}

/* copy_cut: dst = src cut to cap - 1 bytes (what snprintf "%s" keeps). */
static void copy_cut(char *dst, size_t cap, const char *src)
{
    size_t n = strnlen(src, cap - 1);
    memcpy(dst, src, n);
    dst[n] = '\0';
}

/* body_cap: the largest body st's route takes. */
static size_t body_cap(const req_state *st)
{
    return st->route && st->route->has_body == PD_BODY_LARGE ? st->h->cfg.ctx.scene_max_body
                                                              : PD_MAX_BODY;
}

/* too_large: the 413 reply of st's route. */
static enum MHD_Result too_large(pd_http *h, struct MHD_Connection *conn, req_state *st)
{
    char msg[64];
    snprintf(msg, sizeof msg, "request body over %zu bytes", body_cap(st));
    return error_reply(h, conn, st, 413, PD_E_TOO_LARGE, NULL, msg);
}

/* begin: the first callback of a request: state, route, early 413. */
static enum MHD_Result begin(pd_http *h, struct MHD_Connection *conn, const char *url,
                             const char *method, void **req_cls)
{
    req_state *st = calloc(1, sizeof *st);
    if (!st) return MHD_NO;
    st->h = h;
    st->t0 = pd_now_ns();
    st->cache = -1;
    copy_cut(st->method, sizeof st->method, method);
    copy_cut(st->path, sizeof st->path, url);
    set_request_id(h, st, MHD_lookup_connection_value(conn, MHD_HEADER_KIND, "X-Request-Id"));
    st->route = pd_route_find(method, url, &st->allow);
    st->endpoint = pd_metrics_endpoint(url);
    atomic_fetch_add(&h->in_flight, 1);
    *req_cls = st;
    const char *cl = MHD_lookup_connection_value(conn, MHD_HEADER_KIND,
                                                 MHD_HTTP_HEADER_CONTENT_LENGTH);
    unsigned long long len = cl ? strtoull(cl, NULL, 10) : 0;
    /* too big even to drain, or over a large body's own cap: reply now */
    if (len > DISCARD_MAX || (len > body_cap(st) && body_cap(st) > PD_MAX_BODY))
        return too_large(h, conn, st);
    /* libmicrohttpd reads only chunked bodies; any other coding (gzip, ...)
     * it would wait on until the idle timeout: refuse it now */
    const char *te = MHD_lookup_connection_value(conn, MHD_HEADER_KIND,
                                                 MHD_HTTP_HEADER_TRANSFER_ENCODING);
    if (te && strcasecmp(te, "chunked") != 0) {
        st->close = 1;
        return error_reply(h, conn, st, 501, "not_implemented", NULL,
                           "Transfer-Encoding other than chunked is not supported");
    }
    return MHD_YES;
}

/* take_body: append an upload chunk under the cap.  Returns MHD_NO to cut a
 * connection that keeps sending far beyond it. */
static enum MHD_Result take_body(req_state *st, const char *data, size_t n)
{
    if (st->dropped || st->len + n > body_cap(st)) {
        st->dropped += n;
        return st->dropped > DISCARD_MAX ? MHD_NO : MHD_YES;
    }
    if (!st->route || !st->route->has_body) return MHD_YES; /* not needed */
    if (st->len + n > st->cap) {
        size_t cap = st->cap ? st->cap : 1024;
        while (cap < st->len + n) cap *= 2;
        char *nb = realloc(st->body, cap);
        if (!nb) return MHD_NO;
        st->body = nb;
        st->cap = cap;
    }
    memcpy(st->body + st->len, data, n);
    st->len += n;
    return MHD_YES;
}

/* access: MHD's access handler (see the top of the file). */
static enum MHD_Result access_cb(void *cls, struct MHD_Connection *conn, const char *url,
                                 const char *method, const char *version,
                                 const char *upload_data, size_t *upload_data_size,
                                 void **req_cls)
{
    pd_http *h = cls;
    req_state *st = *req_cls;
    (void)version;
    if (!st) return begin(h, conn, url, method, req_cls);
    if (st->status) { /* an early reply is already queued: drop the rest */
        *upload_data_size = 0;
        return MHD_YES;
    }
    if (*upload_data_size) {
        enum MHD_Result r = take_body(st, upload_data, *upload_data_size);
        *upload_data_size = 0;
        return r;
    }
    if (st->dropped) return too_large(h, conn, st);
    if (!st->route && st->allow && strcmp(method, MHD_HTTP_METHOD_OPTIONS) == 0) {
        pd_reply rep = {204, NULL, 0, NULL, st->allow, -1};
        return queue_reply(h, conn, st, &rep);
    }
    if (!st->route)
        return st->allow ? error_reply(h, conn, st, 405, PD_E_METHOD, st->allow,
                                       "method not allowed for this path")
                         : error_reply(h, conn, st, 404, PD_E_NOT_FOUND, NULL,
                                       "no such endpoint");
    pd_request req = {
        method,
        url,
        MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_TYPE),
        MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_ACCEPT),
        st->body,
        st->len,
    };
    pd_reply rep = {500, NULL, 0, NULL, NULL, -1};
    st->route->handler(&h->cfg.ctx, &req, &rep);
    return queue_reply(h, conn, st, &rep);
}

/* completed: log, count and free a request (runs on success and on abort). */
static void completed_cb(void *cls, struct MHD_Connection *conn, void **req_cls,
                         enum MHD_RequestTerminationCode toe)
{
    pd_http *h = cls;
    req_state *st = *req_cls;
    (void)conn;
    if (!st) return;
    uint64_t us = (pd_now_ns() - st->t0) / 1000u;
    pd_metrics_request(h->cfg.ctx.metrics, st->endpoint, st->status);
    if (h->cfg.log_requests) {
        /* "METHOD PATH STATUS USus cache=hit|miss|- id=ID[ aborted]\n", written
         * with the string builder (text.h; a printf was ~2 500 instructions);
         * the fields' sizes bound the line well below the buffer */
        char line[320];
        pendular_sbuf b = {line, 0, sizeof line, 0, 1};
        pendular_sb_str(&b, st->method);
        PENDULAR_SB_LIT(&b, " ");
        pendular_sb_str(&b, st->path);
        PENDULAR_SB_LIT(&b, " ");
        pendular_sb_int(&b, st->status);
        PENDULAR_SB_LIT(&b, " ");
        pendular_sb_int(&b, (long long)us);
        PENDULAR_SB_LIT(&b, "us cache=");
        pendular_sb_str(&b, st->cache < 0 ? "-" : st->cache ? "hit" : "miss");
        PENDULAR_SB_LIT(&b, " id=");
        pendular_sb_str(&b, st->id);
        if (toe != MHD_REQUEST_TERMINATED_COMPLETED_OK) PENDULAR_SB_LIT(&b, " aborted");
        PENDULAR_SB_LIT(&b, "\n");
        if (!b.failed) {
            ssize_t w = write(2, line, b.len);
            (void)w;
        }
    }
    atomic_fetch_sub(&h->held, st->held);
    free(st->body);
    free(st);
    *req_cls = NULL;
    atomic_fetch_sub(&h->in_flight, 1);
}

/* mhd_log: libmicrohttpd's own messages, one log line each; the replies it
 * sends by itself (its "Error processing request (HTTP response code is N
 * ...") are counted in the metrics as foreign replies. */
static void mhd_log(void *cls, const char *fmt, va_list ap)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 0)))
#endif
    ;
static void mhd_log(void *cls, const char *fmt, va_list ap)
{
    pd_http *h = cls;
    char msg[300];
    vsnprintf(msg, sizeof msg, fmt, ap);
    for (char *p = msg; *p; p++)
        if (*p == '\n' || *p == '\r') *p = ' ';
    static const char refused[] = "Error processing request (HTTP response code is ";
    if (strncmp(msg, refused, sizeof refused - 1) == 0)
        pd_metrics_foreign(h->cfg.ctx.metrics, (unsigned)atoi(msg + sizeof refused - 1));
    fprintf(stderr, "pendulard: libmicrohttpd: %s\n", msg);
}

/* id_seed: where this process's request ids start: 64 random bits (from
 * /dev/urandom, else the clock and pid), so replicas rarely collide. */
static unsigned long long id_seed(void)
{
    unsigned long long v = 0;
    FILE *f = fopen("/dev/urandom", "rb");
    if (!f || fread(&v, sizeof v, 1, f) != 1) v = pd_now_ns() ^ ((unsigned long long)getpid() << 40);
    if (f) fclose(f);
    return v;
}

/* pd_http_start: see http.h. */
pd_http *pd_http_start(const pd_http_config *cfg, char *err, size_t errlen)
{
    struct sockaddr_in in4;
    struct sockaddr_in6 in6;
    struct sockaddr *sa;
    unsigned flags = MHD_USE_INTERNAL_POLLING_THREAD | MHD_USE_POLL | MHD_USE_ITC |
                     MHD_USE_ERROR_LOG;
    memset(&in4, 0, sizeof in4);
    memset(&in6, 0, sizeof in6);
    if (inet_pton(AF_INET, cfg->bind, &in4.sin_addr) == 1) {
        in4.sin_family = AF_INET;
        in4.sin_port = htons((uint16_t)cfg->port);
        sa = (struct sockaddr *)&in4;
    } else if (inet_pton(AF_INET6, cfg->bind, &in6.sin6_addr) == 1) {
        in6.sin6_family = AF_INET6;
        in6.sin6_port = htons((uint16_t)cfg->port);
        sa = (struct sockaddr *)&in6;
        flags |= MHD_USE_IPv6;
    } else {
        snprintf(err, errlen, "--bind %s is not a numeric IPv4 or IPv6 address", cfg->bind);
        return NULL;
    }
    pd_http *h = calloc(1, sizeof *h);
    if (!h) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    h->cfg = *cfg;
    h->held_max = (size_t)(cfg->reply_mib ? cfg->reply_mib : PD_REPLY_MIB_DEFAULT) << 20;
    atomic_init(&h->next_id, id_seed());
    errno = 0;
    h->d = MHD_start_daemon(
        flags, (uint16_t)cfg->port, NULL, NULL, access_cb, h,
        /* first, so that every message of the daemon's goes through it */
        MHD_OPTION_EXTERNAL_LOGGER, mhd_log, h, MHD_OPTION_SOCK_ADDR, sa,
        MHD_OPTION_THREAD_POOL_SIZE, (unsigned)(cfg->threads ? cfg->threads : 1),
        MHD_OPTION_CONNECTION_TIMEOUT, cfg->connection_timeout, MHD_OPTION_CONNECTION_LIMIT,
        cfg->connection_limit, MHD_OPTION_NOTIFY_COMPLETED, completed_cb, h,
        MHD_OPTION_CONNECTION_MEMORY_LIMIT, (size_t)POOL_BYTES, MHD_OPTION_END);
    if (!h->d) {
        int e = errno;
        snprintf(err, errlen, "cannot listen on %s port %u: %s", cfg->bind, cfg->port,
                 e == EADDRINUSE ? "address already in use" : e ? strerror(e) : "unknown error");
        free(h);
        return NULL;
    }
    const union MHD_DaemonInfo *info = MHD_get_daemon_info(h->d, MHD_DAEMON_INFO_BIND_PORT);
    h->port = info ? info->port : cfg->port;
    return h;
}

/* pd_http_port: see http.h. */
unsigned pd_http_port(const pd_http *h)
{
    return h->port;
}

/* wait_in_flight: poll every 5 ms until no request is in flight or the
 * monotonic clock reaches until_ns (a clock, not a count of ticks: under
 * load a 5 ms sleep lasts longer). */
static void wait_in_flight(pd_http *h, uint64_t until_ns)
{
    struct timespec tick = {0, 5000000L};
    while (atomic_load(&h->in_flight) > 0 && pd_now_ns() < until_ns) nanosleep(&tick, NULL);
}

/* pd_http_stop: see http.h. */
void pd_http_stop(pd_http *h, int drain_ms)
{
    if (!h) return;
    atomic_store(&h->closing, 1);
    /* After quiescing MHD no longer uses the listening socket; closing it
     * now makes new connections fail at once instead of queueing. */
    MHD_socket lsock = MHD_quiesce_daemon(h->d);
    if (lsock != MHD_INVALID_SOCKET) close(lsock);
    wait_in_flight(h, pd_now_ns() + (uint64_t)drain_ms * 1000000u);
    /* The drain time is over: what still computes stops at its next check
     * (a curve point, a Young-Laplace shot: milliseconds) and answers 503;
     * up to a second more for those replies to go out. */
    pd_budget_cut_all();
    wait_in_flight(h, pd_now_ns() + 1000000000u);
    MHD_stop_daemon(h->d);
    free(h);
}
