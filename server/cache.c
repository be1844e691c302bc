/*
 * cache.c — the store of cache.h: the file's inspection and setup, reader
 * connections per worker, a queue of not-yet-committed puts (which readers
 * consult, so a put is visible at once) and the batching writer thread.
 *
 * Ordering argument for "a put is always visible": the writer removes a
 * batch from the queue only AFTER its COMMIT and after setting the rows' ids
 * in the index, and a reader that finds no id looks in the queue first and
 * then in the index again.  So an entry is, at every instant, in the queue
 * or committed with its id indexed, and the reader sees it in one of them.
 */
#include <pthread.h>
#include <sqlite3.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "cache.h"
#include "cache_hot.h"
#include "cache_index.h"

#define PD_STR2(x) #x
#define PD_STR(x) PD_STR2(x)

/* Pending puts; beyond this they are dropped (a scene's wait for room,
 * pd_cache_put_wait).  16384 was ~0.3 s of /force misses at the HTTP
 * benchmark's rate (4096 dropped a few thousand when a checkpoint held the
 * writer up); 65536 holds the ~40 000 misses of make bench's 10^5-sphere
 * scene, so its solve does not wait for the writer (first request's solve
 * 0.38 -> 0.26 s).  48 bytes a slot, 3 MiB. */
#define QUEUE_CAP 65536
#define INS_ROWS 16 /* rows per INSERT statement in a full group */
/* The writer lets puts gather for 10 ms: at ~25k misses/s that is ~250 rows
 * per transaction; with 2 ms the writer thread cost 4.1 us of CPU per miss
 * (BEGIN/COMMIT, WAL page writes), 14 % of a miss.  Durable: no delay. */
#define BATCH_DELAY_NS 10000000L
/* Keys indexed in memory (16 bytes a slot, at most 7/10 full: <= 128 MiB at
 * the limit).  Beyond it new results are not stored (counted as dropped). */
#define KNOWN_MAX (4u << 20)
/* The recently-hit map: values of at most 2 KiB (a /force result is 160)
 * in 2048 slots, ~5 MiB at most. */
#define HOT_SLOTS 2048u
#define HOT_VALUE_MAX 2048u
/* A durable put waits at most this long for its commit. */
#define DURABLE_WAIT_MS 10000

/* The file format: PRAGMA user_version. */
#define CACHE_FORMAT 2
#define RESULTS_SQL \
    "CREATE TABLE results(id INTEGER PRIMARY KEY, key TEXT NOT NULL, value BLOB NOT NULL)"

typedef struct {
    uint64_t hash;
    char *key;  /* one allocation: the key, its NUL, then the value */
    void *blob; /* points into key's allocation */
    size_t len;
    int64_t id; /* insert: the row id once inserted; delete: the row to delete */
    int del;    /* 1: delete row id if its key is key (a rejected value) */
} entry;

typedef struct {
    pthread_mutex_t mu;
    sqlite3 *db;
    sqlite3_stmt *sel;
} reader;

struct pd_cache {
    char *path;
    pd_cache_config cfg;
    reader *readers;
    atomic_int next_reader;

    sqlite3 *wdb;
    sqlite3_stmt *ins, *insn, *del, *begin, *commit;
    pthread_t writer;
    int writer_started;
    dev_t dev; /* the file opened, to notice it deleted or replaced */
    ino_t ino;
    atomic_int detached;

    pthread_mutex_t qmu;
    pthread_cond_t qcv;    /* signalled on put and on stop */
    pthread_cond_t donecv; /* signalled after each committed batch */
    entry queue[QUEUE_CAP];
    size_t head, tail; /* monotonic; [head, tail) pending */
    int stop;

    pd_index *index;
    pd_hot *hot;

    atomic_uint_fast64_t found, missed, rejected, stored, dropped, errors;
    atomic_int logged; /* one log line for runtime SQLite errors */
};

/* say: format a reason into why (whylen bytes); returns -1. */
static int say(char *why, size_t whylen, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static int say(char *why, size_t whylen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, whylen, fmt, ap);
    va_end(ap);
    return -1;
}

/* log_runtime_error: count an SQLite error and log the first one. */
static void log_runtime_error(pd_cache *c, sqlite3 *db, const char *what)
{
    atomic_fetch_add(&c->errors, 1);
    if (atomic_exchange(&c->logged, 1) == 0)
        fprintf(stderr, "pendulard: cache %s: %s failed: %s (degrading to no cache for it)\n",
                c->path, what, sqlite3_errmsg(db));
}

/* int_query: the integer of a one-row query in *v.  Returns 0, or -1. */
static int int_query(sqlite3 *db, const char *sql, long long *v)
{
    sqlite3_stmt *st = NULL;
    int rc = -1;
    if (sqlite3_prepare_v2(db, sql, -1, &st, NULL) == SQLITE_OK &&
        sqlite3_step(st) == SQLITE_ROW) {
        *v = sqlite3_column_int64(st, 0);
        rc = 0;
    }
    sqlite3_finalize(st);
    return rc;
}

enum { FILE_NEW, FILE_OURS, FILE_FORMAT1 };

/* inspect: classify the open file without writing to it (reads only: the
 * schema, user_version).  Returns FILE_NEW / FILE_OURS / FILE_FORMAT1, or
 * -1 with the reason in why. */
static int inspect(sqlite3 *db, char *why, size_t whylen)
{
    long long v;
    if (int_query(db, "PRAGMA user_version", &v) != 0)
        return say(why, whylen, "not readable as an SQLite database: %s", sqlite3_errmsg(db));
    sqlite3_stmt *st = NULL;
    if (sqlite3_prepare_v2(db, "SELECT type, name, sql FROM sqlite_master", -1, &st, NULL) !=
        SQLITE_OK)
        return say(why, whylen, "not readable as an SQLite database: %s", sqlite3_errmsg(db));
    int n = 0, results = 0, cache = 0, rc;
    char other[64] = "";
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        const char *type = (const char *)sqlite3_column_text(st, 0);
        const char *name = (const char *)sqlite3_column_text(st, 1);
        const char *sql = (const char *)sqlite3_column_text(st, 2);
        n++;
        if (type && name && strcmp(type, "table") == 0 && strcmp(name, "results") == 0 && sql &&
            strcmp(sql, RESULTS_SQL) == 0)
            results = 1;
        else if (type && name && strcmp(type, "table") == 0 && strcmp(name, "cache") == 0)
            cache = 1;
        else if (!other[0])
            snprintf(other, sizeof other, "%s %s", type ? type : "?", name ? name : "?");
    }
    if (rc != SQLITE_DONE) {
        say(why, whylen, "its schema cannot be read: %s", sqlite3_errmsg(db));
        sqlite3_finalize(st);
        return -1;
    }
    sqlite3_finalize(st);
    if (other[0])
        return say(why, whylen, "not a pendulard cache: it holds %s%s", other,
                   n > 1 ? " among others" : "");
    if (n == 0 && v == 0) return FILE_NEW;
    if (v == CACHE_FORMAT && results && n == 1) return FILE_OURS;
    if (v == 0 && cache && n == 1) {
        sqlite3_stmt *probe = NULL;
        int ok = sqlite3_prepare_v2(db, "SELECT key, value FROM cache LIMIT 0", -1, &probe,
                                    NULL) == SQLITE_OK;
        sqlite3_finalize(probe);
        if (ok) return FILE_FORMAT1;
        return say(why, whylen, "not a pendulard cache: its table cache has no key and value");
    }
    if (v != 0 && v != CACHE_FORMAT)
        return say(why, whylen, "cache format %lld, this daemon reads %d and 1", v,
                   CACHE_FORMAT);
    return say(why, whylen, "not a pendulard cache: user_version %lld with %s", v,
               results ? "an extra table" : cache ? "a table cache" : "no table results");
}

/* quick_check: PRAGMA quick_check of the file.  Returns 0 if it says ok,
 * else -1 with its first complaint in why. */
static int quick_check(sqlite3 *db, char *why, size_t whylen)
{
    sqlite3_stmt *st = NULL;
    int rc = -1;
    if (sqlite3_prepare_v2(db, "PRAGMA quick_check", -1, &st, NULL) != SQLITE_OK)
        return say(why, whylen, "damaged (quick_check: %s)", sqlite3_errmsg(db));
    int s = sqlite3_step(st);
    const char *t = s == SQLITE_ROW ? (const char *)sqlite3_column_text(st, 0) : NULL;
    if (t && strcmp(t, "ok") == 0)
        rc = 0;
    else
        say(why, whylen, "damaged (quick_check: %s)", t ? t : sqlite3_errmsg(db));
    sqlite3_finalize(st);
    return rc;
}

/* setup: journal mode, synchronous, page cache (only on a file that is
 * ours), then the schema in one transaction: create it, or migrate format 1
 * (every row kept: its keys are the same text).  Returns 0, or -1 with the
 * reason in why. */
static int setup(pd_cache *c, int kind, char *why, size_t whylen)
{
    sqlite3 *db = c->wdb;
    char *msg = NULL;
    char sql[160];
    /* A 16 MiB page cache: with the default 2 MiB the writer re-reads
     * B-tree pages once the file outgrows it. */
    snprintf(sql, sizeof sql,
             "PRAGMA journal_mode=WAL; PRAGMA synchronous=%s; PRAGMA cache_size=-16384;",
             c->cfg.durable ? "FULL" : "NORMAL");
    if (sqlite3_exec(db, sql, NULL, NULL, &msg) != SQLITE_OK) goto err;
    if (kind == FILE_OURS) return 0;
    if (sqlite3_exec(db, "BEGIN IMMEDIATE; " RESULTS_SQL ";", NULL, NULL, &msg) != SQLITE_OK)
        goto err;
    if (kind == FILE_FORMAT1) {
        if (sqlite3_exec(db, "INSERT INTO results(key, value) SELECT key, value FROM cache;",
                         NULL, NULL, &msg) != SQLITE_OK)
            goto err;
        long long n = (long long)sqlite3_changes64(db);
        if (sqlite3_exec(db, "DROP TABLE cache;", NULL, NULL, &msg) != SQLITE_OK) goto err;
        fprintf(stderr, "pendulard: cache %s: %lld entries migrated from format 1 to %d\n",
                c->path, n, CACHE_FORMAT);
    }
    if (sqlite3_exec(db, "PRAGMA user_version = " PD_STR(CACHE_FORMAT) "; COMMIT;", NULL, NULL,
                     &msg) != SQLITE_OK)
        goto err;
    return 0;
err:
    say(why, whylen, "cannot be set up: %s", msg ? msg : sqlite3_errmsg(db));
    sqlite3_free(msg);
    sqlite3_exec(db, "ROLLBACK", NULL, NULL, NULL);
    return -1;
}

/* load_index: fill the index from the file's rows, checking every step.
 * Returns 0, or -1 with the reason in why (a row that cannot be read). */
static int load_index(pd_cache *c, char *why, size_t whylen)
{
    sqlite3_stmt *st = NULL;
    if (sqlite3_prepare_v2(c->wdb, "SELECT id, key FROM results", -1, &st, NULL) != SQLITE_OK)
        return say(why, whylen, "damaged (%s)", sqlite3_errmsg(c->wdb));
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        const char *k = (const char *)sqlite3_column_text(st, 1);
        int kl = sqlite3_column_bytes(st, 1);
        if (k && pd_index_add(c->index, pd_key_hash(k, (size_t)kl), sqlite3_column_int64(st, 0))) {
            fprintf(stderr, "pendulard: cache %s: more than %u entries; the rest are not used\n",
                    c->path, KNOWN_MAX);
            rc = SQLITE_DONE;
            break;
        }
    }
    if (rc != SQLITE_DONE) say(why, whylen, "damaged (reading its rows: %s)", sqlite3_errmsg(c->wdb));
    sqlite3_finalize(st);
    return rc == SQLITE_DONE ? 0 : -1;
}

/* same_file: 1 if c->path still names the file opened. */
static int same_file(const pd_cache *c)
{
    struct stat s;
    return stat(c->path, &s) == 0 && s.st_dev == c->dev && s.st_ino == c->ino;
}

/* check_file: stop storing (once, with a log line) when the file was
 * deleted or replaced. */
static void check_file(pd_cache *c)
{
    if (atomic_load(&c->detached) || same_file(c)) return;
    atomic_store(&c->detached, 1);
    atomic_fetch_add(&c->errors, 1);
    fprintf(stderr,
            "pendulard: cache %s was deleted or replaced while running; results are no longer "
            "stored (restart to use a new file)\n",
            c->path);
}

/* deadline_in: the CLOCK_REALTIME time timeout_ms from now (for
 * pthread_cond_timedwait). */
static struct timespec deadline_in(int timeout_ms)
{
    struct timespec t;
    clock_gettime(CLOCK_REALTIME, &t);
    t.tv_sec += timeout_ms / 1000;
    t.tv_nsec += (long)(timeout_ms % 1000) * 1000000L;
    if (t.tv_nsec >= 1000000000L) {
        t.tv_sec++;
        t.tv_nsec -= 1000000000L;
    }
    return t;
}

/* take_batch: wait for pending entries (or stop), checking the file every
 * second; returns the end of the batch [head, end), equal to head when
 * stopping with nothing left.  Called with qmu held. */
static size_t take_batch(pd_cache *c)
{
    while (!c->stop && c->head == c->tail) {
        struct timespec t = deadline_in(1000);
        if (pthread_cond_timedwait(&c->qcv, &c->qmu, &t) != 0) {
            pthread_mutex_unlock(&c->qmu);
            check_file(c);
            pthread_mutex_lock(&c->qmu);
        }
    }
    if (!c->stop && !c->cfg.durable) {
        /* Let more puts gather so one transaction carries many rows. */
        struct timespec d = {0, BATCH_DELAY_NS};
        pthread_mutex_unlock(&c->qmu);
        nanosleep(&d, NULL);
        pthread_mutex_lock(&c->qmu);
    }
    return c->tail;
}

/* step_reset: step st once, reset it and clear its bindings; returns the
 * step's result code. */
static int step_reset(sqlite3_stmt *st)
{
    int rc = sqlite3_step(st);
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    return rc;
}

/* run_entries: the statements of entries [i, i + k) (k inserts, or one
 * delete).  Returns 0, or -1 after logging. */
static int run_entries(pd_cache *c, size_t i, size_t k)
{
    entry *e = &c->queue[i % QUEUE_CAP];
    if (e->del) {
        sqlite3_bind_int64(c->del, 1, e->id);
        sqlite3_bind_text(c->del, 2, e->key, -1, SQLITE_STATIC);
        if (step_reset(c->del) == SQLITE_DONE) return 0;
        log_runtime_error(c, c->wdb, "DELETE");
        return -1;
    }
    sqlite3_stmt *st = k == INS_ROWS ? c->insn : c->ins;
    for (size_t j = 0; j < k; j++) {
        e = &c->queue[(i + j) % QUEUE_CAP];
        sqlite3_bind_text(st, (int)(2 * j + 1), e->key, -1, SQLITE_STATIC);
        sqlite3_bind_blob(st, (int)(2 * j + 2), e->blob, (int)e->len, SQLITE_STATIC);
    }
    if (step_reset(st) != SQLITE_DONE) {
        log_runtime_error(c, c->wdb, "INSERT");
        return -1;
    }
    /* The rows of one statement get consecutive ids, the last one's last
     * (max + 1 each; we hold the write lock).  Were that ever not so, the
     * full-key compare of a lookup makes it a miss. */
    int64_t last = sqlite3_last_insert_rowid(c->wdb);
    for (size_t j = 0; j < k; j++)
        c->queue[(i + j) % QUEUE_CAP].id = last - (int64_t)(k - 1 - j);
    return 0;
}

/* commit_batch: write entries [from, to) in one transaction (without qmu:
 * producers never touch slots inside [head, tail)).  Returns the rows
 * stored (0 if the transaction failed). */
static size_t commit_batch(pd_cache *c, size_t from, size_t to)
{
    size_t n = 0;
    if (step_reset(c->begin) != SQLITE_DONE) {
        log_runtime_error(c, c->wdb, "BEGIN");
        return 0;
    }
    for (size_t i = from; i != to;) {
        /* INS_ROWS inserts per statement where there are that many in a
         * row: the per-statement cost (step, reset, bind) was most of a
         * row's. */
        size_t k = 0;
        while (k < INS_ROWS && i + k != to && !c->queue[(i + k) % QUEUE_CAP].del) k++;
        if (k == 0) k = 1; /* a delete */
        else if (k < INS_ROWS) k = 1;
        if (run_entries(c, i, k) != 0) {
            sqlite3_exec(c->wdb, "ROLLBACK", NULL, NULL, NULL);
            return 0;
        }
        if (!c->queue[i % QUEUE_CAP].del) n += k;
        i += k;
    }
    if (step_reset(c->commit) != SQLITE_DONE) {
        log_runtime_error(c, c->wdb, "COMMIT");
        sqlite3_exec(c->wdb, "ROLLBACK", NULL, NULL, NULL);
        return 0;
    }
    return n;
}

/* writer_main: the writer thread: batch, commit, index, then dequeue. */
static void *writer_main(void *arg)
{
    pd_cache *c = arg;
    pthread_mutex_lock(&c->qmu);
    for (;;) {
        size_t from = c->head, to = take_batch(c);
        if (from == to) break; /* stopping and drained */
        pthread_mutex_unlock(&c->qmu);
        size_t puts = 0;
        for (size_t i = from; i != to; i++) puts += !c->queue[i % QUEUE_CAP].del;
        size_t n = commit_batch(c, from, to);
        atomic_fetch_add(&c->stored, n);
        atomic_fetch_add(&c->dropped, puts - n);
        /* Committed rows get their ids in the index BEFORE they leave the
         * queue (see the ordering argument at the top). */
        for (size_t i = from; n && i != to; i++) {
            const entry *e = &c->queue[i % QUEUE_CAP];
            if (!e->del && e->id > 0) pd_index_add(c->index, e->hash, e->id);
        }
        check_file(c);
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

/* open_db: a connection to path (created if missing), or NULL with the
 * reason in why. */
static sqlite3 *open_db(const char *path, int busy_ms, char *why, size_t whylen)
{
    sqlite3 *db = NULL;
    if (sqlite3_open_v2(path, &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                        NULL) != SQLITE_OK) {
        say(why, whylen, "cannot be opened: %s", db ? sqlite3_errmsg(db) : "no memory");
        sqlite3_close(db);
        return NULL;
    }
    sqlite3_busy_timeout(db, busy_ms);
    return db;
}

/* prepare_all: the writer's statements and each reader's connection and
 * SELECT.  Returns 0, or -1 with the reason in why. */
static int prepare_all(pd_cache *c, char *why, size_t whylen)
{
    char insn_sql[64 + 6 * INS_ROWS] = "INSERT INTO results(key, value) VALUES(?,?)";
    for (int j = 1; j < INS_ROWS; j++) strcat(insn_sql, ",(?,?)");
    if (sqlite3_prepare_v2(c->wdb, "INSERT INTO results(key, value) VALUES(?1, ?2)", -1, &c->ins,
                           NULL) != SQLITE_OK ||
        sqlite3_prepare_v2(c->wdb, insn_sql, -1, &c->insn, NULL) != SQLITE_OK ||
        sqlite3_prepare_v2(c->wdb, "DELETE FROM results WHERE id = ?1 AND key = ?2", -1, &c->del,
                           NULL) != SQLITE_OK ||
        sqlite3_prepare_v2(c->wdb, "BEGIN", -1, &c->begin, NULL) != SQLITE_OK ||
        sqlite3_prepare_v2(c->wdb, "COMMIT", -1, &c->commit, NULL) != SQLITE_OK)
        return say(why, whylen, "cannot be used: %s", sqlite3_errmsg(c->wdb));
    for (int i = 0; i < c->cfg.nreaders; i++) {
        reader *r = &c->readers[i];
        if (!(r->db = open_db(c->path, 200, why, whylen))) return -1;
        if (sqlite3_prepare_v2(r->db, "SELECT key, value FROM results WHERE id = ?1", -1, &r->sel,
                               NULL) != SQLITE_OK)
            return say(why, whylen, "cannot be read: %s", sqlite3_errmsg(r->db));
    }
    return 0;
}

/* classify: inspect and (when not new) quick-check the file at path through
 * a READ-ONLY connection, so that nothing of a file that is not ours is
 * changed (a read-write close could checkpoint its WAL).  Returns a FILE_
 * kind (FILE_NEW when there is no file yet), or -1 with the reason in why. */
static int classify(const char *path, char *why, size_t whylen)
{
    struct stat s;
    if (stat(path, &s) != 0) return FILE_NEW;
    sqlite3 *db = NULL;
    if (sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX, NULL) !=
        SQLITE_OK) {
        say(why, whylen, "cannot be opened: %s", db ? sqlite3_errmsg(db) : "no memory");
        sqlite3_close(db);
        return -1;
    }
    sqlite3_busy_timeout(db, 5000);
    int kind = inspect(db, why, whylen);
    if (kind > FILE_NEW && quick_check(db, why, whylen) != 0) kind = -1;
    sqlite3_close(db);
    return kind;
}

/* pd_cache_open_with: see cache.h. */
pd_cache *pd_cache_open_with(const char *path, const pd_cache_config *cfg, char *why,
                             size_t whylen)
{
    pd_cache *c = calloc(1, sizeof *c);
    if (!c) {
        say(why, whylen, "out of memory");
        return NULL;
    }
    c->cfg = *cfg;
    if (c->cfg.nreaders < 1) c->cfg.nreaders = 1;
    c->path = strdup(path);
    c->readers = calloc((size_t)c->cfg.nreaders, sizeof *c->readers);
    pthread_mutex_init(&c->qmu, NULL);
    pthread_cond_init(&c->qcv, NULL);
    pthread_cond_init(&c->donecv, NULL);
    for (int i = 0; i < c->cfg.nreaders && c->readers; i++)
        pthread_mutex_init(&c->readers[i].mu, NULL);
    c->index = pd_index_new(KNOWN_MAX);
    c->hot = pd_hot_new(HOT_SLOTS, HOT_VALUE_MAX);
    if (!c->path || !c->readers || !c->index || !c->hot) {
        say(why, whylen, "out of memory");
        goto err;
    }
    int kind = classify(path, why, whylen);
    if (kind < 0 || !(c->wdb = open_db(path, 5000, why, whylen))) goto err;
    if (setup(c, kind, why, whylen) != 0 || load_index(c, why, whylen) != 0 ||
        prepare_all(c, why, whylen) != 0)
        goto err;
    struct stat s;
    if (stat(path, &s) != 0) {
        say(why, whylen, "cannot be found after opening it");
        goto err;
    }
    c->dev = s.st_dev;
    c->ino = s.st_ino;
    if (pthread_create(&c->writer, NULL, writer_main, c) != 0) {
        say(why, whylen, "no writer thread");
        goto err;
    }
    c->writer_started = 1;
    return c;
err:
    pd_cache_close(c);
    return NULL;
}

/* pd_cache_open: see cache.h. */
pd_cache *pd_cache_open(const char *path, int nreaders)
{
    pd_cache_config cfg = {nreaders, 0};
    char why[256];
    pd_cache *c = pd_cache_open_with(path, &cfg, why, sizeof why);
    if (!c) fprintf(stderr, "pendulard: cache %s not used (%s); running without a cache\n", path, why);
    return c;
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
    for (size_t i = c->head; i != c->tail; i++) /* only if the writer never ran */
        free(c->queue[i % QUEUE_CAP].key);
    for (int i = 0; c->readers && i < c->cfg.nreaders; i++) {
        sqlite3_finalize(c->readers[i].sel);
        sqlite3_close(c->readers[i].db);
        pthread_mutex_destroy(&c->readers[i].mu);
    }
    sqlite3_finalize(c->ins);
    sqlite3_finalize(c->insn);
    sqlite3_finalize(c->del);
    sqlite3_finalize(c->begin);
    sqlite3_finalize(c->commit);
    sqlite3_close(c->wdb); /* the last close checkpoints and removes the WAL */
    pthread_mutex_destroy(&c->qmu);
    pthread_cond_destroy(&c->qcv);
    pthread_cond_destroy(&c->donecv);
    pd_index_free(c->index);
    pd_hot_free(c->hot);
    free(c->readers);
    free(c->path);
    free(c);
}

/* copy_out: a malloc'd copy of n bytes (at least 1 allocated). */
static void *copy_out(const void *v, size_t n)
{
    void *p = malloc(n ? n : 1);
    if (p && n) memcpy(p, v, n);
    return p;
}

/* queue_get: look key up among the pending puts (newest first); on a hit
 * copy the value out.  Returns 1 on a hit. */
static int queue_get(pd_cache *c, const char *key, uint64_t h, void **blob, size_t *len)
{
    int found = 0;
    pthread_mutex_lock(&c->qmu);
    for (size_t i = c->tail; i != c->head; i--) {
        entry *e = &c->queue[(i - 1) % QUEUE_CAP];
        if (e->hash == h && strcmp(e->key, key) == 0) {
            if (e->del) break; /* rejected after this point: not found */
            *blob = copy_out(e->blob, e->len);
            if (*blob) {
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
    return &c->readers[idx % c->cfg.nreaders];
}

/* db_get_locked: db_get on reader r, whose mutex the caller holds; the
 * value is kept in the recently-hit map only when keep is set. */
static int db_get_locked(pd_cache *c, reader *r, int64_t id, const char *key, size_t kl,
                         uint64_t h, void **blob, size_t *len, int keep)
{
    int found = 0;
    sqlite3_bind_int64(r->sel, 1, id);
    int rc = sqlite3_step(r->sel);
    if (rc == SQLITE_ROW) {
        const char *k = (const char *)sqlite3_column_text(r->sel, 0);
        size_t n0 = (size_t)sqlite3_column_bytes(r->sel, 0);
        const void *v = sqlite3_column_blob(r->sel, 1);
        size_t n = (size_t)sqlite3_column_bytes(r->sel, 1);
        if (k && n0 == kl && memcmp(k, key, kl) == 0) {
            *blob = copy_out(v, n);
            if (*blob) {
                *len = n;
                found = 1;
                if (keep) pd_hot_put(c->hot, key, kl, h, v, n);
            }
        }
    } else if (rc != SQLITE_DONE) {
        log_runtime_error(c, r->db, "SELECT");
    }
    sqlite3_reset(r->sel);
    return found;
}

/* db_get: read row id; a hit only if its key is key (kl bytes), so a hash
 * collision is a miss.  Returns 1 on a hit (value copied out and kept in
 * the recently-hit map). */
static int db_get(pd_cache *c, int64_t id, const char *key, size_t kl, uint64_t h, void **blob,
                  size_t *len)
{
    reader *r = my_reader(c);
    pthread_mutex_lock(&r->mu);
    int found = db_get_locked(c, r, id, key, kl, h, blob, len, 1);
    pthread_mutex_unlock(&r->mu);
    return found;
}

/* lookup: the index, then the queue or the recently-hit map, then SQLite.
 * An id of 0 means "queued" (see the ordering argument at the top). */
static int lookup(pd_cache *c, const char *key, void **blob, size_t *len)
{
    size_t kl = strlen(key);
    uint64_t h = pd_key_hash(key, kl);
    int64_t id;
    if (!pd_index_lookup(c->index, h, &id)) return 0;
    if (id == 0) {
        if (queue_get(c, key, h, blob, len)) return 1;
        pd_index_lookup(c->index, h, &id);
        if (id == 0) return 0; /* its commit failed, or it was rejected */
    }
    return pd_hot_get(c->hot, key, kl, h, blob, len) || db_get(c, id, key, kl, h, blob, len) ||
           queue_get(c, key, h, blob, len); /* a hash collision with a queued key */
}

/* free_reader: a reader connection, locked: this thread's if it is free,
 * else any free one (a scene's threads are new on each request, so their
 * round-robin readers can coincide with another thread's for a whole
 * batch), else this thread's once it is. */
static reader *free_reader(pd_cache *c)
{
    reader *mine = my_reader(c);
    if (pthread_mutex_trylock(&mine->mu) == 0) return mine;
    for (int i = 0; i < c->cfg.nreaders; i++)
        if (pthread_mutex_trylock(&c->readers[i].mu) == 0) return &c->readers[i];
    pthread_mutex_lock(&mine->mu);
    return mine;
}

/* pd_cache_get_many: see cache.h.  The keys found in memory (the queue,
 * the recently-hit map) are served first; the rest are read from SQLite
 * on this thread's reader in ONE read transaction: a statement outside one
 * takes and drops the WAL read lock (fcntl calls) for itself, which was
 * most of a scene's cost per bridge.  A row committed before its id was
 * indexed is in the transaction's snapshot (see the ordering argument at
 * the top), so batching changes no answer.  What it reads is not put in
 * the recently-hit map: a scene's tens of thousands of keys would evict
 * every hot /force key from its 2048 slots (and each put costs a malloc). */
void pd_cache_get_many(pd_cache *c, size_t n, const char *const *keys, void **blob, size_t *len,
                       int *hit)
{
    size_t in_db = 0;
    for (size_t i = 0; i < n; i++) {
        blob[i] = NULL;
        len[i] = 0;
        hit[i] = 0;
        if (!keys[i]) continue;
        size_t kl = strlen(keys[i]);
        uint64_t h = pd_key_hash(keys[i], kl);
        int64_t id;
        if (!pd_index_lookup(c->index, h, &id)) continue;
        if (id == 0) {
            if (queue_get(c, keys[i], h, &blob[i], &len[i])) {
                hit[i] = 1;
                continue;
            }
            pd_index_lookup(c->index, h, &id);
            if (id == 0) continue;
        }
        if (pd_hot_get(c->hot, keys[i], kl, h, &blob[i], &len[i])) hit[i] = 1;
        else hit[i] = -1, in_db++; /* -1: read below */
    }
    if (in_db) {
        reader *r = free_reader(c);
        int txn = sqlite3_exec(r->db, "BEGIN", NULL, NULL, NULL) == SQLITE_OK;
        for (size_t i = 0; i < n; i++) {
            if (hit[i] != -1) continue;
            size_t kl = strlen(keys[i]);
            uint64_t h = pd_key_hash(keys[i], kl);
            int64_t id;
            hit[i] = pd_index_lookup(c->index, h, &id) && id != 0 &&
                             db_get_locked(c, r, id, keys[i], kl, h, &blob[i], &len[i], 0)
                         ? 1
                         : -2; /* -2: not the row of its hash */
        }
        if (txn) sqlite3_exec(r->db, "COMMIT", NULL, NULL, NULL);
        pthread_mutex_unlock(&r->mu);
    }
    size_t found = 0;
    for (size_t i = 0; i < n; i++) {
        if (hit[i] == -2) /* a hash collision with a queued key */
            hit[i] = queue_get(c, keys[i], pd_key_hash(keys[i], strlen(keys[i])), &blob[i],
                               &len[i]);
        found += hit[i] == 1;
    }
    atomic_fetch_add(&c->found, found);
    atomic_fetch_add(&c->missed, n - found);
}

/* pd_cache_get: see cache.h. */
int pd_cache_get(pd_cache *c, const char *key, void **blob, size_t *len)
{
    *blob = NULL;
    *len = 0;
    int hit = lookup(c, key, blob, len);
    atomic_fetch_add(hit ? &c->found : &c->missed, 1);
    return hit;
}

/* enqueue: append e to the queue (takes its allocation).  Returns the
 * queue position after it, or 0 if the queue is full or stopping (then e
 * is freed and counted as dropped when it is a put).  Caller holds qmu. */
static size_t enqueue(pd_cache *c, entry *e)
{
    if (c->tail - c->head >= QUEUE_CAP || c->stop) {
        if (!e->del) atomic_fetch_add(&c->dropped, 1);
        free(e->key);
        return 0;
    }
    c->queue[c->tail % QUEUE_CAP] = *e;
    c->tail++;
    pthread_cond_signal(&c->qcv);
    return c->tail;
}

/* make_entry: a queue entry holding copies of key and len bytes of blob. */
static int make_entry(entry *e, const char *key, const void *blob, size_t len)
{
    size_t kl = strlen(key);
    memset(e, 0, sizeof *e);
    e->hash = pd_key_hash(key, kl);
    e->key = malloc(kl + 1 + len);
    if (!e->key) return -1;
    memcpy(e->key, key, kl + 1);
    e->blob = e->key + kl + 1;
    if (len) memcpy(e->blob, blob, len);
    e->len = len;
    return 0;
}

/* pd_cache_reject: see cache.h. */
void pd_cache_reject(pd_cache *c, const char *key)
{
    entry e;
    atomic_fetch_add(&c->rejected, 1);
    atomic_fetch_add(&c->errors, 1);
    if (make_entry(&e, key, NULL, 0) != 0) return;
    size_t kl = strlen(key);
    pd_hot_forget(c->hot, key, kl, e.hash);
    /* Find the row, then make the index say "no row" so that no lookup
     * reads it again while its delete waits in the queue. */
    if (!pd_index_lookup(c->index, e.hash, &e.id) || e.id == 0) {
        free(e.key);
        return;
    }
    pd_index_forget_row(c->index, e.hash);
    e.del = 1;
    pthread_mutex_lock(&c->qmu);
    enqueue(c, &e);
    pthread_mutex_unlock(&c->qmu);
}

/* wait_done: wait (at most timeout_ms) until the queue's head reaches
 * target.  Returns 0 if it did, -1 on timeout.  Caller holds qmu. */
static int wait_done(pd_cache *c, size_t target, int timeout_ms)
{
    struct timespec deadline = deadline_in(timeout_ms);
    while (c->head < target)
        if (pthread_cond_timedwait(&c->donecv, &c->qmu, &deadline) != 0) break;
    return c->head >= target ? 0 : -1;
}

/* wait_room: wait (at most timeout_ms) until the queue has room.  Caller
 * holds qmu. */
static void wait_room(pd_cache *c, int timeout_ms)
{
    struct timespec deadline = deadline_in(timeout_ms);
    while (c->tail - c->head >= QUEUE_CAP && !c->stop)
        if (pthread_cond_timedwait(&c->donecv, &c->qmu, &deadline) != 0) break;
}

/* put: pd_cache_put, or with room set pd_cache_put_wait. */
static void put(pd_cache *c, const char *key, const void *blob, size_t len, int room)
{
    entry e;
    if (atomic_load(&c->detached) || make_entry(&e, key, blob, len) != 0) {
        atomic_fetch_add(&c->dropped, 1);
        return;
    }
    /* Indexed (as "queued") before it is queued, so a lookup that follows
     * finds it; the index being full means it could never be found. */
    if (pd_index_add(c->index, e.hash, 0) != 0) {
        atomic_fetch_add(&c->dropped, 1);
        free(e.key);
        return;
    }
    pthread_mutex_lock(&c->qmu);
    if (room) wait_room(c, DURABLE_WAIT_MS);
    size_t pos = enqueue(c, &e);
    if (pos && c->cfg.durable) wait_done(c, pos, DURABLE_WAIT_MS);
    pthread_mutex_unlock(&c->qmu);
}

/* pd_cache_put: see cache.h. */
void pd_cache_put(pd_cache *c, const char *key, const void *blob, size_t len)
{
    put(c, key, blob, len, 0);
}

/* pd_cache_put_wait: see cache.h. */
void pd_cache_put_wait(pd_cache *c, const char *key, const void *blob, size_t len)
{
    put(c, key, blob, len, 1);
}

/* pd_cache_flush: see cache.h. */
int pd_cache_flush(pd_cache *c, int timeout_ms)
{
    pthread_mutex_lock(&c->qmu);
    int rc = wait_done(c, c->tail, timeout_ms);
    pthread_mutex_unlock(&c->qmu);
    return rc;
}

/* pd_cache_get_stats: see cache.h.  A rejected value was counted as found
 * by pd_cache_get: it is moved to the misses here, so the two counters stay
 * monotonic. */
void pd_cache_get_stats(pd_cache *c, pd_cache_stats *s)
{
    uint64_t rej = atomic_load(&c->rejected);
    uint64_t found = atomic_load(&c->found);
    s->hits = found > rej ? found - rej : 0;
    s->misses = atomic_load(&c->missed) + rej;
    s->stored = atomic_load(&c->stored);
    s->dropped = atomic_load(&c->dropped);
    s->errors = atomic_load(&c->errors);
}

/* pd_cache_problem: see cache.h. */
const char *pd_cache_problem(pd_cache *c)
{
    return atomic_load(&c->detached) ? "the cache file was deleted or replaced while running"
                                     : NULL;
}
