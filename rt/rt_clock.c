/* SPDX-License-Identifier: Apache-2.0
 *
 * Sim and monotonic clocks (see rt_clock.h).
 */
#define _POSIX_C_SOURCE 200809L

#include "rt_clock.h"

#include <errno.h>
#include <stddef.h>
#include <time.h>

static int64_t sim_now(void *ctx)
{
    return ((const rt_sim_clock_t *)ctx)->t_ns;
}

static void sim_sleep_until(void *ctx, int64_t deadline_ns)
{
    rt_sim_clock_t *sim = ctx;
    if (deadline_ns > sim->t_ns) {
        sim->t_ns = deadline_ns;
    }
}

rt_clock_t rt_sim_clock(rt_sim_clock_t *sim)
{
    rt_clock_t c = {sim_now, sim_sleep_until, sim};
    return c;
}

void rt_sim_clock_set_frame(rt_sim_clock_t *sim, uint32_t frame, int64_t period_ns)
{
    sim->t_ns = (int64_t)frame * period_ns;
}

void rt_sim_clock_advance(rt_sim_clock_t *sim, int64_t dt_ns)
{
    sim->t_ns += dt_ns;
}

int64_t rt_monotonic_now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + (int64_t)ts.tv_nsec;
}

static int64_t mono_now(void *ctx)
{
    (void)ctx;
    return rt_monotonic_now_ns();
}

static void mono_sleep_until(void *ctx, int64_t deadline_ns)
{
    (void)ctx;
    struct timespec ts = {(time_t)(deadline_ns / 1000000000LL), (long)(deadline_ns % 1000000000LL)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {
    }
}

rt_clock_t rt_monotonic_clock(void)
{
    rt_clock_t c = {mono_now, mono_sleep_until, NULL};
    return c;
}
