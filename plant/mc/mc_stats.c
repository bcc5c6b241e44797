/* SPDX-License-Identifier: Apache-2.0
 *
 * Campaign statistics (see mc_stats.h). Clopper-Pearson bounds are quantiles of the beta
 * distribution (C. J. Clopper, E. S. Pearson, Biometrika 26, 1934):
 *   lo = B^-1(alpha/2; k, n - k + 1),  hi = B^-1(1 - alpha/2; k + 1, n - k),
 * with the regularized incomplete beta function I_x(a, b) from its continued fraction
 * (modified Lentz evaluation) and inverted by bisection. The footprint ellipse axes are
 * k sqrt(lambda) for the eigenvalues lambda of the 2 x 2 sample covariance: k = 3 for the
 * 3-sigma ellipse (probability 1 - exp(-4.5) = 98.89 % for a bivariate normal) and
 * k = sqrt(-2 ln 0.01) = 3.035 for the 99 % ellipse.
 */
#define _POSIX_C_SOURCE 200809L

#include "mc_stats.h"

#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "mc_metrics.h"
#include "scenario_yaml.h"

#define FIELDS_MAX   (5 + MC_DISPERSIONS_MAX + MC_METRICS_MAX)
#define CHUNK        32 /* numeric columns per pass */
#define TEXTS_MAX    16 /* distinct values counted per text column */
#define LEAD_FIELDS  4  /* index, seed, status, stop_reason */
#define BISECT_STEPS 100

/* ---- the beta distribution ---- */

static double beta_cf(double a, double b, double x)
{
    const double tiny = 1e-300;
    double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
    d = fabs(d) < tiny ? tiny : d;
    d = 1.0 / d;
    double h = d;
    for (int m = 1; m <= 300; m++) {
        double m2 = 2.0 * m;
        double aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
        for (int half = 0; half < 2; half++) {
            d = 1.0 + aa * d;
            d = fabs(d) < tiny ? tiny : d;
            c = 1.0 + aa / c;
            c = fabs(c) < tiny ? tiny : c;
            d = 1.0 / d;
            h *= d * c;
            aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
        }
        if (fabs(d * c - 1.0) < 1e-15) {
            break;
        }
    }
    return h;
}

/* I_x(a, b). */
static double beta_reg(double a, double b, double x)
{
    if (x <= 0.0) {
        return 0.0;
    }
    if (x >= 1.0) {
        return 1.0;
    }
    double front = exp(lgamma(a + b) - lgamma(a) - lgamma(b) + a * log(x) + b * log1p(-x));
    return x < (a + 1.0) / (a + b + 2.0) ? front * beta_cf(a, b, x) / a
                                         : 1.0 - front * beta_cf(b, a, 1.0 - x) / b;
}

static double beta_quantile(double p, double a, double b)
{
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < BISECT_STEPS; i++) {
        double mid = 0.5 * (lo + hi);
        if (beta_reg(a, b, mid) < p) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

void mc_clopper_pearson(uint32_t k, uint32_t n, double alpha, double *lo, double *hi)
{
    *lo = k == 0u ? 0.0 : beta_quantile(0.5 * alpha, k, (double)(n - k) + 1.0);
    *hi = k == n ? 1.0 : beta_quantile(1.0 - 0.5 * alpha, (double)k + 1.0, (double)(n - k));
}

double mc_percentile(const double *sorted, size_t n, double p)
{
    if (n == 0u) {
        return NAN;
    }
    double h = (double)(n - 1u) * p / 100.0;
    size_t i = (size_t)floor(h);
    return i + 1u < n ? sorted[i] + (h - (double)i) * (sorted[i + 1u] - sorted[i]) : sorted[n - 1u];
}

/* ---- trials.csv ---- */

typedef struct {
    size_t n;
    char *f[FIELDS_MAX];
} row_t;

/* Splits line (its '\n' removed) into fields in place, unquoting. */
static void split(char *line, row_t *r)
{
    r->n = 0u;
    char *p = line;
    while (r->n < FIELDS_MAX) {
        char *out = p;
        r->f[r->n++] = p;
        if (*p == '"') {
            char *w = p;
            for (p++; *p != '\0'; p++) {
                if (*p == '"' && p[1] == '"') {
                    *w++ = '"';
                    p++;
                } else if (*p == '"') {
                    p++;
                    break;
                } else {
                    *w++ = *p;
                }
            }
            r->f[r->n - 1u] = out;
            char *end = p;
            *w = '\0';
            p = end;
        } else {
            p += strcspn(p, ",");
        }
        if (*p != ',') {
            *p = '\0';
            return;
        }
        *p++ = '\0';
    }
}

typedef struct {
    FILE *f;
    char *line;
    size_t cap;
    row_t row;
} reader_t;

static bool next_row(reader_t *rd)
{
    ssize_t n = getline(&rd->line, &rd->cap, rd->f);
    if (n <= 0) {
        return false;
    }
    if (rd->line[n - 1] == '\n') {
        rd->line[n - 1] = '\0';
    }
    split(rd->line, &rd->row);
    return true;
}

static int open_reader(reader_t *rd, const char *dir, row_t *header, char names[][MC_PATH_MAX],
                       char *err, size_t len)
{
    char path[640];
    snprintf(path, sizeof path, "%s/trials.csv", dir);
    memset(rd, 0, sizeof *rd);
    rd->f = fopen(path, "r");
    if (rd->f == NULL || !next_row(rd)) {
        snprintf(err, len, "%s: cannot read: %s", path, rd->f == NULL ? strerror(errno) : "empty");
        if (rd->f != NULL) {
            fclose(rd->f);
        }
        return -1;
    }
    header->n = rd->row.n;
    for (size_t i = 0u; names != NULL && i < rd->row.n; i++) {
        snprintf(names[i], MC_PATH_MAX, "%s", rd->row.f[i]);
    }
    return 0;
}

static void close_reader(reader_t *rd)
{
    fclose(rd->f);
    free(rd->line);
}

/* ---- pass 1: counts, criteria, texts, footprint sums ---- */

typedef struct {
    char value[TEXTS_MAX][MC_TEXT_MAX];
    uint32_t count[TEXTS_MAX];
    size_t n;
    uint32_t other;
} text_counts_t;

typedef struct {
    size_t fields, inputs_end; /* columns [LEAD, inputs_end) inputs, then metrics to fields - 1 */
    char (*name)[MC_PATH_MAX];
    uint32_t rows, completed, failed, errors;
    bool *is_text;
    text_counts_t *texts;
    int crit_col[MC_CRITERIA_MAX];
    uint32_t crit_ok[MC_CRITERIA_MAX];
    int down_col, cross_col, outcome_col, dv_col;
    double sx, sy, sxx, syy, sxy; /* footprint sums over the landed trials */
    uint32_t n_foot, captured, within_budget;
} pass1_t;

static int column(const pass1_t *p, const char *name)
{
    for (size_t i = p->inputs_end; i + 1u < p->fields; i++) {
        if (strcmp(p->name[i], name) == 0) {
            return (int)i;
        }
    }
    return -1;
}

static bool number_of(const char *s, double *v)
{
    return s[0] != '\0' && scn_parse_number(s, v);
}

static void count_text(text_counts_t *t, const char *s)
{
    for (size_t i = 0u; i < t->n; i++) {
        if (strcmp(t->value[i], s) == 0) {
            t->count[i]++;
            return;
        }
    }
    if (t->n < TEXTS_MAX) {
        snprintf(t->value[t->n], MC_TEXT_MAX, "%s", s);
        t->count[t->n++] = 1u;
    } else {
        t->other++;
    }
}

static bool criterion_met(const mc_criterion_t *c, const row_t *r, int col, bool completed)
{
    if (!completed || col < 0 || (size_t)col >= r->n || r->f[col][0] == '\0') {
        return false;
    }
    double v;
    return number_of(r->f[col], &v) ? mc_criterion_holds(c, v, NULL)
                                    : mc_criterion_holds(c, 0.0, r->f[col]);
}

static void scan_row(pass1_t *p, const mc_spec_t *spec, const row_t *r, double budget)
{
    p->rows++;
    const char *status = r->n > 2u ? r->f[2] : "";
    bool completed = strcmp(status, "completed") == 0;
    p->completed += completed ? 1u : 0u;
    p->failed += strcmp(status, "failed") == 0 ? 1u : 0u;
    p->errors += strcmp(status, "error") == 0 ? 1u : 0u;
    for (size_t i = LEAD_FIELDS; i + 1u < p->fields && i < r->n; i++) {
        double v;
        if (r->f[i][0] != '\0' && !number_of(r->f[i], &v)) {
            p->is_text[i] = true;
        }
        if (p->is_text[i] && r->f[i][0] != '\0' && (completed || i < p->inputs_end)) {
            count_text(&p->texts[i], r->f[i]);
        }
    }
    for (size_t k = 0u; k < spec->n_success; k++) {
        p->crit_ok[k] += criterion_met(&spec->success[k], r, p->crit_col[k], completed) ? 1u : 0u;
    }
    double x, y, dv;
    if (completed && p->down_col >= 0 && number_of(r->f[p->down_col], &x) &&
        number_of(r->f[p->cross_col], &y)) {
        p->n_foot++;
        p->sx += x;
        p->sy += y;
        p->sxx += x * x;
        p->syy += y * y;
        p->sxy += x * y;
    }
    bool captured =
        completed && p->outcome_col >= 0 && strcmp(r->f[p->outcome_col], "captured") == 0;
    p->captured += captured ? 1u : 0u;
    p->within_budget += captured && budget > 0.0 && p->dv_col >= 0 &&
                                number_of(r->f[p->dv_col], &dv) && dv <= budget
                            ? 1u
                            : 0u;
}

/* ---- later passes: the numeric columns, a chunk at a time ---- */

static int compare_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static cJSON *numeric_stats(double *v, size_t n)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddNumberToObject(o, "n", (double)n);
    if (n == 0u) {
        return o;
    }
    qsort(v, n, sizeof *v, compare_double);
    double sum = 0.0;
    for (size_t i = 0u; i < n; i++) {
        sum += v[i];
    }
    double mean = sum / (double)n, ss = 0.0;
    for (size_t i = 0u; i < n; i++) {
        ss += (v[i] - mean) * (v[i] - mean);
    }
    static const double P[] = {0.135, 1.0, 50.0, 99.0, 99.865};
    static const char *const PN[] = {"p0_135", "p1", "p50", "p99", "p99_865"};
    cJSON_AddNumberToObject(o, "mean", mean);
    cJSON_AddNumberToObject(o, "std", n > 1u ? sqrt(ss / (double)(n - 1u)) : 0.0);
    cJSON_AddNumberToObject(o, "min", v[0]);
    cJSON_AddNumberToObject(o, "max", v[n - 1u]);
    for (size_t i = 0u; i < 5u; i++) {
        cJSON_AddNumberToObject(o, PN[i], mc_percentile(v, n, P[i]));
    }
    return o;
}

static cJSON *text_stats(const text_counts_t *t)
{
    cJSON *o = cJSON_CreateObject();
    cJSON *c = cJSON_AddObjectToObject(o, "counts");
    for (size_t i = 0u; i < t->n; i++) {
        cJSON_AddNumberToObject(c, t->value[i], t->count[i]);
    }
    if (t->other > 0u) {
        cJSON_AddNumberToObject(o, "other", t->other);
    }
    return o;
}

/* Columns [from, to) that are numbers: their statistics into inputs / metrics. */
static int chunk_stats(const pass1_t *p, const char *dir, size_t from, size_t to, double *buf,
                       cJSON *inputs, cJSON *metrics, char *err, size_t len)
{
    reader_t rd;
    row_t header;
    if (open_reader(&rd, dir, &header, NULL, err, len) != 0) {
        return -1;
    }
    size_t n[CHUNK] = {0};
    while (next_row(&rd)) {
        bool completed = rd.row.n > 2u && strcmp(rd.row.f[2], "completed") == 0;
        for (size_t c = from; c < to && c < rd.row.n; c++) {
            double v;
            if (!p->is_text[c] && (completed || c < p->inputs_end) && number_of(rd.row.f[c], &v)) {
                buf[(c - from) * p->rows + n[c - from]++] = v;
            }
        }
    }
    close_reader(&rd);
    for (size_t c = from; c < to; c++) {
        cJSON *dst = c < p->inputs_end ? inputs : metrics;
        cJSON_AddItemToObject(dst, p->name[c],
                              p->is_text[c]
                                  ? text_stats(&p->texts[c])
                                  : numeric_stats(buf + (c - from) * p->rows, n[c - from]));
    }
    return 0;
}

/* ---- campaign.json ---- */

static cJSON *interval(uint32_t k, uint32_t n)
{
    double lo = 0.0, hi = 1.0;
    mc_clopper_pearson(k, n, 0.05, &lo, &hi);
    cJSON *ci = cJSON_CreateArray();
    cJSON_AddItemToArray(ci, cJSON_CreateNumber(lo));
    cJSON_AddItemToArray(ci, cJSON_CreateNumber(hi));
    return ci;
}

static void add_success(cJSON *root, const pass1_t *p, const mc_spec_t *spec)
{
    cJSON *list = cJSON_AddArrayToObject(root, "success");
    for (size_t k = 0u; k < spec->n_success; k++) {
        cJSON *c = cJSON_CreateObject();
        cJSON_AddStringToObject(c, "criterion", spec->success[k].text);
        cJSON_AddNumberToObject(c, "successes", p->crit_ok[k]);
        cJSON_AddNumberToObject(c, "trials", p->rows);
        cJSON_AddNumberToObject(c, "fraction",
                                p->rows > 0u ? (double)p->crit_ok[k] / p->rows : 0.0);
        cJSON_AddItemToObject(c, "ci95", interval(p->crit_ok[k], p->rows));
        cJSON_AddItemToArray(list, c);
    }
}

static cJSON *ellipse(double l1, double l2, double angle_deg, double k, double probability)
{
    cJSON *e = cJSON_CreateObject();
    cJSON_AddNumberToObject(e, "semi_major_m", k * sqrt(fmax(l1, 0.0)));
    cJSON_AddNumberToObject(e, "semi_minor_m", k * sqrt(fmax(l2, 0.0)));
    cJSON_AddNumberToObject(e, "orientation_deg", angle_deg);
    cJSON_AddNumberToObject(e, "scale", k);
    cJSON_AddNumberToObject(e, "probability", probability);
    return e;
}

/* Landing footprint in the local track frame (x downrange, y crossrange), about its mean. */
static void add_footprint(cJSON *root, const pass1_t *p)
{
    if (p->down_col < 0 || p->n_foot < 3u) {
        return;
    }
    double n = p->n_foot, mx = p->sx / n, my = p->sy / n;
    double cxx = (p->sxx - n * mx * mx) / (n - 1.0), cyy = (p->syy - n * my * my) / (n - 1.0);
    double cxy = (p->sxy - n * mx * my) / (n - 1.0);
    double mid = 0.5 * (cxx + cyy), r = hypot(0.5 * (cxx - cyy), cxy);
    double angle = 0.5 * atan2(2.0 * cxy, cxx - cyy) * 180.0 / 3.14159265358979323846;
    cJSON *f = cJSON_AddObjectToObject(root, "footprint");
    cJSON_AddStringToObject(f, "frame",
                            "x: target.downrange_error_m, y: target.crossrange_error_m; "
                            "orientation from x towards y");
    cJSON_AddNumberToObject(f, "n", n);
    cJSON_AddNumberToObject(f, "mean_downrange_m", mx);
    cJSON_AddNumberToObject(f, "mean_crossrange_m", my);
    cJSON_AddNumberToObject(f, "std_downrange_m", sqrt(fmax(cxx, 0.0)));
    cJSON_AddNumberToObject(f, "std_crossrange_m", sqrt(fmax(cyy, 0.0)));
    cJSON_AddNumberToObject(f, "correlation", cxx > 0.0 && cyy > 0.0 ? cxy / sqrt(cxx * cyy) : 0.0);
    cJSON_AddItemToObject(f, "ellipse_3sigma",
                          ellipse(mid + r, mid - r, angle, 3.0, 1.0 - exp(-4.5)));
    cJSON_AddItemToObject(f, "ellipse_99",
                          ellipse(mid + r, mid - r, angle, sqrt(-2.0 * log(0.01)), 0.99));
}

static void add_aerocapture(cJSON *root, const pass1_t *p, double budget)
{
    if (p->outcome_col < 0) {
        return;
    }
    cJSON *a = cJSON_AddObjectToObject(root, "aerocapture");
    cJSON_AddNumberToObject(a, "captured", p->captured);
    cJSON_AddNumberToObject(a, "trials", p->rows);
    cJSON_AddNumberToObject(a, "capture_fraction",
                            p->rows > 0u ? (double)p->captured / p->rows : 0.0);
    cJSON_AddItemToObject(a, "capture_ci95", interval(p->captured, p->rows));
    if (budget > 0.0 && p->dv_col >= 0) {
        cJSON_AddNumberToObject(a, "dv_budget_mps", budget);
        cJSON_AddNumberToObject(a, "within_budget", p->within_budget);
        cJSON_AddNumberToObject(a, "dv_budget_fraction",
                                p->rows > 0u ? (double)p->within_budget / p->rows : 0.0);
        cJSON_AddItemToObject(a, "dv_budget_ci95", interval(p->within_budget, p->rows));
    }
}

static int write_json(const char *dir, cJSON *root, char *err, size_t len)
{
    char path[640], tmp[660];
    snprintf(path, sizeof path, "%s/campaign.json", dir);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    char *text = cJSON_Print(root);
    FILE *f = text != NULL ? fopen(tmp, "w") : NULL;
    bool ok = f != NULL && fputs(text, f) >= 0 && fputc('\n', f) != EOF;
    ok = (f != NULL && fclose(f) == 0) && ok && rename(tmp, path) == 0;
    free(text);
    if (!ok) {
        snprintf(err, len, "%s: cannot write: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

static int first_pass(pass1_t *p, const mc_stats_input_t *in, char *err, size_t len)
{
    reader_t rd;
    row_t header;
    if (open_reader(&rd, in->dir, &header, p->name, err, len) != 0) {
        return -1;
    }
    p->fields = header.n;
    p->inputs_end = LEAD_FIELDS + in->spec->n;
    if (p->fields < p->inputs_end + 1u) {
        close_reader(&rd);
        snprintf(err, len, "%s/trials.csv: its header does not match the dispersions", in->dir);
        return -1;
    }
    for (size_t k = 0u; k < in->spec->n_success; k++) {
        p->crit_col[k] = column(p, in->spec->success[k].metric);
    }
    p->down_col = column(p, "target.downrange_error_m");
    p->cross_col = column(p, "target.crossrange_error_m");
    p->down_col = p->cross_col < 0 ? -1 : p->down_col;
    p->outcome_col = column(p, "aerocapture.outcome");
    p->dv_col = column(p, "aerocapture.dv_total_mps");
    while (next_row(&rd)) {
        scan_row(p, in->spec, &rd.row, in->spec->dv_budget_mps);
    }
    close_reader(&rd);
    return 0;
}

static cJSON *header_json(const mc_stats_input_t *in, const pass1_t *p)
{
    cJSON *root = cJSON_CreateObject();
    cJSON *c = cJSON_AddObjectToObject(root, "campaign");
    cJSON_AddStringToObject(c, "scenario", in->scenario);
    cJSON_AddStringToObject(c, "dispersions", in->spec->path);
    cJSON_AddNumberToObject(c, "seed", in->seed);
    cJSON_AddStringToObject(c, "config_hash", in->config_hash);
    cJSON *t = cJSON_AddObjectToObject(root, "trials");
    cJSON_AddNumberToObject(t, "total", p->rows);
    cJSON_AddNumberToObject(t, "completed", p->completed);
    cJSON_AddNumberToObject(t, "failed", p->failed);
    cJSON_AddNumberToObject(t, "error", p->errors);
    return root;
}

int mc_stats_write(const mc_stats_input_t *in, char *err, size_t len)
{
    pass1_t p;
    memset(&p, 0, sizeof p);
    p.name = calloc(FIELDS_MAX, sizeof *p.name);
    p.is_text = calloc(FIELDS_MAX, sizeof *p.is_text);
    p.texts = calloc(FIELDS_MAX, sizeof *p.texts);
    int rc =
        p.name != NULL && p.is_text != NULL && p.texts != NULL ? first_pass(&p, in, err, len) : -1;
    double *buf = rc == 0 ? malloc(sizeof(double) * CHUNK * (p.rows > 0u ? p.rows : 1u)) : NULL;
    cJSON *root = buf != NULL ? header_json(in, &p) : NULL;
    if (root != NULL) {
        cJSON *inputs = cJSON_AddObjectToObject(root, "inputs");
        cJSON *metrics = cJSON_AddObjectToObject(root, "metrics");
        for (size_t from = LEAD_FIELDS; rc == 0 && from + 1u < p.fields; from += CHUNK) {
            size_t to = from + CHUNK < p.fields - 1u ? from + CHUNK : p.fields - 1u;
            rc = chunk_stats(&p, in->dir, from, to, buf, inputs, metrics, err, len);
        }
        add_success(root, &p, in->spec);
        add_footprint(root, &p);
        add_aerocapture(root, &p, in->spec->dv_budget_mps);
        rc = rc == 0 ? write_json(in->dir, root, err, len) : rc;
    } else if (rc == 0) {
        snprintf(err, len, "campaign statistics: out of memory");
        rc = -1;
    }
    cJSON_Delete(root);
    free(buf);
    free(p.name);
    free(p.is_text);
    free(p.texts);
    return rc;
}
