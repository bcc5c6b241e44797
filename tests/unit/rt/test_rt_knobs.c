/* SPDX-License-Identifier: Apache-2.0
 * test_rt_knobs.c - cmocka tests of rt/rt_knobs: nothing requested is nothing reported; the
 * timer slack (always permitted) is granted; pinning to a CPU that does not exist is refused
 * with EINVAL and makes rt_knobs_apply fail (what --rt-strict turns into an exit). The
 * privileged knobs (mlockall, SCHED_FIFO) depend on the machine and are not asserted.
 */
#define _GNU_SOURCE

#include <errno.h>
#include <sched.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "rt_knobs.h"

static void test_nothing_requested(void **state)
{
    (void)state;
    rt_knobs_request_t req = {false, 0, -1, 0};
    rt_knobs_report_t rep;
    assert_int_equal(rt_knobs_apply(&req, &rep), 0);
    for (int k = 0; k < (int)RT_KNOB_COUNT; k++) {
        assert_false(rep.knob[k].requested);
    }
}

static void test_timer_slack_granted(void **state)
{
    (void)state;
    rt_knobs_request_t req = {false, 0, -1, 1};
    rt_knobs_report_t rep;
    assert_int_equal(rt_knobs_apply(&req, &rep), 0);
    assert_true(rep.knob[RT_KNOB_SLACK].requested);
    assert_true(rep.knob[RT_KNOB_SLACK].granted);
}

static void test_missing_cpu_refused(void **state)
{
    (void)state;
    rt_knobs_request_t req = {false, 0, CPU_SETSIZE - 1, 0};
    rt_knobs_report_t rep;
    assert_int_equal(rt_knobs_apply(&req, &rep), -1);
    assert_true(rep.knob[RT_KNOB_AFFINITY].requested);
    assert_false(rep.knob[RT_KNOB_AFFINITY].granted);
    assert_int_equal(rep.knob[RT_KNOB_AFFINITY].err, EINVAL);
    char buf[512];
    FILE *f = fmemopen(buf, sizeof buf, "w");
    assert_non_null(f);
    rt_knobs_json(&rep, f);
    fclose(f);
    assert_non_null(strstr(buf, "\"affinity\": \"refused: "));
    assert_non_null(strstr(buf, "\"mlockall\": \"not requested\""));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_nothing_requested),
        cmocka_unit_test(test_timer_slack_granted),
        cmocka_unit_test(test_missing_cpu_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
