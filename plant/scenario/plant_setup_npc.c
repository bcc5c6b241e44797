/* SPDX-License-Identifier: Apache-2.0
 *
 * NPC block of the FSW table, built at setup (see plant_setup_npc.h).
 * - Planet: PC_GRE/GRP/GMU/GOMEGA from the plant's planet and rotation flag; PC_GJ2-4 are the
 *   planet's zonal J_n re-referenced to PC_GRE (J_n (R_ref/R_eq)^n) unless given as keys.
 * - Aero tables (PC_CAT, PC_CNT, PC_CLT, PC_CDT): the plant's aerodynamic model sampled at
 *   NPC_SAMPLE_MACH in continuum flow; with a database that trims, at the trim alpha of each
 *   Mach (searched from fsw.guidance.npc.alpha_deg), otherwise at alpha_deg. C_L is stored as
 *   a magnitude: the vehicles fly lift up at bank 0 (the sign convention of the bank). Keys
 *   cl/cd replace C_L/C_D by constants (C_A, C_N from them at alpha): the FSW then keeps its
 *   nominal aero while the plant's is dispersed.
 * - Atmosphere: the plant model's MEAN density (DENSMEAN) and speed of sound at
 *   NPC_SAMPLE_ALT_M over the initial latitude/longitude: the FSW knows the nominal
 *   atmosphere only, never the dispersed one the plant flies.
 */
#define _POSIX_C_SOURCE 200809L
#include "plant_setup_npc.h"

#include <math.h>
#include <string.h>

#include "aero_trim.h"

static const double NPC_SAMPLE_MACH[FSW_NPC_MACH_MAX] = {0.8, 1.2, 1.8, 2.5, 4.0, 8.0, 15.0, 30.0};
#define NPC_ALT_STEP_M  10000.0 /* 0, 10, ..., 150 km */
#define NPC_SAMPLE_Q_PA 5000.0  /* dynamic pressure of the samples (continuum) */
#define NPC_SAMPLE_RHO  1e-3    /* density of the samples, for the Knudsen number */

static void sample_aero(plant_setup_t *ps, const scenario_npc_t *sn, fsw_npc_config_t *n)
{
    const scenario_t *s = &ps->scenario;
    bool trim = s->vehicle.aero == SCN_AERO_DATABASE && s->vehicle.aero_trim.mode != AERO_TRIM_OFF;
    double alpha = sn->num[SCN_NPC_ALPHA];
    n->n_mach = FSW_NPC_MACH_MAX;
    for (uint32_t i = 0u; i < FSW_NPC_MACH_MAX; i++) {
        double mach = NPC_SAMPLE_MACH[i];
        double v = sqrt(2.0 * NPC_SAMPLE_Q_PA / NPC_SAMPLE_RHO);
        if (trim) {
            aero_db_query_t q = {
                mach,           v, alpha, 0.0, aero_db_knudsen(&ps->aero_db.cfg, NPC_SAMPLE_RHO),
                NPC_SAMPLE_Q_PA};
            aero_trim_result_t t;
            aero_trim_solve(&ps->aero_db, &s->vehicle.aero_trim, &q, &t);
            alpha = t.alpha_rad;
        }
        aero_query_t q = {mach, v, alpha, 0.0, NPC_SAMPLE_RHO, NPC_SAMPLE_Q_PA};
        aero_coeffs_t c;
        /* the samples are not part of the flight: no envelope counts from them */
        aero_eval(&ps->aero, &q, NULL, &c);
        if (sn->given[SCN_NPC_CL]) { /* the FSW's own constants: body axes at alpha */
            c.cl = sn->num[SCN_NPC_CL];
            c.cd = sn->num[SCN_NPC_CD];
            c.ca = c.cd * cos(alpha) - c.cl * sin(alpha);
            c.cn = c.cl * cos(alpha) + c.cd * sin(alpha);
        }
        n->mach[i] = (float)mach;
        n->cat[i] = (float)c.ca;
        n->cnt[i] = (float)c.cn;
        n->clt[i] = (float)fabs(c.cl);
        n->cdt[i] = (float)c.cd;
        if (i == FSW_NPC_MACH_MAX / 2u) {
            n->alpha_nom_rad = alpha;
        }
    }
}

static void sample_atmos(const plant_setup_t *ps, fsw_npc_config_t *n)
{
    const scenario_t *s = &ps->scenario;
    n->n_atmos = FSW_NPC_ATMOS_MAX;
    for (uint32_t i = 0u; i < FSW_NPC_ATMOS_MAX; i++) {
        double h = NPC_ALT_STEP_M * (double)i;
        atmos_point_t p;
        atmos_eval(&ps->atmos, h, s->initial.latitude_rad, s->initial.longitude_rad, &p);
        n->atm_alt_m[i] = (float)h;
        n->atm_ln_rho[i] = (float)(p.density_mean_kgm3 > 1e-30 ? log(p.density_mean_kgm3) : -69.0);
        n->atm_sound_mps[i] = (float)(p.speed_of_sound_mps > 10.0 ? p.speed_of_sound_mps : 10.0);
    }
}

static double num_or(const scenario_npc_t *sn, scenario_npc_num_t k, double plant_value)
{
    return sn->given[k] ? sn->num[k] : plant_value;
}

void plant_setup_npc(plant_setup_t *ps)
{
    const scenario_t *s = &ps->scenario;
    const scenario_npc_t *sn = &s->npc;
    const planet_t *pl = &ps->planet;
    fsw_npc_config_t *n = &ps->fsw_config.npc;
    memset(n, 0, sizeof *n);
    n->gre_m = num_or(sn, SCN_NPC_GRE, pl->eq_radius_m);
    n->grp_m = num_or(sn, SCN_NPC_GRP, pl->polar_radius_m);
    n->gmu_m3s2 = num_or(sn, SCN_NPC_GMU, pl->gm_m3s2);
    double *jn[3] = {&n->gj2, &n->gj3, &n->gj4};
    for (int k = 2; k <= 4; k++) {
        double ref = pl->j_ref_radius_m[k] > 0.0 ? pl->j_ref_radius_m[k] : pl->eq_radius_m;
        double j = pl->j_coeff[k] * pow(ref / n->gre_m, (double)k);
        *jn[k - 2] = num_or(sn, (scenario_npc_num_t)(SCN_NPC_GJ2 + (k - 2)), j);
    }
    n->gomega_radps = num_or(sn, SCN_NPC_GOMEGA, ps->env.omega_radps);
    n->ggo_mps2 = sn->num[SCN_NPC_GGO];
    n->mass_kg = num_or(sn, SCN_NPC_MASS, s->vehicle.mass_kg);
    n->gsref_m2 = num_or(sn, SCN_NPC_GSREF, s->vehicle.ref_area_m2);
    n->target_lat_rad = sn->num[SCN_NPC_TARGET_LAT];
    n->target_lon_rad = sn->num[SCN_NPC_TARGET_LON];
    n->seg1_accel_g = sn->num[SCN_NPC_SEG1_ACCEL];
    n->seg3_velocity_mps = sn->num[SCN_NPC_SEG3_VEL];
    n->bank_nominal_rad = sn->num[SCN_NPC_BANK_NOM];
    n->bank_min_rad = sn->num[SCN_NPC_BANK_MIN];
    n->bank_max_rad = sn->num[SCN_NPC_BANK_MAX];
    n->gvrc1_bank_rate_radps = sn->num[SCN_NPC_GVRC1];
    n->dalt_m = sn->num[SCN_NPC_DALT];
    n->daltd_mps = sn->num[SCN_NPC_DALTD];
    n->dveltd_mps = sn->num[SCN_NPC_DVELTD];
    n->eng_start_m = sn->num[SCN_NPC_ENG_START];
    n->eng_mult = sn->num[SCN_NPC_ENG_MULT];
    n->galpha_rad = sn->num[SCN_NPC_GALPHA];
    n->rng_res_m = sn->num[SCN_NPC_RNG_RES];
    n->azi_res_gain = sn->num[SCN_NPC_AZI_RES_GAIN];
    n->bcontrol = sn->num[SCN_NPC_BCONTROL];
    n->delzt_rad = sn->num[SCN_NPC_DELZT];
    n->dusttau = sn->num[SCN_NPC_DUSTTAU];
    n->gjdate_days = sn->num[SCN_NPC_GJDATE];
    n->step_s = sn->num[SCN_NPC_STEP];
    n->trust_rad = sn->num[SCN_NPC_TRUST];
    n->tol_m = sn->num[SCN_NPC_TOL];
    n->est_gain = sn->num[SCN_NPC_EST_GAIN];
    n->outer_gain = sn->num[SCN_NPC_OUTER_GAIN];
    n->outer_dcos_max = sn->num[SCN_NPC_OUTER_DCOS_MAX];
    n->est_min = sn->num[SCN_NPC_EST_MIN];
    n->est_max = sn->num[SCN_NPC_EST_MAX];
    n->est_accel_min_mps2 = sn->num[SCN_NPC_EST_ACCEL_MIN];
    n->maxrate_pc_radps = sn->num[SCN_NPC_MAXRATE_PC];
    n->maxaccel_pc_radps2 = sn->num[SCN_NPC_MAXACCEL_PC];
    n->bnkmode_pc = sn->bnkmode_pc;
    n->pseudo_ctrl_pc = sn->pseudo_ctrl_pc;
    n->iter_max = sn->iter_max;
    n->flgvelr = sn->flgvelr ? 1u : 0u;
    n->profile_alt_vel = sn->profile_alt_vel ? 1u : 0u;
    n->rcalc_set = sn->rcalc_set ? 1u : 0u;
    n->bank_sign_init = sn->bank_sign;
    ps->fsw_config.guidance_divisor = sn->guidance_divisor;
    n->n_eng = sn->given[SCN_NPC_GTVAC] ? 1u : 0u;
    n->gtvac_n[0] = (float)sn->num[SCN_NPC_GTVAC];
    n->gispv_s[0] = (float)sn->num[SCN_NPC_GISPV];
    n->gaexit_m2[0] = (float)sn->num[SCN_NPC_GAEXIT];
    sample_aero(ps, sn, n);
    sample_atmos(ps, n);
}
