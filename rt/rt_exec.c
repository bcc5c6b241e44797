/* SPDX-License-Identifier: Apache-2.0
 *
 * Fixed-rate executive (see rt_exec.h).
 */
#include "rt_exec.h"

#include <stddef.h>
#include <string.h>

int rt_exec_init(rt_exec_t *ex, const rt_clock_t *clock, int64_t period_ns, rt_policy_t policy,
                 uint32_t max_catch_up)
{
    if (ex == NULL || clock == NULL || period_ns <= 0 ||
        (policy != RT_POLICY_SKIP && policy != RT_POLICY_CATCH_UP)) {
        return -1;
    }
    memset(ex, 0, sizeof *ex);
    ex->clock = *clock;
    ex->period_ns = period_ns;
    ex->policy = policy;
    ex->max_catch_up = max_catch_up;
    timing_hist_reset(&ex->wakeup_ns);
    return 0;
}

int rt_exec_add_group(rt_exec_t *ex, const char *name, rt_job_fn job, void *ctx, uint32_t divisor,
                      uint32_t offset, int64_t budget_ns)
{
    if (ex->n_groups >= RT_GROUPS_MAX || job == NULL || divisor == 0u || offset >= divisor ||
        budget_ns < 0) {
        return -1;
    }
    rt_group_t *g = &ex->groups[ex->n_groups++];
    memset(g, 0, sizeof *g);
    g->name = name;
    g->job = job;
    g->ctx = ctx;
    g->divisor = divisor;
    g->offset = offset;
    g->budget_ns = budget_ns;
    timing_hist_reset(&g->exec_ns);
    return 0;
}

void rt_exec_run_frame(rt_exec_t *ex, uint32_t frame)
{
    int64_t start = ex->clock.now_ns(ex->clock.ctx);
    for (uint32_t i = 0u; i < ex->n_groups; i++) {
        rt_group_t *g = &ex->groups[i];
        if (frame % g->divisor != g->offset) {
            continue;
        }
        int64_t t0 = ex->clock.now_ns(ex->clock.ctx);
        g->job(g->ctx, frame);
        int64_t dt = ex->clock.now_ns(ex->clock.ctx) - t0;
        timing_hist_add(&g->exec_ns, dt > 0 ? (uint64_t)dt : 0u);
        g->runs++;
        if (g->budget_ns > 0 && dt > g->budget_ns) {
            g->budget_overruns++;
        }
    }
    int64_t took = ex->clock.now_ns(ex->clock.ctx) - start;
    ex->counters.max_frame_ns = took > ex->counters.max_frame_ns ? took : ex->counters.max_frame_ns;
    ex->counters.frames_run++;
}

void rt_exec_start(rt_exec_t *ex, int64_t start_ns)
{
    ex->start_ns = start_ns > 0 ? start_ns : ex->clock.now_ns(ex->clock.ctx) + ex->period_ns;
    ex->next_frame = 0u;
}

uint32_t rt_exec_tick(rt_exec_t *ex)
{
    int64_t deadline = ex->start_ns + (int64_t)ex->next_frame * ex->period_ns;
    ex->clock.sleep_until_ns(ex->clock.ctx, deadline);
    int64_t late = ex->clock.now_ns(ex->clock.ctx) - deadline;
    if (late < 0) {
        late = 0;
    }
    timing_hist_add(&ex->wakeup_ns, (uint64_t)late);
    if (late > ex->counters.max_lateness_ns) {
        ex->counters.max_lateness_ns = late;
    }
    uint32_t missed = (uint32_t)(late / ex->period_ns); /* frames whose slot has gone */
    uint32_t run_late = 0u;
    if (missed > 0u) {
        ex->counters.cycle_slips++;
        if (ex->policy == RT_POLICY_CATCH_UP) {
            run_late = missed < ex->max_catch_up ? missed : ex->max_catch_up;
        }
        uint32_t skipped = missed - run_late;
        ex->counters.frames_skipped += skipped;
        ex->next_frame += skipped;
    }
    for (uint32_t k = 0u; k < run_late; k++) {
        rt_exec_run_frame(ex, ex->next_frame++);
        ex->counters.frames_caught_up++;
    }
    rt_exec_run_frame(ex, ex->next_frame++);
    return run_late + 1u;
}
