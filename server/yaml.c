/*
 * yaml.c — the JSON-to-YAML emitter of yaml.h.  The output is meant to be
 * read by people and parsed back to the same JSON by any YAML 1.2 parser, so
 * it is conservative: a string is written plain only when it is made of
 * letters, digits and a few safe punctuation marks, does not look like a
 * number, boolean or null, and does not start with a YAML indicator.
 */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "yaml.h"

/* looks_special: 1 if s, written plain, would be read as non-string. */
static int looks_special(const char *s)
{
    static const char *const words[] = {"true", "false", "null", "yes", "no", "on", "off",
                                        "True", "False", "Null", "NULL", "TRUE", "FALSE",
                                        "Yes", "No", "~", ".inf", ".nan"};
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (strcmp(s, words[i]) == 0) return 1;
    const char *p = s;
    if (*p == '-' || *p == '+' || *p == '.') p++;
    return isdigit((unsigned char)*p) != 0;
}

/* plain_ok: 1 if s can be written as a plain scalar. */
static int plain_ok(const char *s)
{
    if (!*s || looks_special(s) || s[0] == '-' || s[0] == ' ') return 0;
    for (const char *p = s; *p; p++) {
        unsigned char c = (unsigned char)*p;
        if (!(isalnum(c) || c == '_' || c == '/' || c == '.' || c == '-' || c == '{' ||
              c == '}' || c == '(' || c == ')' || c == ' ' || c == ','))
            return 0;
    }
    if (s[0] == '{' || s[strlen(s) - 1] == ' ') return 0;
    return 1;
}

/* block_ok: 1 if s (with newlines) can be a literal block: no tabs or
 * carriage returns, no line with leading or trailing spaces, no leading
 * blank line. */
static int block_ok(const char *s)
{
    if (!strchr(s, '\n') || s[0] == '\n' || s[0] == ' ') return 0;
    for (const char *p = s; *p; p++) {
        if (*p == '\t' || *p == '\r') return 0;
        if (*p == ' ' && (p[1] == '\n' || p[1] == '\0')) return 0;
        if (*p == '\n' && p[1] == ' ') return 0;
    }
    return 1;
}

/* emit_string: a string scalar (after "key:" or "- "), at indent ind. */
static void emit_string(const char *s, int ind, FILE *f)
{
    if (plain_ok(s)) {
        fprintf(f, " %s\n", s);
    } else if (block_ok(s)) {
        size_t n = strlen(s);
        int trailing = n > 0 && s[n - 1] == '\n';
        int more = trailing && n > 1 && s[n - 2] == '\n';
        fprintf(f, " |%s\n", trailing ? (more ? "+" : "") : "-");
        const char *p = s;
        while (*p) {
            const char *e = strchr(p, '\n');
            size_t len = e ? (size_t)(e - p) : strlen(p);
            if (len) fprintf(f, "%*s%.*s\n", ind + 2, "", (int)len, p);
            else fputc('\n', f);
            p += len;
            if (*p == '\n') p++;
            if (!*p) break;
        }
    } else {
        json_t *j = json_string(s);
        char *q = j ? json_dumps(j, JSON_ENCODE_ANY) : NULL;
        fprintf(f, " %s\n", q ? q : "\"\"");
        free(q);
        json_decref(j);
    }
}

static void emit(json_t *v, int ind, FILE *f);

/* emit_key: a mapping key, quoted unless plain-safe. */
static void emit_key(const char *k, FILE *f)
{
    if (plain_ok(k)) {
        fputs(k, f);
    } else {
        json_t *j = json_string(k);
        char *q = j ? json_dumps(j, JSON_ENCODE_ANY) : NULL;
        fputs(q ? q : "\"\"", f);
        free(q);
        json_decref(j);
    }
    fputc(':', f);
}

/* emit_value: the value after "key:" or "- " at indent ind. */
static void emit_value(json_t *v, int ind, FILE *f)
{
    if (json_is_object(v) && json_object_size(v)) {
        fputc('\n', f);
        emit(v, ind + 2, f);
    } else if (json_is_array(v) && json_array_size(v)) {
        fputc('\n', f);
        emit(v, ind + 2, f);
    } else if (json_is_string(v)) {
        emit_string(json_string_value(v), ind, f);
    } else if (json_is_real(v)) {
        /* The shortest of 15, 16, 17 significant digits that reads back. */
        char buf[40];
        double x = json_real_value(v);
        for (int prec = 15; prec <= 17; prec++) {
            snprintf(buf, sizeof buf, "%.*g", prec, x);
            if (strtod(buf, NULL) == x) break;
        }
        /* A '.' in the mantissa, so YAML 1.1 parsers read a float too. */
        char *e = strpbrk(buf, "eE");
        if (!strchr(buf, '.') && !strchr(buf, 'n')) {
            if (e) {
                memmove(e + 2, e, strlen(e) + 1);
                e[0] = '.';
                e[1] = '0';
            } else {
                strcat(buf, ".0");
            }
        }
        fprintf(f, " %s\n", buf);
    } else {
        char *s = json_dumps(v, JSON_ENCODE_ANY | JSON_COMPACT | JSON_REAL_PRECISION(17));
        fprintf(f, " %s\n", s ? s : "null");
        free(s);
    }
}

/* emit: a node whose lines start at indent ind. */
static void emit(json_t *v, int ind, FILE *f)
{
    if (json_is_object(v)) {
        const char *k;
        json_t *x;
        json_object_foreach(v, k, x) {
            fprintf(f, "%*s", ind, "");
            emit_key(k, f);
            emit_value(x, ind, f);
        }
    } else if (json_is_array(v)) {
        for (size_t i = 0; i < json_array_size(v); i++) {
            fprintf(f, "%*s-", ind, "");
            emit_value(json_array_get(v, i), ind, f);
        }
    } else {
        fprintf(f, "%*s", ind, "");
        emit_value(v, ind - 1, f);
    }
}

/* pd_yaml_emit: see yaml.h. */
int pd_yaml_emit(json_t *v, FILE *f)
{
    emit(v, 0, f);
    return ferror(f) ? -1 : 0;
}
