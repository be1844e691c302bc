/*
 * strbuf.c — the growing text buffer of strbuf.h: vsnprintf into what is
 * left, and on overflow grow to twice what is needed and format again.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "strbuf.h"

/* grow: make room for at least need more bytes; 0, or -1 (failed set). */
static int grow(pd_strbuf *b, size_t need)
{
    size_t cap = b->cap ? b->cap : 4096;
    while (cap - b->len <= need) cap *= 2;
    if (cap == b->cap) return 0;
    char *nb = realloc(b->buf, cap);
    if (!nb) {
        b->failed = 1;
        return -1;
    }
    b->buf = nb;
    b->cap = cap;
    return 0;
}

/* pd_strbuf_printf: see strbuf.h. */
void pd_strbuf_printf(pd_strbuf *b, const char *fmt, ...)
{
    va_list ap;
    if (b->failed || grow(b, 64) != 0) return;
    va_start(ap, fmt);
    int k = vsnprintf(b->buf + b->len, b->cap - b->len, fmt, ap);
    va_end(ap);
    if (k < 0) {
        b->failed = 1;
        return;
    }
    if ((size_t)k >= b->cap - b->len) { /* did not fit: grow and format again */
        if (grow(b, (size_t)k + 1) != 0) return;
        va_start(ap, fmt);
        k = vsnprintf(b->buf + b->len, b->cap - b->len, fmt, ap);
        va_end(ap);
        if (k < 0 || (size_t)k >= b->cap - b->len) {
            b->failed = 1;
            return;
        }
    }
    b->len += (size_t)k;
}
