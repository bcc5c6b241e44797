/* SPDX-License-Identifier: Apache-2.0
 *
 * The FSW partition (DESIGN §5): all flight-software state in one struct, configured once
 * from the validated table and stepped once per base frame. Rate groups: navigation, the
 * TH_* ranges and the bank controller every frame; terminal guidance, the sequencer and entry
 * guidance every guidance_divisor frames; telemetry every telemetry_divisor frames. No OS,
 * no heap, no I/O: the app layer (fsw/app) owns the bus.
 */
#ifndef EDL_FSW_PARTITION_H
#define EDL_FSW_PARTITION_H

#include <stdbool.h>
#include <stdint.h>

#include "bank_controller.h"
#include "fsw_config.h"
#include "fsw_sequencer.h"
#include "fsw_types.h"
#include "gravity_turn.h"
#include "guidance.h"
#include "nav.h"

typedef struct {
    fsw_config_t cfg;
    bool configured;
    uint32_t frame; /* frames stepped since init */
    nav_config_t nav_cfg;
    nav_state_t nav;
    guidance_state_t guidance;
    guidance_output_t guidance_out;
    bank_controller_state_t controller;
    sequencer_state_t sequencer;
    gravity_turn_state_t gravity_turn;
    gravity_turn_output_t gt_out;
    theoretical_range_t th_range; /* TH_* of this frame (theoretical mode) */
    uint32_t staging_request;     /* latched staging requests */
    uint32_t health;              /* FSW_HEALTH_* latched for the last frame */
    uint32_t bad_input_frames;    /* frames whose Sensors were rejected */
    bool nav_ok;                  /* this frame's Sensors were accepted */
    bool guidance_ran;            /* guidance cycled in this frame */
} fsw_partition_t;

typedef enum {
    FSW_OK = 0,
    FSW_E_CONFIG,   /* table rejected by fsw_config_validate() or a module's init */
    FSW_E_NOT_READY /* fsw_step() before a successful fsw_init() */
} fsw_status_t;

fsw_status_t fsw_init(fsw_partition_t *p, const fsw_config_t *table);

/* Runs one base frame. *tlm_due is set when this frame is a telemetry frame. A bad Sensors
 * sample does not stop the partition: it holds the previous commands and raises
 * FSW_HEALTH_BAD_INPUT (STYLE P10-5: degrade to a reported fault). */
fsw_status_t fsw_step(fsw_partition_t *p, const fsw_sensors_t *in, fsw_commands_t *out,
                      fsw_telemetry_t *tlm, bool *tlm_due);

/* The parts of one frame, for an executive that runs them as rate groups (rt/rt_exec; the
 * app wires them in fsw/app/fsw_exec.c). fsw_step runs exactly this, in this order, on a
 * configured partition: nav; guidance on frames % guidance_divisor == 0; control; telemetry
 * on frames % telemetry_divisor == 0; commands (which ends the frame). Guidance and control
 * hold their state when nav rejected the Sensors. */
void fsw_part_nav(fsw_partition_t *p, const fsw_sensors_t *in);
void fsw_part_guidance(fsw_partition_t *p);
void fsw_part_control(fsw_partition_t *p);
void fsw_part_telemetry(const fsw_partition_t *p, const fsw_sensors_t *in, fsw_telemetry_t *tlm);
void fsw_part_commands(fsw_partition_t *p, fsw_commands_t *out);

#endif
