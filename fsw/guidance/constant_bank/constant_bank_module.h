/* SPDX-License-Identifier: Apache-2.0
 *
 * Constant-bank guidance: commands a fixed bank angle and angle of attack (or the plant's trim)
 * for the whole entry, the open-loop baseline of the report's guidance comparisons (§5.2).
 * Module contract: fsw/core/fsw_module.h; block and keys: module.toml.
 */
#ifndef EDL_CONSTANT_BANK_MODULE_H
#define EDL_CONSTANT_BANK_MODULE_H

#include "fsw_module.h"

typedef struct {
    constant_bank_config_t cfg;
} constant_bank_module_t;

int constant_bank_module_init(constant_bank_module_t *m, const constant_bank_config_t *cfg,
                              const fsw_core_config_t *core);
void constant_bank_module_reset(constant_bank_module_t *m);
void constant_bank_module_step(constant_bank_module_t *m, const fsw_guidance_in_t *in,
                               fsw_guidance_out_t *out);
int32_t constant_bank_config_check(const constant_bank_config_t *cfg,
                                   const fsw_core_config_t *core);

#endif
