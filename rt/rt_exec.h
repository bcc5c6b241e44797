/* SPDX-License-Identifier: Apache-2.0
 *
 * Fixed-rate executive with rate groups (docs/real-time.md; anchors: cFS SCH slot table with
 * its skipped/multiple-slot counters, F Prime ActiveRateGroup with RgMaxTime and
 * RgCycleSlips). One base frame of period P; each group runs its job on the frames f with
 * f % divisor == offset, groups in the order they were added. Every job run is timed on the
 * executive's clock into the group's histogram; a run longer than the group's budget counts
 * as a budget overrun.
 *
 * Pacing (rt_exec_tick): frame f is due at start + f * P. The executive sleeps until the
 * next frame's deadline and records the wake-up latency (now - deadline). If one or more
 * whole periods have passed (a cycle slip: the previous frame overran), the frames whose
 * slot has gone are either skipped (RT_POLICY_SKIP: jump to the newest due frame, count the
 * skipped ones) or run back to back (RT_POLICY_CATCH_UP, at most max_catch_up of them; any
 * beyond are skipped and counted). Nothing is silently absorbed.
 */
#ifndef EDL_RT_EXEC_H
#define EDL_RT_EXEC_H

#include <stdint.h>

#include "rt_clock.h"
#include "timing_hist.h"

#define RT_GROUPS_MAX 8u

typedef void (*rt_job_fn)(void *ctx, uint32_t frame);

typedef struct {
    const char *name;
    rt_job_fn job;
    void *ctx;
    uint32_t divisor, offset;
    int64_t budget_ns; /* 0: no budget */
    timing_hist_t exec_ns;
    uint64_t runs;
    uint64_t budget_overruns;
} rt_group_t;

typedef enum { RT_POLICY_SKIP = 0, RT_POLICY_CATCH_UP = 1 } rt_policy_t;

typedef struct {
    uint64_t frames_run;       /* frames executed */
    uint64_t cycle_slips;      /* wake-ups that found at least one whole period gone */
    uint64_t frames_skipped;   /* frames never run (skip policy, or beyond the catch-up bound) */
    uint64_t frames_caught_up; /* missed frames run late, back to back */
    int64_t max_lateness_ns;
    int64_t max_frame_ns; /* longest rt_exec_run_frame, on the executive's clock */
} rt_exec_counters_t;

typedef struct {
    rt_clock_t clock;
    int64_t period_ns;
    rt_policy_t policy;
    uint32_t max_catch_up;
    rt_group_t groups[RT_GROUPS_MAX];
    uint32_t n_groups;
    uint32_t next_frame;     /* the frame rt_exec_tick runs next */
    int64_t start_ns;        /* deadline of frame 0 */
    timing_hist_t wakeup_ns; /* lateness of each wake-up */
    rt_exec_counters_t counters;
} rt_exec_t;

/* 0 ok; -1 on a bad period or policy. */
int rt_exec_init(rt_exec_t *ex, const rt_clock_t *clock, int64_t period_ns, rt_policy_t policy,
                 uint32_t max_catch_up);
/* 0 ok; -1 when the table is full, divisor is 0, offset >= divisor or the job is NULL. */
int rt_exec_add_group(rt_exec_t *ex, const char *name, rt_job_fn job, void *ctx, uint32_t divisor,
                      uint32_t offset, int64_t budget_ns);

/* Runs the groups due at `frame`, in order, timing each (lockstep: the frame comes from the
 * Sensors; no pacing). */
void rt_exec_run_frame(rt_exec_t *ex, uint32_t frame);

/* Real time: frame 0 is due one period from now (or at start_ns if given > 0). */
void rt_exec_start(rt_exec_t *ex, int64_t start_ns);
/* Sleeps until the next frame is due, applies the slip policy and runs the frame(s).
 * Returns the number of frames run (>= 1). */
uint32_t rt_exec_tick(rt_exec_t *ex);

#endif
