/* SPDX-License-Identifier: Apache-2.0
 *
 * The five vehicle databases (see aero_db.h): file loading, the per-model index and blending
 * rules of report §5.1.1-5.1.5, Knudsen bridging, resolution of total-angle-of-attack data
 * into pitch and yaw, moment transfer to the cg and the §5.1.6 dispersions.
 *
 * Reading of §5.1.6 used here: free molecular (UNC1) at Kn >= 1000, continuum at Kn <= 1e-3,
 * linear in log10(Kn) between; inside the continuum hypersonic (UNC2) at Mach >= 10 and
 * supersonic (UNC3) at Mach <= 5, linear in Mach between; for the dynamic derivatives the
 * Mach limits are 6 and 3. A _MULT value m and an _ADD value a give C (1 + m) + a.
 */
#define _POSIX_C_SOURCE 200809L

#include "aero_db.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI        3.14159265358979323846
#define DEG       (PI / 180.0)
#define AVOGADRO  6.02214076e23
#define KN_CONT   1.0e-3 /* bridging: continuum at and below */
#define KN_FM     10.0   /* bridging: free molecular at and above */
#define KN_VACUUM 1.0e30

/* ---------------------------------------------------------------- model facts sheets */

static const aero_db_info_t infos[AERO_DB_COUNT] = {
    {"mer", "mer.txt", "70 deg sphere-cone, rn/rb 0.5, 46.6 deg backshell (Viking/MER/MSL)",
     "static: Mach 1.48-26.65 (V <= 5534 m/s), total alpha 0-16 deg continuum, 0-26 deg "
     "transitional; damping Mach 1-26.65, alpha to 30 deg",
     "velocity-indexed above Mach 12, Mach-indexed below 8, linear blend 8-12; static data "
     "floored at Mach 1.48; damping extrapolated linearly below Mach 1",
     "report §5.1.1; Schoenenberger et al. AIAA 2005-56 (trends only)",
     "NOT the NASA MER database: modified-Newtonian panel integration with a Rayleigh-pitot "
     "Cp,max (CO2, effective gamma 1.29 -> 1.20 with speed), base pressure trend, "
     "hyperthermal diffuse free-molecular panels, Newtonian pitch damping plus a low-"
     "supersonic dynamic-instability trend"},
    {"genesis", "genesis.txt",
     "60 deg sphere-cone, rn/rb 0.57, 30 deg backshell (Genesis/Stardust)",
     "static: Mach 0.2-12 tabulated, Newtonian (Mach-independent) above 12; total alpha to "
     "30 deg below Mach 12, 45 deg above",
     "Mach-indexed only; above Mach 12 the Mach-12 Newtonian data",
     "report §5.1.2; Desai & Cheatwood, JSR 38(3) 2001 (trends only)",
     "NOT the NASA Genesis database: modified Newtonian (air, gamma 1.4, Rayleigh-pitot "
     "Cp,max), base pressure trend, free-molecular panels, damping trend"},
    {"microprobe", "microprobe.txt",
     "45 deg sphere-cone, rn/rb 0.5, spherical backshell centred "
     "on the design cg (Mars Microprobe / DS-2)",
     "low-speed set Mach 0.2-5 (alpha to 13.5 deg for Mach 0.65-1, 20 deg otherwise); "
     "Newtonian set from Mach 10, alpha 0-180 deg",
     "linear blend of the two sets between Mach 5 and 10; damping: Viking-like set above "
     "Mach 1.4, Pioneer-Venus-like set below 1.24, linear blend between",
     "report §5.1.3; Mitcheltree et al., JSR 36(3) 1999 (trends only)",
     "NOT the NASA Microprobe database: the low-speed set is modified Newtonian with a "
     "Rayleigh-pitot Cp,max in air plus a base pressure trend, not wind-tunnel data; the "
     "hypersonic set is modified Newtonian with Cp,max 1.9 as in the report"},
    {"ellipsled", "ellipsled.txt",
     "mid-L/D ellipsled, 30 m long, 10 m wide, 6 m high, body "
     "flap and two speed brakes at the base",
     "Mach 1.3-50, alpha 0-90 deg, dynamic pressure 1e-7-0.75 bar, body flap -10-50 deg, "
     "speed brake 0-60 deg",
     "every index clipped to its range (no extrapolation); beta not modelled",
     "report §5.1.4 (CBAERO/CART3D/DPLR database, not public)",
     "NOT the NASA ellipsled database: modified Newtonian (CO2, Rayleigh-pitot Cp,max) "
     "panels over an elliptic-section body with an ellipsoidal nose, laminar/turbulent "
     "flat-plate skin friction vs dynamic pressure, Newtonian flap and brake increments"},
    {"hiad", "hiad.txt",
     "23 m Apollo-like heat shield (spherical segment R/D 1.2), 33 deg "
     "backshell",
     "Mach 0.3-50, total alpha 0-33 deg, dynamic pressure 1e-7-0.75 bar (checked by the "
     "envelope monitor; the data do not depend on it)",
     "low-speed set Mach 0.3-0.95, supersonic/hypersonic set from Mach 1.3, linear blend "
     "0.95-1.3",
     "report §5.1.5 (CEV-derived database, not public)",
     "NOT the NASA HIAD database: modified Newtonian (CO2, Rayleigh-pitot Cp,max), base "
     "pressure trend, free-molecular panels, damping trend; no payload container"},
};

/* Grids each model file must contain, in this order. */
static const char *const grid_names[AERO_DB_COUNT][AERO_DB_GRIDS] = {
    {"static_mach", "static_vel", "fm", "damping", NULL, NULL},
    {"static_mach", "fm", "damping", NULL, NULL, NULL},
    {"static_low", "static_newt", "fm", "damping_viking", "damping_pv", NULL},
    {"static", "viscous", "fm", "flap", "brake", "damping"},
    {"static_low", "static_high", "fm", "damping", NULL, NULL},
};

enum { G0 = 0, G1, G2, G3, G4, G5 };

const aero_db_info_t *aero_db_info(aero_db_id_t id)
{
    return (unsigned)id < AERO_DB_COUNT ? &infos[id] : NULL;
}

int aero_db_lookup(const char *name)
{
    for (int i = 0; i < AERO_DB_COUNT; i++) {
        if (strcmp(name, infos[i].name) == 0) {
            return i;
        }
    }
    return -1;
}

const char *aero_env_var_name(aero_env_var_t v)
{
    static const char *const names[AERO_ENV_COUNT] = {"mach", "velocity", "alpha",
                                                      "dynamic_pressure", "deflection"};
    return (unsigned)v < AERO_ENV_COUNT ? names[v] : "?";
}

void aero_db_default_config(aero_db_config_t *cfg, double d_m, bool mars)
{
    memset(cfg, 0, sizeof *cfg);
    cfg->shape_length_m = d_m;
    cfg->drefr_m = cfg->drefp_m = cfg->drefy_m = cfg->lref_m = d_m;
    /* report Table 5.1.6.1: Earth 28.97 g/mol, 3.78e-10 m; Mars 43.45 g/mol, 4.64e-10 m */
    cfg->molecular_weight_kgmol = mars ? 0.04345 : 0.02897;
    cfg->molecule_diameter_m = mars ? 4.64e-10 : 3.78e-10;
}

/* ---------------------------------------------------------------- loading */

typedef struct {
    const char *path;
    int line;
    char *err;
    size_t err_len;
} reader_t;

static int fail(const reader_t *r, const char *msg)
{
    snprintf(r->err, r->err_len, "%s:%d: %s", r->path, r->line, msg);
    return -1;
}

/* Reads the next data line (skipping blanks and '#' comments) into buf; 0 at end of file. */
static int next_line(FILE *f, reader_t *r, char *buf, size_t len)
{
    while (fgets(buf, (int)len, f) != NULL) {
        r->line++;
        size_t skip = strspn(buf, " \t\r\n");
        if (buf[skip] != '\0' && buf[skip] != '#') {
            memmove(buf, buf + skip, strlen(buf + skip) + 1u);
            return 1;
        }
    }
    return 0;
}

static int read_grid_rows(FILE *f, reader_t *r, aero_grid_t *g)
{
    char buf[512];
    for (size_t i = 0; i < g->nx; i++) {
        for (size_t j = 0; j < g->ny; j++) {
            if (!next_line(f, r, buf, sizeof buf)) {
                return fail(r, "grid ends early (expected nx*ny rows)");
            }
            double x, y, c[AERO_GRID_C_MAX];
            int n = sscanf(buf, "%lf %lf %lf %lf %lf", &x, &y, &c[0], &c[1], &c[2]);
            if (n != (int)(2u + g->nc) || !isfinite(x) || !isfinite(y)) {
                return fail(r, "expected x y and the grid's coefficient columns");
            }
            if (j == 0u) {
                if (i > 0u && !(x > g->x[i - 1u])) {
                    return fail(r, "x axis not strictly ascending");
                }
                g->x[i] = x;
            } else if (x != g->x[i]) {
                return fail(r, "x changes inside a block of y rows");
            }
            if (i == 0u) {
                if (j > 0u && !(y > g->y[j - 1u])) {
                    return fail(r, "y axis not strictly ascending");
                }
                g->y[j] = y;
            } else if (y != g->y[j]) {
                return fail(r, "y list differs from the first block");
            }
            for (size_t k = 0; k < g->nc; k++) {
                if (!isfinite(c[k])) {
                    return fail(r, "non-finite coefficient");
                }
                g->v[i][j][k] = c[k];
            }
        }
    }
    return 0;
}

static int read_grid(FILE *f, reader_t *r, const char *header, const char *want, aero_grid_t *g)
{
    char name[24], extra;
    unsigned nx, ny, nc;
    if (sscanf(header, "grid %23s %u %u %u %c", name, &nx, &ny, &nc, &extra) != 4) {
        return fail(r, "expected 'grid NAME NX NY NC'");
    }
    if (strcmp(name, want) != 0) {
        char msg[96];
        snprintf(msg, sizeof msg, "expected grid '%s', found '%s'", want, name);
        return fail(r, msg);
    }
    if (nx < 1u || nx > AERO_GRID_X_MAX || ny < 1u || ny > AERO_GRID_Y_MAX || nc < 1u ||
        nc > AERO_GRID_C_MAX) {
        return fail(r, "grid size out of range (nx 1-24, ny 1-40, nc 1-3)");
    }
    snprintf(g->name, sizeof g->name, "%s", name);
    g->nx = nx;
    g->ny = ny;
    g->nc = nc;
    if (read_grid_rows(f, r, g) != 0) {
        return -1;
    }
    double step = g->ny > 1u ? (g->y[g->ny - 1u] - g->y[0]) / (double)(g->ny - 1u) : 0.0;
    bool uniform = g->ny > 1u;
    for (size_t j = 1; j < g->ny; j++) {
        uniform = uniform && fabs(g->y[j] - (g->y[0] + step * (double)j)) < 1e-9 * fabs(step);
    }
    g->y_step_inv = uniform ? 1.0 / step : 0.0;
    return 0;
}

int aero_db_load_file(aero_db_t *db, aero_db_id_t id, const char *path, char *err, size_t err_len)
{
    aero_db_config_t keep = db->cfg;
    memset(db, 0, sizeof *db);
    db->cfg = keep;
    db->id = id;
    reader_t r = {path, 0, err, err_len};
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        snprintf(err, err_len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    char buf[512], model[32];
    int rc = 0;
    if (!next_line(f, &r, buf, sizeof buf) || sscanf(buf, "model %31s", model) != 1 ||
        strcmp(model, infos[id].name) != 0) {
        rc = fail(&r, "expected 'model <name>' naming this model first");
    }
    for (size_t k = 0; rc == 0 && k < AERO_DB_GRIDS && grid_names[id][k] != NULL; k++) {
        if (!next_line(f, &r, buf, sizeof buf)) {
            rc = fail(&r, "missing grid");
        } else {
            rc = read_grid(f, &r, buf, grid_names[id][k], &db->grid[k]);
            db->n_grids = k + 1u;
        }
    }
    if (rc == 0 && next_line(f, &r, buf, sizeof buf)) {
        rc = fail(&r, "unexpected data after the last grid");
    }
    fclose(f);
    return rc;
}

int aero_db_load(aero_db_t *db, aero_db_id_t id, const char *data_dir, const aero_db_config_t *cfg,
                 char *err, size_t err_len)
{
    if ((unsigned)id >= AERO_DB_COUNT) {
        snprintf(err, err_len, "unknown aerodynamic model %d", (int)id);
        return -1;
    }
    char path[1024];
    snprintf(path, sizeof path, "%s/aero/%s", data_dir, infos[id].file);
    db->cfg = *cfg;
    return aero_db_load_file(db, id, path, err, err_len);
}

/* ---------------------------------------------------------------- interpolation */

static double clampd(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x); /* inline, unlike the NaN-aware fmin/fmax calls */
}

/* Index i and weight w of x on an ascending axis; clipped (w in [0,1]) unless extrapolate. */
static size_t bracket(const double *a, size_t n, double x, bool extrapolate, double *w)
{
    if (n == 1u) {
        *w = 0.0;
        return 0u;
    }
    size_t lo = 0u, hi = n - 1u;
    if (x <= a[0]) {
        hi = 1u;
    } else if (x >= a[n - 1u]) {
        lo = n - 2u;
    } else {
        while (hi - lo > 1u) {
            size_t mid = (lo + hi) / 2u;
            if (a[mid] <= x) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
    }
    double t = (x - a[lo]) / (a[lo + 1u] - a[lo]);
    *w = extrapolate ? t : clampd(t, 0.0, 1.0);
    return lo;
}

/* Bilinear interpolation of all nc values at (x, y). */
static void grid_at(const aero_grid_t *g, double x, double y, bool extrapolate_x, double *c)
{
    double wx, wy;
    size_t i = bracket(g->x, g->nx, x, extrapolate_x, &wx);
    size_t j;
    if (g->y_step_inv > 0.0) { /* uniform axis: clipped direct index */
        double t = clampd((y - g->y[0]) * g->y_step_inv, 0.0, (double)(g->ny - 1u));
        j = (size_t)t < g->ny - 1u ? (size_t)t : g->ny - 2u;
        wy = t - (double)j;
    } else {
        j = bracket(g->y, g->ny, y, false, &wy);
    }
    size_t i1 = g->nx > 1u ? i + 1u : i;
    size_t j1 = g->ny > 1u ? j + 1u : j;
    for (size_t k = 0; k < g->nc; k++) {
        double a = g->v[i][j][k] + wy * (g->v[i][j1][k] - g->v[i][j][k]);
        double b = g->v[i1][j][k] + wy * (g->v[i1][j1][k] - g->v[i1][j][k]);
        c[k] = a + wx * (b - a);
    }
}

static double clamp01(double x)
{
    return clampd(x, 0.0, 1.0);
}

static void blend3(double *out, const double *lo, const double *hi, double w)
{
    for (int k = 0; k < 3; k++) {
        out[k] = lo[k] + w * (hi[k] - lo[k]);
    }
}

/* ---------------------------------------------------------------- model rules */

/* Continuum static C_A, C_N, C_m (total-alpha plane, about the nose) by the model's rules. */
static void continuum_static(const aero_db_t *db, const aero_db_query_t *q, double at_deg,
                             double *c)
{
    const aero_grid_t *g = db->grid;
    double m = q->mach, lo[3], hi[3];
    switch (db->id) {
    case AERO_DB_MER: {
        double w = clamp01((m - 8.0) / 4.0);
        grid_at(&g[G0], fmax(m, 1.48), at_deg, false, lo);
        grid_at(&g[G1], q->velocity_mps, at_deg, false, hi);
        blend3(c, lo, hi, w);
        return;
    }
    case AERO_DB_GENESIS:
        grid_at(&g[G0], m, at_deg, false, c);
        return;
    case AERO_DB_MICROPROBE:
        grid_at(&g[G0], m, at_deg, false, lo);
        grid_at(&g[G1], m, at_deg, false, hi);
        blend3(c, lo, hi, clamp01((m - 5.0) / 5.0));
        return;
    case AERO_DB_ELLIPSLED: {
        double d[3], qbar_bar = q->dynamic_pressure_pa * 1e-5;
        grid_at(&g[G0], m, at_deg, false, c);
        grid_at(&g[G1], m, log10(fmax(qbar_bar, 1e-30)), false, d);
        c[0] += d[0];
        grid_at(&g[G3], db->cfg.body_flap_deg, at_deg, false, d);
        for (int k = 0; k < 3; k++) {
            c[k] += d[k];
        }
        grid_at(&g[G4], db->cfg.speed_brake_deg, at_deg, false, d);
        for (int k = 0; k < 3; k++) {
            c[k] += d[k];
        }
        return;
    }
    case AERO_DB_HIAD:
        grid_at(&g[G0], m, at_deg, false, lo);
        grid_at(&g[G1], m, at_deg, false, hi);
        blend3(c, lo, hi, clamp01((m - 0.95) / (1.3 - 0.95)));
        return;
    case AERO_DB_COUNT:
        break;
    }
    c[0] = c[1] = c[2] = 0.0;
}

/* Pitch damping C_mq (= C_nr for the axisymmetric shapes) by the model's rules. */
static double damping(const aero_db_t *db, double mach)
{
    const aero_grid_t *g = db->grid;
    double v, lo, hi;
    switch (db->id) {
    case AERO_DB_MER:
        grid_at(&g[G3], mach, 0.0, true, &v); /* defined to Mach 1, extrapolated below */
        return v;
    case AERO_DB_GENESIS:
        grid_at(&g[G2], mach, 0.0, false, &v);
        return v;
    case AERO_DB_MICROPROBE:
        grid_at(&g[G4], mach, 0.0, false, &lo); /* Pioneer-Venus-like below 1.24 */
        grid_at(&g[G3], mach, 0.0, false, &hi); /* Viking-like above 1.4 */
        return lo + clamp01((mach - 1.24) / (1.4 - 1.24)) * (hi - lo);
    case AERO_DB_ELLIPSLED:
        grid_at(&g[G5], mach, 0.0, false, &v);
        return v;
    case AERO_DB_HIAD:
        grid_at(&g[G3], mach, 0.0, false, &v);
        return v;
    case AERO_DB_COUNT:
        break;
    }
    return 0.0;
}

static const aero_grid_t *fm_grid(const aero_db_t *db)
{
    return &db->grid[db->id == AERO_DB_GENESIS ? G1 : G2];
}

/* ---------------------------------------------------------------- envelope */

/* Ellipsled and HIAD dynamic-pressure range, 1e-7 .. 0.75 bar. */
static unsigned qbar_outside(double q_pa)
{
    return (q_pa < 1e-2 || q_pa > 7.5e4) ? 1u << AERO_ENV_DYNAMIC_PRESSURE : 0u;
}

unsigned aero_db_check_envelope(const aero_db_t *db, const aero_db_query_t *q,
                                aero_db_envelope_t *count)
{
    double m = q->mach;
    double at = (q->beta_rad == 0.0 ? fabs(q->alpha_rad)
                                    : acos(fmin(1.0, cos(q->alpha_rad) * cos(q->beta_rad)))) /
                DEG;
    double a_max = 90.0, m_min = 0.0, m_max = INFINITY;
    unsigned bad = 0u;
    switch (db->id) {
    case AERO_DB_MER:
        m_min = 1.48;
        a_max = q->knudsen < KN_CONT ? 16.0 : 26.0;
        bad |= (m > 8.0 && q->velocity_mps > 5534.0) ? 1u << AERO_ENV_VELOCITY : 0u;
        break;
    case AERO_DB_GENESIS:
        m_min = 0.2;
        a_max = m >= 12.0 ? 45.0 : 30.0;
        break;
    case AERO_DB_MICROPROBE:
        m_min = 0.2;
        a_max = m >= 10.0 ? 180.0 : (m >= 0.65 && m <= 1.0 ? 13.5 : 20.0);
        break;
    case AERO_DB_ELLIPSLED: {
        m_min = 1.3;
        m_max = 50.0;
        at = q->alpha_rad / DEG;
        bad |= qbar_outside(q->dynamic_pressure_pa);
        bad |= (at < 0.0) ? 1u << AERO_ENV_ALPHA : 0u;
        double fl = db->cfg.body_flap_deg, sb = db->cfg.speed_brake_deg;
        bad |= (fl < -10.0 || fl > 50.0 || sb < 0.0 || sb > 60.0) ? 1u << AERO_ENV_DEFLECTION : 0u;
        break;
    }
    case AERO_DB_HIAD:
        m_min = 0.3;
        m_max = 50.0;
        a_max = 33.0;
        bad |= qbar_outside(q->dynamic_pressure_pa);
        break;
    case AERO_DB_COUNT:
        break;
    }
    bad |= (m < m_min || m > m_max) ? 1u << AERO_ENV_MACH : 0u;
    bad |= at > a_max ? 1u << AERO_ENV_ALPHA : 0u;
    if (count != NULL) {
        for (int v = 0; v < AERO_ENV_COUNT; v++) {
            count->n[v] += (bad >> v) & 1u;
        }
    }
    return bad;
}

uint64_t aero_db_envelope_total(const aero_db_envelope_t *count)
{
    uint64_t n = 0u;
    for (int v = 0; v < AERO_ENV_COUNT; v++) {
        n += count->n[v];
    }
    return n;
}

/* ---------------------------------------------------------------- Knudsen and regimes */

double aero_db_knudsen(const aero_db_config_t *cfg, double density_kgm3)
{
    if (!(density_kgm3 > 0.0)) {
        return KN_VACUUM;
    }
    double d = cfg->molecule_diameter_m;
    double lambda =
        cfg->molecular_weight_kgmol / (AVOGADRO * sqrt(2.0) * PI * d * d * density_kgm3);
    return lambda / cfg->lref_m;
}

static double bridge_weight(double kn, double log10_kn)
{
    if (kn <= KN_CONT) {
        return 0.0;
    }
    if (kn >= KN_FM) {
        return 1.0;
    }
    double s = sin(PI * (3.0 + log10_kn) / 8.0);
    return s * s;
}

static void weights(double lk, double mach, bool dynamic, double *w_fm, double *w_hyp)
{
    *w_fm = clamp01((lk - log10(AERO_DISP_KN_CONT)) /
                    (log10(AERO_DISP_KN_FM) - log10(AERO_DISP_KN_CONT)));
    double hyp = dynamic ? AERO_DISP_DYN_MACH_HYP : AERO_DISP_MACH_HYP;
    double sup = dynamic ? AERO_DISP_DYN_MACH_SUP : AERO_DISP_MACH_SUP;
    *w_hyp = clamp01((mach - sup) / (hyp - sup));
}

void aero_disp_weights(double knudsen, double mach, bool dynamic, double *w_fm, double *w_hyp)
{
    weights(log10(fmax(knudsen, 1e-300)), mach, dynamic, w_fm, w_hyp);
}

static double regime_value(const double u[3], double w_fm, double w_hyp)
{
    double cont = u[2] + w_hyp * (u[1] - u[2]);
    return cont + w_fm * (u[0] - cont);
}

/* ---------------------------------------------------------------- transfer and dispersion */

/* Moves the moment reference by r (body axes, metres): M' = M - r x F (sign +1), or back
 * (sign -1). Moments are coefficients times their reference lengths. */
static void transfer(const aero_db_config_t *cfg, const aero_set_t *in, double sign,
                     aero_set_t *out)
{
    double r[3] = {-(cfg->xcg_m + cfg->xcg_offset_m), cfg->ycg_m, cfg->zcg_m};
    double f[3] = {-in->ca, in->cy, -in->cn};
    double rxf[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2],
                     r[0] * f[1] - r[1] * f[0]};
    *out = *in;
    out->cll = in->cll - sign * rxf[0] / cfg->drefr_m;
    out->cm = in->cm - sign * rxf[1] / cfg->drefp_m;
    out->cw = in->cw - sign * rxf[2] / cfg->drefy_m;
}

static double disperse(const aero_disp_t *d, aero_unc_coef_t k, double c, double w_fm, double w_hyp)
{
    double m[3] = {d->mult[0][k], d->mult[1][k], d->mult[2][k]};
    double a[3] = {d->add[0][k], d->add[1][k], d->add[2][k]};
    return c * (1.0 + regime_value(m, w_fm, w_hyp)) + regime_value(a, w_fm, w_hyp);
}

static void disperse_set(const aero_disp_t *d, aero_set_t *s, bool lateral, double w_fm,
                         double w_hyp)
{
    s->ca = disperse(d, AERO_UNC_CA, s->ca, w_fm, w_hyp);
    s->cn = disperse(d, AERO_UNC_CN, s->cn, w_fm, w_hyp);
    s->cm = disperse(d, AERO_UNC_CM, s->cm, w_fm, w_hyp);
    if (lateral) {
        s->cy = disperse(d, AERO_UNC_CY, s->cy, w_fm, w_hyp);
        s->cw = disperse(d, AERO_UNC_CW, s->cw, w_fm, w_hyp);
    }
}

static void disperse_damping(const aero_disp_t *d, aero_set_t *s, double log10_kn, double mach)
{
    double w_fm, w_hyp;
    weights(log10_kn, mach, true, &w_fm, &w_hyp);
    double mult[3] = {0.0, 0.0, d->cmq_cwr_unc3_mult};
    double m = regime_value(mult, w_fm, w_hyp), a = regime_value(d->cmq_cwr_add, w_fm, w_hyp);
    s->cmq = s->cmq * (1.0 + m) + a;
    s->cwr = s->cwr * (1.0 + m) + a;
}

/* ---------------------------------------------------------------- evaluation */

void aero_db_eval_pure(const aero_db_t *db, const aero_db_query_t *q, aero_db_result_t *out)
{
    memset(out, 0, sizeof *out);
    const aero_db_config_t *cfg = &db->cfg;
    bool axisym = db->id != AERO_DB_ELLIPSLED;
    /* Total angle of attack and the unit crossflow direction (c_y, c_z) in the body y-z plane. */
    double at = q->alpha_rad, cy_dir = 0.0, cz_dir = 1.0;
    if (axisym && q->beta_rad == 0.0 && fabs(q->alpha_rad) <= PI) { /* pitch plane only */
        at = fabs(q->alpha_rad);
        cz_dir = q->alpha_rad < 0.0 ? -1.0 : 1.0;
    } else if (axisym) {
        double vy = sin(q->beta_rad), vz = sin(q->alpha_rad) * cos(q->beta_rad);
        double s_at = sqrt(vy * vy + vz * vz);
        at = atan2(s_at, cos(q->alpha_rad) * cos(q->beta_rad));
        cy_dir = s_at > 1e-12 ? vy / s_at : 0.0;
        cz_dir = s_at > 1e-12 ? vz / s_at : 1.0;
    }
    double at_deg = at / DEG;
    double cont[3], fm[3];
    continuum_static(db, q, at_deg, cont);
    grid_at(fm_grid(db), 0.0, at_deg, false, fm);
    double lk = log10(fmax(q->knudsen, 1e-300));
    double w = bridge_weight(q->knudsen, lk);
    double c[3];
    blend3(c, cont, fm, w);
    double scale = cfg->shape_length_m; /* table moments are per shape length */
    aero_set_t *t = &out->total_nom;
    t->ca = c[0];
    t->cn = c[1] * cz_dir;
    t->cy = -c[1] * cy_dir + 0.0; /* + 0.0: no -0 in the outputs */
    t->cm = c[2] * cz_dir * scale / cfg->drefp_m;
    t->cw = -c[2] * cy_dir * scale / cfg->drefy_m + 0.0;
    t->cmq = t->cwr = damping(db, q->mach);
    transfer(cfg, t, 1.0, &out->nom);
    const aero_disp_t *d = &cfg->disp;
    double w_fm = 0.0, w_hyp = 0.0;
    if (d->idisp != 0) {
        weights(lk, q->mach, false, &w_fm, &w_hyp);
    }
    if (d->idisp == 1) {
        out->total_dis = *t;
        disperse_set(d, &out->total_dis, false, w_fm, w_hyp);
        disperse_damping(d, &out->total_dis, lk, q->mach);
        transfer(cfg, &out->total_dis, 1.0, &out->dis);
    } else if (d->idisp == 2) {
        out->dis = out->nom;
        disperse_set(d, &out->dis, true, w_fm, w_hyp);
        disperse_damping(d, &out->dis, lk, q->mach);
        transfer(cfg, &out->dis, -1.0, &out->total_dis);
    } else {
        out->total_dis = *t;
        out->dis = out->nom;
    }
    out->knudsen = q->knudsen;
    out->xcg_over_d = (cfg->xcg_m + cfg->xcg_offset_m) / cfg->drefp_m;
    out->alpha_total_rad = at;
}

void aero_db_eval(const aero_db_t *db, const aero_db_query_t *q, aero_db_envelope_t *count,
                  aero_db_result_t *out)
{
    (void)aero_db_check_envelope(db, q, count);
    aero_db_eval_pure(db, q, out);
}
