/* SPDX-License-Identifier: Apache-2.0
 *
 * U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, NASA-TM-X-74335, public domain).
 * 0-86 km: the defining equations (section 1.2-1.3): geopotential H = r0 Z / (r0 + Z), seven
 * layers of linear molecular-scale temperature T_M in H, hydrostatic pressure per layer, and
 * the Table 8 ratio M/M0 for 80-86 km that turns T_M into kinetic temperature.
 * 86-1000 km: kinetic temperature from the defining equations (section 1.3.2, eqs. 25-31);
 * pressure and density from data/atmos/us76_upper.txt (the report's Table I values),
 * interpolated along the hydrostatic equation (see us76_upper_eval).
 */
#include "atmos_internal.h"

#include <math.h>
#include <stdio.h>

#define R0_M      6356766.0 /* effective Earth radius for geopotential (US76 eq. 18) */
#define G0_MPS2   9.80665   /* sea-level gravity */
#define RSTAR     8314.32   /* US76 gas constant, J/(kmol K) */
#define M0_KGKMOL ATMOS_US76_M0_KGKMOL
#define T0_K      288.15
#define P0_PA     101325.0
#define N_LAYERS  7
#define Z86_M     86000.0 /* geometric; = 84.852 km geopotential */
#define ZTOP_M    1000000.0
#define SIMPSON_N 16 /* intervals for the in-segment hydrostatic integral (even) */

/* Layer bases (geopotential m') and molecular-temperature lapse rates (K/m'), US76 Table 4. */
static const double k_base_h_m[N_LAYERS + 1] = {0.0,     11000.0, 20000.0, 32000.0,
                                                47000.0, 51000.0, 71000.0, 84852.0};
static const double k_lapse_kpm[N_LAYERS] = {-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002};

/* M/M0 at 80.0, 80.5, ... 86.0 km geometric, US76 Table 8. */
#define N_MRATIO 13
static const double k_mratio[N_MRATIO] = {1.000000, 0.999996, 0.999989, 0.999971, 0.999941,
                                          0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                          0.999694, 0.999641, 0.999579};

static double layer_base_temperature(size_t layer)
{
    double t_k = T0_K;
    for (size_t i = 0; i < layer && i < N_LAYERS; i++) {
        t_k += k_lapse_kpm[i] * (k_base_h_m[i + 1] - k_base_h_m[i]);
    }
    return t_k;
}

/* Molecular-scale temperature and pressure at dh above the base of a layer (US76 eqs. 23, 33). */
static void layer_state(size_t layer, double p_base_pa, double dh_m, double *tm_k, double *p_pa)
{
    const double tb_k = layer_base_temperature(layer);
    const double lapse = k_lapse_kpm[layer];
    const double gmr = G0_MPS2 * M0_KGKMOL / RSTAR;
    if (lapse == 0.0) {
        *tm_k = tb_k;
        *p_pa = p_base_pa * exp(-gmr * dh_m / tb_k);
    } else {
        *tm_k = tb_k + lapse * dh_m;
        *p_pa = p_base_pa * pow(tb_k / *tm_k, gmr / lapse);
    }
}

static double gravity_mps2(double z_m)
{
    const double s = R0_M / (R0_M + z_m);
    return G0_MPS2 * s * s;
}

/* Kinetic temperature above 86 km, US76 eqs. 25-31 (Z in km inside the formulas). */
static double us76_upper_temperature(double z_m)
{
    const double z_km = z_m / 1000.0;
    const double r0_km = R0_M / 1000.0;
    if (z_km <= 91.0) {
        return 186.8673;
    }
    if (z_km <= 110.0) {
        const double x = (z_km - 91.0) / -19.9429;
        return 263.1905 - 76.3232 * sqrt(1.0 - x * x);
    }
    if (z_km <= 120.0) {
        return 240.0 + 12.0 * (z_km - 110.0);
    }
    const double xi_km = (z_km - 120.0) * (r0_km + 120.0) / (r0_km + z_km);
    return 1000.0 - (1000.0 - 360.0) * exp(-0.01875 * xi_km);
}

/* Mean molecular weight inside segment i, log-linear between the rows' derived values. */
static double segment_mol_weight(const atmos_table_t *t, size_t i, double z_m)
{
    const double u = (z_m - t->alt_m[i]) / (t->alt_m[i + 1] - t->alt_m[i]);
    return t->mol_weight_kgkmol[i] * pow(t->mol_weight_kgkmol[i + 1] / t->mol_weight_kgkmol[i], u);
}

/* The integrand M g / (R* T) of the hydrostatic integral inside segment i, 1/m. */
static double integrand_pm(const atmos_table_t *t, size_t i, double z_m)
{
    return segment_mol_weight(t, i, z_m) * gravity_mps2(z_m) /
           (RSTAR * us76_upper_temperature(z_m));
}

/* Integral of M g / (R* T) dz from the start of segment i to z (composite Simpson). */
static double segment_integral(const atmos_table_t *t, size_t i, double z_m)
{
    const double z0 = t->alt_m[i];
    const double h = (z_m - z0) / SIMPSON_N;
    double sum = 0.0;
    for (int k = 0; k <= SIMPSON_N; k++) {
        const double z = z0 + h * k;
        const double f = integrand_pm(t, i, z);
        const double w = (k == 0 || k == SIMPSON_N) ? 1.0 : ((k % 2 != 0) ? 4.0 : 2.0);
        sum += w * f;
    }
    return sum * h / 3.0;
}

static int prepare_upper_table(atmos_model_t *m, const char *path, char *err, size_t err_len)
{
    atmos_table_t *t = &m->table;
    if (t->alt_m[0] != Z86_M || t->alt_m[t->n_rows - 1] != ZTOP_M) {
        (void)snprintf(err, err_len, "%s:0: the table must start at 86 km and end at 1000 km",
                       path);
        return -1;
    }
    if (t->n_rows > ATMOS_US76_MAX_SEG + 1) {
        (void)snprintf(err, err_len, "%s:0: more than %d rows", path, ATMOS_US76_MAX_SEG + 1);
        return -1;
    }
    for (size_t i = 0; i < t->n_rows; i++) {
        t->temperature_k[i] = us76_upper_temperature(t->alt_m[i]);
        t->mol_weight_kgkmol[i] =
            t->density_kgm3[i] * RSTAR * t->temperature_k[i] / t->pressure_pa[i];
    }
    for (size_t i = 0; i + 1 < t->n_rows; i++) {
        t->hydro_integral[i] = segment_integral(t, i, t->alt_m[i + 1]);
        const double h = (t->alt_m[i + 1] - t->alt_m[i]) / ATMOS_US76_SUB;
        for (int k = 0; k <= ATMOS_US76_SUB; k++) {
            const double z = k == ATMOS_US76_SUB ? t->alt_m[i + 1] : t->alt_m[i] + h * k;
            m->us76_sub_integral[i][k] =
                k == ATMOS_US76_SUB ? t->hydro_integral[i] : segment_integral(t, i, z);
            m->us76_sub_integrand_pm[i][k] = integrand_pm(t, i, z);
        }
    }
    return 0;
}

/* The in-segment integral at z by cubic Hermite interpolation of the precomputed points
 * (values and slopes = the integrand). Against the per-call Simpson integral it replaced: density
 * within 8e-7 over 86-1000 km (the 7 printed digits), 6x faster. */
static double segment_integral_fast(const atmos_model_t *m, size_t i, double z_m)
{
    const atmos_table_t *t = &m->table;
    const double h = (t->alt_m[i + 1] - t->alt_m[i]) / ATMOS_US76_SUB;
    const double x = (z_m - t->alt_m[i]) / h;
    int k = (int)x;
    k = k < 0 ? 0 : (k >= ATMOS_US76_SUB ? ATMOS_US76_SUB - 1 : k);
    const double u = x - k;
    const double u2 = u * u;
    const double u3 = u2 * u;
    return (2.0 * u3 - 3.0 * u2 + 1.0) * m->us76_sub_integral[i][k] +
           (u3 - 2.0 * u2 + u) * h * m->us76_sub_integrand_pm[i][k] +
           (-2.0 * u3 + 3.0 * u2) * m->us76_sub_integral[i][k + 1] +
           (u3 - u2) * h * m->us76_sub_integrand_pm[i][k + 1];
}

int atmos_us76_init(atmos_model_t *m, const char *data_dir, char *err, size_t err_len)
{
    char path[1024];
    atmos_table_t *t = &m->table;
    double *const cols[3] = {t->alt_m, t->pressure_pa, t->density_kgm3};
    const double scale[3] = {1000.0, 1.0, 1.0}; /* altitude_km -> m */

    m->us76_base_pressure_pa[0] = P0_PA;
    for (size_t i = 0; i < N_LAYERS; i++) {
        double tm_k;
        layer_state(i, m->us76_base_pressure_pa[i], k_base_h_m[i + 1] - k_base_h_m[i], &tm_k,
                    &m->us76_base_pressure_pa[i + 1]);
    }
    if (atmos_data_path(path, sizeof path, data_dir, "atmos/us76_upper.txt", err, err_len) != 0 ||
        atmos_read_table(path, 3, cols, scale, ATMOS_ALL_POSITIVE, &t->n_rows, NULL, err,
                         err_len) != 0) {
        return -1;
    }
    return prepare_upper_table(m, path, err, err_len);
}

/* M/M0 of US76 Table 8, linear between its 0.5 km entries; 1 below 80 km. */
static double mol_weight_ratio(double z_m)
{
    if (z_m <= 80000.0) {
        return 1.0;
    }
    const double x = (z_m - 80000.0) / 500.0;
    size_t i = (size_t)x;
    if (i >= N_MRATIO - 1) {
        i = N_MRATIO - 2;
    }
    return k_mratio[i] + (k_mratio[i + 1] - k_mratio[i]) * (x - (double)i);
}

static void us76_lower_eval(const atmos_model_t *m, double z_m, double gamma, atmos_point_t *out)
{
    const double h_m = R0_M * z_m / (R0_M + z_m);
    size_t layer = 0;
    while (layer + 1 < N_LAYERS && h_m >= k_base_h_m[layer + 1]) {
        layer++;
    }
    double tm_k;
    double p_pa;
    layer_state(layer, m->us76_base_pressure_pa[layer], h_m - k_base_h_m[layer], &tm_k, &p_pa);
    /* The T_M trap: density is P M / (R* T) with kinetic T = T_M M/M0, i.e. P M0 / (R* T_M);
     * only the reported temperature carries the ratio. */
    out->temperature_k = tm_k * mol_weight_ratio(z_m);
    out->pressure_pa = p_pa;
    out->density_kgm3 = p_pa * M0_KGKMOL / (RSTAR * tm_k);
    out->speed_of_sound_mps = sqrt(gamma * RSTAR * tm_k / M0_KGKMOL); /* = sqrt(gamma P/rho) */
}

/* Inside segment i the pressure follows the hydrostatic equation with T from the defining
 * equations and M log-linear between the rows, scaled so both rows are met exactly:
 * ln P = ln P_i + ln(P_i+1 / P_i) * I(z) / I(z_i+1), I by Simpson at init on 16 sub-points
 * per segment and cubic Hermite (slope = integrand) between them at run time. Off-row accuracy
 * against published US76 values: 0.05 % below 200 km, <= 2 % in density at 500-1000 km
 * (tests/unit/atmos). */
static void us76_upper_eval(const atmos_model_t *m, double z_m, double gamma, atmos_point_t *out)
{
    const atmos_table_t *t = &m->table;
    const size_t i = atmos_table_segment(t, z_m);
    const double frac = segment_integral_fast(m, i, z_m) / t->hydro_integral[i];
    const double p_pa =
        t->pressure_pa[i] * exp(log(t->pressure_pa[i + 1] / t->pressure_pa[i]) * frac);
    const double temp_k = us76_upper_temperature(z_m);
    const double mol_kgkmol = segment_mol_weight(t, i, z_m);
    out->temperature_k = temp_k;
    out->pressure_pa = p_pa;
    out->density_kgm3 = p_pa * mol_kgkmol / (RSTAR * temp_k);
    out->speed_of_sound_mps = sqrt(gamma * RSTAR * temp_k / mol_kgkmol); /* = sqrt(gamma P/rho) */
}

void atmos_us76_eval(const atmos_model_t *m, double alt_m, atmos_point_t *out)
{
    const double gamma = m->cfg.gamma;
    if (alt_m < ATMOS_MIN_ALT_M) {
        alt_m = ATMOS_MIN_ALT_M;
    }
    if (alt_m < Z86_M) {
        us76_lower_eval(m, alt_m, gamma, out);
    } else if (alt_m <= ZTOP_M) {
        us76_upper_eval(m, alt_m, gamma, out);
    } else {
        /* Above the 1000 km top: vacuum, temperature and speed of sound held at the top. */
        us76_upper_eval(m, ZTOP_M, gamma, out);
        out->pressure_pa = 0.0;
        out->density_kgm3 = 0.0;
    }
}
