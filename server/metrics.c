/*
 * metrics.c — recording (metrics.h) and GET /metrics: the Prometheus text
 * exposition of the counters, plus the cache's own counters.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cache.h"
#include "errors.h"
#include "metrics.h"
#include "strbuf.h"
#include "pendulard.h"

static const char *const endpoint_names[PD_METRIC_ENDPOINTS] = {
    "/force", "/curve", "/health", "/openapi.json", "/metrics", "other"};
static const unsigned status_codes[PD_METRIC_STATUSES - 1] = {200, 400, 404, 405,
                                                              413, 415, 422, 500};
/* Upper bounds of the solve-time buckets, seconds. */
static const double bucket_le[PD_SOLVE_BUCKETS] = {1e-6,   2.5e-6, 5e-6, 1e-5, 2.5e-5, 5e-5,
                                                   1e-4,   2.5e-4, 1e-3, 1e-2, 1e-1,   1.0};

/* pd_metrics_endpoint: see metrics.h. */
int pd_metrics_endpoint(const char *path)
{
    for (int i = 0; i < PD_METRIC_ENDPOINTS - 1; i++)
        if (strcmp(path, endpoint_names[i]) == 0) return i;
    return PD_METRIC_ENDPOINTS - 1;
}

/* pd_metrics_request: see metrics.h. */
void pd_metrics_request(pd_metrics *m, int endpoint, unsigned status)
{
    int s = PD_METRIC_STATUSES - 1;
    for (int i = 0; i < PD_METRIC_STATUSES - 1; i++)
        if (status_codes[i] == status) s = i;
    if (endpoint < 0 || endpoint >= PD_METRIC_ENDPOINTS) endpoint = PD_METRIC_ENDPOINTS - 1;
    atomic_fetch_add(&m->requests[endpoint][s], 1);
}

static const unsigned foreign_codes[PD_METRIC_FOREIGN - 1] = {400, 413, 414, 431, 505};

/* pd_metrics_foreign: see metrics.h. */
void pd_metrics_foreign(pd_metrics *m, unsigned status)
{
    int s = PD_METRIC_FOREIGN - 1;
    for (int i = 0; i < PD_METRIC_FOREIGN - 1; i++)
        if (foreign_codes[i] == status) s = i;
    atomic_fetch_add(&m->foreign[s], 1);
}

/* pd_metrics_solve: see metrics.h. */
void pd_metrics_solve(pd_metrics *m, uint64_t ns)
{
    double sec = (double)ns * 1e-9;
    int b = PD_SOLVE_BUCKETS;
    for (int i = 0; i < PD_SOLVE_BUCKETS; i++)
        if (sec <= bucket_le[i]) {
            b = i;
            break;
        }
    atomic_fetch_add(&m->solve_bucket[b], 1);
    atomic_fetch_add(&m->solve_count, 1);
    atomic_fetch_add(&m->solve_ns_sum, ns);
}

/* pd_handle_metrics: GET /metrics. */
void pd_handle_metrics(const pd_context *ctx, const pd_request *req, pd_reply *out)
{
    (void)req;
    pd_metrics *m = ctx->metrics;
    pd_strbuf b = {malloc(4096), 0, 4096, 0, 0};
    if (!b.buf) b.failed = 1;
    pd_strbuf_printf(&b, "# HELP pendulard_requests_total HTTP requests by endpoint and status.\n"
            "# TYPE pendulard_requests_total counter\n");
    for (int e = 0; e < PD_METRIC_ENDPOINTS; e++)
        for (int s = 0; s < PD_METRIC_STATUSES; s++) {
            uint64_t n = atomic_load(&m->requests[e][s]);
            if (!n) continue;
            if (s < PD_METRIC_STATUSES - 1)
                pd_strbuf_printf(&b, "pendulard_requests_total{endpoint=\"%s\",status=\"%u\"} %llu\n",
                    endpoint_names[e], status_codes[s], (unsigned long long)n);
            else
                pd_strbuf_printf(&b, "pendulard_requests_total{endpoint=\"%s\",status=\"other\"} %llu\n",
                    endpoint_names[e], (unsigned long long)n);
        }
    pd_cache_stats cs = {0, 0, 0, 0, 0};
    if (ctx->cache) pd_cache_get_stats(ctx->cache, &cs);
    pd_strbuf_printf(&b,
        "# HELP pendulard_cache_enabled 1 if the SQLite cache is in use.\n"
        "# TYPE pendulard_cache_enabled gauge\npendulard_cache_enabled %d\n"
        "# HELP pendulard_cache_hits_total Cache lookups that hit.\n"
        "# TYPE pendulard_cache_hits_total counter\npendulard_cache_hits_total %llu\n"
        "# HELP pendulard_cache_misses_total Cache lookups that missed.\n"
        "# TYPE pendulard_cache_misses_total counter\npendulard_cache_misses_total %llu\n"
        "# HELP pendulard_cache_stored_total Rows committed to the cache.\n"
        "# TYPE pendulard_cache_stored_total counter\npendulard_cache_stored_total %llu\n"
        "# HELP pendulard_cache_dropped_total Results not stored (queue full or error).\n"
        "# TYPE pendulard_cache_dropped_total counter\npendulard_cache_dropped_total %llu\n"
        "# HELP pendulard_cache_errors_total SQLite errors.\n"
        "# TYPE pendulard_cache_errors_total counter\npendulard_cache_errors_total %llu\n",
        ctx->cache != NULL, (unsigned long long)cs.hits, (unsigned long long)cs.misses,
        (unsigned long long)cs.stored, (unsigned long long)cs.dropped,
        (unsigned long long)cs.errors);
    pd_strbuf_printf(&b, "# HELP pendulard_foreign_replies_total Replies libmicrohttpd sent by "
                         "itself (malformed or oversized requests), by status.\n"
                         "# TYPE pendulard_foreign_replies_total counter\n");
    for (int i = 0; i < PD_METRIC_FOREIGN; i++) {
        char st[8] = "other";
        if (i < PD_METRIC_FOREIGN - 1) snprintf(st, sizeof st, "%u", foreign_codes[i]);
        pd_strbuf_printf(&b, "pendulard_foreign_replies_total{status=\"%s\"} %llu\n", st,
                         (unsigned long long)atomic_load(&m->foreign[i]));
    }
    pd_strbuf_printf(&b, "# HELP pendulard_replies_refused_total Large replies answered 503 "
                         "because the replies waiting to be sent filled --reply-memory.\n"
                         "# TYPE pendulard_replies_refused_total counter\n"
                         "pendulard_replies_refused_total %llu\n",
                     (unsigned long long)atomic_load(&m->reply_refused));
    pd_strbuf_printf(&b, "# HELP pendulard_solve_seconds Time of each solve or curve computation "
            "(cache misses only).\n# TYPE pendulard_solve_seconds histogram\n");
    uint64_t cum = 0;
    for (int i = 0; i <= PD_SOLVE_BUCKETS; i++) {
        cum += atomic_load(&m->solve_bucket[i]);
        if (i < PD_SOLVE_BUCKETS)
            pd_strbuf_printf(&b, "pendulard_solve_seconds_bucket{le=\"%g\"} %llu\n", bucket_le[i],
                (unsigned long long)cum);
        else
            pd_strbuf_printf(&b, "pendulard_solve_seconds_bucket{le=\"+Inf\"} %llu\n",
                (unsigned long long)cum);
    }
    pd_strbuf_printf(&b, "pendulard_solve_seconds_sum %.9f\npendulard_solve_seconds_count %llu\n",
        (double)atomic_load(&m->solve_ns_sum) * 1e-9,
        (unsigned long long)atomic_load(&m->solve_count));
    pd_reply_built(out, "text/plain; version=0.0.4", &b);
}
