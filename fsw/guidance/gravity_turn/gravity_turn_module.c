/* SPDX-License-Identifier: Apache-2.0
 *
 * Gravity-turn terminal descent module (see gravity_turn_module.h). Embedded-safe.
 */
#include "gravity_turn_module.h"

#include <stddef.h>
#include <string.h>

int gravity_turn_module_init(gravity_turn_module_t *m, const gravity_turn_config_t *cfg,
                             const fsw_core_config_t *core)
{
    if (m == NULL || cfg == NULL || core == NULL) {
        return -1;
    }
    memset(m, 0, sizeof *m);
    return gravity_turn_init(&m->st, cfg, core->g0_mps2);
}

void gravity_turn_module_reset(gravity_turn_module_t *m)
{
    gravity_turn_config_t cfg = m->st.cfg;
    double g0 = m->st.g0_mps2;
    memset(m, 0, sizeof *m);
    (void)gravity_turn_init(&m->st, &cfg, g0); /* accepted once: cannot fail now */
}

void gravity_turn_module_step(gravity_turn_module_t *m, const fsw_terminal_in_t *in,
                              fsw_terminal_out_t *out)
{
    gravity_turn_step(&m->st, &in->nav, in->cycle_s, &m->out);
    const gravity_turn_output_t *g = &m->out;
    out->phase = g->mode == FSW_GT_EXECUTE ? (uint32_t)FSW_PHASE_POWERED_DESCENT
                 : g->mode == FSW_GT_HOLD  ? (uint32_t)FSW_PHASE_TERMINAL_HOLD
                                           : (uint32_t)FSW_PHASE_INIT;
    out->engine_on = g->engine_on ? 1u : 0u;
    out->throttle = g->eta;
    memcpy(out->thrust_dir_pcpf, g->thrust_dir_pcpf, sizeof out->thrust_dir_pcpf);
    out->staging_request = g->mode != FSW_GT_PREDICT ? m->st.cfg.staging_mask : 0u;
}

void gravity_turn_module_telemetry(const gravity_turn_module_t *m, const fsw_tlm_in_t *in,
                                   gravity_turn_tlm_t *tlm)
{
    const gravity_turn_output_t *g = &m->out;
    bool engines = g->engine_on && in->phase != (uint32_t)FSW_PHASE_TOUCHDOWN;
    tlm->gt_mode = (uint32_t)g->mode;
    tlm->eta = engines ? g->eta : 0.0;
    tlm->gt_accel_cmd_mps2 = g->accel_cmd_mps2;
    tlm->gt_thrust_cmd_n = g->thrust_cmd_n;
    tlm->gt_alt_loss_m = g->alt_loss_m;
    tlm->gt_time_to_go_s = g->time_to_go_s;
    tlm->gt_prop_pred_kg = g->prop_pred_kg;
    tlm->gt_altitude_m = in->nav.geodetic.alt_m;
    tlm->gt_velr_mps = in->nav.velocity_mps;
    tlm->gt_mass_kg = in->nav.mass_kg;
    tlm->gt_asmx_mps2[0] = in->nav.sensed_accel_pci_mps2.x;
    tlm->gt_asmx_mps2[1] = in->nav.sensed_accel_pci_mps2.y;
    tlm->gt_asmx_mps2[2] = in->nav.sensed_accel_pci_mps2.z;
}

int32_t gravity_turn_config_check(const gravity_turn_config_t *cfg, const fsw_core_config_t *core)
{
    (void)cfg; /* ranges, and min_thrust_n <= max_thrust_n, are in module.toml */
    (void)core;
    return -1;
}
