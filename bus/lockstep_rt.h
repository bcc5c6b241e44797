/* SPDX-License-Identifier: Apache-2.0
 *
 * Real-time mode, plant side (`edl run --realtime`; docs/real-time.md): instead of waiting for
 * each Commands(k), the plant paces frames on the monotonic clock. Frame k is due at
 * start + k * P (start: the first frame): the plant sleeps until then (absolute
 * clock_nanosleep), sends Sensors(k), and collects Commands(k) (and the FswTelemetry(k) they
 * announce) until frame k + 1 is due. Commands(k) in time are flown; if they miss the window
 * the frame is flown on the newest Commands held (counted as missed); Commands of an older
 * frame arriving later are counted late and dropped. A FSW silent for the reply timeout ends
 * the run. The physics stays fixed-step: the plant never skips frames, and counts the frames
 * it itself started more than one period late.
 */
#ifndef EDL_LOCKSTEP_RT_H
#define EDL_LOCKSTEP_RT_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "lockstep.h"
#include "timing_hist.h"

typedef struct {
    uint64_t frames;             /* frames paced */
    uint64_t on_time;            /* Commands(k) received before frame k + 1 was due */
    uint64_t missed;             /* frames flown on held Commands */
    uint64_t late;               /* Commands of an earlier frame, arriving after their window */
    uint64_t plant_overruns;     /* frames the plant started more than one period late */
    timing_hist_t wakeup_ns;     /* plant lateness at each frame deadline */
    timing_hist_t round_trip_ns; /* Sensors(k) sent -> Commands(k) received */
} lockstep_rt_stats_t;

typedef struct {
    lockstep_plant_t *lp;
    int64_t period_ns;
    int64_t start_ns;      /* deadline of frame 0 */
    int64_t last_reply_ns; /* when the FSW last answered */
    fsw_commands_t held;   /* the newest Commands received */
    lockstep_rt_stats_t stats;
} lockstep_rt_t;

void lockstep_rt_init(lockstep_rt_t *rt, lockstep_plant_t *lp, int64_t period_ns);

/* One paced frame (seq counts from 0). *commands is what frame seq flies. */
lockstep_status_t lockstep_rt_frame(lockstep_rt_t *rt, uint32_t seq, int64_t t_ns,
                                    const fsw_sensors_t *sensors, fsw_commands_t *commands,
                                    fsw_telemetry_t *tlm, bool *tlm_received);

/* The plant object of timing.json: the counters, wake-up lateness and round trip. */
void lockstep_rt_json(const lockstep_rt_t *rt, FILE *f);

#endif
