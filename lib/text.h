/*
 * text.h — the one module for numbers as text and text building, shared by
 * the library's readers and writers, the CLI and the daemon:
 *
 *  - pendular_fmt_g17: a double as "%.17g" (round-trips), byte for byte what
 *    glibc writes, about 8x faster (exact 128-bit integer arithmetic; outside
 *    its exact range it calls snprintf);
 *  - pendular_round12: strtod(printf("%.12g", x)), likewise exact and fast
 *    (the cache key's rounding);
 *  - pendular_text_number: a JSON-grammar number read exactly as jansson
 *    reads it (integers as strtoll, reals correctly rounded as strtod);
 *  - pendular_sbuf: a string builder, fixed-size or growing (realloc: the
 *    library's only heap use, and only when the caller asks for it), with
 *    appends for text, numbers, JSON strings and CSV cells.
 * One power-of-ten table serves all of them.  tests/test_server_units.c
 * compares the conversions with glibc on millions of values.
 */
#ifndef PENDULAR_TEXT_H
#define PENDULAR_TEXT_H

#include <stddef.h>
#include <string.h>

#define PENDULAR_G17_MAX 32 /* enough for any "%.17g" output and its NUL */

/* pendular_fmt_g17: write x as snprintf(buf, PENDULAR_G17_MAX, "%.17g", x)
 * would (default rounding mode), NUL-terminated; returns the length. */
size_t pendular_fmt_g17(char *buf, double x);

/* pendular_round12: x rounded to 12 significant decimal digits and read back
 * (correctly rounded); -0.0 becomes +0.0; NaN and Inf are returned as they
 * are. */
double pendular_round12(double x);

/* pendular_text_number: if s[0..n) is exactly one number in JSON's grammar
 * (-?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?), return 1 with *d its value,
 * *is_int = 1 when it has neither fraction nor exponent (then *iv is its
 * value, as strtoll); else 0 (also for an integer beyond long long and a
 * real beyond the double range, which jansson rejects too). */
int pendular_text_number(const char *s, size_t n, double *d, int *is_int, long long *iv);

/* pendular_text_scan_number: like pendular_text_number for the number that
 * starts at *pp and ends before end or at the first byte that cannot
 * continue it; on success *pp moves past it. */
int pendular_text_scan_number(const char **pp, const char *end, double *d, int *is_int,
                              long long *iv);

/* A string builder.  Appends never write past cap - 1 bytes and keep the text
 * NUL-terminated.  fixed = 0 (a zeroed struct): buf grows with realloc (it may
 * start NULL; the caller frees it); fixed = 1: buf is the caller's and an
 * append that does not fit sets failed.  After a failure every append is a
 * no-op, so a writer checks once at the end. */
typedef struct {
    char *buf;
    size_t len, cap;
    int failed;
    int fixed;
} pendular_sbuf;

void pendular_sb_mem(pendular_sbuf *b, const char *s, size_t n); /* n bytes verbatim */
void pendular_sb_str(pendular_sbuf *b, const char *s);           /* s verbatim */
void pendular_sb_g17(pendular_sbuf *b, double x);                /* "%.17g" */
void pendular_sb_int(pendular_sbuf *b, long long v);             /* "%lld" */
/* PENDULAR_SB_LIT: append a string literal (its length known at compile
 * time, the copy inlined: the writers' many short names). */
static inline void pendular_sb_lit_(pendular_sbuf *b, const char *s, size_t n)
{
    if (!b->failed && b->len + n < b->cap) {
        memcpy(b->buf + b->len, s, n);
        b->len += n;
        b->buf[b->len] = '\0';
    } else {
        pendular_sb_mem(b, s, n);
    }
}
#define PENDULAR_SB_LIT(b, s) pendular_sb_lit_((b), "" s, sizeof(s) - 1)

/* pendular_sb_json: s as a quoted JSON string ('"', '\\' and control
 * characters escaped as jansson does); bytes of invalid UTF-8 become '?'. */
void pendular_sb_json(pendular_sbuf *b, const char *s);
/* pendular_sb_csv: s as one CSV cell (RFC 4180: quoted, quotes doubled,
 * when it holds a comma, quote or line break). */
void pendular_sb_csv(pendular_sbuf *b, const char *s);
/* pendular_sb_printf: printf-formatted text. */
void pendular_sb_printf(pendular_sbuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* THE RESULT WRITERS (write.c): the bytes of a result, shared by the CLI
 * and the daemon, so the same result prints the same JSON and CSV from both.
 * Numbers are "%.17g" (every double round-trips); booleans true/false;
 * status and error codes are the library's (pendular_status_code /
 * pendular_error_code).  A writer never writes NaN or Inf (the library never
 * produces one): pendular_write_result_json fails instead; a curve point
 * that is not finite is written as failed ("bad_function"). */
#include "pendular.h"

/* pendular_write_error_json: {"error":{"code":..,"message":..[,"field":..]}}
 * (field NULL: left out). */
void pendular_write_error_json(pendular_sbuf *b, const char *code, const char *field,
                               const char *message);

/* pendular_write_result_json: the JSON object of POST /force for r, with
 * "cached" last unless cached < 0; a failed r (status != OK) is written as
 * its error.  Returns 0, or -1 (a non-finite number; b->failed is set). */
int pendular_write_result_json(pendular_sbuf *b, const pendular_result *r, int cached);

/* pendular_write_result_csv_header / _csv: a force result as CSV: the
 * header row, and one row per result (error rows carry the code, field and
 * message in the last three columns). */
void pendular_write_result_csv_header(pendular_sbuf *b);
void pendular_write_result_csv(pendular_sbuf *b, const pendular_result *r);

/* pendular_write_curve_json: the JSON object of POST /curve: the n points
 * (failed ones with null forces and their status; under model "auto" each
 * with its model and error_bound), the rupture distance, criterion, model
 * and the normalised case; "cached" last unless < 0. */
void pendular_write_curve_json(pendular_sbuf *b, const pendular_curve_info *info,
                               const pendular_point *pts, size_t n, int cached);

/* pendular_write_curve_csv: the points as CSV with a header row (under
 * model "auto", info->model, the columns model and error_bound too). */
void pendular_write_curve_csv(pendular_sbuf *b, const pendular_curve_info *info,
                              const pendular_point *pts, size_t n);

/* pendular_write_cycle_json: the JSON object of POST /curve with motion
 * "cycle": {"motion":"cycle","bridge":..,"approach":<curve>,"retract":
 * <curve>,"work_of_rupture":J,"effects":[..]} and "cached" last unless < 0;
 * each <curve> is the object pendular_write_curve_json writes for that
 * branch's points (n each) without "cached". */
void pendular_write_cycle_json(pendular_sbuf *b, const pendular_cycle_info *info,
                               const pendular_point *approach, const pendular_point *retract,
                               size_t n, int cached);

/* pendular_write_cycle_csv: both branches as CSV: a first column "branch"
 * (approach, then retract), then the columns of pendular_write_curve_csv. */
void pendular_write_cycle_csv(pendular_sbuf *b, const pendular_cycle_info *info,
                              const pendular_point *approach, const pendular_point *retract,
                              size_t n);

#endif
