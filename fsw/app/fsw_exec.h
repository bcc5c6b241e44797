/* SPDX-License-Identifier: Apache-2.0
 *
 * The FSW partition's rate groups on the rt/ executive: the parts of fsw_step (see
 * fsw_partition.h) as groups, in this fixed order each base frame:
 *   nav        every frame
 *   guidance   every guidance_divisor frames (terminal guidance, sequencer, entry guidance)
 *   control    every frame (TH_* ranges, bank controller)
 *   telemetry  every telemetry_divisor frames
 *   commands   every frame (ends the frame)
 * with the divisors from the FSW table, so a frame run by the executive is fsw_step exactly
 * (lockstep results are bit-identical). Each group's budget is the base frame period. The
 * telemetry group adds the executive's counters (rg_* fields) to the partition's telemetry.
 * In real time the app adds a bus input group before them and a bus output group after.
 */
#ifndef EDL_FSW_EXEC_H
#define EDL_FSW_EXEC_H

#include <stdbool.h>

#include "fsw_partition.h"
#include "rt_exec.h"

typedef struct {
    fsw_partition_t *partition;
    const rt_exec_t *exec; /* for the rg_* telemetry counters */
    fsw_sensors_t sensors; /* the Sensors this frame uses */
    fsw_commands_t commands;
    fsw_telemetry_t telemetry;
    bool telemetry_due; /* the telemetry group ran in this frame */
} fsw_exec_io_t;

/* Optional app groups around the partition's (real time: newest Sensors in, Commands out). */
typedef struct {
    rt_job_fn input, output;
    void *ctx;
} fsw_exec_hooks_t;

/* 0 ok; -1 if the executive refuses the period or a divisor. p must be configured; hooks may
 * be NULL. */
int fsw_exec_init(rt_exec_t *ex, const rt_clock_t *clock, fsw_exec_io_t *io, fsw_partition_t *p,
                  rt_policy_t policy, uint32_t max_catch_up, const fsw_exec_hooks_t *hooks);

#endif
