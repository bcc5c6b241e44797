/* SPDX-License-Identifier: Apache-2.0
 *
 * FNPAG aerocapture guidance module (see fnpag_module.h). Embedded-safe.
 */
#include "fnpag_module.h"

#include <stddef.h>
#include <string.h>

#include "lut.h"

int fnpag_module_init(fnpag_module_t *m, const fnpag_config_t *cfg, const fsw_core_config_t *core)
{
    if (m == NULL || cfg == NULL || core == NULL || fnpag_config_check(cfg, core) >= 0) {
        return -1;
    }
    memset(m, 0, sizeof *m);
    double cycle_s = (double)core->frame_period_ns * 1e-9 * (double)core->guidance_divisor;
    ellipsoid_t ell = {core->eq_radius_m, core->polar_radius_m};
    return fnpag_init(&m->st, cfg, &ell, core->omega_radps, cycle_s);
}

void fnpag_module_reset(fnpag_module_t *m)
{
    fnpag_models_t mod = m->st.mod;
    double cycle_s = m->st.cycle_s;
    memset(m, 0, sizeof *m);
    (void)fnpag_init(&m->st, &mod.cfg, &mod.ell, mod.omega_radps, cycle_s); /* accepted once */
}

void fnpag_module_step(fnpag_module_t *m, const fsw_guidance_in_t *in, fsw_guidance_out_t *out)
{
    const nav_state_t *nav = &in->nav;
    fnpag_step(&m->st, nav->pos_pci_m, nav->vel_pci_mps, nav->sensed_accel_pci_mps2,
               nav->geodetic.alt_m, &m->out);
    out->bank_cmd_rad = m->out.bank_cmd_rad;
    out->alpha_cmd_rad = 0.0;
    out->use_trim = 1u;
    out->phase = (uint32_t)FSW_PHASE_ENTRY; /* FNPAG's own phases are fn_phase */
    out->engine_on = 0u;
    out->throttle = 0.0;
}

void fnpag_module_telemetry(const fnpag_module_t *m, const fsw_tlm_in_t *in, fnpag_tlm_t *tlm)
{
    (void)in;
    const fnpag_output_t *o = &m->out;
    tlm->fn_phase = o->phase;
    tlm->fn_bnkcmd_rad = o->bank_cmd_rad;
    tlm->fn_switch_energy_jpkg = o->e_switch_jpkg;
    tlm->fn_switch_time_s = o->switch_time_s;
    tlm->fn_bank_final_rad = o->bank_final_rad;
    tlm->fn_pred_apo_alt_m = o->pred_apo_alt_m;
    tlm->fn_pred_err = o->pred_err;
    tlm->fn_density_factor = o->k_rho;
    tlm->fn_iterations = o->iterations;
    tlm->fn_pred_steps = o->pred_steps;
    tlm->fn_wedge_rad = o->wedge_rad;
    tlm->fn_bnk_sum = o->bnk_sum;
}

int32_t fnpag_config_check(const fnpag_config_t *cfg, const fsw_core_config_t *core)
{
    if (!(cfg->target_apo_radius_m >= core->eq_radius_m)) {
        return (int32_t)FNPAG_F_TARGET_APO_RADIUS_M;
    }
    if (!(cfg->max_time_s / cfg->step_s <= (double)FNPAG_STEPS_MAX)) {
        return (int32_t)FNPAG_F_MAX_TIME_S;
    }
    if (cfg->iter_max > FNPAG_ITER_MAX) {
        return (int32_t)FNPAG_F_ITER_MAX;
    }
    if (cfg->final_reserve_rad > 0.0 &&
        !(cfg->final_reserve_rad <= cfg->bank_d_rad - cfg->final_reserve_knee_rad)) {
        return (int32_t)FNPAG_F_FINAL_RESERVE_RAD;
    }
    return lut_axis_increasing(cfg->atm_alt_m, cfg->n_atmos) ? -1 : (int32_t)FNPAG_F_ATM_ALT_M;
}
