/* SPDX-License-Identifier: Apache-2.0
 *
 * Theoretical entry guidance as a module of the guidance slot (fsw/core/fsw_module.h): the
 * algorithm (theoretical.h) plus its phase logic, the DRA 5.0 entry phases of report §5.2.3:
 *   INIT -> ENTRY (first cycle); ENTRY -> DECEL_HOLD when the sensed deceleration reaches the
 *   capture level; -> LIFT_UP below the lift-up speed; -> HEADING_ALIGN below TH_VEL_HA (or from
 *   the start with TH_HA_INIT); the terminal slot's floor (powered descent, hold, touchdown)
 *   raises it. Phases only move forward. TH_* ranges are refreshed every frame.
 */
#ifndef EDL_THEORETICAL_MODULE_H
#define EDL_THEORETICAL_MODULE_H

#include "fsw_module.h"
#include "theoretical.h"

typedef struct {
    theoretical_state_t st;
    uint32_t phase;            /* fsw_phase_t reached */
    theoretical_output_t out;  /* the last guidance cycle */
    theoretical_range_t range; /* TH_* of this frame */
} theoretical_module_t;

int theoretical_module_init(theoretical_module_t *m, const theoretical_config_t *cfg,
                            const fsw_core_config_t *core);
void theoretical_module_reset(theoretical_module_t *m);
void theoretical_module_step(theoretical_module_t *m, const fsw_guidance_in_t *in,
                             fsw_guidance_out_t *out);
void theoretical_module_frame(theoretical_module_t *m, const fsw_guidance_in_t *in,
                              fsw_guidance_out_t *out);
void theoretical_module_telemetry(const theoretical_module_t *m, const fsw_tlm_in_t *in,
                                  theoretical_tlm_t *tlm);
int32_t theoretical_config_check(const theoretical_config_t *cfg, const fsw_core_config_t *core);

#endif
