/* SPDX-License-Identifier: Apache-2.0
 *
 * Demo guidance mode (see demo_bank_module.h). Embedded-safe.
 */
#include "demo_bank_module.h"

#include <stddef.h>

int demo_bank_module_init(demo_bank_module_t *m, const demo_bank_config_t *cfg,
                          const fsw_core_config_t *core)
{
    if (m == NULL || cfg == NULL || demo_bank_config_check(cfg, core) >= 0) {
        return -1;
    }
    m->cfg = *cfg;
    m->bank_cmd_rad = 0.0;
    m->cycles = 0u;
    return 0;
}

void demo_bank_module_reset(demo_bank_module_t *m)
{
    m->bank_cmd_rad = 0.0;
    m->cycles = 0u;
}

void demo_bank_module_step(demo_bank_module_t *m, const fsw_guidance_in_t *in,
                           fsw_guidance_out_t *out)
{
    const demo_bank_config_t *c = &m->cfg;
    double v = in->nav.velocity_mps;
    double span = c->v_hi_mps - c->v_lo_mps;
    double f = span > 0.0 ? (v - c->v_lo_mps) / span : (v >= c->v_hi_mps ? 1.0 : 0.0);
    f = f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
    m->bank_cmd_rad = (double)c->side * (c->bank_lo_rad + f * (c->bank_hi_rad - c->bank_lo_rad));
    m->cycles++;
    out->bank_cmd_rad = m->bank_cmd_rad;
    out->alpha_cmd_rad = 0.0;
    out->use_trim = 1u;
    out->phase = (uint32_t)FSW_PHASE_ENTRY;
    out->engine_on = 0u;
    out->throttle = 0.0;
}

void demo_bank_module_telemetry(const demo_bank_module_t *m, const fsw_tlm_in_t *in,
                                demo_bank_tlm_t *tlm)
{
    (void)in;
    tlm->demo_bnkcmd_rad = m->bank_cmd_rad;
    tlm->demo_cycles = m->cycles;
}

int32_t demo_bank_config_check(const demo_bank_config_t *cfg, const fsw_core_config_t *core)
{
    (void)cfg; /* the ranges and v_lo <= v_hi of module.toml are all it needs */
    (void)core;
    return -1;
}
