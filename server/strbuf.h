/*
 * strbuf.h — a growing, printf-appended text buffer for the response bodies
 * that are built piece by piece (curve JSON and CSV, the metrics page).
 * A failed allocation sets `failed` and every later append is a no-op, so a
 * caller checks once at the end.  The caller frees buf.
 */
#ifndef PD_STRBUF_H
#define PD_STRBUF_H

#include <stddef.h>

typedef struct {
    char *buf;     /* NUL-terminated text, or NULL before the first append */
    size_t len;    /* bytes of text, without the NUL */
    size_t cap;    /* bytes allocated */
    int failed;    /* an allocation or format error happened */
} pd_strbuf;

/* pd_strbuf_printf: append printf-formatted text to b, growing it as
 * needed; on no memory sets b->failed (and appends nothing more). */
void pd_strbuf_printf(pd_strbuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
