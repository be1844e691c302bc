/*
 * cache.c — the SQLite cache of cache.h: reader connections per worker, a
 * batching writer thread, and an in-memory queue of not-yet-committed puts
 * that readers consult first (so a put is visible at once).
 *
 * Ordering argument for "a put is always visible": the writer removes a
 * batch from the queue only AFTER its COMMIT, and a reader looks in the
 * queue BEFORE it looks in SQLite.  So an entry is, at every instant, in the
 * queue or committed, and the reader sees it in one of the two places.
 */
#include <pthread.h>
#include <sqlite3.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cache.h"

#define QUEUE_CAP 4096       /* pending puts; beyond this they are dropped */
/* The writer lets puts gather for 10 ms: at ~25k misses/s that is ~250 rows
 * per transaction; with 2 ms the writer thread cost 4.1 us of CPU per miss
 * (BEGIN/COMMIT, WAL page writes), 14 % of a miss, on the cores the workers
 * need. */
#define BATCH_DELAY_NS 10000000L
#define KNOWN_MAX (4u << 20)    /* keys tracked in memory; beyond, no filter */

typedef struct {
    uint64_t hash;
    char *key;  /* one allocation: the key, its NUL, then the value */
    void *blob; /* points into key's allocation */
    size_t len;
} entry;

typedef struct {
    pthread_mutex_t mu;
    sqlite3 *db;
    sqlite3_stmt *sel;
} reader;

struct pd_cache {
    char *path;
    int nreaders;
    reader *readers;
    atomic_int next_reader;

    sqlite3 *wdb;
    sqlite3_stmt *ins, *begin, *commit;
    pthread_t writer;
    int writer_started;

    pthread_mutex_t qmu;
    pthread_cond_t qcv;   /* signalled on put and on stop */
    pthread_cond_t donecv; /* signalled after each committed batch */
    entry queue[QUEUE_CAP];
    size_t head, tail; /* monotonic; [head, tail) pending */
    int stop;

    /* The set of the 64-bit hashes of every key in the file or the queue
     * (open addressing, 0 = empty), so a certain miss skips SQLite: most
     * misses cost a hash probe instead of a ~5 us SELECT.  A hash collision
     * only costs a SELECT; keys written by ANOTHER process after we opened
     * are not in the set, so they are recomputed (never wrong). */
    pthread_rwlock_t known_lk;
    uint64_t *known;
    size_t known_cap, known_n;
    int known_on;

    atomic_uint_fast64_t hits, misses, stored, dropped, errors;
    atomic_int logged; /* one log line for runtime SQLite errors */
};

/* fnv1a: a 64-bit hash of a key, to skip most string compares. */
static uint64_t fnv1a(const char *s)
{
    uint64_t h = 1469598103934665603ull;
    for (; *s; s++) h = (h ^ (unsigned char)*s) * 1099511628211ull;
    return h;
}

/* known_insert: add h to the set (caller holds the write lock); grows the
 * table at half load; turns the filter off past KNOWN_MAX or on no memory. */
static void known_insert(pd_cache *c, uint64_t h)
{
    if (!c->known_on) return;
    if (h == 0) h = 1;
    if (2 * (c->known_n + 1) > c->known_cap) {
        size_t cap = c->known_cap ? c->known_cap * 2 : 4096;
        uint64_t *t = c->known_n < KNOWN_MAX ? calloc(cap, sizeof *t) : NULL;
        if (!t) {
            c->known_on = 0;
            free(c->known);
            c->known = NULL;
            return;
        }
        for (size_t i = 0; i < c->known_cap; i++) {
            uint64_t v = c->known[i];
            if (!v) continue;
            size_t j = (size_t)v & (cap - 1);
            while (t[j]) j = (j + 1) & (cap - 1);
            t[j] = v;
        }
        free(c->known);
        c->known = t;
        c->known_cap = cap;
    }
    size_t j = (size_t)h & (c->known_cap - 1);
    while (c->known[j] && c->known[j] != h) j = (j + 1) & (c->known_cap - 1);
    if (!c->known[j]) {
        c->known[j] = h;
        c->known_n++;
    }
}

/* known_maybe: 0 if key hash h is certainly not stored, else 1. */
static int known_maybe(pd_cache *c, uint64_t h)
{
    int maybe = 1;
    if (h == 0) h = 1;
    pthread_rwlock_rdlock(&c->known_lk);
    if (c->known_on && c->known_cap == 0) {
        maybe = 0; /* an empty set */
    } else if (c->known_on) {
        size_t j = (size_t)h & (c->known_cap - 1);
        while (c->known[j] && c->known[j] != h) j = (j + 1) & (c->known_cap - 1);
        maybe = c->known[j] != 0;
    }
    pthread_rwlock_unlock(&c->known_lk);
    return maybe;
}

static uint64_t fnv1a(const char *s);

/* known_load: fill the set from the file's keys (at open). */
static void known_load(pd_cache *c)
{
    sqlite3_stmt *st = NULL;
    c->known_on = 1;
    if (sqlite3_prepare_v2(c->wdb, "SELECT key FROM cache", -1, &st, NULL) != SQLITE_OK) {
        c->known_on = 0;
        return;
    }
    int rc;
    while (c->known_on && (rc = sqlite3_step(st)) == SQLITE_ROW) {
        const unsigned char *k = sqlite3_column_text(st, 0);
        if (k) known_insert(c, fnv1a((const char *)k));
    }
    if (c->known_on && rc != SQLITE_DONE) c->known_on = 0;
    sqlite3_finalize(st);
}

/* log_runtime_error: count an SQLite error and log the first one. */
static void log_runtime_error(pd_cache *c, sqlite3 *db, const char *what)
{
    atomic_fetch_add(&c->errors, 1);
    if (atomic_exchange(&c->logged, 1) == 0)
        fprintf(stderr, "pendulard: cache %s: %s failed: %s (degrading to no cache for it)\n",
                c->path, what, sqlite3_errmsg(db));
}

/* open_conn: one connection with the daemon's settings.  Returns NULL and
 * logs on failure.  create: also set WAL and create the table. */
static sqlite3 *open_conn(const char *path, int create, int busy_ms)
{
    sqlite3 *db = NULL;
    char *msg = NULL;
    int rc = sqlite3_open_v2(path, &db,
                             SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                             NULL);
    if (rc != SQLITE_OK) goto err;
    sqlite3_busy_timeout(db, busy_ms);
    static const char setup[] =
        "PRAGMA journal_mode=WAL;"
        "PRAGMA synchronous=NORMAL;"
        /* A 16 MiB page cache: with the default 2 MiB the writer re-reads
         * B-tree pages once the file outgrows it. */
        "PRAGMA cache_size=-16384;"
        "CREATE TABLE IF NOT EXISTS cache(key TEXT PRIMARY KEY, value BLOB NOT NULL) "
        "WITHOUT ROWID;";
    /* Readers only touch the schema, which fails early on a corrupt file. */
    rc = sqlite3_exec(db, create ? setup : "SELECT count(*) FROM sqlite_master;", NULL, NULL,
                      &msg);
    if (rc != SQLITE_OK) goto err;
    return db;
err:
    fprintf(stderr, "pendulard: cache %s unusable (%s); running without a cache\n", path,
            msg ? msg : db ? sqlite3_errmsg(db) : "cannot open");
    sqlite3_free(msg);
    sqlite3_close(db);
    return NULL;
}

/* take_batch: wait for pending entries (or stop); returns the end of the
 * batch [head, end), equal to head when stopping with nothing left.  Called
 * with qmu held. */
static size_t take_batch(pd_cache *c)
{
    while (!c->stop && c->head == c->tail) pthread_cond_wait(&c->qcv, &c->qmu);
    if (!c->stop) {
        /* Let more puts gather so one transaction carries many rows. */
        struct timespec d = {0, BATCH_DELAY_NS};
        pthread_mutex_unlock(&c->qmu);
        nanosleep(&d, NULL);
        pthread_mutex_lock(&c->qmu);
    }
    return c->tail;
}

/* commit_batch: write entries [from, to) in one transaction (without qmu:
 * producers never touch slots inside [head, tail)).  Returns rows stored. */
static size_t commit_batch(pd_cache *c, size_t from, size_t to)
{
    size_t n = 0;
    int brc = sqlite3_step(c->begin);
    sqlite3_reset(c->begin);
    if (brc != SQLITE_DONE) {
        log_runtime_error(c, c->wdb, "BEGIN");
        return 0;
    }
    for (size_t i = from; i != to; i++) {
        entry *e = &c->queue[i % QUEUE_CAP];
        sqlite3_bind_text(c->ins, 1, e->key, -1, SQLITE_STATIC);
        sqlite3_bind_blob(c->ins, 2, e->blob, (int)e->len, SQLITE_STATIC);
        int rc = sqlite3_step(c->ins);
        sqlite3_reset(c->ins);
        sqlite3_clear_bindings(c->ins);
        if (rc != SQLITE_DONE) {
            log_runtime_error(c, c->wdb, "INSERT");
            sqlite3_exec(c->wdb, "ROLLBACK", NULL, NULL, NULL);
            return 0;
        }
        n++;
    }
    int crc = sqlite3_step(c->commit);
    sqlite3_reset(c->commit);
    if (crc != SQLITE_DONE) {
        log_runtime_error(c, c->wdb, "COMMIT");
        sqlite3_exec(c->wdb, "ROLLBACK", NULL, NULL, NULL);
        return 0;
    }
    return n;
}

/* writer_main: the writer thread: batch, commit, then dequeue and free. */
static void *writer_main(void *arg)
{
    pd_cache *c = arg;
    pthread_mutex_lock(&c->qmu);
    for (;;) {
        size_t from = c->head, to = take_batch(c);
        if (from == to) break; /* stopping and drained */
        pthread_mutex_unlock(&c->qmu);
        size_t n = commit_batch(c, from, to);
        atomic_fetch_add(&c->stored, n);
        atomic_fetch_add(&c->dropped, (to - from) - n);
        pthread_mutex_lock(&c->qmu);
        for (size_t i = from; i != to; i++) {
            entry *e = &c->queue[i % QUEUE_CAP];
            free(e->key);
            e->key = NULL;
            e->blob = NULL;
        }
        c->head = to;
        pthread_cond_broadcast(&c->donecv);
    }
    pthread_mutex_unlock(&c->qmu);
    return NULL;
}

/* pd_cache_open: see cache.h. */
pd_cache *pd_cache_open(const char *path, int nreaders)
{
    pd_cache *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->path = strdup(path);
    c->nreaders = nreaders < 1 ? 1 : nreaders;
    c->readers = calloc((size_t)c->nreaders, sizeof *c->readers);
    pthread_mutex_init(&c->qmu, NULL);
    pthread_rwlock_init(&c->known_lk, NULL);
    pthread_cond_init(&c->qcv, NULL);
    pthread_cond_init(&c->donecv, NULL);
    for (int i = 0; i < c->nreaders && c->readers; i++)
        pthread_mutex_init(&c->readers[i].mu, NULL);
    if (!c->path || !c->readers) goto err;
    c->wdb = open_conn(path, 1, 5000);
    if (!c->wdb) goto err;
    if (sqlite3_prepare_v2(c->wdb, "INSERT OR REPLACE INTO cache(key, value) VALUES(?1, ?2)",
                           -1, &c->ins, NULL) != SQLITE_OK ||
        sqlite3_prepare_v2(c->wdb, "BEGIN", -1, &c->begin, NULL) != SQLITE_OK ||
        sqlite3_prepare_v2(c->wdb, "COMMIT", -1, &c->commit, NULL) != SQLITE_OK) {
        fprintf(stderr, "pendulard: cache %s unusable (%s); running without a cache\n", path,
                sqlite3_errmsg(c->wdb));
        goto err;
    }
    known_load(c);
    for (int i = 0; i < c->nreaders; i++) {
        reader *r = &c->readers[i];
        r->db = open_conn(path, 0, 200);
        if (!r->db) goto err;
        if (sqlite3_prepare_v2(r->db, "SELECT value FROM cache WHERE key = ?1", -1, &r->sel,
                               NULL) != SQLITE_OK) {
            fprintf(stderr, "pendulard: cache %s unusable (%s); running without a cache\n",
                    path, sqlite3_errmsg(r->db));
            goto err;
        }
    }
    if (pthread_create(&c->writer, NULL, writer_main, c) != 0) goto err;
    c->writer_started = 1;
    return c;
err:
    pd_cache_close(c);
    return NULL;
}

/* pd_cache_close: see cache.h. */
void pd_cache_close(pd_cache *c)
{
    if (!c) return;
    if (c->writer_started) {
        pthread_mutex_lock(&c->qmu);
        c->stop = 1;
        pthread_cond_broadcast(&c->qcv);
        pthread_mutex_unlock(&c->qmu);
        pthread_join(c->writer, NULL);
    }
    for (size_t i = c->head; i != c->tail; i++) { /* only if the writer never ran */
        free(c->queue[i % QUEUE_CAP].key);
    }
    for (int i = 0; c->readers && i < c->nreaders; i++) {
        sqlite3_finalize(c->readers[i].sel);
        sqlite3_close(c->readers[i].db);
        pthread_mutex_destroy(&c->readers[i].mu);
    }
    sqlite3_finalize(c->ins);
    sqlite3_finalize(c->begin);
    sqlite3_finalize(c->commit);
    sqlite3_close(c->wdb); /* the last close checkpoints and removes the WAL */
    pthread_mutex_destroy(&c->qmu);
    pthread_rwlock_destroy(&c->known_lk);
    free(c->known);
    pthread_cond_destroy(&c->qcv);
    pthread_cond_destroy(&c->donecv);
    free(c->readers);
    free(c->path);
    free(c);
}

/* queue_get: look key up among the pending puts (newest first); on a hit
 * copy the value out.  Returns 1 on a hit. */
static int queue_get(pd_cache *c, const char *key, uint64_t h, void **blob, size_t *len)
{
    int found = 0;
    pthread_mutex_lock(&c->qmu);
    for (size_t i = c->tail; i != c->head && !found; i--) {
        entry *e = &c->queue[(i - 1) % QUEUE_CAP];
        if (e->hash == h && strcmp(e->key, key) == 0) {
            *blob = malloc(e->len ? e->len : 1);
            if (*blob) {
                memcpy(*blob, e->blob, e->len);
                *len = e->len;
                found = 1;
            }
            break;
        }
    }
    pthread_mutex_unlock(&c->qmu);
    return found;
}

/* my_reader: this thread's reader connection (assigned round-robin on the
 * thread's first call, so each worker of a pool of nreaders has its own). */
static reader *my_reader(pd_cache *c)
{
    static _Thread_local int idx = -1;
    if (idx < 0) idx = atomic_fetch_add(&c->next_reader, 1);
    return &c->readers[idx % c->nreaders];
}

/* db_get: look key up in SQLite.  Returns 1 on a hit (value copied out). */
static int db_get(pd_cache *c, const char *key, void **blob, size_t *len)
{
    reader *r = my_reader(c);
    int found = 0;
    pthread_mutex_lock(&r->mu);
    sqlite3_bind_text(r->sel, 1, key, -1, SQLITE_TRANSIENT);
    int rc = sqlite3_step(r->sel);
    if (rc == SQLITE_ROW) {
        const void *v = sqlite3_column_blob(r->sel, 0);
        int n = sqlite3_column_bytes(r->sel, 0);
        *blob = malloc(n > 0 ? (size_t)n : 1);
        if (*blob) {
            if (n > 0) memcpy(*blob, v, (size_t)n);
            *len = (size_t)n;
            found = 1;
        }
    } else if (rc != SQLITE_DONE) {
        log_runtime_error(c, r->db, "SELECT");
    }
    sqlite3_reset(r->sel);
    sqlite3_clear_bindings(r->sel);
    pthread_mutex_unlock(&r->mu);
    return found;
}

/* pd_cache_get: see cache.h.  Queue first, then SQLite (see the top). */
int pd_cache_get(pd_cache *c, const char *key, void **blob, size_t *len)
{
    uint64_t h = fnv1a(key);
    *blob = NULL;
    *len = 0;
    int hit = known_maybe(c, h) &&
              (queue_get(c, key, h, blob, len) || db_get(c, key, blob, len));
    atomic_fetch_add(hit ? &c->hits : &c->misses, 1);
    return hit;
}

/* pd_cache_put: see cache.h. */
void pd_cache_put(pd_cache *c, const char *key, const void *blob, size_t len)
{
    size_t kl = strlen(key);
    entry e = {fnv1a(key), malloc(kl + 1 + len), NULL, len};
    if (!e.key) goto drop;
    memcpy(e.key, key, kl + 1);
    e.blob = e.key + kl + 1;
    memcpy(e.blob, blob, len);
    pthread_mutex_lock(&c->qmu);
    if (c->tail - c->head >= QUEUE_CAP || c->stop) {
        pthread_mutex_unlock(&c->qmu);
        goto drop;
    }
    c->queue[c->tail % QUEUE_CAP] = e;
    c->tail++;
    pthread_rwlock_wrlock(&c->known_lk);
    known_insert(c, e.hash);
    pthread_rwlock_unlock(&c->known_lk);
    pthread_cond_signal(&c->qcv);
    pthread_mutex_unlock(&c->qmu);
    return;
drop:
    atomic_fetch_add(&c->dropped, 1);
    free(e.key);
}

/* pd_cache_flush: see cache.h. */
int pd_cache_flush(pd_cache *c, int timeout_ms)
{
    struct timespec deadline;
    clock_gettime(CLOCK_REALTIME, &deadline);
    deadline.tv_sec += timeout_ms / 1000;
    deadline.tv_nsec += (long)(timeout_ms % 1000) * 1000000L;
    if (deadline.tv_nsec >= 1000000000L) {
        deadline.tv_sec++;
        deadline.tv_nsec -= 1000000000L;
    }
    int rc = 0;
    pthread_mutex_lock(&c->qmu);
    size_t target = c->tail;
    while (c->head < target && rc == 0)
        if (pthread_cond_timedwait(&c->donecv, &c->qmu, &deadline) != 0) rc = -1;
    if (c->head >= target) rc = 0;
    pthread_mutex_unlock(&c->qmu);
    return rc;
}

/* pd_cache_get_stats: see cache.h. */
void pd_cache_get_stats(pd_cache *c, pd_cache_stats *s)
{
    s->hits = atomic_load(&c->hits);
    s->misses = atomic_load(&c->misses);
    s->stored = atomic_load(&c->stored);
    s->dropped = atomic_load(&c->dropped);
    s->errors = atomic_load(&c->errors);
}
