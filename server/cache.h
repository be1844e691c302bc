/*
 * cache.h — the SQLite result cache of pendulard.
 *
 * One table, results(id INTEGER PRIMARY KEY, key TEXT, value BLOB), rows
 * appended in id order, and an in-memory index from a 64-bit hash of each
 * key to its row id (built at open from the file, bounded to 4 M keys; past
 * that new results are not stored, counted as dropped).  A lookup reads the
 * row by id and compares the full key, so a hash collision is a miss, never
 * a wrong answer.  A small recently-hit map (full keys compared; values of
 * at most 2 KiB, ~5 MiB in all) lets a repeated hit skip SQLite.  WAL mode
 * with synchronous=NORMAL and a busy timeout.  Connections: one reader
 * connection per worker thread (each thread is given its own on first use;
 * each has its own prepared SELECT and a mutex that is in practice never
 * contended), and ONE writer connection owned by a writer thread.  Puts are
 * write-behind: pd_cache_put copies the entry into a bounded in-memory queue
 * and returns; the writer commits the queue in batches (one transaction per
 * batch, so a miss costs a few microseconds instead of a ~40 us commit).
 * Entries stay visible to pd_cache_get while queued, so a request that
 * follows a miss always hits.  When the queue is full an entry is dropped
 * (counted): the cache is an optimisation, never a source of failure.
 *
 * File format: PRAGMA user_version 2.  A format-1 file (user_version 0, the
 * table cache(key TEXT PRIMARY KEY, value BLOB) WITHOUT ROWID, the same key
 * text) is migrated at open, every row kept; a file of any other format is
 * left untouched and the daemon runs without a cache (one log line).
 *
 * Any SQLite error degrades to "miss" or "not stored" with one log line; a
 * file that cannot be opened as a database makes pd_cache_open return NULL
 * and the daemon runs without a cache.
 */
#ifndef PD_CACHE_H
#define PD_CACHE_H

#include <stddef.h>
#include <stdint.h>

typedef struct pd_cache pd_cache;

typedef struct {
    uint64_t hits, misses; /* pd_cache_get outcomes */
    uint64_t stored;       /* rows committed */
    uint64_t dropped;      /* puts dropped (queue full, or a failed commit) */
    uint64_t errors;       /* SQLite errors seen */
} pd_cache_stats;

/* pd_cache_open: open (creating if needed) the cache at path for up to
 * nreaders worker threads (nreaders >= 1).  Returns NULL, after logging the
 * reason to stderr, if the file cannot be used. */
pd_cache *pd_cache_open(const char *path, int nreaders);

/* pd_cache_close: commit what is queued, stop the writer, close every
 * connection and free c.  NULL is a no-op. */
void pd_cache_close(pd_cache *c);

/* pd_cache_get: look key up.  On a hit returns 1 and a malloc'd copy of the
 * value in *blob (caller frees) with its length in *len; on a miss or any
 * error returns 0.  Thread-safe. */
int pd_cache_get(pd_cache *c, const char *key, void **blob, size_t *len);

/* pd_cache_put: queue (key, value) for storage; both are copied.  Never
 * blocks on SQLite.  Thread-safe. */
void pd_cache_put(pd_cache *c, const char *key, const void *blob, size_t len);

/* pd_cache_flush: wait (at most timeout_ms) until everything queued so far
 * is committed.  Returns 0 if it was, -1 on timeout. */
int pd_cache_flush(pd_cache *c, int timeout_ms);

/* pd_cache_get_stats: a snapshot of the counters. */
void pd_cache_get_stats(pd_cache *c, pd_cache_stats *s);

#endif
