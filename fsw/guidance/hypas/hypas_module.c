/* SPDX-License-Identifier: Apache-2.0
 *
 * HYPAS aerocapture guidance module (see hypas_module.h). Embedded-safe.
 */
#include "hypas_module.h"

#include <stddef.h>
#include <string.h>

int hypas_module_init(hypas_module_t *m, const hypas_config_t *cfg, const fsw_core_config_t *core)
{
    if (m == NULL || cfg == NULL || core == NULL || hypas_config_check(cfg, core) >= 0) {
        return -1;
    }
    memset(m, 0, sizeof *m);
    double cycle_s = (double)core->frame_period_ns * 1e-9 * (double)core->guidance_divisor;
    return hypas_init(&m->st, cfg, cycle_s);
}

void hypas_module_reset(hypas_module_t *m)
{
    hypas_config_t cfg = m->st.cfg;
    double cycle_s = m->st.cycle_s;
    memset(m, 0, sizeof *m);
    (void)hypas_init(&m->st, &cfg, cycle_s); /* accepted once: cannot fail now */
}

void hypas_module_step(hypas_module_t *m, const fsw_guidance_in_t *in, fsw_guidance_out_t *out)
{
    hypas_step(&m->st, &in->nav, &m->out);
    out->bank_cmd_rad = m->out.bank_cmd_rad;
    out->alpha_cmd_rad = 0.0;
    out->use_trim = 1u;
    out->phase = (uint32_t)FSW_PHASE_ENTRY; /* HYPAS's own phases are HP_AC_PHASE */
    out->engine_on = 0u;
    out->throttle = 0.0;
}

void hypas_module_telemetry(const hypas_module_t *m, const fsw_tlm_in_t *in, hypas_tlm_t *tlm)
{
    (void)in;
    const hypas_output_t *o = &m->out;
    tlm->hp_ac_phase = o->ac_phase;
    tlm->hp_flag1 = o->flag1;
    tlm->hp_iflag_rev = o->iflag_rev;
    tlm->hp_ibnknum = o->ibnknum;
    tlm->hp_bnk_sum = o->bnk_sum;
    tlm->hp_bnkcmd_rad = o->bank_cmd_rad;
    tlm->hp_cos_phi_cmd = o->cos_phi_cmd;
    tlm->hp_bnk_rate_radps = o->bnk_rate_radps;
    tlm->hp_phi_no_wedge_rad = o->phi_no_wedge_rad;
    tlm->hp_drag_ref_n = o->drag_ref_n;
    tlm->hp_rdot_ref_mps = o->rdot_ref_mps;
    tlm->hp_wedge_rad = o->wedge_rad;
    tlm->hp_cp1 = o->cp1;
    tlm->hp_cp2 = o->cp2;
    tlm->hp_cp3 = o->cp3;
    tlm->hp_aimin_rad = o->aimin_rad;
    tlm->hp_aimax_rad = o->aimax_rad;
    tlm->hp_rho_est_kgm3 = o->rho_est_kgm3;
    tlm->hp_hs_est_m = o->hs_est_m;
    tlm->hp_href_est_m = o->href_est_m;
}

int32_t hypas_config_check(const hypas_config_t *cfg, const fsw_core_config_t *core)
{
    return cfg->target_apo_radius_m >= core->eq_radius_m ? -1
                                                         : (int32_t)HYPAS_F_TARGET_APO_RADIUS_M;
}
