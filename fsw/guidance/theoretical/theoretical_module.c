/* SPDX-License-Identifier: Apache-2.0
 *
 * Theoretical entry guidance module (see theoretical_module.h). Embedded-safe.
 */
#include "theoretical_module.h"

#include <stddef.h>
#include <string.h>

int theoretical_module_init(theoretical_module_t *m, const theoretical_config_t *cfg,
                            const fsw_core_config_t *core)
{
    if (m == NULL || cfg == NULL || core == NULL) {
        return -1;
    }
    memset(m, 0, sizeof *m);
    ellipsoid_t e = {core->eq_radius_m, core->polar_radius_m};
    m->phase = (uint32_t)FSW_PHASE_INIT;
    return theoretical_init(&m->st, cfg, &e);
}

void theoretical_module_reset(theoretical_module_t *m)
{
    theoretical_config_t cfg = m->st.cfg;
    ellipsoid_t e = m->st.ellipsoid;
    memset(m, 0, sizeof *m);
    m->phase = (uint32_t)FSW_PHASE_INIT;
    (void)theoretical_init(&m->st, &cfg, &e); /* accepted once: cannot fail now */
}

/* The entry phase the conditions call for; never earlier than the current one. */
static uint32_t entry_phase(const theoretical_module_t *m, const nav_state_t *nav)
{
    const theoretical_config_t *c = &m->st.cfg;
    uint32_t p = m->phase < (uint32_t)FSW_PHASE_ENTRY ? (uint32_t)FSW_PHASE_ENTRY : m->phase;
    if (p == (uint32_t)FSW_PHASE_ENTRY && nav->sensed_accel_mps2 >= c->capture_decel_mps2) {
        p = (uint32_t)FSW_PHASE_DECEL_HOLD;
    }
    if (p == (uint32_t)FSW_PHASE_DECEL_HOLD && nav->velocity_mps < c->vel_liftup_mps) {
        p = (uint32_t)FSW_PHASE_LIFT_UP;
    }
    if (c->ha_init != 0u ||
        (p >= (uint32_t)FSW_PHASE_DECEL_HOLD && nav->velocity_mps < c->vel_ha_mps)) {
        p = p > (uint32_t)FSW_PHASE_HEADING_ALIGN ? p : (uint32_t)FSW_PHASE_HEADING_ALIGN;
    }
    return p;
}

void theoretical_module_step(theoretical_module_t *m, const fsw_guidance_in_t *in,
                             fsw_guidance_out_t *out)
{
    uint32_t p = m->phase;
    if (p < (uint32_t)FSW_PHASE_POWERED_DESCENT) {
        p = entry_phase(m, &in->nav);
    }
    p = p > in->phase_floor ? p : in->phase_floor;
    m->phase = p;
    theoretical_step(&m->st, &in->nav, (fsw_phase_t)p, &m->out);
    out->bank_cmd_rad = m->out.bank_cmd_rad;
    out->alpha_cmd_rad = 0.0;
    out->use_trim = 1u;
    out->phase = p;
    out->engine_on = 0u;
    out->throttle = 0.0;
}

void theoretical_module_frame(theoretical_module_t *m, const fsw_guidance_in_t *in,
                              fsw_guidance_out_t *out)
{
    (void)out;
    /* TH_* every frame; on a guidance frame they are the TH_GUID_* just computed */
    m->range = in->cycle_ran ? m->out.guid : theoretical_range(&m->st, &in->nav);
}

void theoretical_module_telemetry(const theoretical_module_t *m, const fsw_tlm_in_t *in,
                                  theoretical_tlm_t *tlm)
{
    (void)in;
    tlm->th_total_range_m = m->range.total_range_m;
    tlm->th_crossrange_m = m->range.crossrange_m;
    tlm->th_downrang_m = m->range.downrange_m;
    tlm->th_targ_az_rad = m->range.targ_az_rad;
    tlm->th_delaz_rad = m->range.delaz_rad;
    tlm->th_guid_total_range_m = m->out.guid.total_range_m;
    tlm->th_guid_crossrange_m = m->out.guid.crossrange_m;
    tlm->th_guid_downrang_m = m->out.guid.downrange_m;
    tlm->th_guid_targ_az_rad = m->out.guid.targ_az_rad;
    tlm->th_guid_delaz_rad = m->out.guid.delaz_rad;
    tlm->th_bnkcmd_rad = m->out.bank_cmd_rad;
    tlm->th_lat_guid_init_rad = m->st.init.lat_rad;
    tlm->th_lon_guid_init_rad = m->st.init.lon_rad;
    tlm->th_drag_mps2 = m->out.drag_mps2;
    tlm->th_drag_ref_mps2 = m->out.drag_ref_mps2;
    tlm->th_reversals = m->out.reversals;
}

int32_t theoretical_config_check(const theoretical_config_t *cfg, const fsw_core_config_t *core)
{
    (void)cfg; /* the ranges of module.toml keep the gains positive */
    (void)core;
    return -1;
}
