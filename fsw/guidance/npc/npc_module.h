/* SPDX-License-Identifier: Apache-2.0
 *
 * NPC precision-landing guidance as a module of the guidance slot (fsw/core/fsw_module.h): the
 * predictor-corrector of npc.h each guidance cycle (rate_hz), its outer loop every frame, the
 * engines of segment 4 along -V_rel. The trim angle of attack is flown until segment 4 (the
 * table was sampled at trim).
 */
#ifndef EDL_NPC_MODULE_H
#define EDL_NPC_MODULE_H

#include "fsw_module.h"
#include "npc.h"

typedef struct {
    npc_state_t st;
    npc_output_t out; /* the last guidance cycle, with this frame's outer-loop correction */
} npc_module_t;

int npc_module_init(npc_module_t *m, const npc_config_t *cfg, const fsw_core_config_t *core);
void npc_module_reset(npc_module_t *m);
void npc_module_step(npc_module_t *m, const fsw_guidance_in_t *in, fsw_guidance_out_t *out);
void npc_module_frame(npc_module_t *m, const fsw_guidance_in_t *in, fsw_guidance_out_t *out);
void npc_module_telemetry(const npc_module_t *m, const fsw_tlm_in_t *in, npc_tlm_t *tlm);
/* Strictly increasing Mach and altitude axes, rates and accelerations for the pseudo-controller,
 * the polar radius within [gre/2, gre], and at most FSW_NPC_ITER_MAX corrector iterations. */
int32_t npc_config_check(const npc_config_t *cfg, const fsw_core_config_t *core);

#endif
