/* SPDX-License-Identifier: Apache-2.0
 *
 * HYPAS aerocapture guidance as a module of the guidance slot (fsw/core/fsw_module.h): the
 * algorithm of hypas.h each guidance cycle, flying the plant's trim angle of attack.
 */
#ifndef EDL_HYPAS_MODULE_H
#define EDL_HYPAS_MODULE_H

#include "fsw_module.h"
#include "hypas.h"

typedef struct {
    hypas_state_t st;
    hypas_output_t out; /* the last guidance cycle */
} hypas_module_t;

int hypas_module_init(hypas_module_t *m, const hypas_config_t *cfg, const fsw_core_config_t *core);
void hypas_module_reset(hypas_module_t *m);
void hypas_module_step(hypas_module_t *m, const fsw_guidance_in_t *in, fsw_guidance_out_t *out);
void hypas_module_telemetry(const hypas_module_t *m, const fsw_tlm_in_t *in, hypas_tlm_t *tlm);
/* The target apoapsis radius must lie on or above the equator (the core's radius). */
int32_t hypas_config_check(const hypas_config_t *cfg, const fsw_core_config_t *core);

#endif
