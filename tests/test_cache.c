/*
 * test_cache.c — the cache's parts one by one (cache_index, cache_hot) and
 * the store's refusals: a foreign file (other tables, another schema,
 * another format, not a database) left byte for byte as it was, journal
 * mode included; a file with one damaged page left alone and reported; a
 * file deleted while open detected; an undecodable value deleted and
 * counted as an error, never a hit; a durable put committed when it
 * returns; a burst of waiting puts larger than the queue all stored.  Every file is under /tmp, named by the pid.
 */
#include "testutil.h"

#include <sqlite3.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cache.h"
#include "cache_hot.h"
#include "cache_index.h"

/* tmp_path: /tmp/pendular-cache-test-PID-NAME.sqlite into buf. */
static const char *tmp_path(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "/tmp/pendular-cache-test-%d-%s.sqlite", (int)getpid(), name);
    remove_sqlite(buf);
    return buf;
}

/* slurp: the whole file (malloc'd) and its size; NULL if unreadable. */
static unsigned char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *b = malloc(n > 0 ? (size_t)n : 1);
    *len = b ? fread(b, 1, (size_t)n, f) : 0;
    fclose(f);
    return b;
}

/* sql: run statements on the file at path (created if needed). */
static void sql(const char *path, const char *stmts)
{
    sqlite3 *db = NULL;
    assert_int_equal(sqlite3_open(path, &db), SQLITE_OK);
    char *msg = NULL;
    int rc = sqlite3_exec(db, stmts, NULL, NULL, &msg);
    if (rc != SQLITE_OK) fail_msg("%s: %s", stmts, msg);
    sqlite3_close(db);
}

/* sql_int: the integer of a one-row query on path. */
static long long sql_int(const char *path, const char *q)
{
    sqlite3 *db = NULL;
    sqlite3_stmt *st = NULL;
    long long v = -1;
    assert_int_equal(sqlite3_open(path, &db), SQLITE_OK);
    if (sqlite3_prepare_v2(db, q, -1, &st, NULL) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
        v = sqlite3_column_int64(st, 0);
    sqlite3_finalize(st);
    sqlite3_close(db);
    return v;
}

/* test_index: hashes found with their ids through several growths, absent
 * ones not; a queued id (0) kept until set; forget_row; the key limit. */
static void test_index(void **state)
{
    (void)state;
    enum { N = 50000 };
    pd_index *ix = pd_index_new(N);
    assert_non_null(ix);
    int64_t id;
    for (uint64_t i = 1; i <= N; i++) assert_int_equal(pd_index_add(ix, i * 0x9e3779b97f4a7c15ull, (int64_t)i), 0);
    assert_int_equal(pd_index_count(ix), N);
    for (uint64_t i = 1; i <= N; i++) {
        assert_int_equal(pd_index_lookup(ix, i * 0x9e3779b97f4a7c15ull, &id), 1);
        assert_int_equal(id, (int64_t)i);
    }
    assert_int_equal(pd_index_lookup(ix, 12345, &id), 0);
    /* at the limit: a new hash fails, a known one is still updated */
    assert_int_equal(pd_index_add(ix, 777, 1), -1);
    assert_int_equal(pd_index_add(ix, 0x9e3779b97f4a7c15ull, 0), 0);
    assert_int_equal(pd_index_lookup(ix, 0x9e3779b97f4a7c15ull, &id), 1);
    assert_int_equal(id, 1); /* an add with id 0 keeps the id */
    pd_index_forget_row(ix, 0x9e3779b97f4a7c15ull);
    assert_int_equal(pd_index_lookup(ix, 0x9e3779b97f4a7c15ull, &id), 1);
    assert_int_equal(id, 0);
    pd_index_free(ix);
    /* the hash: never 0, different for keys that differ in one byte */
    assert_true(pd_key_hash("", 0) != 0);
    assert_true(pd_key_hash("F1|a|1", 6) != pd_key_hash("F1|a|2", 6));
}

/* test_hot: a hit needs the full key; a slot's new key replaces the old;
 * values over the limit are not kept; forget. */
static void test_hot(void **state)
{
    (void)state;
    pd_hot *h = pd_hot_new(4, 8);
    assert_non_null(h);
    void *b;
    size_t n;
    pd_hot_put(h, "key-a", 5, 1, "val", 3);
    assert_int_equal(pd_hot_get(h, "key-a", 5, 1, &b, &n), 1);
    assert_int_equal(n, 3);
    assert_memory_equal(b, "val", 3);
    free(b);
    assert_int_equal(pd_hot_get(h, "key-b", 5, 1, &b, &n), 0); /* same hash, other key */
    pd_hot_put(h, "key-c", 5, 5, "other", 5);                 /* 5 & 3 == 1: same slot */
    assert_int_equal(pd_hot_get(h, "key-a", 5, 1, &b, &n), 0);
    assert_int_equal(pd_hot_get(h, "key-c", 5, 5, &b, &n), 1);
    free(b);
    pd_hot_put(h, "key-d", 5, 2, "123456789", 9); /* over 8 bytes */
    assert_int_equal(pd_hot_get(h, "key-d", 5, 2, &b, &n), 0);
    pd_hot_forget(h, "key-c", 5, 5);
    assert_int_equal(pd_hot_get(h, "key-c", 5, 5, &b, &n), 0);
    pd_hot_free(h);
}

/* refused_untouched: opening path is refused with a reason containing
 * expect, and the file's bytes are what they were. */
static void refused_untouched(const char *path, const char *expect)
{
    size_t n0, n1;
    unsigned char *before = slurp(path, &n0);
    assert_non_null(before);
    char why[256] = "";
    pd_cache_config cfg = {1, 0};
    pd_cache *c = pd_cache_open_with(path, &cfg, why, sizeof why);
    assert_null(c);
    if (!strstr(why, expect)) fail_msg("reason \"%s\" lacks \"%s\"", why, expect);
    unsigned char *after = slurp(path, &n1);
    assert_non_null(after);
    assert_int_equal(n0, n1);
    assert_memory_equal(before, after, n0);
    free(before);
    free(after);
}

/* test_foreign: other tables, another schema, another format, a text file:
 * each refused and left byte for byte as it was (a rollback-journal file
 * stays one: the journal mode is in the header bytes compared). */
static void test_foreign(void **state)
{
    (void)state;
    char p[160];
    tmp_path(p, sizeof p, "foreign");
    sql(p, "CREATE TABLE foo(x); INSERT INTO foo VALUES(1);");
    refused_untouched(p, "table foo");
    assert_int_equal(sql_int(p, "SELECT count(*) FROM sqlite_master WHERE name = 'results'"), 0);
    remove_sqlite(p);

    /* our table name and user_version, another schema */
    sql(p, "CREATE TABLE results(k, v); PRAGMA user_version = 2;");
    refused_untouched(p, "table results");
    remove_sqlite(p);

    /* our schema plus another table */
    sql(p, "CREATE TABLE results(id INTEGER PRIMARY KEY, key TEXT NOT NULL, value BLOB NOT NULL);"
           "CREATE TABLE extra(y); PRAGMA user_version = 2;");
    refused_untouched(p, "table extra");
    remove_sqlite(p);

    /* another format number */
    sql(p, "CREATE TABLE results(id INTEGER PRIMARY KEY, key TEXT NOT NULL, value BLOB NOT NULL);"
           "PRAGMA user_version = 9;");
    refused_untouched(p, "format 9");
    remove_sqlite(p);

    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs("this is not a database, but a text file of more than a hundred bytes, so that SQLite "
          "reads a header and refuses it.\n",
          f);
    fclose(f);
    refused_untouched(p, "not readable");
    remove_sqlite(p);
}

/* fill: a cache at path holding n rows "key-I" -> "value of I ...". */
static void fill(const char *path, int n)
{
    pd_cache *c = pd_cache_open(path, 1);
    assert_non_null(c);
    char k[32], v[96];
    for (int i = 0; i < n; i++) {
        snprintf(k, sizeof k, "key-%d", i);
        snprintf(v, sizeof v, "value of %d, long enough to fill pages quickly ............", i);
        pd_cache_put_wait(c, k, v, strlen(v));
    }
    assert_int_equal(pd_cache_flush(c, 10000), 0);
    pd_cache_close(c);
}

/* test_damaged: one 4 KiB page in the middle of a populated cache
 * overwritten with (fixed-seed) random bytes: refused as damaged, left as
 * it is (not rebuilt, nothing appended). */
static void test_damaged(void **state)
{
    (void)state;
    char p[160];
    tmp_path(p, sizeof p, "damaged");
    fill(p, 3000);
    struct stat s;
    assert_int_equal(stat(p, &s), 0);
    long pages = (long)(s.st_size / 4096);
    assert_true(pages >= 8);
    FILE *f = fopen(p, "r+b");
    assert_non_null(f);
    fseek(f, (pages / 2) * 4096L, SEEK_SET);
    uint64_t x = 88172645463325252ull;
    for (int i = 0; i < 4096; i++) {
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        fputc((int)(x & 0xff), f);
    }
    fclose(f);
    refused_untouched(p, "damaged");
    remove_sqlite(p);
}

/* test_deleted: a file unlinked while open is noticed (within the writer's
 * 1 s check), reported by pd_cache_problem and counted; later puts are
 * dropped, not written to a file nobody will see. */
static void test_deleted(void **state)
{
    (void)state;
    char p[160];
    tmp_path(p, sizeof p, "deleted");
    pd_cache *c = pd_cache_open(p, 1);
    assert_non_null(c);
    pd_cache_put(c, "k1", "v1", 2);
    assert_int_equal(pd_cache_flush(c, 5000), 0);
    assert_null(pd_cache_problem(c));
    remove_sqlite(p);
    for (int i = 0; i < 300 && !pd_cache_problem(c); i++) nanosleep(&(struct timespec){0, 10000000L}, NULL);
    assert_non_null(pd_cache_problem(c));
    pd_cache_stats st;
    pd_cache_get_stats(c, &st);
    assert_true(st.errors >= 1);
    uint64_t dropped = st.dropped;
    pd_cache_put(c, "k2", "v2", 2);
    pd_cache_get_stats(c, &st);
    assert_int_equal(st.dropped, dropped + 1);
    pd_cache_close(c);
    remove_sqlite(p);
}

/* test_reject: a value reported undecodable is an error and a miss, not a
 * hit; it is gone from the map, the queue and the file; a new put of the
 * key is found again. */
static void test_reject(void **state)
{
    (void)state;
    char p[160];
    tmp_path(p, sizeof p, "reject");
    pd_cache *c = pd_cache_open(p, 1);
    assert_non_null(c);
    void *b;
    size_t n;
    pd_cache_put(c, "bad", "garbage", 7);
    assert_int_equal(pd_cache_flush(c, 5000), 0);
    for (int rep = 0; rep < 2; rep++) { /* the second read comes from the hot map */
        assert_int_equal(pd_cache_get(c, "bad", &b, &n), 1);
        free(b);
    }
    pd_cache_reject(c, "bad");
    pd_cache_stats st;
    pd_cache_get_stats(c, &st);
    assert_int_equal(st.hits, 1);
    assert_int_equal(st.misses, 1);
    assert_int_equal(st.errors, 1);
    assert_int_equal(pd_cache_get(c, "bad", &b, &n), 0);
    assert_int_equal(pd_cache_flush(c, 5000), 0);
    assert_int_equal(sql_int(p, "SELECT count(*) FROM results WHERE key = 'bad'"), 0);
    pd_cache_put(c, "bad", "good", 4);
    assert_int_equal(pd_cache_get(c, "bad", &b, &n), 1);
    assert_memory_equal(b, "good", 4);
    free(b);
    assert_int_equal(pd_cache_flush(c, 5000), 0);
    pd_cache_close(c);
    c = pd_cache_open(p, 1);
    assert_non_null(c);
    assert_int_equal(pd_cache_get(c, "bad", &b, &n), 1);
    assert_memory_equal(b, "good", 4);
    free(b);
    pd_cache_close(c);
    remove_sqlite(p);
}

/* test_durable: with durable set, a put's row is in the file (seen by
 * another connection) as soon as pd_cache_put returns. */
static void test_durable(void **state)
{
    (void)state;
    char p[160], why[256];
    tmp_path(p, sizeof p, "durable");
    pd_cache_config cfg = {1, 1};
    pd_cache *c = pd_cache_open_with(p, &cfg, why, sizeof why);
    assert_non_null(c);
    char k[32];
    for (int i = 0; i < 20; i++) {
        snprintf(k, sizeof k, "d-%d", i);
        pd_cache_put(c, k, "v", 1);
        assert_int_equal(sql_int(p, "SELECT count(*) FROM results"), i + 1);
    }
    pd_cache_close(c);
    remove_sqlite(p);
}

/* test_put_wait: more puts than the queue holds (65536) in one burst, as a
 * scene's misses come: pd_cache_put_wait waits for room, so every one is
 * stored (none dropped) and found again with its value. */
static void test_put_wait(void **state)
{
    (void)state;
    char p[160], k[32], v[32];
    tmp_path(p, sizeof p, "putwait");
    pd_cache *c = pd_cache_open(p, 1);
    assert_non_null(c);
    enum { N = 70000 };
    for (int i = 0; i < N; i++) {
        snprintf(k, sizeof k, "w-%d", i);
        snprintf(v, sizeof v, "v%d", 7 * i);
        pd_cache_put_wait(c, k, v, strlen(v));
    }
    assert_int_equal(pd_cache_flush(c, 30000), 0);
    pd_cache_stats s;
    pd_cache_get_stats(c, &s);
    assert_int_equal(s.dropped, 0);
    assert_int_equal(s.stored, N);
    for (int i = 0; i < N; i += 97) {
        void *b;
        size_t n;
        snprintf(k, sizeof k, "w-%d", i);
        snprintf(v, sizeof v, "v%d", 7 * i);
        assert_int_equal(pd_cache_get(c, k, &b, &n), 1);
        assert_int_equal(n, strlen(v));
        assert_memory_equal(b, v, n);
        free(b);
    }
    pd_cache_close(c);
    assert_int_equal(sql_int(p, "SELECT count(*) FROM results"), N);
    remove_sqlite(p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_index),   cmocka_unit_test(test_hot),
        cmocka_unit_test(test_foreign), cmocka_unit_test(test_damaged),
        cmocka_unit_test(test_deleted), cmocka_unit_test(test_reject),
        cmocka_unit_test(test_durable), cmocka_unit_test(test_put_wait),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
