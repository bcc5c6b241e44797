/* SPDX-License-Identifier: Apache-2.0
 *
 * FSW sequencer: the guidance phase and its transitions (DESIGN §1 core/, report §5.2.3: the
 * DRA 5.0 entry, pull-out and heading-alignment phases, then powered descent). Transitions
 * are driven by navigated conditions and by the gravity-turn mode:
 *   INIT -> ENTRY (first frame); ENTRY -> DECEL_HOLD when the sensed deceleration reaches the
 *   capture level; -> LIFT_UP below the lift-up speed; -> HEADING_ALIGN below TH_VEL_HA (or
 *   from the start with TH_HA_INIT); any entry phase -> POWERED_DESCENT at gravity-turn
 *   ignition; -> TERMINAL_HOLD when the gravity turn enters hold; -> TOUCHDOWN at altitude <= 0.
 * Phases only move forward. Guidance modes other than theoretical stay in ENTRY.
 */
#ifndef EDL_FSW_SEQUENCER_H
#define EDL_FSW_SEQUENCER_H

#include <stdbool.h>
#include <stdint.h>

#include "fsw_config.h"
#include "fsw_types.h"

typedef struct {
    double velocity_mps;
    double altitude_m;
    double sensed_accel_mps2;
    uint32_t gt_mode; /* fsw_gt_mode_t of this cycle (FSW_GT_PREDICT without terminal guidance) */
} sequencer_input_t;

typedef struct {
    bool theoretical;
    double capture_mps2, vel_liftup_mps, vel_ha_mps;
    bool ha_init;
    fsw_phase_t phase;
} sequencer_state_t;

void sequencer_init(sequencer_state_t *st, const fsw_config_t *cfg);

/* Advances the phase for this frame and returns it. */
fsw_phase_t sequencer_step(sequencer_state_t *st, const sequencer_input_t *in);

#endif
