/* SPDX-License-Identifier: Apache-2.0
 *
 * Gravity-turn terminal descent as the module of the terminal slot (fsw/core/fsw_module.h):
 * the algorithm (gravity_turn.h) each guidance cycle; its mode gives the partition's phase
 * floor (execute: powered descent, hold: terminal hold) and, once it leaves predict, the
 * staging requests of GT ignition.
 */
#ifndef EDL_GRAVITY_TURN_MODULE_H
#define EDL_GRAVITY_TURN_MODULE_H

#include "fsw_module.h"
#include "gravity_turn.h"

typedef struct {
    gravity_turn_state_t st;
    gravity_turn_output_t out; /* the last guidance cycle */
} gravity_turn_module_t;

int gravity_turn_module_init(gravity_turn_module_t *m, const gravity_turn_config_t *cfg,
                             const fsw_core_config_t *core);
void gravity_turn_module_reset(gravity_turn_module_t *m);
void gravity_turn_module_step(gravity_turn_module_t *m, const fsw_terminal_in_t *in,
                              fsw_terminal_out_t *out);
void gravity_turn_module_telemetry(const gravity_turn_module_t *m, const fsw_tlm_in_t *in,
                                   gravity_turn_tlm_t *tlm);
int32_t gravity_turn_config_check(const gravity_turn_config_t *cfg, const fsw_core_config_t *core);

#endif
