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
#include "canon.h"

#define PD_STR2(x) #x
#define PD_STR(x) PD_STR2(x)

/* Pending puts; beyond this they are dropped.  16384: ~0.3 s of misses at
 * the benchmark's rate (4096 dropped a few thousand when a checkpoint held
 * the writer up). */
#define QUEUE_CAP 16384
#define INS_ROWS 16 /* rows per INSERT statement in a full group */
/* The writer lets puts gather for 10 ms: at ~25k misses/s that is ~250 rows
 * per transaction; with 2 ms the writer thread cost 4.1 us of CPU per miss
 * (BEGIN/COMMIT, WAL page writes), 14 % of a miss, on the cores the workers
 * need. */
#define BATCH_DELAY_NS 10000000L
/* Keys indexed in memory (16 bytes a slot, at most 7/10 full: <= 128 MiB at
 * the limit, 192 MiB while the table grows to it).  Beyond it new results are not stored (counted as dropped). */
#define KNOWN_MAX (4u << 20)
/* The recently-hit map: HOT_SLOTS direct-mapped slots holding a copy of a
 * key and its value, for values of at most HOT_VALUE_MAX bytes (a /force
 * result is 160), so a repeated hit skips the SELECT.  Bounded: at most
 * HOT_SLOTS * (PD_KEY_MAX + HOT_VALUE_MAX) bytes, ~5 MiB. */
#define HOT_SLOTS 2048u
#define HOT_VALUE_MAX 2048u

/* The file format: PRAGMA user_version.  0 with a table "cache" is format 1
 * (key TEXT PRIMARY KEY ... WITHOUT ROWID), migrated row for row at open;
 * newer than this daemon's: not used (the daemon computes without it). */
#define CACHE_FORMAT 2

typedef struct {
    uint64_t hash;
    char *key;  /* one allocation: the key, its NUL, then the value */
    void *blob; /* points into key's allocation */
    size_t len;
    int64_t id; /* the row id, once inserted (writer only) */
} entry;

typedef struct {
    pthread_mutex_t mu;
    sqlite3 *db;
    sqlite3_stmt *sel;
} reader;

typedef struct {
    uint64_t hash; /* 0 = empty */
    int64_t id;    /* the row of the key; 0 = queued, not yet committed */
} slot;

typedef struct {
    uint64_t hash;
    size_t klen, vlen;
    char *kv; /* klen bytes of key, then vlen bytes of value; NULL = empty */
} hot_slot;

struct pd_cache {
    char *path;
    int nreaders;
    reader *readers;
    atomic_int next_reader;

    sqlite3 *wdb;
    sqlite3_stmt *ins, *insn, *begin, *commit;
    pthread_t writer;
    int writer_started;

    pthread_mutex_t qmu;
    pthread_cond_t qcv;   /* signalled on put and on stop */
    pthread_cond_t donecv; /* signalled after each committed batch */
    entry queue[QUEUE_CAP];
    size_t head, tail; /* monotonic; [head, tail) pending */
    int stop;

    /* The index: the 64-bit hash of every key in the file or the queue ->
     * its row id (open addressing).  The table results(id INTEGER PRIMARY
     * KEY, key, value) has no index of its own: rows are appended in id
     * order, so a batch of inserts dirties a few pages at the end of the
     * B-tree instead of one random page per row (a keyed table of ~1.7 M
     * random keys cost the writer ~2.5 us a row in WAL page writes).  A
     * lookup reads the row by id and compares the FULL key, so a hash
     * collision is only a miss, never a wrong answer.  A key not in the
     * index is a certain miss (keys written by ANOTHER process after we
     * opened are not in it, so they are recomputed: never wrong). */
    pthread_rwlock_t known_lk;
    slot *known, *old; /* old: the table being moved into known (growing) */
    size_t known_cap, known_n, old_cap, mig;
    int known_full; /* no more keys can be added (limit or no memory) */

    pthread_mutex_t hot_mu;
    hot_slot *hot;

    atomic_uint_fast64_t hits, misses, stored, dropped, errors;
    atomic_int logged; /* one log line for runtime SQLite errors */
};

/* key_hash: a 64-bit hash of the n bytes of key s, 8 bytes a step (the
 * index lives in memory only, so the hash need not be stable across
 * builds); fnv1a, byte by byte, was a chain of ~110 dependent multiplies. */
static uint64_t key_hash(const char *s, size_t n)
{
    uint64_t h = 0x9e3779b97f4a7c15ull ^ (uint64_t)n, w;
    for (; n >= 8; s += 8, n -= 8) {
        memcpy(&w, s, 8);
        h = (h ^ w) * 0xff51afd7ed558ccdull;
        h ^= h >> 32;
    }
    w = 0;
    memcpy(&w, s, n);
    h = (h ^ w) * 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 29;
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 32;
    return h ? h : 1; /* 0 marks an empty slot */
}

/* find_in: the slot of h in tab (cap slots, a power of 2), or the empty
 * slot where it would go. */
static slot *find_in(slot *tab, size_t cap, uint64_t h)
{
    size_t j = (size_t)h & (cap - 1);
    while (tab[j].hash && tab[j].hash != h) j = (j + 1) & (cap - 1);
    return &tab[j];
}

/* known_slot: the slot holding h, in the table or (while it grows) the old
 * one, or NULL (caller holds the lock). */
static slot *known_slot(const pd_cache *c, uint64_t h)
{
    if (c->known_cap) {
        slot *s = find_in(c->known, c->known_cap, h);
        if (s->hash) return s;
    }
    if (c->old) {
        slot *s = find_in(c->old, c->old_cap, h);
        if (s->hash) return s;
    }
    return NULL;
}

/* migrate: move up to k more slots of the old table into the new one; free
 * the old one when done.  The table grows INCREMENTALLY: rehashing 1.5 M
 * keys at once stalled the worker that happened to add one for ~85 ms (the
 * benchmark's /force-miss p99 went from 5 to 19-74 ms).  A key is in
 * exactly one of the two tables (known_add looks in both before adding). */
static void migrate(pd_cache *c, size_t k)
{
    for (; c->old && k && c->mig < c->old_cap; c->mig++, k--) {
        const slot *o = &c->old[c->mig];
        if (!o->hash) continue;
        slot *t = find_in(c->known, c->known_cap, o->hash);
        if (!t->hash) *t = *o;
    }
    if (c->old && c->mig == c->old_cap) {
        free(c->old);
        c->old = NULL;
        c->old_cap = c->mig = 0;
    }
}

/* known_add: make sure h is in the index (caller holds the write lock);
 * set its id when id != 0.  Grows the table at 7/10 load, moving 16 old
 * slots per call (done long before the new table is 7/10 full).  Returns
 * 0, or -1 if h is absent and cannot be added (then known_full is set). */
static int known_add(pd_cache *c, uint64_t h, int64_t id)
{
    slot *s = known_slot(c, h);
    if (s) {
        if (id) s->id = id;
        return 0;
    }
    if (c->known_full) return -1;
    if (c->known_n >= KNOWN_MAX) {
        c->known_full = 1;
        return -1;
    }
    migrate(c, 16);
    if (c->old && 10 * (c->known_n + 1) > 7 * c->known_cap) migrate(c, (size_t)-1);
    if (10 * (c->known_n + 1) > 7 * c->known_cap) {
        size_t cap = c->known_cap ? c->known_cap * 2 : 4096;
        slot *t = calloc(cap, sizeof *t);
        if (!t) {
            c->known_full = 1;
            return -1;
        }
        c->old = c->known;
        c->old_cap = c->known_cap;
        c->mig = 0;
        c->known = t;
        c->known_cap = cap;
        if (!c->old_cap) {
            free(c->old);
            c->old = NULL;
        }
        migrate(c, 16);
    }
    s = find_in(c->known, c->known_cap, h);
    s->hash = h;
    s->id = id;
    c->known_n++;
    return 0;
}

/* known_lookup: 0 if h is certainly not stored; else 1, with the row id in
 * *id (0 while the key is only queued). */
static int known_lookup(pd_cache *c, uint64_t h, int64_t *id)
{
    pthread_rwlock_rdlock(&c->known_lk);
    const slot *s = known_slot(c, h);
    *id = s ? s->id : 0;
    pthread_rwlock_unlock(&c->known_lk);
    return s != NULL;
}

/* known_load: fill the index from the file's rows (at open). */
static void known_load(pd_cache *c)
{
    sqlite3_stmt *st = NULL;
    if (sqlite3_prepare_v2(c->wdb, "SELECT id, key FROM results", -1, &st, NULL) != SQLITE_OK) {
        c->known_full = 1;
        return;
    }
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        const char *k = (const char *)sqlite3_column_text(st, 1);
        int kl = sqlite3_column_bytes(st, 1);
        if (k && known_add(c, key_hash(k, (size_t)kl), sqlite3_column_int64(st, 0)) != 0) {
            fprintf(stderr, "pendulard: cache %s: more than %u entries; the rest are not used\n",
                    c->path, KNOWN_MAX);
            break;
        }
    }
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
 * logs on failure.  create: also set WAL (the schema is set_schema's). */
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
        "PRAGMA cache_size=-16384;";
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

/* int_query: the integer of a one-row query, or -1 on error. */
static long long int_query(sqlite3 *db, const char *sql)
{
    sqlite3_stmt *st = NULL;
    long long v = -1;
    if (sqlite3_prepare_v2(db, sql, -1, &st, NULL) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
        v = sqlite3_column_int64(st, 0);
    sqlite3_finalize(st);
    return v;
}

/* set_schema: create the format-CACHE_FORMAT table, or check it, or migrate
 * a format-1 file (every row kept: its keys are the same text), in one
 * transaction.  Returns 0, or -1 after logging (the file is then not used;
 * a file of a NEWER format is left untouched). */
static int set_schema(sqlite3 *db, const char *path)
{
    char *msg = NULL;
    if (sqlite3_exec(db, "BEGIN IMMEDIATE", NULL, NULL, &msg) != SQLITE_OK) goto err;
    long long v = int_query(db, "PRAGMA user_version");
    long long old = int_query(
        db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'cache'");
    if (v < 0 || old < 0) goto err;
    if (v != 0 && v != CACHE_FORMAT) {
        sqlite3_exec(db, "ROLLBACK", NULL, NULL, NULL);
        fprintf(stderr,
                "pendulard: cache %s has format %lld, this daemon reads %d; running without "
                "a cache (the file is left as it is)\n",
                path, v, CACHE_FORMAT);
        return -1;
    }
    if (sqlite3_exec(db,
                     "CREATE TABLE IF NOT EXISTS results(id INTEGER PRIMARY KEY, "
                     "key TEXT NOT NULL, value BLOB NOT NULL);",
                     NULL, NULL, &msg) != SQLITE_OK)
        goto err;
    if (v == 0 && old > 0) {
        if (sqlite3_exec(db, "INSERT INTO results(key, value) SELECT key, value FROM cache;",
                         NULL, NULL, &msg) != SQLITE_OK)
            goto err;
        long long n = (long long)sqlite3_changes64(db);
        if (sqlite3_exec(db, "DROP TABLE cache;", NULL, NULL, &msg) != SQLITE_OK) goto err;
        fprintf(stderr, "pendulard: cache %s: %lld entries migrated from format 1 to %d\n", path,
                n, CACHE_FORMAT);
    }
    if (v != CACHE_FORMAT &&
        sqlite3_exec(db, "PRAGMA user_version = " PD_STR(CACHE_FORMAT), NULL, NULL, &msg) !=
            SQLITE_OK)
        goto err;
    if (sqlite3_exec(db, "COMMIT", NULL, NULL, &msg) != SQLITE_OK) goto err;
    return 0;
err:
    fprintf(stderr, "pendulard: cache %s unusable (%s); running without a cache\n", path,
            msg ? msg : sqlite3_errmsg(db));
    sqlite3_free(msg);
    sqlite3_exec(db, "ROLLBACK", NULL, NULL, NULL);
    return -1;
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
    for (size_t i = from; i != to;) {
        /* INS_ROWS rows per statement where there are that many left: the
         * per-statement cost (step, reset, bind) was most of a row's. */
        size_t k = to - i >= INS_ROWS ? INS_ROWS : 1;
        sqlite3_stmt *st = k == INS_ROWS ? c->insn : c->ins;
        for (size_t j = 0; j < k; j++) {
            entry *e = &c->queue[(i + j) % QUEUE_CAP];
            sqlite3_bind_text(st, (int)(2 * j + 1), e->key, -1, SQLITE_STATIC);
            sqlite3_bind_blob(st, (int)(2 * j + 2), e->blob, (int)e->len, SQLITE_STATIC);
        }
        int rc = sqlite3_step(st);
        sqlite3_reset(st);
        sqlite3_clear_bindings(st);
        if (rc != SQLITE_DONE) {
            log_runtime_error(c, c->wdb, "INSERT");
            sqlite3_exec(c->wdb, "ROLLBACK", NULL, NULL, NULL);
            return 0;
        }
        /* The rows of one statement get consecutive ids, the last one's
         * last (max + 1 each; we hold the write lock).  Were that ever not
         * so, the full-key compare of a lookup makes it a miss. */
        int64_t last = sqlite3_last_insert_rowid(c->wdb);
        for (size_t j = 0; j < k; j++)
            c->queue[(i + j) % QUEUE_CAP].id = last - (int64_t)(k - 1 - j);
        i += k;
        n += k;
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
        /* Committed rows get their ids in the index BEFORE they leave the
         * queue, so a reader that no longer finds one in the queue finds
         * its id (see pd_cache_get). */
        if (n) {
            pthread_rwlock_wrlock(&c->known_lk);
            for (size_t i = from; i != to; i++) {
                entry *e = &c->queue[i % QUEUE_CAP];
                if (e->id > 0) known_add(c, e->hash, e->id);
            }
            pthread_rwlock_unlock(&c->known_lk);
        }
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
    c->hot = calloc(HOT_SLOTS, sizeof *c->hot);
    pthread_mutex_init(&c->hot_mu, NULL);
    if (!c->hot) goto err;
    c->wdb = open_conn(path, 1, 5000);
    if (!c->wdb || set_schema(c->wdb, path) != 0) goto err;
    char insn_sql[64 + 6 * INS_ROWS] = "INSERT INTO results(key, value) VALUES(?,?)";
    for (int j = 1; j < INS_ROWS; j++) strcat(insn_sql, ",(?,?)");
    if (sqlite3_prepare_v2(c->wdb, "INSERT INTO results(key, value) VALUES(?1, ?2)",
                           -1, &c->ins, NULL) != SQLITE_OK ||
        sqlite3_prepare_v2(c->wdb, insn_sql, -1, &c->insn, NULL) != SQLITE_OK ||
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
        if (sqlite3_prepare_v2(r->db, "SELECT key, value FROM results WHERE id = ?1", -1, &r->sel,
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
    sqlite3_finalize(c->insn);
    sqlite3_finalize(c->begin);
    sqlite3_finalize(c->commit);
    sqlite3_close(c->wdb); /* the last close checkpoints and removes the WAL */
    pthread_mutex_destroy(&c->qmu);
    pthread_rwlock_destroy(&c->known_lk);
    free(c->known);
    free(c->old);
    for (size_t i = 0; c->hot && i < HOT_SLOTS; i++) free(c->hot[i].kv);
    free(c->hot);
    pthread_mutex_destroy(&c->hot_mu);
    pthread_cond_destroy(&c->qcv);
    pthread_cond_destroy(&c->donecv);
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

/* hot_get: look key (kl bytes, hash h) up in the recently-hit map; the full
 * key is compared.  Returns 1 on a hit (value copied out). */
static int hot_get(pd_cache *c, const char *key, size_t kl, uint64_t h, void **blob, size_t *len)
{
    int found = 0;
    hot_slot *s = &c->hot[h & (HOT_SLOTS - 1)];
    pthread_mutex_lock(&c->hot_mu);
    if (s->kv && s->hash == h && s->klen == kl && memcmp(s->kv, key, kl) == 0) {
        *blob = copy_out(s->kv + kl, s->vlen);
        if (*blob) {
            *len = s->vlen;
            found = 1;
        }
    }
    pthread_mutex_unlock(&c->hot_mu);
    return found;
}

/* hot_put: remember (key, value) in the recently-hit map (small values). */
static void hot_put(pd_cache *c, const char *key, size_t kl, uint64_t h, const void *v,
                    size_t vl)
{
    if (vl > HOT_VALUE_MAX) return;
    char *kv = malloc(kl + vl + 1);
    if (!kv) return;
    memcpy(kv, key, kl);
    if (vl) memcpy(kv + kl, v, vl);
    hot_slot *s = &c->hot[h & (HOT_SLOTS - 1)];
    pthread_mutex_lock(&c->hot_mu);
    char *old = s->kv;
    s->hash = h;
    s->klen = kl;
    s->vlen = vl;
    s->kv = kv;
    pthread_mutex_unlock(&c->hot_mu);
    free(old);
}

/* my_reader: this thread's reader connection (assigned round-robin on the
 * thread's first call, so each worker of a pool of nreaders has its own). */
static reader *my_reader(pd_cache *c)
{
    static _Thread_local int idx = -1;
    if (idx < 0) idx = atomic_fetch_add(&c->next_reader, 1);
    return &c->readers[idx % c->nreaders];
}

/* db_get: read row id; a hit only if its key is key (kl bytes), so a hash
 * collision is a miss.  Returns 1 on a hit (value copied out). */
static int db_get(pd_cache *c, int64_t id, const char *key, size_t kl, uint64_t h, void **blob,
                  size_t *len)
{
    reader *r = my_reader(c);
    int found = 0;
    pthread_mutex_lock(&r->mu);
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
                hot_put(c, key, kl, h, v, n);
            }
        }
    } else if (rc != SQLITE_DONE) {
        log_runtime_error(c, r->db, "SELECT");
    }
    sqlite3_reset(r->sel);
    pthread_mutex_unlock(&r->mu);
    return found;
}

/* lookup: the index, then the queue or the recently-hit map, then SQLite.
 * An id of 0 means "queued": the writer sets the id in the index before it
 * removes the entry from the queue, so if the queue no longer has it, a
 * second look at the index has its id. */
static int lookup(pd_cache *c, const char *key, void **blob, size_t *len)
{
    size_t kl = strlen(key);
    uint64_t h = key_hash(key, kl);
    int64_t id;
    if (!known_lookup(c, h, &id)) return 0;
    if (id == 0) {
        if (queue_get(c, key, h, blob, len)) return 1;
        known_lookup(c, h, &id);
        if (id == 0) return 0; /* its commit failed */
    }
    return hot_get(c, key, kl, h, blob, len) || db_get(c, id, key, kl, h, blob, len) ||
           queue_get(c, key, h, blob, len); /* a hash collision with a queued key */
}

/* pd_cache_get: see cache.h. */
int pd_cache_get(pd_cache *c, const char *key, void **blob, size_t *len)
{
    *blob = NULL;
    *len = 0;
    int hit = lookup(c, key, blob, len);
    atomic_fetch_add(hit ? &c->hits : &c->misses, 1);
    return hit;
}

/* pd_cache_put: see cache.h. */
void pd_cache_put(pd_cache *c, const char *key, const void *blob, size_t len)
{
    size_t kl = strlen(key);
    entry e = {key_hash(key, kl), malloc(kl + 1 + len), NULL, len, 0};
    if (!e.key) goto drop;
    memcpy(e.key, key, kl + 1);
    e.blob = e.key + kl + 1;
    memcpy(e.blob, blob, len);
    pthread_mutex_lock(&c->qmu);
    if (c->tail - c->head >= QUEUE_CAP || c->stop) {
        pthread_mutex_unlock(&c->qmu);
        goto drop;
    }
    pthread_rwlock_wrlock(&c->known_lk);
    int added = known_add(c, e.hash, 0);
    pthread_rwlock_unlock(&c->known_lk);
    if (added != 0) { /* the index is full: the row could never be found */
        pthread_mutex_unlock(&c->qmu);
        goto drop;
    }
    c->queue[c->tail % QUEUE_CAP] = e;
    c->tail++;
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
