/* SPDX-License-Identifier: Apache-2.0
 *
 * FSW sequencer (see fsw_sequencer.h). Embedded-safe.
 */
#include "fsw_sequencer.h"

#include <stddef.h>

void sequencer_init(sequencer_state_t *st, const fsw_config_t *cfg)
{
    st->theoretical = cfg->guidance_mode == (uint32_t)FSW_GUIDANCE_THEORETICAL;
    st->capture_mps2 = cfg->th_capture_decel_mps2;
    st->vel_liftup_mps = cfg->th_vel_liftup_mps;
    st->vel_ha_mps = cfg->th_vel_ha_mps;
    st->ha_init = cfg->th_ha_init != 0u;
    st->phase = FSW_PHASE_INIT;
}

/* The entry phase the conditions call for; never earlier than the current one. */
static fsw_phase_t entry_phase(const sequencer_state_t *st, const sequencer_input_t *in)
{
    fsw_phase_t p = st->phase < FSW_PHASE_ENTRY ? FSW_PHASE_ENTRY : st->phase;
    if (p == FSW_PHASE_ENTRY && in->sensed_accel_mps2 >= st->capture_mps2) {
        p = FSW_PHASE_DECEL_HOLD;
    }
    if (p == FSW_PHASE_DECEL_HOLD && in->velocity_mps < st->vel_liftup_mps) {
        p = FSW_PHASE_LIFT_UP;
    }
    if (st->ha_init || (p >= FSW_PHASE_DECEL_HOLD && in->velocity_mps < st->vel_ha_mps)) {
        p = p > FSW_PHASE_HEADING_ALIGN ? p : FSW_PHASE_HEADING_ALIGN;
    }
    return p;
}

fsw_phase_t sequencer_step(sequencer_state_t *st, const sequencer_input_t *in)
{
    if (!st->theoretical) {
        st->phase = FSW_PHASE_ENTRY;
        return st->phase;
    }
    fsw_phase_t p = st->phase;
    if (p < FSW_PHASE_POWERED_DESCENT) {
        p = entry_phase(st, in);
    }
    if (in->gt_mode == (uint32_t)FSW_GT_EXECUTE && p < FSW_PHASE_POWERED_DESCENT) {
        p = FSW_PHASE_POWERED_DESCENT;
    }
    if (in->gt_mode == (uint32_t)FSW_GT_HOLD && p < FSW_PHASE_TERMINAL_HOLD) {
        p = FSW_PHASE_TERMINAL_HOLD;
    }
    if (p >= FSW_PHASE_POWERED_DESCENT && in->altitude_m <= 0.0) {
        p = FSW_PHASE_TOUCHDOWN;
    }
    st->phase = p;
    return p;
}
