/* SPDX-License-Identifier: Apache-2.0
 *
 * Reader for the plain-text atmosphere tables under data/atmos/ (format: '#' comment header,
 * then one row of whitespace-separated numbers per line; see each file's header) and the
 * segment search used to interpolate them. Every error names the file and line so a bad data
 * file is found at once: "path:line: what is wrong".
 */
#include "atmos_internal.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LINE_MAX_CHARS       1024
#define ATMOS_TABLE_MAX_COLS 8

typedef struct {
    const char *path;
    FILE *fp;
    long line;
    char *err;
    size_t err_len;
} reader_t;

static int fail(const reader_t *r, const char *what)
{
    (void)snprintf(r->err, r->err_len, "%s:%ld: %s", r->path, r->line, what);
    return -1;
}

static int is_blank_or_comment(const char *s)
{
    while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') {
        s++;
    }
    return *s == '\0' || *s == '#';
}

/* Parses exactly n numbers from s into v; -1 with a message when the row is malformed. */
static int parse_row(const reader_t *r, const char *s, size_t n, double *v)
{
    char msg[96];
    for (size_t c = 0; c < n; c++) {
        char *end = NULL;
        errno = 0;
        v[c] = strtod(s, &end);
        if (end == s) {
            (void)snprintf(msg, sizeof msg,
                           "expected %zu numbers, column %zu is missing or not a "
                           "number",
                           n, c + 1);
            return fail(r, msg);
        }
        if (errno == ERANGE) {
            (void)snprintf(msg, sizeof msg, "column %zu is out of range", c + 1);
            return fail(r, msg);
        }
        s = end;
    }
    if (!is_blank_or_comment(s)) {
        (void)snprintf(msg, sizeof msg, "more than %zu columns", n);
        return fail(r, msg);
    }
    return 0;
}

static int check_row(const reader_t *r, const double *v, size_t n, unsigned positive_mask,
                     size_t row, double prev_alt)
{
    char msg[96];
    for (size_t c = 0; c < n; c++) {
        if (!isfinite(v[c])) {
            (void)snprintf(msg, sizeof msg, "column %zu is not a finite number", c + 1);
            return fail(r, msg);
        }
    }
    if (row > 0 && !(v[0] > prev_alt)) {
        return fail(r, "altitude does not increase strictly");
    }
    for (size_t c = 1; c < n; c++) {
        if ((positive_mask & (1u << c)) != 0u && !(v[c] > 0.0)) {
            (void)snprintf(msg, sizeof msg, "column %zu must be > 0", c + 1);
            return fail(r, msg);
        }
    }
    return 0;
}

static int read_rows(reader_t *r, size_t n_cols, double *const cols[], const double scale[],
                     unsigned positive_mask, size_t *n_rows, long *row_line)
{
    char buf[LINE_MAX_CHARS];
    double v[ATMOS_TABLE_MAX_COLS];
    double prev_alt = 0.0;
    size_t row = 0;
    while (fgets(buf, sizeof buf, r->fp) != NULL) {
        r->line++;
        if (strchr(buf, '\n') == NULL && !feof(r->fp)) {
            return fail(r, "line too long");
        }
        if (is_blank_or_comment(buf)) {
            continue;
        }
        if (row >= ATMOS_MAX_ROWS) {
            return fail(r, "too many rows (limit ATMOS_MAX_ROWS)");
        }
        if (parse_row(r, buf, n_cols, v) != 0 ||
            check_row(r, v, n_cols, positive_mask, row, prev_alt) != 0) {
            return -1;
        }
        prev_alt = v[0];
        if (row_line != NULL) {
            row_line[row] = r->line;
        }
        for (size_t c = 0; c < n_cols; c++) {
            cols[c][row] = v[c] * scale[c];
        }
        row++;
    }
    if (ferror(r->fp)) {
        return fail(r, "read error");
    }
    if (row < 2) {
        r->line = 0;
        return fail(r, "fewer than 2 data rows");
    }
    *n_rows = row;
    return 0;
}

int atmos_read_table(const char *path, size_t n_cols, double *const cols[], const double scale[],
                     unsigned positive_mask, size_t *n_rows, long *row_line, char *err,
                     size_t err_len)
{
    reader_t r = {path, NULL, 0, err, err_len};
    if (n_cols == 0 || n_cols > ATMOS_TABLE_MAX_COLS) {
        return fail(&r, "internal error: bad column count");
    }
    r.fp = fopen(path, "r");
    if (r.fp == NULL) {
        char msg[160];
        (void)snprintf(msg, sizeof msg, "cannot open: %s", strerror(errno));
        return fail(&r, msg);
    }
    int rc = read_rows(&r, n_cols, cols, scale, positive_mask, n_rows, row_line);
    if (fclose(r.fp) != 0 && rc == 0) {
        r.line = 0;
        rc = fail(&r, "close failed");
    }
    return rc;
}

size_t atmos_table_segment(const atmos_table_t *t, double alt_m)
{
    size_t lo = 0;
    size_t hi = t->n_rows - 1;
    /* Binary search: at most log2(ATMOS_MAX_ROWS) + 1 passes. */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (alt_m < t->alt_m[mid]) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    return lo;
}

int atmos_data_path(char *out, size_t out_len, const char *data_dir, const char *name, char *err,
                    size_t err_len)
{
    int n = snprintf(out, out_len, "%s/%s", data_dir, name);
    if (n < 0 || (size_t)n >= out_len) {
        (void)snprintf(err, err_len, "atmos: data path too long: %s/%s", data_dir, name);
        return -1;
    }
    return 0;
}
