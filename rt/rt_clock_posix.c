/* SPDX-License-Identifier: Apache-2.0
 *
 * The monotonic clock (see rt_clock.h): CLOCK_MONOTONIC with absolute clock_nanosleep. POSIX
 * only; the sim clock and the executive (rt_clock.c, rt_exec.c) build without an OS.
 */
#define _POSIX_C_SOURCE 200809L

#include "rt_clock.h"

#include <errno.h>
#include <stddef.h>
#include <time.h>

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
