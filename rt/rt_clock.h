/* SPDX-License-Identifier: Apache-2.0
 *
 * The executive's clock (docs/real-time.md): one interface, two implementations. The sim clock
 * is integer nanoseconds set from the frame being served (time = frame x frame period, driven
 * by the Sensors in lockstep); sleeping on it only moves it forward. The monotonic clock is
 * CLOCK_MONOTONIC with absolute clock_nanosleep (EINTR retried). Code run by the executive
 * reads time only through this interface, never the wall clock.
 */
#ifndef EDL_RT_CLOCK_H
#define EDL_RT_CLOCK_H

#include <stdint.h>

typedef struct {
    int64_t (*now_ns)(void *ctx);
    void (*sleep_until_ns)(void *ctx, int64_t deadline_ns); /* returns at or after deadline */
    void *ctx;
} rt_clock_t;

/* Sim clock state: the current simulated time. */
typedef struct {
    int64_t t_ns;
} rt_sim_clock_t;

rt_clock_t rt_sim_clock(rt_sim_clock_t *sim);
/* Lockstep: the time of the frame the Sensors carry. */
void rt_sim_clock_set_frame(rt_sim_clock_t *sim, uint32_t frame, int64_t period_ns);
/* Test hook for a job that "takes" dt of simulated time. */
void rt_sim_clock_advance(rt_sim_clock_t *sim, int64_t dt_ns);

rt_clock_t rt_monotonic_clock(void);
int64_t rt_monotonic_now_ns(void);

#endif
