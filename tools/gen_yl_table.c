/*
 * gen_yl_table.c — writes the data file of the "young-laplace-table" model
 * (`make table`: YLT_NQ young-laplace stability limits and up to YLT_NC
 * force solves, spread over THREADS threads, default 2).  Every line of
 * nodes is computed by ylt_line (lib/yl_table.c), the same function the test
 * uses to recompute a slice and compare it bit for bit, and the second
 * differences by ylt_second_differences; each line is independent of the
 * others, so the file does not depend on the number of threads.  The format
 * is described in yl_table.h.
 *
 * Usage: gen_yl_table OUTFILE [THREADS]   (prints progress and the failures)
 */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "yl_table.h"

/* put_f32: v as 4 little-endian bytes at p. */
static void put_f32(unsigned char *p, float v)
{
    unsigned int u;
    memcpy(&u, &v, 4);
    for (int i = 0; i < 4; i++) p[i] = (unsigned char)(u >> (8 * i));
}

/* The work shared by the threads: the next line to compute, and the
 * results (q per line, c per node). */
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static size_t next_line, lines_done;
static float *qv, *cv;
static time_t t0;

/* worker: compute lines until none is left, printing progress every 5 %. */
static void *worker(void *arg)
{
    (void)arg;
    for (;;) {
        pthread_mutex_lock(&lock);
        size_t line = next_line++;
        pthread_mutex_unlock(&lock);
        if (line >= YLT_NQ) return NULL;
        int iw = (int)(line % YLT_NW), ib = (int)(line / YLT_NW % YLT_NB);
        int ia = (int)(line / ((size_t)YLT_NW * YLT_NB) % YLT_NA);
        int ir = (int)(line / ((size_t)YLT_NW * YLT_NB * YLT_NA));
        ylt_line(ir, ia, ib, iw, &qv[line], &cv[line * YLT_NS]);
        pthread_mutex_lock(&lock);
        size_t done = ++lines_done;
        pthread_mutex_unlock(&lock);
        if (done % (YLT_NQ / 20) == 0)
            fprintf(stderr, "%zu of %zu lines, %ld s\n", done, (size_t)YLT_NQ,
                    (long)(time(NULL) - t0));
    }
}

int main(int argc, char **argv)
{
    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: gen_yl_table OUTFILE [THREADS]\n");
        return 2;
    }
    int nt = argc == 3 ? atoi(argv[2]) : 2;
    if (nt < 1 || nt > 64) nt = 1;
    unsigned char *buf = calloc(1, YLT_BYTES);
    float *d[4];
    qv = calloc(YLT_NQ, sizeof *qv);
    cv = calloc(YLT_NC, sizeof *cv);
    for (int k = 0; k < 4; k++) d[k] = calloc(YLT_NC, sizeof **d);
    if (!buf || !qv || !cv || !d[0] || !d[1] || !d[2] || !d[3]) return 1;
    t0 = time(NULL);
    pthread_t th[64];
    for (int i = 0; i < nt; i++)
        if (pthread_create(&th[i], NULL, worker, NULL) != 0) return 1;
    for (int i = 0; i < nt; i++) pthread_join(th[i], NULL);
    ylt_second_differences(cv, d);
    ylt_header(buf);
    unsigned char *qp = buf + YLT_HEADER, *cp = qp + 4 * YLT_NQ;
    size_t qbad = 0, cbad = 0;
    for (size_t line = 0; line < YLT_NQ; line++) {
        put_f32(qp + 4 * line, qv[line]);
        qbad += qv[line] == 0.0f;
    }
    for (size_t node = 0; node < YLT_NC; node++) {
        unsigned char *p = cp + 4 * YLT_NV * node;
        put_f32(p, cv[node]);
        for (int k = 0; k < 4; k++) put_f32(p + 4 * (k + 1), d[k][node]);
        cbad += cv[node] == 0.0f;
    }
    FILE *f = fopen(argv[1], "wb");
    if (!f || fwrite(buf, 1, YLT_BYTES, f) != YLT_BYTES || fclose(f) != 0) {
        perror(argv[1]);
        return 1;
    }
    printf("wrote %s: %zu bytes in %ld s on %d threads; %zu of %zu limits failed, %zu of %zu "
           "nodes without a force (beyond the cut or failed; stored as 0)\n",
           argv[1], (size_t)YLT_BYTES, (long)(time(NULL) - t0), nt, qbad, (size_t)YLT_NQ, cbad,
           (size_t)YLT_NC);
    free(buf);
    free(qv);
    free(cv);
    for (int k = 0; k < 4; k++) free(d[k]);
    return 0;
}
