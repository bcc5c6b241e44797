/* SPDX-License-Identifier: Apache-2.0
 *
 * The sim clock (see rt_clock.h): integer nanoseconds, no OS. The monotonic clock is in
 * rt_clock_posix.c.
 */
#include "rt_clock.h"

#include <stddef.h>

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
