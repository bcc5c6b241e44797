/* SPDX-License-Identifier: Apache-2.0
 *
 * NPC block of the FSW configuration table (see fsw_config_npc.h): scalars as f64 in
 * declaration order, then the integers, then the aero, atmosphere and engine tables as f32
 * at their full fixed sizes (unused rows zero). Embedded-safe.
 */
#include "fsw_config_npc.h"

#include <math.h>

void fsw_config_npc_encode(byte_writer_t *c, const fsw_npc_config_t *n)
{
    byte_put_f64(c, n->gre_m);
    byte_put_f64(c, n->grp_m);
    byte_put_f64(c, n->gmu_m3s2);
    byte_put_f64(c, n->gj2);
    byte_put_f64(c, n->gj3);
    byte_put_f64(c, n->gj4);
    byte_put_f64(c, n->gomega_radps);
    byte_put_f64(c, n->ggo_mps2);
    byte_put_f64(c, n->mass_kg);
    byte_put_f64(c, n->gsref_m2);
    byte_put_f64(c, n->target_lat_rad);
    byte_put_f64(c, n->target_lon_rad);
    byte_put_f64(c, n->seg1_accel_g);
    byte_put_f64(c, n->seg3_velocity_mps);
    byte_put_f64(c, n->bank_nominal_rad);
    byte_put_f64(c, n->bank_min_rad);
    byte_put_f64(c, n->bank_max_rad);
    byte_put_f64(c, n->gvrc1_bank_rate_radps);
    byte_put_f64(c, n->dalt_m);
    byte_put_f64(c, n->daltd_mps);
    byte_put_f64(c, n->dveltd_mps);
    byte_put_f64(c, n->eng_start_m);
    byte_put_f64(c, n->eng_mult);
    byte_put_f64(c, n->galpha_rad);
    byte_put_f64(c, n->rng_res_m);
    byte_put_f64(c, n->azi_res_gain);
    byte_put_f64(c, n->bcontrol);
    byte_put_f64(c, n->delzt_rad);
    byte_put_f64(c, n->dusttau);
    byte_put_f64(c, n->gjdate_days);
    byte_put_f64(c, n->alpha_nom_rad);
    byte_put_f64(c, n->step_s);
    byte_put_f64(c, n->trust_rad);
    byte_put_f64(c, n->tol_m);
    byte_put_f64(c, n->est_gain);
    byte_put_f64(c, n->est_min);
    byte_put_f64(c, n->est_max);
    byte_put_f64(c, n->est_accel_min_mps2);
    byte_put_f64(c, n->outer_gain);
    byte_put_f64(c, n->outer_dcos_max);
    byte_put_f64(c, n->maxrate_pc_radps);
    byte_put_f64(c, n->maxaccel_pc_radps2);
    byte_put_u32(c, (uint32_t)n->bnkmode_pc);
    byte_put_u32(c, (uint32_t)n->pseudo_ctrl_pc);
    byte_put_u32(c, n->iter_max);
    byte_put_u32(c, n->flgvelr);
    byte_put_u32(c, n->profile_alt_vel);
    byte_put_u32(c, n->rcalc_set);
    byte_put_u32(c, (uint32_t)n->bank_sign_init);
    byte_put_u32(c, n->n_mach);
    for (uint32_t i = 0u; i < FSW_NPC_MACH_MAX; i++) {
        byte_put_f32(c, n->mach[i]);
        byte_put_f32(c, n->cat[i]);
        byte_put_f32(c, n->cnt[i]);
        byte_put_f32(c, n->clt[i]);
        byte_put_f32(c, n->cdt[i]);
    }
    byte_put_u32(c, n->n_atmos);
    for (uint32_t i = 0u; i < FSW_NPC_ATMOS_MAX; i++) {
        byte_put_f32(c, n->atm_alt_m[i]);
        byte_put_f32(c, n->atm_ln_rho[i]);
        byte_put_f32(c, n->atm_sound_mps[i]);
    }
    byte_put_u32(c, n->n_eng);
    for (uint32_t i = 0u; i < FSW_NPC_ENG_MAX; i++) {
        byte_put_f32(c, n->gtvac_n[i]);
        byte_put_f32(c, n->gispv_s[i]);
        byte_put_f32(c, n->gaexit_m2[i]);
    }
}

void fsw_config_npc_decode(byte_reader_t *c, fsw_npc_config_t *n)
{
    n->gre_m = byte_get_f64(c);
    n->grp_m = byte_get_f64(c);
    n->gmu_m3s2 = byte_get_f64(c);
    n->gj2 = byte_get_f64(c);
    n->gj3 = byte_get_f64(c);
    n->gj4 = byte_get_f64(c);
    n->gomega_radps = byte_get_f64(c);
    n->ggo_mps2 = byte_get_f64(c);
    n->mass_kg = byte_get_f64(c);
    n->gsref_m2 = byte_get_f64(c);
    n->target_lat_rad = byte_get_f64(c);
    n->target_lon_rad = byte_get_f64(c);
    n->seg1_accel_g = byte_get_f64(c);
    n->seg3_velocity_mps = byte_get_f64(c);
    n->bank_nominal_rad = byte_get_f64(c);
    n->bank_min_rad = byte_get_f64(c);
    n->bank_max_rad = byte_get_f64(c);
    n->gvrc1_bank_rate_radps = byte_get_f64(c);
    n->dalt_m = byte_get_f64(c);
    n->daltd_mps = byte_get_f64(c);
    n->dveltd_mps = byte_get_f64(c);
    n->eng_start_m = byte_get_f64(c);
    n->eng_mult = byte_get_f64(c);
    n->galpha_rad = byte_get_f64(c);
    n->rng_res_m = byte_get_f64(c);
    n->azi_res_gain = byte_get_f64(c);
    n->bcontrol = byte_get_f64(c);
    n->delzt_rad = byte_get_f64(c);
    n->dusttau = byte_get_f64(c);
    n->gjdate_days = byte_get_f64(c);
    n->alpha_nom_rad = byte_get_f64(c);
    n->step_s = byte_get_f64(c);
    n->trust_rad = byte_get_f64(c);
    n->tol_m = byte_get_f64(c);
    n->est_gain = byte_get_f64(c);
    n->est_min = byte_get_f64(c);
    n->est_max = byte_get_f64(c);
    n->est_accel_min_mps2 = byte_get_f64(c);
    n->outer_gain = byte_get_f64(c);
    n->outer_dcos_max = byte_get_f64(c);
    n->maxrate_pc_radps = byte_get_f64(c);
    n->maxaccel_pc_radps2 = byte_get_f64(c);
    n->bnkmode_pc = (int32_t)byte_get_u32(c);
    n->pseudo_ctrl_pc = (int32_t)byte_get_u32(c);
    n->iter_max = byte_get_u32(c);
    n->flgvelr = byte_get_u32(c);
    n->profile_alt_vel = byte_get_u32(c);
    n->rcalc_set = byte_get_u32(c);
    n->bank_sign_init = (int32_t)byte_get_u32(c);
    n->n_mach = byte_get_u32(c);
    for (uint32_t i = 0u; i < FSW_NPC_MACH_MAX; i++) {
        n->mach[i] = byte_get_f32(c);
        n->cat[i] = byte_get_f32(c);
        n->cnt[i] = byte_get_f32(c);
        n->clt[i] = byte_get_f32(c);
        n->cdt[i] = byte_get_f32(c);
    }
    n->n_atmos = byte_get_u32(c);
    for (uint32_t i = 0u; i < FSW_NPC_ATMOS_MAX; i++) {
        n->atm_alt_m[i] = byte_get_f32(c);
        n->atm_ln_rho[i] = byte_get_f32(c);
        n->atm_sound_mps[i] = byte_get_f32(c);
    }
    n->n_eng = byte_get_u32(c);
    for (uint32_t i = 0u; i < FSW_NPC_ENG_MAX; i++) {
        n->gtvac_n[i] = byte_get_f32(c);
        n->gispv_s[i] = byte_get_f32(c);
        n->gaexit_m2[i] = byte_get_f32(c);
    }
}

static int in_range(double v, double lo, double hi)
{
    return isfinite(v) && v >= lo && v <= hi;
}

/* Strictly increasing, finite axis of n >= 2 samples. */
static int axis_valid(const float *x, uint32_t n, uint32_t max)
{
    if (n < 2u || n > max) {
        return 0;
    }
    for (uint32_t i = 1u; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(x[i - 1u]) || !(x[i] > x[i - 1u])) {
            return 0;
        }
    }
    return 1;
}

static int tables_valid(const fsw_npc_config_t *n)
{
    int ok = axis_valid(n->mach, n->n_mach, FSW_NPC_MACH_MAX) &&
             axis_valid(n->atm_alt_m, n->n_atmos, FSW_NPC_ATMOS_MAX) && n->n_eng <= FSW_NPC_ENG_MAX;
    for (uint32_t i = 0u; ok && i < n->n_mach; i++) {
        ok = in_range(n->cdt[i], 1e-3, 10.0) && in_range(n->clt[i], -10.0, 10.0) &&
             in_range(n->cat[i], -10.0, 10.0) && in_range(n->cnt[i], -10.0, 10.0);
    }
    for (uint32_t i = 0u; ok && i < n->n_atmos; i++) {
        ok = in_range(n->atm_ln_rho[i], -80.0, 5.0) && in_range(n->atm_sound_mps[i], 10.0, 5000.0);
    }
    for (uint32_t i = 0u; ok && i < n->n_eng; i++) {
        ok = in_range(n->gtvac_n[i], 0.0, 1e9) && in_range(n->gispv_s[i], 1.0, 1e11) &&
             in_range(n->gaexit_m2[i], 0.0, 1e3);
    }
    return ok;
}

int fsw_config_npc_valid(const fsw_config_t *cfg)
{
    const double pi = 3.14159265358979323846;
    const fsw_npc_config_t *n = &cfg->npc;
    if (cfg->guidance_mode != (uint32_t)FSW_GUIDANCE_NPC) {
        return 1;
    }
    return in_range(n->gre_m, 1e3, 1e9) && in_range(n->grp_m, 0.5 * n->gre_m, n->gre_m) &&
           in_range(n->gmu_m3s2, 1.0, 1e21) && in_range(n->gj2, -0.1, 0.1) &&
           in_range(n->gj3, -0.1, 0.1) && in_range(n->gj4, -0.1, 0.1) &&
           in_range(n->gomega_radps, -1e-2, 1e-2) && in_range(n->ggo_mps2, 0.01, 100.0) &&
           in_range(n->mass_kg, 1.0, 1e7) && in_range(n->gsref_m2, 1e-3, 1e4) &&
           in_range(n->target_lat_rad, -pi / 2, pi / 2) &&
           in_range(n->target_lon_rad, -2 * pi, 2 * pi) && in_range(n->seg1_accel_g, 0.0, 20.0) &&
           in_range(n->seg3_velocity_mps, 0.0, 1e5) && in_range(n->bank_min_rad, 0.0, pi) &&
           in_range(n->bank_max_rad, n->bank_min_rad, pi) &&
           in_range(n->bank_nominal_rad, n->bank_min_rad, n->bank_max_rad) &&
           in_range(n->gvrc1_bank_rate_radps, 0.0, 10.0) && in_range(n->dalt_m, -1e4, 1e6) &&
           in_range(n->daltd_mps, -1e4, 1e4) && in_range(n->dveltd_mps, 0.0, 1e4) &&
           in_range(n->eng_start_m, 0.0, 1e7) && in_range(n->eng_mult, 0.0, 1.0) &&
           in_range(n->galpha_rad, 0.0, pi / 2) && in_range(n->rng_res_m, 0.0, 1e7) &&
           in_range(n->azi_res_gain, 0.0, 100.0) && in_range(n->bcontrol, -10.0, 10.0) &&
           in_range(n->delzt_rad, 0.0, pi / 2) && in_range(n->dusttau, 0.0, 10.0) &&
           in_range(n->gjdate_days, 0.0, 1e7) && in_range(n->alpha_nom_rad, -pi, pi) &&
           in_range(n->step_s, 0.01, 10.0) && in_range(n->trust_rad, 1e-4, pi) &&
           in_range(n->tol_m, 0.0, 1e6) && in_range(n->est_gain, 1e-6, 1.0) &&
           in_range(n->est_min, 0.01, 1.0) && in_range(n->est_max, 1.0, 100.0) &&
           in_range(n->est_accel_min_mps2, 0.0, 1e3) && in_range(n->outer_gain, 0.0, 1.0) &&
           in_range(n->outer_dcos_max, 0.0, 1.0) && in_range(n->maxrate_pc_radps, 0.0, 10.0) &&
           in_range(n->maxaccel_pc_radps2, 0.0, 100.0) && n->bnkmode_pc >= -2 &&
           n->bnkmode_pc <= 2 && n->pseudo_ctrl_pc >= -1 && n->pseudo_ctrl_pc <= 2 &&
           (n->pseudo_ctrl_pc < 0 || (n->maxrate_pc_radps > 0.0 && n->maxaccel_pc_radps2 > 0.0)) &&
           n->iter_max >= 1u && n->iter_max <= FSW_NPC_ITER_MAX && n->flgvelr <= 1u &&
           n->profile_alt_vel <= 1u && n->rcalc_set <= 1u &&
           (n->bank_sign_init == 1 || n->bank_sign_init == -1) && tables_valid(n);
}
