/* SPDX-License-Identifier: Apache-2.0
 *
 * Demo guidance mode (tests/integration/test_demo_mode.sh): bank magnitude linear in
 * planet-relative speed between (v_lo, bank_lo) and (v_hi, bank_hi), held beyond, on one side;
 * trim angle of attack. Module contract: fsw/core/fsw_module.h.
 */
#ifndef EDL_DEMO_BANK_MODULE_H
#define EDL_DEMO_BANK_MODULE_H

#include "fsw_module.h"

typedef struct {
    demo_bank_config_t cfg;
    double bank_cmd_rad;
    uint32_t cycles;
} demo_bank_module_t;

int demo_bank_module_init(demo_bank_module_t *m, const demo_bank_config_t *cfg,
                          const fsw_core_config_t *core);
void demo_bank_module_reset(demo_bank_module_t *m);
void demo_bank_module_step(demo_bank_module_t *m, const fsw_guidance_in_t *in,
                           fsw_guidance_out_t *out);
void demo_bank_module_telemetry(const demo_bank_module_t *m, const fsw_tlm_in_t *in,
                                demo_bank_tlm_t *tlm);
int32_t demo_bank_config_check(const demo_bank_config_t *cfg, const fsw_core_config_t *core);

#endif
