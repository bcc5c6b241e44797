/* SPDX-License-Identifier: Apache-2.0
 *
 * Atmosphere model front end: configuration checks, dispatch on the model kind, and the two
 * analytic models. Exponential: rho = rho0 exp(-h/H), isothermal, P = rho R* T / M with
 * T = H g0 M / R* unless given (the isothermal hydrostatic solution, so dP/dh = -rho g0);
 * a = sqrt(gamma P / rho). US76 lives in atmos_us76.c, the tabulated bodies in
 * atmos_profile.c, the GRAM-style variability (modes, perturbations, winds) in atmos_pert.c,
 * the auxiliary profile in atmos_aux.c, the per-body variability curves in atmos_var.c.
 */
#include "atmos.h"
#include "atmos_internal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static int bad_config(char *err, size_t err_len, const char *what)
{
    (void)snprintf(err, err_len, "atmos: %s", what);
    return -1;
}

static int init_exponential(atmos_model_t *m, char *err, size_t err_len)
{
    const atmos_config_t *c = &m->cfg;
    if (!(c->rho0_kgm3 > 0.0) || !isfinite(c->rho0_kgm3)) {
        return bad_config(err, err_len, "exponential: rho0_kgm3 must be > 0");
    }
    if (!(c->scale_height_m > 0.0) || !isfinite(c->scale_height_m)) {
        return bad_config(err, err_len, "exponential: scale_height_m must be > 0");
    }
    if (!(c->gamma > 0.0) || !(c->mol_weight_kgkmol > 0.0)) {
        return bad_config(err, err_len, "exponential: gamma and mol_weight_kgkmol must be > 0");
    }
    if (c->temperature_k > 0.0) {
        m->exp_temperature_k = c->temperature_k;
        return 0;
    }
    if (c->temperature_k < 0.0 || !(c->surface_gravity_mps2 > 0.0)) {
        return bad_config(err, err_len,
                          "exponential: temperature_k must be > 0, or 0 with "
                          "surface_gravity_mps2 > 0 to derive it from the scale height");
    }
    m->exp_temperature_k =
        c->scale_height_m * c->surface_gravity_mps2 * c->mol_weight_kgkmol / ATMOS_RSTAR_JKMOLK;
    return 0;
}

/* Fills the body defaults (gamma 0 = default; molecular weight fixed by the model). */
static int set_body_defaults(atmos_config_t *c, double gamma, double mol_kgkmol, char *err,
                             size_t err_len)
{
    if (c->gamma < 0.0) {
        return bad_config(err, err_len, "gamma must be > 0 (or 0 for the body default)");
    }
    if (c->gamma == 0.0) {
        c->gamma = gamma;
    }
    c->mol_weight_kgkmol = mol_kgkmol;
    return 0;
}

static int init_kind(atmos_model_t *m, const char *data_dir, char *err, size_t err_len)
{
    switch (m->cfg.kind) {
    case ATMOS_NONE:
        return 0;
    case ATMOS_EXPONENTIAL:
        return init_exponential(m, err, err_len);
    case ATMOS_EARTH_US76:
        if (set_body_defaults(&m->cfg, m->var->gamma, ATMOS_US76_M0_KGKMOL, err, err_len) != 0) {
            return -1;
        }
        return atmos_us76_init(m, data_dir, err, err_len);
    case ATMOS_MARS_MEAN:
    case ATMOS_VENUS_MEAN:
    case ATMOS_TITAN_MEAN:
    case ATMOS_NEPTUNE_MEAN:
    case ATMOS_URANUS_MEAN:
    case ATMOS_JUPITER_MEAN:
    case ATMOS_SATURN_MEAN:
        /* The molecular weight is the profile's own (atmos_profile_init sets it). */
        if (set_body_defaults(&m->cfg, m->var->gamma, 0.0, err, err_len) != 0) {
            return -1;
        }
        return atmos_profile_init(m, data_dir, m->var->body, err, err_len);
    }
    return bad_config(err, err_len, "unknown model kind");
}

/* The GRAM-style options: ranges, and only where the body model has them. */
static int check_variability(atmos_model_t *m, char *err, size_t err_len)
{
    atmos_config_t *c = &m->cfg;
    if ((int)c->mode < (int)ATMOS_MODE_MEAN || (int)c->mode > (int)ATMOS_MODE_HIGH3) {
        return bad_config(err, err_len, "mode must be 0..9 (IATMFL3)");
    }
    if (!(c->rpscale >= 0.0 && c->rpscale <= 2.0) || !(c->corlmin >= 0.0 && c->corlmin <= 1.0)) {
        return bad_config(err, err_len, "rpscale must be in 0..2 and corlmin in 0..1");
    }
    if (!(c->fminmax >= -1.0 && c->fminmax <= 1.0)) {
        return bad_config(err, err_len, "fminmax must be in -1..1");
    }
    const int gram = c->mode != ATMOS_MODE_MEAN || c->winds != ATMOS_WINDS_NONE ||
                     c->fminmax != 0.0 || c->aux_profile[0] != '\0';
    if (gram && m->var == NULL) {
        return bad_config(err, err_len,
                          "modes, winds, fminmax and the auxiliary profile need a body model "
                          "(earth, mars, venus, titan, neptune, uranus, jupiter, saturn)");
    }
    if (c->fminmax != 0.0 && !m->var->has_fminmax) {
        return bad_config(err, err_len, "fminmax exists only for titan and neptune");
    }
    if (c->aux_profile[0] != '\0' &&
        !(c->aux_near_rad >= 0.0 && c->aux_far_rad >= c->aux_near_rad)) {
        return bad_config(err, err_len, "auxiliary profile: need 0 <= near <= far");
    }
    m->needs_var = gram;
    return 0;
}

int atmos_init(atmos_model_t *m, const atmos_config_t *cfg, const char *data_dir, char *err,
               size_t err_len)
{
    if (m == NULL || cfg == NULL || err == NULL || err_len == 0) {
        return -1;
    }
    memset(m, 0, sizeof *m);
    err[0] = '\0';
    m->cfg = *cfg;
    m->var = atmos_var_find(cfg->kind);
    if (m->var != NULL && data_dir == NULL) {
        memset(m, 0, sizeof *m);
        return bad_config(err, err_len, "data_dir is required for this model");
    }
    if (init_kind(m, data_dir, err, err_len) != 0 || check_variability(m, err, err_len) != 0 ||
        (m->cfg.aux_profile[0] != '\0' &&
         atmos_aux_load(&m->aux, m->cfg.aux_profile, err, err_len) != 0)) {
        memset(m, 0, sizeof *m); /* a failed model evaluates as ATMOS_NONE, never half-loaded */
        return -1;
    }
    return 0;
}

static void exponential_eval(const atmos_model_t *m, double alt_m, atmos_point_t *out)
{
    const atmos_config_t *c = &m->cfg;
    if (alt_m < ATMOS_MIN_ALT_M) {
        alt_m = ATMOS_MIN_ALT_M;
    }
    const double rt_over_m = ATMOS_RSTAR_JKMOLK * m->exp_temperature_k / c->mol_weight_kgkmol;
    out->density_kgm3 = c->rho0_kgm3 * exp(-alt_m / c->scale_height_m);
    out->pressure_pa = out->density_kgm3 * rt_over_m;
    out->temperature_k = m->exp_temperature_k;
    out->speed_of_sound_mps = sqrt(c->gamma * rt_over_m); /* = sqrt(gamma P / rho) */
}

static void mean_eval(const atmos_model_t *m, double alt_m, atmos_point_t *out)
{
    switch (m->cfg.kind) {
    case ATMOS_NONE:
        return;
    case ATMOS_EXPONENTIAL:
        exponential_eval(m, alt_m, out);
        return;
    case ATMOS_EARTH_US76:
        atmos_us76_eval(m, alt_m, out);
        return;
    case ATMOS_MARS_MEAN:
    case ATMOS_VENUS_MEAN:
    case ATMOS_TITAN_MEAN:
    case ATMOS_NEPTUNE_MEAN:
    case ATMOS_URANUS_MEAN:
    case ATMOS_JUPITER_MEAN:
    case ATMOS_SATURN_MEAN:
        atmos_profile_eval(m, alt_m, out);
        return;
    }
}

void atmos_eval_perturbed(const atmos_model_t *m, const atmos_pert_t *pert, double alt_m,
                          double lat_rad, double lon_rad, atmos_point_t *out)
{
    memset(out, 0, sizeof *out);
    if (m == NULL || !isfinite(alt_m)) {
        return;
    }
    mean_eval(m, alt_m, out);
    out->density_mean_kgm3 = out->density_kgm3;
    if (m->needs_var) {
        atmos_gram_apply(m, pert, alt_m, lat_rad, lon_rad, out);
    }
}

void atmos_eval(const atmos_model_t *m, double alt_m, double lat_rad, double lon_rad,
                atmos_point_t *out)
{
    atmos_eval_perturbed(m, NULL, alt_m, lat_rad, lon_rad, out);
}

void atmos_alt_range(const atmos_model_t *m, double *lo_m, double *hi_m)
{
    *lo_m = 0.0;
    *hi_m = 0.0;
    switch (m->cfg.kind) {
    case ATMOS_NONE:
        return;
    case ATMOS_EXPONENTIAL:
        *lo_m = ATMOS_MIN_ALT_M;
        *hi_m = INFINITY;
        return;
    case ATMOS_EARTH_US76:
        *lo_m = ATMOS_MIN_ALT_M;
        *hi_m = m->table.alt_m[m->table.n_rows - 1];
        return;
    case ATMOS_MARS_MEAN:
    case ATMOS_VENUS_MEAN:
    case ATMOS_TITAN_MEAN:
    case ATMOS_NEPTUNE_MEAN:
    case ATMOS_URANUS_MEAN:
    case ATMOS_JUPITER_MEAN:
    case ATMOS_SATURN_MEAN:
        *lo_m = m->table.alt_m[0];
        *hi_m = m->table.alt_m[m->table.n_rows - 1];
        return;
    }
}
