/* SPDX-License-Identifier: Apache-2.0
 *
 * GRAM-style variability layer (report section 5.5.1; scheme as described in the GRAM series
 * papers, implemented independently): FMINMAX shift of the mean, auxiliary-profile blending,
 * the IATMFL3 density modes with 1-sigma / 3-sigma envelopes (3-sigma low >= 10 % of the mean),
 * the correlated Markov perturbation in distance travelled, and mean / perturbed winds.
 *   s += |R dlat|/L_h + |R cos(lat) dlon|/L_h + |dh|/L_z + |V_wind| dt/L_h;
 *   when s >= CORLMIN: A = exp(-s), B = sqrt(1 - A^2), r <- A r + B N(0,1), s <- 0.
 *   rho = base + r (rho_hi1 - rho_mean) RPSCALE (r >= 0) or r (rho_mean - rho_lo1) RPSCALE
 *   (r < 0), clamped to 0.1..10 rho_mean; with the symmetric 1-sigma envelope of this model
 *   both branches are r sigma rho_mean RPSCALE.
 * Random numbers: splitmix64 (Steele, Lea and Flood 2014) and Marsaglia's polar method.
 */
#include "atmos_internal.h"

#include <math.h>
#include <string.h>

#define PI_D         3.14159265358979323846
#define RHO_CLAMP_LO 0.1
#define RHO_CLAMP_HI 10.0
#define LOW3_FLOOR   0.1
#define FD_STEP_M    50.0

static uint64_t splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* Uniform on (-1, 1): 53 random bits. */
static double uniform_pm1(uint64_t *state)
{
    return ((double)(splitmix64(state) >> 11) + 0.5) * 0x1.0p-52 - 1.0;
}

/* Marsaglia polar method: two independent N(0,1) values per accepted pair (no trig). */
static void normal_pair(uint64_t *state, double *a, double *b)
{
    double u, v, q;
    do {
        u = uniform_pm1(state);
        v = uniform_pm1(state);
        q = u * u + v * v;
    } while (q >= 1.0 || q == 0.0);
    const double f = sqrt(-2.0 * log(q) / q);
    *a = u * f;
    *b = v * f;
}

static double normal_one(uint64_t *state)
{
    double a, b;
    normal_pair(state, &a, &b);
    return a;
}

/* The three innovations of one update: one pair for density and east wind, one value of a
 * second pair for the north wind. */
static void normal_triple(uint64_t *state, double *x, double *y, double *z)
{
    normal_pair(state, x, y);
    *z = normal_one(state);
}

void atmos_pert_init(atmos_pert_t *p, uint32_t seed)
{
    memset(p, 0, sizeof *p);
    p->rng = 0x5EEDA7305ull ^ ((uint64_t)seed << 32) ^ (uint64_t)seed;
    normal_triple(&p->rng, &p->r_rho, &p->r_u, &p->r_v);
}

static double wind_speed_mean(const struct atmos_var_spec *v, double alt_m)
{
    return hypot(atmos_curve_eval(&v->wind_east_mps, alt_m),
                 atmos_curve_eval(&v->wind_north_mps, alt_m));
}

void atmos_pert_step(atmos_pert_t *p, const atmos_model_t *m, double alt_m, double lat_rad,
                     double lon_rad, double dt_s)
{
    const struct atmos_var_spec *v = m->var;
    if (v == NULL || !m->needs_var || !isfinite(alt_m + lat_rad + lon_rad)) {
        return; /* nothing varies: the mean model needs no state */
    }
    if (p->started) {
        const double lz_m = atmos_curve_eval(&v->lz_km, alt_m) * 1e3;
        const double lh_m = lz_m * v->lh_over_lz;
        const double r_m = m->cfg.body_radius_m;
        double dlon = lon_rad - p->lon_rad;
        dlon = dlon > PI_D ? dlon - 2.0 * PI_D : (dlon < -PI_D ? dlon + 2.0 * PI_D : dlon);
        p->s += (fabs(r_m * (lat_rad - p->lat_rad)) + fabs(r_m * cos(lat_rad) * dlon) +
                 wind_speed_mean(v, alt_m) * fabs(dt_s)) /
                    lh_m +
                fabs(alt_m - p->alt_m) / lz_m;
        if (p->s >= m->cfg.corlmin) {
            const double a = exp(-p->s);
            const double b = sqrt(1.0 - a * a);
            double n_rho, n_u, n_v;
            normal_triple(&p->rng, &n_rho, &n_u, &n_v);
            p->r_rho = a * p->r_rho + b * n_rho;
            p->r_u = a * p->r_u + b * n_u;
            p->r_v = a * p->r_v + b * n_v;
            p->s = 0.0;
        }
    }
    p->alt_m = alt_m;
    p->lat_rad = lat_rad;
    p->lon_rad = lon_rad;
    p->started = 1;
}

static double low3_factor(double sigma)
{
    return fmax(1.0 - 3.0 * sigma, LOW3_FLOOR);
}

/* Density / mean of the mode before perturbation, and whether the mode is perturbed. */
static double mode_factor(atmos_mode_t mode, double sigma, int *perturbed)
{
    *perturbed = mode == ATMOS_MODE_PERTURBED || mode == ATMOS_MODE_COSPAR_PERTURBED ||
                 mode == ATMOS_MODE_LOW1_PERTURBED || mode == ATMOS_MODE_HIGH1_PERTURBED;
    switch (mode) {
    case ATMOS_MODE_LOW1:
    case ATMOS_MODE_LOW1_PERTURBED:
        return 1.0 - sigma;
    case ATMOS_MODE_HIGH1:
    case ATMOS_MODE_HIGH1_PERTURBED:
        return 1.0 + sigma;
    case ATMOS_MODE_LOW3:
        return low3_factor(sigma);
    case ATMOS_MODE_HIGH3:
        return 1.0 + 3.0 * sigma;
    case ATMOS_MODE_MEAN:
    case ATMOS_MODE_PERTURBED:
    case ATMOS_MODE_COSPAR:
    case ATMOS_MODE_COSPAR_PERTURBED:
        return 1.0;
    }
    return 1.0;
}

/* Applied by atmos_eval_perturbed to the mean state of the base model when needs_var is set. */
void atmos_gram_apply(const atmos_model_t *m, const atmos_pert_t *pert, double alt_m,
                      double lat_rad, double lon_rad, atmos_point_t *out)
{
    const struct atmos_var_spec *v = m->var;
    const atmos_config_t *c = &m->cfg;
    if (!(out->density_kgm3 > 0.0)) {
        return; /* vacuum above the model top: no winds, nothing to perturb */
    }
    const double sigma = atmos_curve_eval(&v->sigma_pct, alt_m) * 0.01;
    out->wind_east_mps = atmos_curve_eval(&v->wind_east_mps, alt_m);
    out->wind_north_mps = atmos_curve_eval(&v->wind_north_mps, alt_m);
    if (c->fminmax != 0.0) {
        const double f = fmax(1.0 + 3.0 * sigma * c->fminmax, LOW3_FLOOR);
        out->density_kgm3 *= f;
        out->pressure_pa *= f;
    }
    if (m->aux.n_rows > 0) {
        atmos_aux_blend(m, alt_m, lat_rad, lon_rad, out);
    }
    const double mean = out->density_kgm3;
    out->density_mean_kgm3 = mean;
    int perturbed = 0;
    double k = mode_factor(c->mode, sigma, &perturbed);
    if (perturbed && pert != NULL) {
        k += pert->r_rho * sigma * c->rpscale;
    }
    out->density_kgm3 = mean * fmin(fmax(k, RHO_CLAMP_LO), RHO_CLAMP_HI);
    out->speed_of_sound_mps = sqrt(c->gamma * out->pressure_pa / out->density_kgm3);
    if (c->winds == ATMOS_WINDS_NONE) {
        out->wind_east_mps = 0.0;
        out->wind_north_mps = 0.0;
        return;
    }
    if (c->winds == ATMOS_WINDS_PERTURBED && pert != NULL) {
        const double su = atmos_curve_eval(&v->sigma_east_mps, alt_m);
        out->wind_east_mps += pert->r_u * su;
        out->wind_north_mps += pert->r_v * su * v->sigma_north_over_east;
    }
    const double w = hypot(out->wind_east_mps, out->wind_north_mps);
    if (w > out->speed_of_sound_mps) {
        const double scale = out->speed_of_sound_mps / w;
        out->wind_east_mps *= scale;
        out->wind_north_mps *= scale;
    }
}

void atmos_envelope(const atmos_model_t *m, double alt_m, double lat_rad, double lon_rad,
                    atmos_envelope_t *out)
{
    memset(out, 0, sizeof *out);
    atmos_point_t p, lo, hi;
    atmos_eval(m, alt_m, lat_rad, lon_rad, &p);
    atmos_eval(m, alt_m - FD_STEP_M, lat_rad, lon_rad, &lo);
    atmos_eval(m, alt_m + FD_STEP_M, lat_rad, lon_rad, &hi);
    const double rho = p.density_mean_kgm3;
    if (!(rho > 0.0)) {
        return;
    }
    /* One-sided differences at the model top (vacuum just above it). */
    double dz = 2.0 * FD_STEP_M;
    if (!(hi.density_mean_kgm3 > 0.0)) {
        hi = p;
        dz = FD_STEP_M;
    }
    const struct atmos_var_spec *v = m->var;
    const double sigma = v != NULL ? atmos_curve_eval(&v->sigma_pct, alt_m) * 0.01 : 0.0;
    out->sigma_frac = sigma;
    out->density_low3_kgm3 = rho * low3_factor(sigma);
    out->density_low1_kgm3 = rho * (1.0 - sigma);
    out->density_high1_kgm3 = rho * (1.0 + sigma);
    out->density_high3_kgm3 = rho * (1.0 + 3.0 * sigma);
    /* Mean state: P and T are mean in every mode, rho_mean is the matching density. */
    out->mol_weight_kgkmol = rho * ATMOS_RSTAR_JKMOLK * p.temperature_k / p.pressure_pa;
    out->pressure_scale_height_m = dz / log(lo.pressure_pa / hi.pressure_pa);
    out->density_scale_height_m = dz / log(lo.density_mean_kgm3 / hi.density_mean_kgm3);
    if (v != NULL) {
        out->lz_m = atmos_curve_eval(&v->lz_km, alt_m) * 1e3;
        out->lh_m = out->lz_m * v->lh_over_lz;
        out->sigma_wind_east_mps = atmos_curve_eval(&v->sigma_east_mps, alt_m);
        out->sigma_wind_north_mps = out->sigma_wind_east_mps * v->sigma_north_over_east;
        memcpy(out->mole_pct, v->mole_pct, sizeof out->mole_pct);
    }
}
