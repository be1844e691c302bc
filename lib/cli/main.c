/*
 * main.c — `pendular`, the command-line front end of libpendular.
 *
 *   pendular force  --FIELD VALUE ...  [--format json|csv|table]
 *   pendular curve  --FIELD VALUE ...  [--format json|csv|table]
 *   pendular batch  [--FIELD VALUE ...] [--format jsonl|csv]  < cases
 *   pendular scene  [--format json|csv] [--max-particles N]  < scene.json
 *   pendular --version | --help
 *
 * Every --FIELD is a field of the library's table (pendular.h, "fields"),
 * its name with '-' for '_' (--radius-a, --contact-angle, --model, ...),
 * given as --flag VALUE or --flag=VALUE;
 * --help lists them with their units, bounds and defaults.  force and curve
 * print what POST /force and POST /curve answer (the same bytes, without
 * "cached"); batch reads one case per line — a JSON object of the same
 * fields (read by the daemon's reader, server/input.c), or CSV with a header
 * row of field names (an empty cell: not given) — and writes one result per
 * line in the same format, in input order, one output line per input line
 * (blank and # comment lines give empty ones; an "id" is passed through;
 * CSV by RFC 4180, a UTF-8 BOM and CRLF taken, a nameless column ignored); the flags are given for
 * every line.  A bad line gives an error line and the run goes on.  Errors are the
 * library's: the same code, field and message as over HTTP.  --format
 * table prints the same result for a person: aligned columns, numbers to 6
 * significant digits, units in the headings.
 *
 * Exit status: 0 on success, 1 if a case (a line, a point) failed, 2 for a
 * malformed command line.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <jansson.h>

#include "input.h"
#include "pendular.h"
#include "pendular_scene.h"
#include "text.h"

/* out_flush: write b's text to stdout and empty it. */
static void out_flush(pendular_sbuf *b)
{
    if (b->len) fwrite(b->buf, 1, b->len, stdout);
    b->len = 0;
    fflush(stdout);
}

/* print_error: the error object of err, one line. */
static void print_error(pendular_sbuf *b, const pendular_error *err)
{
    pendular_write_error_json(b, pendular_error_code(err), err->field,
                              err->message[0] ? err->message : pendular_strerror(err->status));
    pendular_sb_str(b, "\n");
}

/* The exit statuses, in every --help. */
static const char exit_help[] =
    "exit status: 0 every case solved (ruptured counts as solved), 1 a case, line or\n"
    "  point failed (its error is in the output), 2 a malformed command line.\n";

/* usage: the help of command cmd ("force", "curve", "batch" or NULL): the
 * fields of the table that it reads. */
static void usage(FILE *f, const char *cmd)
{
    const char *cmds[] = {"force", "curve", "batch"};
    for (int k = 0; k < 3; k++) {
        if (cmd && strcmp(cmd, cmds[k]) != 0) continue;
        unsigned ep = k == 1 ? PENDULAR_FOR_CURVE : PENDULAR_FOR_FORCE;
        fprintf(f, "usage: pendular %s [--FIELD VALUE | --FIELD=VALUE ...] [--format %s]%s\n",
                cmds[k], k == 2 ? "jsonl|csv" : "json|csv|table", k == 2 ? " < cases" : "");
        if (k == 0) fputs("  Prints the force (N, attractive positive) and the bridge geometry.\n", f);
        if (k == 1) fputs("  Prints the force against the separation.\n", f);
        if (k == 2)
            fputs("  Reads one case per line (a JSON object, or CSV under a header row of\n"
                  "  field names) and writes one result per line; flags apply to every line.\n",
                  f);
        fputs("  fields (* required; contact_angle, or contact_angle_a and _b):\n", f);
        for (size_t i = 0; i < pendular_field_count(); i++) {
            const pendular_field *fd = pendular_field_at(i);
            if (!(fd->endpoints & ep)) continue;
            char flag[48], bounds[160], def[48] = "";
            snprintf(flag, sizeof flag, "--%s", fd->name);
            for (char *p = flag + 2; *p; p++)
                if (*p == '_') *p = '-';
            pendular_field_bounds(fd, bounds, sizeof bounds);
            if (fd->kind == PENDULAR_ENUM) snprintf(def, sizeof def, " (default %s)", fd->choice(0));
            else if (!(fd->flags & PENDULAR_F_REQUIRED) && !fd->alias[0])
                snprintf(def, sizeof def, " (default %g)", fd->def);
            fprintf(f, "    %-20s %c %s%s\n%27s%s\n", flag,
                    fd->flags & PENDULAR_F_REQUIRED ? '*' : ' ', bounds, def, "", fd->doc);
        }
    }
    if (!cmd) {
        fputs("models:", f);
        for (size_t i = 0; i < pendular_model_count(); i++) fprintf(f, " %s", pendular_model_name(i));
        fputs("\n       pendular scene [--format json|csv] [--max-particles N] < scene.json\n"
              "       pendular --version | --help\n", f);
    }
    fputs(exit_help, f);
}

/* Parsed command line: the fields given by flags (a preset input) and the
 * output format. */
typedef struct {
    pendular_input preset;
    pendular_error err; /* the first bad flag, reported as a result */
    int bad;
    char field[64];     /* the unknown field's name */
    const char *format;
} cli_args;

/* parse_args: the flags of argv[2..] into a; returns 0, 1 for --help, or -1
 * (after printing why) for a malformed command line.  A flag that names no
 * field or has a bad value is kept in a->err, reported like any bad input. */
static int parse_args(int argc, char **argv, unsigned endpoint, cli_args *a)
{
    pendular_input_init(&a->preset, endpoint);
    for (int i = 2; i < argc; i++) {
        const char *k = argv[i];
        if (strcmp(k, "--help") == 0 || strcmp(k, "-h") == 0) return 1;
        const char *eq = strncmp(k, "--", 2) == 0 ? strchr(k, '=') : NULL;
        if (strncmp(k, "--", 2) != 0 || (!eq && i + 1 >= argc)) {
            fprintf(stderr, "pendular: %s: expected --flag VALUE or --flag=VALUE\n", k);
            return -1;
        }
        const char *v = eq ? eq + 1 : argv[++i];
        size_t klen = eq ? (size_t)(eq - k) : strlen(k);
        if (klen == 8 && strncmp(k, "--format", 8) == 0) {
            a->format = v;
            continue;
        }
        if (a->bad) continue;
        snprintf(a->field, sizeof a->field, "%.*s", (int)(klen - 2), k + 2);
        for (char *p = a->field; *p; p++)
            if (*p == '-') *p = '_';
        int f = pendular_input_field(&a->preset, a->field, strlen(a->field), &a->err);
        if (f < 0) {
            if (!a->err.field) a->err.field = a->field;
            a->bad = 1;
        } else if (pendular_input_set_text(&a->preset, f, v, strlen(v), &a->err) != PENDULAR_OK) {
            a->bad = 1;
        }
    }
    return 0;
}

/* check_format: 0 (JSON), 1 (CSV), 2 (table, when table_ok), or -1 after
 * printing why. */
static int check_format(const char *format, const char *json_name, int table_ok)
{
    if (!format || strcmp(format, json_name) == 0) return 0;
    if (strcmp(format, "csv") == 0) return 1;
    if (table_ok && strcmp(format, "table") == 0) return 2;
    fprintf(stderr, "pendular: --format: use %s, csv%s\n", json_name, table_ok ? " or table" : "");
    return -1;
}

/* print_error_table: err for a person, one line. */
static void print_error_table(const pendular_error *err)
{
    printf("error %s%s%s: %s\n", pendular_error_code(err), err->field ? " in " : "",
           err->field ? err->field : "", err->message[0] ? err->message : pendular_strerror(err->status));
}

/* print_force_table: --format table of `force`: one quantity per line. */
static void print_force_table(const pendular_result *r)
{
    if (r->status != PENDULAR_OK) {
        print_error_table(&r->error);
        return;
    }
    const struct { const char *name; double v; const char *unit; } q[] = {
        {"force", r->force, "N"},
        {"force_normalised", r->force_normalised, "F/(pi R_max sigma)"},
        {"force_tension", r->force_tension, "N"},
        {"force_pressure", r->force_pressure, "N"},
        {"pressure_difference", r->pressure_difference, "Pa"},
        {"filling_angle_a", r->filling_angle_a, "deg"},
        {"filling_angle_b", r->filling_angle_b, "deg"},
        {"neck_radius", r->neck_radius, "m"},
        {"meridian_radius", r->meridian_radius, "m"},
        {"rupture_distance", r->rupture_distance, "m"},
    };
    for (size_t i = 0; i < sizeof q / sizeof q[0]; i++)
        printf("%-20s %14.6g  %s\n", q[i].name, q[i].v, q[i].unit);
    printf("%-20s %14s\n%-20s %14s\n%-20s %14s\n", "ruptured", r->ruptured ? "yes" : "no",
           "model", r->model, "rupture_criterion", r->rupture_criterion);
}

/* print_points_table: the rows of n points (the model column under auto). */
static void print_points_table(const pendular_curve_info *info, const pendular_point *p, size_t n)
{
    int models = strcmp(info->model, "auto") == 0;
    printf("%14s %14s %16s %9s  %-10s%s\n", "separation_m", "force_N", "force_normalised",
           "ruptured", "status", models ? "  model" : "");
    for (size_t i = 0; i < n; i++) {
        const char *st = p[i].not_formed ? "not_formed" : pendular_status_code(p[i].status);
        printf("%14.6g %14.6g %16.6g %9s  %-10s", p[i].separation, p[i].force,
               p[i].force_normalised, p[i].ruptured ? "yes" : "no", st);
        if (models) printf("  %s", p[i].model ? p[i].model : "-");
        printf("\n");
    }
}

/* print_curve_table: --format table of `curve`: a row per point. */
static void print_curve_table(const pendular_curve_info *info, const pendular_point *p, size_t n)
{
    printf("# model %s, rupture criterion %s, rupture distance %.6g m\n", info->model,
           info->rupture_criterion, info->rupture_distance);
    print_points_table(info, p, n);
}

/* print_cycle_table: --format table of a cycle: each branch, then the work. */
static void print_cycle_table(const pendular_cycle_info *info, const pendular_point *approach,
                              const pendular_point *retract, size_t n)
{
    printf("# approach (bridge %s)\n", info->bridge == PENDULAR_BRIDGE_EXISTS ? "exists"
                                                                               : "at_contact");
    print_curve_table(&info->approach, approach, n);
    printf("# retract\n");
    print_curve_table(&info->retract, retract, n);
    if (info->work_status == PENDULAR_OK)
        printf("# work of rupture %.6g J\n", info->work_of_rupture);
    else
        printf("# no work of rupture: %s\n", info->work_error.message);
}

/* cmd_force: `pendular force`. */
static int cmd_force(cli_args *a, int csv)
{
    pendular_sbuf b = {NULL, 0, 0, 0, 0};
    pendular_result r;
    if (a->bad || pendular_input_finish(&a->preset, &a->err)) {
        memset(&r, 0, sizeof r);
        r.status = a->err.status;
        r.error = a->err;
    } else {
        pendular_force_moving(&a->preset.c, &a->preset.d, &a->preset.o, &r);
    }
    if (csv == 2) {
        print_force_table(&r);
    } else if (csv) {
        pendular_write_result_csv_header(&b);
        pendular_write_result_csv(&b, &r);
    } else {
        pendular_write_result_json(&b, &r, -1);
        pendular_sb_str(&b, "\n");
    }
    out_flush(&b);
    free(b.buf);
    return r.status == PENDULAR_OK ? 0 : 1;
}

/* cmd_curve: `pendular curve`: the daemon's steps without its cache
 * (pendular_curve_input, or for motion cycle pendular_curve_cycle). */
static int cmd_curve(cli_args *a, int csv)
{
    pendular_sbuf b = {NULL, 0, 0, 0, 0};
    pendular_input *in = &a->preset;
    pendular_curve_info info;
    pendular_cycle_info cinfo;
    int rc = 1;
    pendular_status st = a->bad ? PENDULAR_EINVAL : pendular_input_finish(in, &a->err);
    int cycle = in->d.motion == PENDULAR_MOTION_CYCLE;
    size_t n = st == PENDULAR_OK ? (size_t)in->range.points : 0;
    pendular_point *pts = n ? calloc(cycle ? 2 * n : n, sizeof *pts) : NULL;
    if (st == PENDULAR_OK && !pts) {
        fprintf(stderr, "pendular: out of memory\n");
        goto done;
    }
    if (st == PENDULAR_OK)
        st = cycle ? pendular_curve_cycle(in, pts, pts + n, &cinfo, &a->err)
                   : pendular_curve_input(in, pts, &info, &a->err);
    if (!pendular_curve_answered(st, &a->err)) {
        if (csv == 2) print_error_table(&a->err);
        else print_error(&b, &a->err);
    } else {
        if (csv == 2 && cycle) print_cycle_table(&cinfo, pts, pts + n, n);
        else if (csv == 2) print_curve_table(&info, pts, n);
        else if (csv && cycle) pendular_write_cycle_csv(&b, &cinfo, pts, pts + n, n);
        else if (csv) pendular_write_curve_csv(&b, &info, pts, n);
        else if (cycle) pendular_write_cycle_json(&b, &cinfo, pts, pts + n, n, -1);
        else pendular_write_curve_json(&b, &info, pts, n, -1);
        if (!csv) pendular_sb_str(&b, "\n");
        rc = st == PENDULAR_OK ? 0 : 1;
    }
    out_flush(&b);
done:
    free(b.buf);
    free(pts);
    return rc;
}

/* A CSV header: the column names (each looked up as a field per row), the
 * id column (-1: none) and the unknown columns (an error on every row). */
#define CSV_MAX_COLS 64
typedef struct {
    char name[CSV_MAX_COLS][64];
    int n;
    int id;             /* the column called "id", passed through */
    int unknown;        /* the first unknown column, or -1 */
    char unknown_list[160]; /* all of them, for the message */
} csv_header;

/* split_csv: split line (n bytes, no line end) into cells by RFC 4180: a
 * cell may be quoted ("..."), with "" for a quote inside; unquoted cells are
 * trimmed of blanks.  The cells' text goes to tmp (n bytes suffice), and
 * cell/len point into it.  Returns the number of cells, -1 for a malformed
 * quote (text after a closing quote, a quote inside an unquoted cell, or a
 * quote left open: a record is one line), -2 for over max cells. */
static int split_csv(const char *line, size_t n, char *tmp, const char **cell, size_t *len,
                     int max)
{
    int k = 0;
    size_t i = 0, o = 0;
    for (;;) {
        if (k == max) return -2;
        while (i < n && (line[i] == ' ' || line[i] == '\t')) i++;
        cell[k] = tmp + o;
        size_t start = o;
        if (i < n && line[i] == '"') {
            for (i++;; i++) {
                if (i >= n) return -1;
                if (line[i] == '"') {
                    if (i + 1 < n && line[i + 1] == '"') i++;
                    else break;
                }
                tmp[o++] = line[i];
            }
            for (i++; i < n && (line[i] == ' ' || line[i] == '\t'); i++) {}
            if (i < n && line[i] != ',') return -1;
        } else {
            for (; i < n && line[i] != ','; i++) {
                if (line[i] == '"') return -1;
                tmp[o++] = line[i];
            }
            while (o > start && (tmp[o - 1] == ' ' || tmp[o - 1] == '\t')) o--;
        }
        len[k++] = o - start;
        if (i >= n) return k;
        i++; /* the comma */
    }
}

/* csv_shape_error: *err for a row that split_csv refused (rc < 0). */
static pendular_status csv_shape_error(int rc, pendular_error *err)
{
    memset(err, 0, sizeof *err);
    err->status = PENDULAR_EINVAL;
    snprintf(err->message, sizeof err->message,
             rc == -1 ? "malformed CSV quoting (RFC 4180; a record must be one line)"
                      : "a row has more than %d cells", CSV_MAX_COLS);
    return PENDULAR_EINVAL;
}

/* read_csv_header: the column names of the header line; which is id and
 * which are unknown (for endpoint's fields).  Returns 0, or -1 (err filled)
 * for a header that cannot be split. */
static int read_csv_header(const char *line, size_t n, char *tmp, csv_header *h,
                           pendular_error *err)
{
    const char *cell[CSV_MAX_COLS];
    size_t len[CSV_MAX_COLS];
    int k = split_csv(line, n, tmp, cell, len, CSV_MAX_COLS);
    if (k < 0) return csv_shape_error(k, err), -1;
    h->n = k;
    h->id = h->unknown = -1;
    h->unknown_list[0] = '\0';
    for (int i = 0; i < k; i++) {
        snprintf(h->name[i], sizeof h->name[i], "%.*s", (int)len[i], cell[i]);
        if (strcmp(h->name[i], "id") == 0 && h->id < 0) {
            h->id = i;
            continue;
        }
        if (!h->name[i][0]) continue; /* a nameless column (R's row names): ignored */
        pendular_input probe;
        pendular_error e;
        pendular_input_init(&probe, PENDULAR_FOR_FORCE);
        if (pendular_input_field(&probe, h->name[i], strlen(h->name[i]), &e) >= 0) continue;
        if (h->unknown < 0) h->unknown = i;
        size_t u = strlen(h->unknown_list);
        snprintf(h->unknown_list + u, sizeof h->unknown_list - u, "%s\"%s\"", u ? ", " : "",
                 h->name[i]);
    }
    return 0;
}

/* read_csv_row: one row under header h into *in (from preset); *id, *id_len
 * its id cell (in tmp), if the header has one. */
static pendular_status read_csv_row(const char *line, size_t n, char *tmp, const csv_header *h,
                                    const pendular_input *preset, pendular_input *in,
                                    const char **id, size_t *id_len, pendular_error *err)
{
    const char *cell[CSV_MAX_COLS];
    size_t len[CSV_MAX_COLS];
    *in = *preset;
    int k = split_csv(line, n, tmp, cell, len, CSV_MAX_COLS);
    if (k < 0) return csv_shape_error(k, err);
    if (h->id >= 0 && h->id < k) *id = cell[h->id], *id_len = len[h->id];
    if (k != h->n) {
        memset(err, 0, sizeof *err);
        err->status = PENDULAR_EINVAL;
        snprintf(err->message, sizeof err->message, "a row has %d cells, the header %d", k, h->n);
        return PENDULAR_EINVAL;
    }
    if (h->unknown >= 0) { /* the library's unknown_field, naming every such column */
        int f = pendular_input_field(in, h->name[h->unknown], strlen(h->name[h->unknown]), err);
        (void)f;
        err->field = h->name[h->unknown];
        if (strchr(h->unknown_list, ','))
            snprintf(err->message, sizeof err->message, "unknown fields %s", h->unknown_list);
        return PENDULAR_EINVAL;
    }
    for (int i = 0; i < k; i++) {
        if (len[i] == 0 || i == h->id || !h->name[i][0]) continue; /* empty: not given */
        int f = pendular_input_field(in, h->name[i], strlen(h->name[i]), err);
        if (f < 0) {
            if (!err->field) err->field = h->name[i];
            return PENDULAR_EINVAL;
        }
        pendular_status st = pendular_input_set_text(in, f, cell[i], len[i], err);
        if (st) return st;
    }
    return pendular_input_finish(in, err);
}

/* take_json_id: if the JSON line has a top-level "id" (a string or a
 * number), move it out: *id = its JSON text (malloc'd), *rest = the object
 * without it (malloc'd).  Returns 0 (nothing taken: the line is read as it
 * is), 1 (taken), or -1 (an id of another type: err filled). */
static int take_json_id(const char *line, size_t n, char **id, char **rest, pendular_error *err)
{
    *id = *rest = NULL;
    const char *q = line, *end = line + n;
    while ((q = memchr(q, '"', (size_t)(end - q))) && (end - q < 4 || memcmp(q, "\"id\"", 4) != 0))
        q++; /* quote by quote: a line has a few dozen */
    if (!q || end - q < 4) return 0; /* the usual line: no jansson */
    json_t *o = json_loadb(line, n, JSON_REJECT_DUPLICATES, NULL), *v = json_object_get(o, "id");
    int rc = 0;
    if (v && !json_is_string(v) && !json_is_number(v)) {
        memset(err, 0, sizeof *err);
        err->status = PENDULAR_EINVAL;
        err->code = "wrong_type";
        err->field = "id";
        snprintf(err->message, sizeof err->message, "id must be a string or a number");
        rc = -1;
    } else if (v) {
        *id = json_dumps(v, JSON_ENCODE_ANY | JSON_COMPACT | JSON_REAL_PRECISION(17));
        json_object_del(o, "id");
        *rest = json_dumps(o, JSON_COMPACT | JSON_REAL_PRECISION(17));
        rc = *id && *rest ? 1 : 0;
    }
    json_decref(o);
    return rc;
}

/* cmd_batch: `pendular batch`.  One output line for every input line, so
 * that results join back by line number: a case gives its result (or its
 * error), a blank line or a comment (#...) an empty line, the CSV header the
 * output header.  A UTF-8 byte-order mark and CRLF line ends are taken.  An
 * "id" (JSON field or CSV column) is passed through, first in the output.
 * Input is read with read(2) into a buffer that grows to hold a whole line;
 * results collect in one buffer, written out when large and before every
 * read that may block, so a program that writes a line and waits for its
 * answer gets it. */
static int cmd_batch(cli_args *a, int csv)
{
    pendular_sbuf out = {NULL, 0, 0, 0, 0}, one = {NULL, 0, 0, 0, 0};
    size_t cap = 1 << 16, len = 0, pos = 0, tcap = 0;
    char *buf = malloc(cap), *tmp = NULL;
    csv_header h;
    pendular_error herr;
    int bad = 0, have_header = 0, header_bad = 0, eof = 0, first = 1;
    if (!buf) return 1;
    while (!eof || pos < len) {
        char *nl = memchr(buf + pos, '\n', len - pos);
        if (!nl && !eof) { /* need more input */
            memmove(buf, buf + pos, len - pos);
            len -= pos;
            pos = 0;
            if (len == cap) {
                char *nb = realloc(buf, cap * 2);
                if (!nb) break;
                buf = nb;
                cap *= 2;
            }
            out_flush(&out);
            ssize_t k = read(0, buf + len, cap - len);
            if (k < 0 && errno == EINTR) continue;
            if (k <= 0) eof = 1;
            else len += (size_t)k;
            continue;
        }
        const char *line = buf + pos;
        size_t n = nl ? (size_t)(nl - line) : len - pos;
        pos += n + (nl ? 1 : 0);
        if (first && n >= 3 && memcmp(line, "\xEF\xBB\xBF", 3) == 0) line += 3, n -= 3;
        first = 0;
        if (n && line[n - 1] == '\r') n--;
        size_t sp = 0;
        while (sp < n && (line[sp] == ' ' || line[sp] == '\t')) sp++;
        if (sp == n || line[sp] == '#') { /* blank or comment: an empty line */
            if (nl) pendular_sb_str(&out, "\n");
            continue;
        }
        if (csv && n + 1 > tcap) {
            char *nt = realloc(tmp, n + 1);
            if (!nt) break;
            tmp = nt;
            tcap = n + 1;
        }
        if (csv && !have_header) {
            have_header = 1;
            header_bad = read_csv_header(line, n, tmp, &h, &herr) != 0;
            if (header_bad) h.id = -1;
            if (h.id >= 0) pendular_sb_str(&out, "id,");
            pendular_write_result_csv_header(&out);
            continue;
        }
        pendular_input in;
        pendular_result r;
        pendular_error e;
        char field[64], *jid = NULL, *rest = NULL;
        const char *id = NULL;
        size_t id_len = 0;
        memset(&e, 0, sizeof e);
        pendular_status st;
        if (a->bad) {
            e = a->err;
            st = PENDULAR_EINVAL;
        } else if (csv && header_bad) {
            e = herr;
            st = PENDULAR_EINVAL;
        } else if (csv) {
            st = read_csv_row(line, n, tmp, &h, &a->preset, &in, &id, &id_len, &e);
        } else {
            int t = take_json_id(line, n, &jid, &rest, &e);
            st = t < 0 ? PENDULAR_EINVAL
                       : pd_read_json(t ? rest : line, t ? strlen(rest) : n, PENDULAR_FOR_FORCE,
                                      &a->preset, &in, &e, field, NULL);
        }
        if (st == PENDULAR_OK) {
            pendular_force_moving(&in.c, &in.d, &in.o, &r);
        } else {
            memset(&r, 0, sizeof r);
            r.status = st;
            r.error = e;
        }
        if (r.status != PENDULAR_OK) bad = 1;
        if (csv) {
            if (h.id >= 0) {
                char idc[256];
                snprintf(idc, sizeof idc, "%.*s", (int)(id_len < 255 ? id_len : 255), id ? id : "");
                pendular_sb_csv(&out, idc);
                pendular_sb_str(&out, ",");
            }
            pendular_write_result_csv(&out, &r);
        } else if (jid) { /* {"id":ID, then the result's members */
            one.len = 0;
            pendular_write_result_json(&one, &r, -1);
            pendular_sb_str(&out, "{\"id\":");
            pendular_sb_str(&out, jid);
            pendular_sb_str(&out, ",");
            if (one.len > 1) pendular_sb_mem(&out, one.buf + 1, one.len - 1);
            pendular_sb_str(&out, "\n");
        } else {
            if (pendular_write_result_json(&out, &r, -1)) out.failed = 0; /* cannot happen */
            pendular_sb_str(&out, "\n");
        }
        free(jid);
        free(rest);
        if (out.failed) break;
        if (out.len > (1u << 16)) out_flush(&out);
    }
    out_flush(&out);
    free(out.buf);
    free(one.buf);
    free(buf);
    free(tmp);
    return bad;
}

/* read_all: all of f into a malloc'd buffer (*len bytes), or NULL. */
static char *read_all(FILE *f, size_t *len)
{
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap) break;
        char *nb = realloc(buf, cap *= 2);
        if (!nb) free(buf);
        buf = nb;
    }
    *len = n;
    return buf;
}

/* cmd_scene: `pendular scene < scene.json`: the scene of POST /scene read
 * by the same reader, solved on this thread (no cache), written by the same
 * writer (JSON, or the bridges as CSV). */
static int cmd_scene(int argc, char **argv)
{
    int csv = 0;
    unsigned long max = PENDULAR_SCENE_MAX_PARTICLES;
    for (int i = 2; i < argc; i++) {
        const char *k = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        char *end = NULL;
        if (strcmp(k, "--help") == 0 || strcmp(k, "-h") == 0) {
            puts("usage: pendular scene [--format json|csv] [--max-particles N] < scene.json\n"
                 "  Reads a scene (the body of POST /scene: particles, bridges or\n"
                 "  volume_per_bridge, surface_tension, ...) and prints its bridges, the net\n"
                 "  force on every particle, the counts and the effects (csv: the bridges).");
            return 0;
        }
        if (strcmp(k, "--format") == 0 && v && (strcmp(v, "csv") == 0 || strcmp(v, "json") == 0)) {
            csv = strcmp(v, "csv") == 0;
            i++;
        } else if (strcmp(k, "--max-particles") == 0 && v && (max = strtoul(v, &end, 10)) > 1 &&
                   *end == '\0') {
            i++;
        } else {
            fprintf(stderr, "pendular scene: bad argument %s (see --help)\n", k);
            return 2;
        }
    }
    size_t len = 0;
    char *doc = read_all(stdin, &len), *body = NULL;
    pendular_scene_input in;
    pendular_scene_result r;
    pendular_error e;
    pendular_sbuf b = {NULL, 0, 0, 0, 0};
    memset(&r, 0, sizeof r);
    memset(&e, 0, sizeof e);
    double t0 = pendular_clock(); /* wall time: the bridges are solved on every core */
    int failed = 1;
    if (!doc) {
        pendular_write_error_json(&b, "internal_error", NULL, "out of memory reading the scene");
    } else if (pendular_scene_read_json(doc, len, max, &in, &e)) {
        pendular_write_error_json(&b, in.code, e.field, e.message);
    } else if (pendular_scene_run(&in.scene, NULL, NULL, &r) != PENDULAR_OK) {
        pendular_write_error_json(&b, pendular_error_code(&r.error), r.error.field, r.error.message);
    } else {
        body = csv ? pendular_scene_write_csv(&in.scene, &r, &len)
                   : pendular_scene_write_json(&in.scene, &r, pendular_clock() - t0, &len);
        failed = body == NULL;
        if (!body) pendular_write_error_json(&b, "internal_error", NULL, "out of memory writing");
    }
    if (body) {
        fwrite(body, 1, len, stdout);
        if (!csv) fputc('\n', stdout);
    } else {
        pendular_sb_str(&b, "\n");
        out_flush(&b);
    }
    free(body);
    free(b.buf);
    free(doc);
    pendular_scene_free(&r);
    if (doc) pendular_scene_input_free(&in);
    return failed;
}

/* main: dispatch on the command word. */
int main(int argc, char **argv)
{
    static cli_args a;
    if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(argc < 2 ? stderr : stdout, NULL);
        return argc < 2 ? 2 : 0;
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("pendular %s (solver %d)\n", PENDULAR_VERSION, PENDULAR_SOLVER_VERSION);
        return 0;
    }
    const char *cmd = argv[1];
    if (strcmp(cmd, "scene") == 0) return cmd_scene(argc, argv);
    int force = strcmp(cmd, "force") == 0, curve = strcmp(cmd, "curve") == 0;
    if (!force && !curve && strcmp(cmd, "batch") != 0) {
        fprintf(stderr, "pendular: unknown command \"%s\"\n", cmd);
        usage(stderr, NULL);
        return 2;
    }
    int rc = parse_args(argc, argv, curve ? PENDULAR_FOR_CURVE : PENDULAR_FOR_FORCE, &a);
    if (rc) {
        usage(rc > 0 ? stdout : stderr, cmd);
        return rc > 0 ? 0 : 2;
    }
    int csv = check_format(a.format, force || curve ? "json" : "jsonl", force || curve);
    if (csv < 0) return 2;
    if (force) return cmd_force(&a, csv);
    if (curve) return cmd_curve(&a, csv);
    return cmd_batch(&a, csv);
}
