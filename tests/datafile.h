/*
 * datafile.h — reading the experimental curves of ../shared/data (two-column
 * CSV, one header row), shared by the tests and the benchmark.  Header-only,
 * libc only.
 */
#ifndef PENDULAR_DATAFILE_H
#define PENDULAR_DATAFILE_H

#include <stdio.h>
#include <stdlib.h>

/* data_path: the path of a file of ../shared/data (relative to the repo
 * root, where the tests run); PENDULAR_DATA overrides the folder. */
static inline const char *data_path(const char *name, char *buf, size_t n)
{
    const char *dir = getenv("PENDULAR_DATA");
    snprintf(buf, n, "%s/%s", dir ? dir : "../shared/data", name);
    return buf;
}

/* read_xy: read a two-column CSV with one header row into x[], y[] (at most
 * cap rows).  Returns the number of rows, or -1 if the file cannot be read. */
static inline int read_xy(const char *path, double *x, double *y, int cap)
{
    FILE *f = fopen(path, "r");
    char line[256];
    int n = 0;
    if (!f) return -1;
    if (!fgets(line, sizeof line, f)) { fclose(f); return -1; }
    while (n < cap && fgets(line, sizeof line, f))
        if (sscanf(line, "%lf,%lf", &x[n], &y[n]) == 2) n++;
    fclose(f);
    return n;
}

#endif
