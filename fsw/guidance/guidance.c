/* SPDX-License-Identifier: Apache-2.0
 *
 * Entry guidance dispatcher (see guidance.h). Embedded-safe.
 */
#include "guidance.h"

#include <stddef.h>

guidance_status_t guidance_init(guidance_state_t *st, const fsw_config_t *cfg)
{
    if (st == NULL || cfg == NULL) {
        return GUIDANCE_E_CONFIG;
    }
    st->mode = (fsw_guidance_mode_t)cfg->guidance_mode;
    st->use_trim = cfg->use_trim;
    switch (st->mode) {
    case FSW_GUIDANCE_NONE:
        return GUIDANCE_OK;
    case FSW_GUIDANCE_CONSTANT_BANK: {
        constant_bank_config_t cb = {cfg->bank_cmd_rad, cfg->alpha_cmd_rad};
        return constant_bank_init(&st->constant_bank, &cb) == 0 ? GUIDANCE_OK : GUIDANCE_E_CONFIG;
    }
    case FSW_GUIDANCE_THEORETICAL:
        return theoretical_init(&st->theoretical, cfg) == 0 ? GUIDANCE_OK : GUIDANCE_E_CONFIG;
    case FSW_GUIDANCE_HYPAS:
        return hypas_init(&st->hypas, cfg) == 0 ? GUIDANCE_OK : GUIDANCE_E_CONFIG;
    case FSW_GUIDANCE_NPC: {
        double period_s = (double)cfg->frame_period_ns * 1.0e-9 * (double)cfg->guidance_divisor;
        return npc_init(&st->npc, &cfg->npc, period_s) == 0 ? GUIDANCE_OK : GUIDANCE_E_CONFIG;
    }
    }
    return GUIDANCE_E_MODE;
}

guidance_status_t guidance_step(guidance_state_t *st, const nav_state_t *nav, fsw_phase_t phase,
                                guidance_output_t *out)
{
    if (st == NULL || nav == NULL || out == NULL) {
        return GUIDANCE_E_CONFIG;
    }
    out->use_trim = 0u;
    switch (st->mode) {
    case FSW_GUIDANCE_NONE:
        out->bank_cmd_rad = 0.0;
        out->alpha_cmd_rad = 0.0;
        return GUIDANCE_OK;
    case FSW_GUIDANCE_CONSTANT_BANK:
        constant_bank_step(&st->constant_bank, &out->bank_cmd_rad, &out->alpha_cmd_rad);
        out->use_trim = st->use_trim;
        return GUIDANCE_OK;
    case FSW_GUIDANCE_THEORETICAL:
        theoretical_step(&st->theoretical, nav, phase, &out->th);
        out->bank_cmd_rad = out->th.bank_cmd_rad;
        out->alpha_cmd_rad = 0.0;
        out->use_trim = 1u;
        return GUIDANCE_OK;
    case FSW_GUIDANCE_HYPAS:
        hypas_step(&st->hypas, nav, &out->hp);
        out->bank_cmd_rad = out->hp.bank_cmd_rad;
        out->alpha_cmd_rad = 0.0;
        out->use_trim = 1u;
        return GUIDANCE_OK;
    case FSW_GUIDANCE_NPC:
        npc_step(&st->npc, nav, &out->npc);
        out->bank_cmd_rad = out->npc.bank_cmd_rad;
        out->alpha_cmd_rad = out->npc.alpha_cmd_rad;
        out->use_trim = out->npc.segment < 4u ? 1u : 0u; /* the tables are at trim */
        return GUIDANCE_OK;
    }
    return GUIDANCE_E_MODE;
}

void guidance_outer_step(const guidance_state_t *st, const nav_state_t *nav, guidance_output_t *out)
{
    if (st == NULL || nav == NULL || out == NULL || st->mode != FSW_GUIDANCE_NPC) {
        return;
    }
    npc_outer(&st->npc, nav, &out->npc);
    out->bank_cmd_rad = out->npc.bank_cmd_rad;
}
