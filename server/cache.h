/*
 * cache.h — the SQLite result cache of pendulard, made of three parts:
 *   cache_index.h  hash of each key -> its row id, in memory (bounded);
 *   cache_hot.h    a bounded recently-hit map of small values;
 *   cache.c        the store: the file, reader connections, a queue of
 *                  pending puts and the writer thread that commits them.
 *
 * One table, results(id INTEGER PRIMARY KEY, key TEXT, value BLOB), rows
 * appended in id order.  A lookup finds the row id in the index, reads the
 * row and compares the FULL key, so a hash collision is a miss, never a
 * wrong answer.  WAL mode, synchronous=NORMAL (FULL with durable), a busy
 * timeout; one reader connection per worker thread, ONE writer connection
 * owned by the writer thread.  Puts are write-behind: pd_cache_put copies
 * the entry into a bounded queue and returns; the writer commits the queue
 * in batches (one transaction per ~10 ms).  Entries stay visible to
 * pd_cache_get while queued.  When the queue is full an entry is dropped
 * (counted): the cache is an optimisation, never a source of failure.
 * With durable set, a put returns only after the transaction holding it is
 * committed with synchronous=FULL (no batching delay).
 *
 * The cache never adopts a file that is not its own.  At open, before
 * anything is written (journal mode included), the file is inspected: an
 * empty database is set up; format 2 (user_version 2, exactly the table
 * results as this daemon creates it) is used; format 1 (user_version 0,
 * only the table cache(key, value)) is migrated row for row; anything else
 * (other tables, another schema, another user_version, not a database) is
 * left byte for byte as it was and the cache is not used.  A file of ours
 * that fails PRAGMA quick_check, or whose rows cannot all be read, is left
 * alone the same way (the operator moves it aside; a new one is created
 * next start).  While running, the writer checks every second and after
 * every batch that the path still names the file it opened (device and
 * inode): a deleted or replaced file stops the storing, with one log line
 * (pd_cache_problem says why); lookups go on from the open file.
 * A value the caller cannot decode is reported with pd_cache_reject: the
 * row is deleted, the lookup counted as an error, not a hit.
 */
#ifndef PD_CACHE_H
#define PD_CACHE_H

#include <stddef.h>
#include <stdint.h>

typedef struct pd_cache pd_cache;

typedef struct {
    uint64_t hits, misses; /* pd_cache_get outcomes (rejected values: misses) */
    uint64_t stored;       /* rows committed */
    uint64_t dropped;      /* puts dropped (queue full, a failed commit, detached) */
    uint64_t errors;       /* SQLite errors and rejected values */
} pd_cache_stats;

typedef struct {
    int nreaders; /* worker threads that will call pd_cache_get (>= 1) */
    int durable;  /* 1: pd_cache_put returns after its commit (synchronous=FULL) */
} pd_cache_config;

/* pd_cache_open_with: open (creating if needed) the cache at path.  Returns
 * NULL if the file is not used, with the reason in why (one phrase, e.g.
 * "not a pendulard cache: it has other tables (foo)"); logs nothing except
 * a migration. */
pd_cache *pd_cache_open_with(const char *path, const pd_cache_config *cfg, char *why,
                             size_t whylen);

/* pd_cache_open: pd_cache_open_with for nreaders workers, not durable; on
 * failure logs "pendulard: cache PATH not used (WHY); running without a
 * cache" to stderr and returns NULL. */
pd_cache *pd_cache_open(const char *path, int nreaders);

/* pd_cache_close: commit what is queued, stop the writer, close every
 * connection and free c.  NULL is a no-op. */
void pd_cache_close(pd_cache *c);

/* pd_cache_get: look key up.  On a hit returns 1 and a malloc'd copy of the
 * value in *blob (caller frees) with its length in *len; on a miss or any
 * error returns 0.  Thread-safe. */
int pd_cache_get(pd_cache *c, const char *key, void **blob, size_t *len);

/* pd_cache_reject: the value pd_cache_get just returned for key cannot be
 * decoded: delete its row, forget it, count the lookup as an error and a
 * miss instead of a hit.  Thread-safe. */
void pd_cache_reject(pd_cache *c, const char *key);

/* pd_cache_get_many: pd_cache_get of n keys at once (a NULL key is a miss
 * and counted as one): hit[i] is 1 with a malloc'd copy of the value in
 * blob[i] (caller frees) and its length in len[i], else 0 with blob[i]
 * NULL.  Those not in memory are read in one SQLite read transaction.
 * Thread-safe. */
void pd_cache_get_many(pd_cache *c, size_t n, const char *const *keys, void **blob, size_t *len,
                       int *hit);

/* pd_cache_put: queue (key, value) for storage; both are copied.  Never
 * blocks on SQLite unless durable (then waits, at most 10 s, for the
 * commit).  Thread-safe. */
void pd_cache_put(pd_cache *c, const char *key, const void *blob, size_t len);

/* pd_cache_put_wait: pd_cache_put, but when the queue is full it waits (at
 * most 10 s) for the writer to make room instead of dropping the put: for a
 * scene, whose tens of thousands of misses come faster than commits and
 * must all be stored for its repeat to hit.  Thread-safe. */
void pd_cache_put_wait(pd_cache *c, const char *key, const void *blob, size_t len);

/* pd_cache_flush: wait (at most timeout_ms) until everything queued so far
 * is committed.  Returns 0 if it was, -1 on timeout. */
int pd_cache_flush(pd_cache *c, int timeout_ms);

/* pd_cache_get_stats: a snapshot of the counters. */
void pd_cache_get_stats(pd_cache *c, pd_cache_stats *s);

/* pd_cache_problem: NULL while the cache works; else a static phrase saying
 * why results are no longer stored (the file was deleted or replaced). */
const char *pd_cache_problem(pd_cache *c);

#endif
