/* SPDX-License-Identifier: Apache-2.0
 *
 * The FSW application in real-time mode (`edl run --realtime`; docs/real-time.md). Start-up is
 * the lockstep one (Hello, table, docs/design.md §3); then the FSW runs on its own timer: the
 * partition's rate groups (fsw_exec.h) on the monotonic clock, between a bus input group,
 * which takes the newest Sensors of the run (older ones are dropped), and a bus output group,
 * which sends Commands (+ FswTelemetry) echoing that sample's sequence number and time. The
 * first Sensors sets the phase: FSW frame k is due a quarter period after Sensors(k) is
 * expected, so a sample on time is always the one used. Counters: frames on a fresh sample,
 * stale frames (no new sample: the previous one again), samples missed (never used) and late
 * frames (run on a sample older than the frame), plus the executive's slips and overruns.
 */
#ifndef EDL_FSW_APP_RT_H
#define EDL_FSW_APP_RT_H

#include <stdint.h>
#include <stdio.h>

#include "fsw_app.h"
#include "rt_knobs.h"

typedef struct {
    rt_policy_t policy;
    uint32_t max_catch_up;
} fsw_rt_options_t;

typedef struct {
    uint64_t fresh;  /* frames run on a sample new since the previous frame */
    uint64_t stale;  /* frames run again on the previous sample */
    uint64_t missed; /* samples never used (lost, or overtaken by a newer one) */
    uint64_t late;   /* frames run on a sample older than the frame */
} fsw_rt_counters_t;

typedef struct {
    fsw_app_t *app;
    fsw_app_result_t *res;
    bus_msg_t newest; /* the newest Sensors of the run */
    uint32_t used_seq;
    bool have_used;
    bool done;
    int64_t last_fresh_ns, frame_timeout_ns;
    fsw_rt_counters_t counters;
} fsw_rt_t;

/* The whole process life in real time (like fsw_app_run) on the caller's app state, which
 * rt keeps pointing at for the report (fsw_rt_json). */
void fsw_app_run_realtime(fsw_app_t *app, bus_t *bus, const fsw_app_options_t *opt,
                          const fsw_rt_options_t *ro, fsw_app_result_t *res, fsw_rt_t *rt);

/* The FSW object of timing.json: wake-up latency, per-group execution time and budget
 * overruns, slips, the Sensors counters. */
void fsw_rt_json(const fsw_rt_t *rt, FILE *f);

/* Writes {"knobs": {...}, "fsw": {...}} to path (the FSW part of timing.json). 0 or -1. */
int fsw_rt_write_timing(const char *path, const rt_knobs_report_t *knobs, const fsw_rt_t *rt);

#endif
