/* SPDX-License-Identifier: Apache-2.0
 * test_rt_exec.c - cmocka tests of rt/rt_exec and rt/rt_clock with the injected sim clock (no
 * absolute timings): rate-group order, divisors and offsets; per-group execution time and
 * budget overruns; a job made slow triggers exactly the expected cycle slips under the skip
 * policy and the bounded catch-up policy; argument checks.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "rt_clock.h"
#include "rt_exec.h"

#define MS        1000000LL
#define TRACE_MAX 256

typedef struct {
    rt_sim_clock_t *sim;
    uint32_t frame[TRACE_MAX];
    int group[TRACE_MAX];
    uint32_t n;
} trace_t;

typedef struct {
    trace_t *trace;
    int id;
    int64_t cost_ns;     /* simulated time every run takes */
    uint32_t slow_frame; /* this frame takes slow_cost_ns instead */
    int64_t slow_cost_ns;
} job_t;

static void job_run(void *ctx, uint32_t frame)
{
    job_t *j = ctx;
    trace_t *t = j->trace;
    if (t->n < TRACE_MAX) {
        t->frame[t->n] = frame;
        t->group[t->n] = j->id;
        t->n++;
    }
    rt_sim_clock_advance(t->sim, frame == j->slow_frame ? j->slow_cost_ns : j->cost_ns);
}

static void test_sim_clock(void **state)
{
    (void)state;
    rt_sim_clock_t sim = {0};
    rt_clock_t c = rt_sim_clock(&sim);
    rt_sim_clock_set_frame(&sim, 7u, 20 * MS);
    assert_int_equal(c.now_ns(c.ctx), 140 * MS);
    c.sleep_until_ns(c.ctx, 100 * MS); /* never backwards */
    assert_int_equal(c.now_ns(c.ctx), 140 * MS);
    c.sleep_until_ns(c.ctx, 150 * MS);
    assert_int_equal(c.now_ns(c.ctx), 150 * MS);
}

static void test_monotonic_clock_moves_forward(void **state)
{
    (void)state;
    rt_clock_t c = rt_monotonic_clock();
    int64_t t0 = c.now_ns(c.ctx);
    c.sleep_until_ns(c.ctx, t0 + 1 * MS);
    assert_true(c.now_ns(c.ctx) >= t0 + 1 * MS);
}

/* controller every frame, guidance every 4th frame at offset 1, telemetry every 5th at 0:
 * the trace is exactly that, in the order the groups were added. */
static void test_order_and_divisors(void **state)
{
    (void)state;
    rt_sim_clock_t sim = {0};
    rt_clock_t c = rt_sim_clock(&sim);
    trace_t tr = {&sim, {0}, {0}, 0u};
    job_t ctrl = {&tr, 0, 0, UINT32_MAX, 0}, guid = {&tr, 1, 0, UINT32_MAX, 0},
          tlm = {&tr, 2, 0, UINT32_MAX, 0};
    rt_exec_t ex;
    assert_int_equal(rt_exec_init(&ex, &c, 20 * MS, RT_POLICY_SKIP, 0u), 0);
    assert_int_equal(rt_exec_add_group(&ex, "controller", job_run, &ctrl, 1u, 0u, 0), 0);
    assert_int_equal(rt_exec_add_group(&ex, "guidance", job_run, &guid, 4u, 1u, 0), 0);
    assert_int_equal(rt_exec_add_group(&ex, "telemetry", job_run, &tlm, 5u, 0u, 0), 0);
    uint32_t expect_n = 0u;
    for (uint32_t f = 0u; f < 40u; f++) {
        rt_exec_run_frame(&ex, f);
        int expect[3], m = 0;
        expect[m++] = 0;
        if (f % 4u == 1u) {
            expect[m++] = 1;
        }
        if (f % 5u == 0u) {
            expect[m++] = 2;
        }
        for (int k = 0; k < m; k++) {
            assert_int_equal(tr.frame[expect_n], f);
            assert_int_equal(tr.group[expect_n], expect[k]);
            expect_n++;
        }
        assert_int_equal(tr.n, expect_n);
    }
    assert_int_equal(ex.groups[0].runs, 40u);
    assert_int_equal(ex.groups[1].runs, 10u);
    assert_int_equal(ex.groups[2].runs, 8u);
    assert_int_equal(ex.counters.frames_run, 40u);
}

/* Period 20 ms, the job takes 1 ms, except frame 5 which takes `slow_ms`; budget 5 ms. */
static void run_paced(rt_exec_t *ex, trace_t *tr, job_t *job, rt_policy_t policy,
                      uint32_t max_catch_up, int64_t slow_ms, uint32_t frames)
{
    static rt_sim_clock_t sim;
    sim.t_ns = 0;
    rt_clock_t c = rt_sim_clock(&sim);
    memset(tr, 0, sizeof *tr);
    tr->sim = &sim;
    job_t j = {tr, 0, 1 * MS, 5u, slow_ms * MS};
    *job = j;
    assert_int_equal(rt_exec_init(ex, &c, 20 * MS, policy, max_catch_up), 0);
    assert_int_equal(rt_exec_add_group(ex, "frame", job_run, job, 1u, 0u, 5 * MS), 0);
    rt_exec_start(ex, 0);
    assert_int_equal(ex->start_ns, 20 * MS);
    while (ex->next_frame < frames) {
        (void)rt_exec_tick(ex);
    }
}

/* Frame 5 (due at 120 ms) ends at 170 ms: frame 6's slot (140 ms) has gone, frame 7 (160 ms)
 * is due. Skip: frame 6 is never run, one slip, one skipped frame, one budget overrun. */
static void test_slow_job_skip_policy(void **state)
{
    (void)state;
    rt_exec_t ex;
    static trace_t tr;
    job_t job;
    run_paced(&ex, &tr, &job, RT_POLICY_SKIP, 0u, 50, 12u);
    uint32_t expect[] = {0, 1, 2, 3, 4, 5, 7, 8, 9, 10, 11};
    assert_int_equal(tr.n, sizeof expect / sizeof expect[0]);
    for (uint32_t i = 0u; i < tr.n; i++) {
        assert_int_equal(tr.frame[i], expect[i]);
    }
    assert_int_equal(ex.counters.cycle_slips, 1u);
    assert_int_equal(ex.counters.frames_skipped, 1u);
    assert_int_equal(ex.counters.frames_caught_up, 0u);
    assert_int_equal(ex.counters.frames_run, 11u);
    assert_int_equal(ex.counters.max_lateness_ns, 30 * MS); /* woke at 170 for 140 */
    assert_int_equal(ex.counters.max_frame_ns, 50 * MS);
    assert_int_equal(ex.groups[0].budget_overruns, 1u);
    assert_int_equal(ex.wakeup_ns.n, 11u); /* one wake-up per tick */
    assert_int_equal(ex.groups[0].exec_ns.max_ns, (uint64_t)(50 * MS));
    assert_int_equal(ex.groups[0].exec_ns.min_ns, (uint64_t)(1 * MS));
}

/* Frame 5 ends at 210 ms: slots of 6, 7, 8 have gone, 9 (200 ms) is due. Catch-up bounded to
 * 2: frame 6 is skipped, 7 and 8 run late back to back, then 9; the run is back on time at
 * 213 ms, before frame 10 (220 ms): exactly one slip. */
static void test_slow_job_bounded_catch_up(void **state)
{
    (void)state;
    rt_exec_t ex;
    static trace_t tr;
    job_t job;
    run_paced(&ex, &tr, &job, RT_POLICY_CATCH_UP, 2u, 90, 12u);
    uint32_t expect[] = {0, 1, 2, 3, 4, 5, 7, 8, 9, 10, 11};
    assert_int_equal(tr.n, sizeof expect / sizeof expect[0]);
    for (uint32_t i = 0u; i < tr.n; i++) {
        assert_int_equal(tr.frame[i], expect[i]);
    }
    assert_int_equal(ex.counters.cycle_slips, 1u);
    assert_int_equal(ex.counters.frames_skipped, 1u);
    assert_int_equal(ex.counters.frames_caught_up, 2u);
    assert_int_equal(ex.counters.frames_run, 11u);
    assert_int_equal(ex.groups[0].budget_overruns, 1u);
    assert_int_equal(ex.wakeup_ns.n, 9u); /* the two caught-up frames had no wake-up */
}

/* Catch-up with room for every missed frame: nothing is skipped. */
static void test_catch_up_within_bound_skips_nothing(void **state)
{
    (void)state;
    rt_exec_t ex;
    static trace_t tr;
    job_t job;
    run_paced(&ex, &tr, &job, RT_POLICY_CATCH_UP, 5u, 90, 12u);
    assert_int_equal(tr.n, 12u);
    for (uint32_t i = 0u; i < tr.n; i++) {
        assert_int_equal(tr.frame[i], i);
    }
    assert_int_equal(ex.counters.cycle_slips, 1u);
    assert_int_equal(ex.counters.frames_skipped, 0u);
    assert_int_equal(ex.counters.frames_caught_up, 3u);
}

/* A run on time has no slips and zero lateness on the sim clock. */
static void test_on_time_run_has_no_slips(void **state)
{
    (void)state;
    rt_exec_t ex;
    static trace_t tr;
    job_t job;
    run_paced(&ex, &tr, &job, RT_POLICY_SKIP, 0u, 19, 30u);
    assert_int_equal(ex.counters.cycle_slips, 0u);
    assert_int_equal(ex.counters.frames_skipped, 0u);
    assert_int_equal(ex.counters.frames_run, 30u);
    assert_int_equal(ex.wakeup_ns.max_ns, 0u);
    assert_int_equal(ex.groups[0].budget_overruns, 1u); /* 19 ms > 5 ms budget, still on time */
}

static void test_bad_arguments(void **state)
{
    (void)state;
    rt_sim_clock_t sim = {0};
    rt_clock_t c = rt_sim_clock(&sim);
    rt_exec_t ex;
    trace_t tr = {&sim, {0}, {0}, 0u};
    job_t j = {&tr, 0, 0, UINT32_MAX, 0};
    assert_int_equal(rt_exec_init(&ex, &c, 0, RT_POLICY_SKIP, 0u), -1);
    assert_int_equal(rt_exec_init(&ex, &c, 1, (rt_policy_t)7, 0u), -1);
    assert_int_equal(rt_exec_init(&ex, &c, 20 * MS, RT_POLICY_SKIP, 0u), 0);
    assert_int_equal(rt_exec_add_group(&ex, "a", job_run, &j, 0u, 0u, 0), -1);
    assert_int_equal(rt_exec_add_group(&ex, "a", job_run, &j, 4u, 4u, 0), -1);
    assert_int_equal(rt_exec_add_group(&ex, "a", NULL, &j, 1u, 0u, 0), -1);
    assert_int_equal(rt_exec_add_group(&ex, "a", job_run, &j, 1u, 0u, -1), -1);
    for (uint32_t i = 0u; i < RT_GROUPS_MAX; i++) {
        assert_int_equal(rt_exec_add_group(&ex, "a", job_run, &j, 1u, 0u, 0), 0);
    }
    assert_int_equal(rt_exec_add_group(&ex, "a", job_run, &j, 1u, 0u, 0), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sim_clock),
        cmocka_unit_test(test_monotonic_clock_moves_forward),
        cmocka_unit_test(test_order_and_divisors),
        cmocka_unit_test(test_slow_job_skip_policy),
        cmocka_unit_test(test_slow_job_bounded_catch_up),
        cmocka_unit_test(test_catch_up_within_bound_skips_nothing),
        cmocka_unit_test(test_on_time_run_has_no_slips),
        cmocka_unit_test(test_bad_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
