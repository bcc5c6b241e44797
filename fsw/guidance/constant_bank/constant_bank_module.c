/* SPDX-License-Identifier: Apache-2.0
 *
 * Constant-bank guidance (see constant_bank_module.h). Embedded-safe.
 */
#include "constant_bank_module.h"

#include <stddef.h>

int constant_bank_module_init(constant_bank_module_t *m, const constant_bank_config_t *cfg,
                              const fsw_core_config_t *core)
{
    if (m == NULL || cfg == NULL || core == NULL || constant_bank_config_check(cfg, core) >= 0) {
        return -1;
    }
    m->cfg = *cfg;
    return 0;
}

void constant_bank_module_reset(constant_bank_module_t *m)
{
    (void)m; /* no state beyond the configuration */
}

void constant_bank_module_step(constant_bank_module_t *m, const fsw_guidance_in_t *in,
                               fsw_guidance_out_t *out)
{
    (void)in;
    out->bank_cmd_rad = m->cfg.bank_rad;
    out->alpha_cmd_rad = m->cfg.alpha_rad;
    out->use_trim = m->cfg.use_trim;
    out->phase = (uint32_t)FSW_PHASE_ENTRY;
    out->engine_on = 0u;
    out->throttle = 0.0;
}

int32_t constant_bank_config_check(const constant_bank_config_t *cfg, const fsw_core_config_t *core)
{
    (void)cfg; /* the ranges of module.toml are all it needs */
    (void)core;
    return -1;
}
