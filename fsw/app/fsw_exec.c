/* SPDX-License-Identifier: Apache-2.0
 *
 * The partition's rate groups (see fsw_exec.h).
 */
#include "fsw_exec.h"

#include <stdint.h>
#include <string.h>

static void job_nav(void *ctx, uint32_t frame)
{
    (void)frame;
    fsw_exec_io_t *io = ctx;
    io->telemetry_due = false;
    fsw_part_nav(io->partition, &io->sensors);
}

static void job_guidance(void *ctx, uint32_t frame)
{
    (void)frame;
    fsw_part_guidance(((fsw_exec_io_t *)ctx)->partition);
}

static void job_control(void *ctx, uint32_t frame)
{
    (void)frame;
    fsw_part_control(((fsw_exec_io_t *)ctx)->partition);
}

static uint32_t saturate_u32(uint64_t v)
{
    return v > UINT32_MAX ? UINT32_MAX : (uint32_t)v;
}

static void job_telemetry(void *ctx, uint32_t frame)
{
    (void)frame;
    fsw_exec_io_t *io = ctx;
    fsw_telemetry_t *t = &io->telemetry;
    fsw_part_telemetry(io->partition, t);
    const rt_exec_t *ex = io->exec;
    uint64_t over = 0u;
    for (uint32_t i = 0u; i < ex->n_groups; i++) {
        over += ex->groups[i].budget_overruns;
    }
    t->rg_frames_run = saturate_u32(ex->counters.frames_run);
    t->rg_cycle_slips = saturate_u32(ex->counters.cycle_slips);
    t->rg_frames_skipped = saturate_u32(ex->counters.frames_skipped);
    t->rg_frames_caught_up = saturate_u32(ex->counters.frames_caught_up);
    t->rg_over_budget = saturate_u32(over);
    t->rg_max_frame_us = saturate_u32((uint64_t)ex->counters.max_frame_ns / 1000u);
    io->telemetry_due = true;
}

static void job_commands(void *ctx, uint32_t frame)
{
    (void)frame;
    fsw_exec_io_t *io = ctx;
    fsw_part_commands(io->partition, &io->commands);
}

int fsw_exec_init(rt_exec_t *ex, const rt_clock_t *clock, fsw_exec_io_t *io, fsw_partition_t *p,
                  rt_policy_t policy, uint32_t max_catch_up, const fsw_exec_hooks_t *hooks)
{
    memset(io, 0, sizeof *io);
    io->partition = p;
    io->exec = ex;
    const fsw_core_config_t *cfg = &p->core;
    int64_t period = (int64_t)cfg->frame_period_ns;
    if (rt_exec_init(ex, clock, period, policy, max_catch_up) != 0) {
        return -1;
    }
    int rc = 0;
    if (hooks != NULL && hooks->input != NULL) {
        rc |= rt_exec_add_group(ex, "bus_in", hooks->input, hooks->ctx, 1u, 0u, period);
    }
    rc |= rt_exec_add_group(ex, "nav", job_nav, io, 1u, 0u, period);
    rc |= rt_exec_add_group(ex, "guidance", job_guidance, io, cfg->guidance_divisor, 0u, period);
    rc |= rt_exec_add_group(ex, "control", job_control, io, 1u, 0u, period);
    rc |= rt_exec_add_group(ex, "telemetry", job_telemetry, io, cfg->telemetry_divisor, 0u, period);
    rc |= rt_exec_add_group(ex, "commands", job_commands, io, 1u, 0u, period);
    if (hooks != NULL && hooks->output != NULL) {
        rc |= rt_exec_add_group(ex, "bus_out", hooks->output, hooks->ctx, 1u, 0u, period);
    }
    return rc == 0 ? 0 : -1;
}
