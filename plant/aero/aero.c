/* SPDX-License-Identifier: Apache-2.0
 *
 * Constant and tabulated aerodynamic coefficients (see aero.h). Tables are interpolated
 * bilinearly in (Mach, alpha) and clipped, never extrapolated, at their edges.
 */
#include "aero.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define DEG_TO_RAD (3.14159265358979323846 / 180.0)

void aero_init_constant(aero_model_t *m, aero_kind_t kind, double c1, double c2)
{
    memset(m, 0, sizeof *m);
    m->kind = kind;
    m->c1 = c1;
    m->c2 = c2;
}

void aero_init_database(aero_model_t *m, const aero_db_t *db)
{
    memset(m, 0, sizeof *m);
    m->kind = AERO_DATABASE;
    m->db = db;
}

typedef struct {
    const char *path;
    int line;
    char *err;
    size_t err_len;
} table_reader_t;

static int fail(const table_reader_t *r, const char *msg)
{
    snprintf(r->err, r->err_len, "%s:%d: %s", r->path, r->line, msg);
    return -1;
}

/* Adds one grid row; the first Mach block defines the alpha list every later block repeats. */
static int add_row(aero_model_t *m, const table_reader_t *r, size_t *in_block, double mach,
                   double alpha_rad, const double c[3])
{
    if (m->n_mach == 0u || mach != m->mach[m->n_mach - 1u]) {
        if (m->n_mach > 0u && (mach <= m->mach[m->n_mach - 1u] || *in_block != m->n_alpha)) {
            return fail(r, mach <= m->mach[m->n_mach - 1u] ? "Mach must be ascending"
                                                           : "Mach block has too few alpha rows");
        }
        if (m->n_mach == AERO_TABLE_MACH_MAX) {
            return fail(r, "too many Mach values (limit 128)");
        }
        m->mach[m->n_mach++] = mach;
        *in_block = 0u;
    }
    size_t i = m->n_mach - 1u;
    size_t j = *in_block;
    if (i == 0u) {
        if (j == AERO_TABLE_ALPHA_MAX) {
            return fail(r, "too many alpha values (limit 64)");
        }
        if (j > 0u && alpha_rad <= m->alpha_rad[j - 1u]) {
            return fail(r, "alpha must be ascending within a Mach block");
        }
        m->alpha_rad[j] = alpha_rad;
        m->n_alpha = j + 1u;
    } else if (j >= m->n_alpha || fabs(alpha_rad - m->alpha_rad[j]) > 1e-12) {
        return fail(r, "alpha list differs from the first Mach block");
    }
    m->ca[i][j] = c[0];
    m->cn[i][j] = c[1];
    m->cy[i][j] = c[2];
    (*in_block)++;
    return 0;
}

static int parse_line(aero_model_t *m, table_reader_t *r, const char *text, size_t *in_block)
{
    double mach, alpha_deg, c[3] = {0.0, 0.0, 0.0};
    char extra;
    int n = sscanf(text, "%lf %lf %lf %lf %lf %c", &mach, &alpha_deg, &c[0], &c[1], &c[2], &extra);
    if (n != 4 && n != 5) {
        return fail(r, "expected four or five numbers: mach alpha_deg ca cn [cy]");
    }
    if (!(mach >= 0.0 && mach < 1e3) || !(fabs(alpha_deg) <= 180.0) || !isfinite(c[0]) ||
        !isfinite(c[1]) || !isfinite(c[2])) {
        return fail(r, "value out of range (mach [0,1000), |alpha_deg| <= 180, finite ca/cn/cy)");
    }
    return add_row(m, r, in_block, mach, alpha_deg * DEG_TO_RAD, c);
}

int aero_load_table(aero_model_t *m, const char *path, char *err, size_t err_len)
{
    memset(m, 0, sizeof *m);
    m->kind = AERO_TABLE;
    table_reader_t r = {path, 0, err, err_len};
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        snprintf(err, err_len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    char text[512];
    size_t in_block = 0u;
    int rc = 0;
    while (rc == 0 && fgets(text, sizeof text, f) != NULL) {
        r.line++;
        size_t skip = strspn(text, " \t\r\n");
        if (text[skip] != '\0' && text[skip] != '#') {
            rc = parse_line(m, &r, text + skip, &in_block);
        }
    }
    fclose(f);
    if (rc == 0 && (m->n_mach == 0u || in_block != m->n_alpha)) {
        rc = fail(&r, m->n_mach == 0u ? "no table rows" : "last Mach block has too few alpha rows");
    }
    return rc;
}

/* Index i and weight w such that x lies between grid[i] and grid[i+1]; clips and flags. */
static size_t bracket(const double *grid, size_t n, double x, double *w, int *clipped)
{
    if (n == 1u || x <= grid[0]) {
        *clipped |= n > 1u ? x < grid[0] : x != grid[0];
        *w = 0.0;
        return 0u;
    }
    if (x >= grid[n - 1u]) {
        *clipped |= x > grid[n - 1u];
        *w = 1.0;
        return n - 2u;
    }
    size_t lo = 0u, hi = n - 1u;
    while (hi - lo > 1u) { /* bisection: at most log2(128) passes */
        size_t mid = (lo + hi) / 2u;
        if (grid[mid] <= x) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    *w = (x - grid[lo]) / (grid[lo + 1u] - grid[lo]);
    return lo;
}

static double bilinear(const double t[AERO_TABLE_MACH_MAX][AERO_TABLE_ALPHA_MAX], size_t i,
                       double wi, size_t ni, size_t j, double wj, size_t nj)
{
    size_t i1 = ni > 1u ? i + 1u : i;
    size_t j1 = nj > 1u ? j + 1u : j;
    double a = t[i][j] + wj * (t[i][j1] - t[i][j]);
    double b = t[i1][j] + wj * (t[i1][j1] - t[i1][j]);
    return a + wi * (b - a);
}

static void wind_axes(double alpha_rad, aero_coeffs_t *out)
{
    double c = cos(alpha_rad), s = sin(alpha_rad);
    out->cd = out->ca * c + out->cn * s;
    out->cl = out->cn * c - out->ca * s;
}

void aero_eval(const aero_model_t *m, const aero_query_t *q, aero_envelope_t *count,
               aero_coeffs_t *out)
{
    double a = q->alpha_rad;
    out->cy = 0.0;
    switch (m->kind) {
    case AERO_CONSTANT_CDCL:
        out->cd = m->c1;
        out->cl = m->c2;
        out->ca = m->c1 * cos(a) - m->c2 * sin(a);
        out->cn = m->c2 * cos(a) + m->c1 * sin(a);
        return;
    case AERO_CONSTANT_CACN:
        out->ca = m->c1;
        out->cn = m->c2;
        break;
    case AERO_TABLE: {
        double wi, wj;
        int clipped = 0;
        size_t i = bracket(m->mach, m->n_mach, q->mach, &wi, &clipped);
        size_t j = bracket(m->alpha_rad, m->n_alpha, a, &wj, &clipped);
        if (count != NULL) {
            count->table_clipped += clipped != 0 ? 1u : 0u;
        }
        out->ca = bilinear(m->ca, i, wi, m->n_mach, j, wj, m->n_alpha);
        out->cn = bilinear(m->cn, i, wi, m->n_mach, j, wj, m->n_alpha);
        out->cy = bilinear(m->cy, i, wi, m->n_mach, j, wj, m->n_alpha);
        break;
    }
    case AERO_DATABASE: {
        aero_db_query_t dq = {q->mach,
                              q->velocity_mps,
                              a,
                              q->beta_rad,
                              aero_db_knudsen(&m->db->cfg, q->density_kgm3),
                              q->dynamic_pressure_pa};
        aero_db_result_t r;
        aero_db_eval(m->db, &dq, count != NULL ? &count->db : NULL, &r);
        out->ca = r.dis.ca;
        out->cn = r.dis.cn;
        out->cy = r.dis.cy;
        break;
    }
    }
    wind_axes(a, out);
}

uint64_t aero_envelope_total(const aero_envelope_t *count)
{
    return count->table_clipped + aero_db_envelope_total(&count->db);
}
