/* SPDX-License-Identifier: Apache-2.0
 * test_bank_pseudo_controller.c - cmocka tests of the bank pseudo-controller (report §5.4.1,
 * docs/guidance/bank-controller.md): rest-to-rest time against the minimum-time formula
 * t = D/w + w/a (D >= w^2/a) or 2 sqrt(D/a), rate and acceleration limits on every CTRL_DT
 * step, the arc each direction mode takes in a reversal, no-wrong-way never moving away
 * from the command, no-overshoot never passing it, and the perfect mode being exact.
 * Defaults of the report: CTRL_MAXACCEL 5 deg/s^2, CTRL_MAXRATE 20 deg/s.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "bank_controller.h"

#define PI       3.14159265358979323846
#define DEG2RAD  (PI / 180.0)
#define ACC_RAD  (5.0 * DEG2RAD)
#define RATE_RAD (20.0 * DEG2RAD)

static bank_controller_state_t make(double frame_s, uint32_t substeps, fsw_ctrl_osmode_t os,
                                    int32_t idir)
{
    bank_controller_config_t c = {
        FSW_CONTROLLER_PSEUDO, frame_s, frame_s / substeps, substeps, ACC_RAD, RATE_RAD, os, idir};
    bank_controller_state_t st;
    assert_int_equal(bank_controller_init(&st, &c), 0);
    return st;
}

/* Frames until the bank sits on the command at rest; returns the elapsed time. */
static double time_to_settle(bank_controller_state_t *st, double cmd_rad)
{
    for (int k = 1; k < 100000; k++) {
        bank_controller_step(st, cmd_rad);
        if (st->bank_rad == cmd_rad && st->bank_rate_radps == 0.0) {
            return k * st->cfg.frame_s;
        }
    }
    fail_msg("never settled");
    return 0.0;
}

static double min_time(double d, double w, double a)
{
    return d >= w * w / a ? d / w + w / a : 2.0 * sqrt(d / a);
}

/* Arrival is seen at frame granularity (20 ms) and braking starts up to one CTRL_DT (5 ms)
 * late by construction (it must not overshoot), so the tolerance is one frame + one step. */
static void test_rest_to_rest_minimum_time(void **state)
{
    (void)state;
    const double frame = 0.02, tol = 0.02 + 0.005;
    const double cases_deg[][2] = {{60.0, -60.0}, {20.0, -20.0}, {0.0, 80.0}, {10.0, 12.0}};
    for (size_t i = 0; i < sizeof cases_deg / sizeof cases_deg[0]; i++) {
        bank_controller_state_t st = make(frame, 4u, FSW_CTRL_OS_NORMAL, 0);
        bank_controller_reset(&st, cases_deg[i][0] * DEG2RAD);
        double d = fabs(cases_deg[i][1] - cases_deg[i][0]) * DEG2RAD;
        double t = time_to_settle(&st, cases_deg[i][1] * DEG2RAD);
        double expected = min_time(d, RATE_RAD, ACC_RAD);
        print_message("  %6.1f -> %6.1f deg: %.3f s (formula %.3f s)\n", cases_deg[i][0],
                      cases_deg[i][1], t, expected);
        assert_true(fabs(t - expected) <= tol);
    }
    /* 120 deg reversal: 120/20 + 20/5 = 10 s exactly by the formula. */
    assert_true(fabs(min_time(120.0 * DEG2RAD, RATE_RAD, ACC_RAD) - 10.0) < 1e-12);
}

/* A demanding command history (steps, reversals, a command that jumps while moving); on
 * every CTRL_DT step |rate| <= max rate and |delta rate| / dt <= max accel (1e-9 relative
 * for rounding) in the normal and no-wrong-way modes; in no-wrong-way mode the documented
 * forced snaps onto a command behind the vehicle (rate set to 0) are the exception and are
 * not counted. */
static void test_limits_never_exceeded(void **state)
{
    (void)state;
    const fsw_ctrl_osmode_t modes[] = {FSW_CTRL_OS_NORMAL, FSW_CTRL_OS_NO_WRONG_WAY};
    const double cmds_deg[] = {70.0, -70.0, 170.0, -170.0, 5.0, 120.0, -45.0, 0.0};
    for (size_t m = 0; m < 2; m++) {
        bank_controller_state_t st = make(0.01, 1u, modes[m], 0);
        double max_rate = 0.0, max_acc = 0.0;
        for (int k = 0; k < 8000; k++) {
            double before = st.bank_rate_radps;
            bank_controller_step(&st, cmds_deg[(k / 700) % 8] * DEG2RAD + 0.001 * k);
            max_rate = fmax(max_rate, fabs(st.bank_rate_radps));
            if (st.bank_rate_radps != 0.0 || modes[m] == FSW_CTRL_OS_NORMAL) {
                max_acc = fmax(max_acc, fabs(st.bank_rate_radps - before) / 0.01);
            }
        }
        print_message("  mode %d: max rate %.6f deg/s, max accel %.6f deg/s^2\n", (int)modes[m],
                      max_rate / DEG2RAD, max_acc / DEG2RAD);
        assert_true(max_rate <= RATE_RAD * (1.0 + 1e-12));
        assert_true(max_acc <= ACC_RAD * (1.0 + 1e-9));
    }
}

typedef struct {
    double min_abs_rad, max_abs_rad;
    int rate_sign_changes;
} arc_t;

static arc_t fly_reversal(int32_t idir, double from_deg, double to_deg)
{
    bank_controller_state_t st = make(0.02, 2u, FSW_CTRL_OS_NORMAL, idir);
    bank_controller_reset(&st, from_deg * DEG2RAD);
    arc_t arc = {PI, 0.0, 0};
    double last_sign = 0.0;
    for (int k = 0; k < 2000; k++) {
        bank_controller_step(&st, to_deg * DEG2RAD);
        arc.min_abs_rad = fmin(arc.min_abs_rad, fabs(st.bank_rad));
        arc.max_abs_rad = fmax(arc.max_abs_rad, fabs(st.bank_rad));
        double s = st.bank_rate_radps > 0.0 ? 1.0 : (st.bank_rate_radps < 0.0 ? -1.0 : 0.0);
        if (s != 0.0 && last_sign != 0.0 && s != last_sign) {
            arc.rate_sign_changes++;
        }
        last_sign = s != 0.0 ? s : last_sign;
    }
    assert_true(st.bank_rad == to_deg * DEG2RAD);
    return arc;
}

static void expect_through(arc_t a, bool through_zero)
{
    assert_int_equal(a.rate_sign_changes, 0); /* one monotonic arc */
    if (through_zero) {
        assert_true(a.min_abs_rad < 1.0 * DEG2RAD && a.max_abs_rad <= 60.0 * DEG2RAD + 1e-12);
    } else {
        assert_true(a.max_abs_rad > 179.0 * DEG2RAD && a.min_abs_rad >= 60.0 * DEG2RAD - 1e-12);
    }
}

/* +60 -> -60: over, left and shortest go through 0 (a 120 deg arc, negative rate); under and
 * right through 180 (240 deg, positive rate). -60 -> +60: left goes under, right goes over. */
static void test_direction_modes(void **state)
{
    (void)state;
    expect_through(fly_reversal(2, 60.0, -60.0), true);
    expect_through(fly_reversal(-1, 60.0, -60.0), true);
    expect_through(fly_reversal(0, 60.0, -60.0), true);
    expect_through(fly_reversal(-2, 60.0, -60.0), false);
    expect_through(fly_reversal(1, 60.0, -60.0), false);
    expect_through(fly_reversal(-1, -60.0, 60.0), false);
    expect_through(fly_reversal(1, -60.0, 60.0), true);
    /* shortest across 180: 170 -> -170 is a 20 deg move through 180 */
    expect_through(fly_reversal(0, 170.0, -170.0), false);
    /* a non-reversal move ignores the flag: 60 -> 80 'under' is +20 deg, not -340 */
    assert_true(fabs(bank_controller_error_rad(60.0 * DEG2RAD, 80.0 * DEG2RAD, -2) -
                     20.0 * DEG2RAD) < 1e-12);
}

/* Moving at full rate towards 90 deg, the command jumps behind the vehicle to -30 deg: in
 * no-wrong-way mode the bank never moves away from the command (forced to it); in normal
 * mode it first brakes and overshoots past where the command changed. */
static void test_no_wrong_way(void **state)
{
    (void)state;
    bank_controller_state_t nww = make(0.02, 2u, FSW_CTRL_OS_NO_WRONG_WAY, 0);
    bank_controller_state_t nor = make(0.02, 2u, FSW_CTRL_OS_NORMAL, 0);
    for (int k = 0; k < 150; k++) { /* 3 s */
        bank_controller_step(&nww, 90.0 * DEG2RAD);
        bank_controller_step(&nor, 90.0 * DEG2RAD);
    }
    double at_switch = nor.bank_rad;
    assert_true(nor.bank_rate_radps > 0.0);
    double max_normal = at_switch;
    for (int k = 0; k < 1000; k++) {
        double before = nww.bank_rad;
        bank_controller_step(&nww, -30.0 * DEG2RAD);
        bank_controller_step(&nor, -30.0 * DEG2RAD);
        double e_before = bank_controller_error_rad(before, -30.0 * DEG2RAD, 0);
        assert_true((nww.bank_rad - before) * e_before >= 0.0); /* never away */
        max_normal = fmax(max_normal, nor.bank_rad);
    }
    assert_true(nww.bank_rad == -30.0 * DEG2RAD && nww.bank_rate_radps == 0.0);
    assert_true(max_normal > at_switch + 1.0 * DEG2RAD); /* normal kept going the wrong way */
    assert_true(nor.bank_rad == -30.0 * DEG2RAD);
}

/* Moving at 20 deg/s, the command is moved to 1 deg ahead: no-overshoot stops on it (using
 * more than CTRL_MAXACCEL, the documented exception); normal passes it and comes back. */
static void test_no_overshoot(void **state)
{
    (void)state;
    bank_controller_state_t nos = make(0.02, 2u, FSW_CTRL_OS_NO_OVERSHOOT, 0);
    bank_controller_state_t nor = make(0.02, 2u, FSW_CTRL_OS_NORMAL, 0);
    for (int k = 0; k < 250; k++) { /* 5 s: at full rate */
        bank_controller_step(&nos, 150.0 * DEG2RAD);
        bank_controller_step(&nor, 150.0 * DEG2RAD);
    }
    assert_true(fabs(nos.bank_rate_radps - RATE_RAD) < 1e-12);
    double cmd = nos.bank_rad + 1.0 * DEG2RAD;
    double max_nos = -PI, max_nor = -PI;
    for (int k = 0; k < 500; k++) {
        bank_controller_step(&nos, cmd);
        bank_controller_step(&nor, cmd);
        max_nos = fmax(max_nos, nos.bank_rad);
        max_nor = fmax(max_nor, nor.bank_rad);
    }
    assert_true(max_nos <= cmd + 1e-12);
    assert_true(max_nor > cmd + 10.0 * DEG2RAD); /* 20^2/(2*5) = 40 deg stopping distance */
    assert_true(nos.bank_rad == cmd && nor.bank_rad == cmd);
}

/* Perfect mode: bank == command exactly, every frame, whatever the command does. */
static void test_perfect_exact(void **state)
{
    (void)state;
    bank_controller_config_t c = {FSW_CONTROLLER_PERFECT, 0.02, 0.02, 1u, 0.0, 0.0,
                                  FSW_CTRL_OS_NORMAL,     0};
    bank_controller_state_t st;
    assert_int_equal(bank_controller_init(&st, &c), 0);
    for (int k = 0; k < 100; k++) {
        double cmd = sin(0.37 * k) * 3.0;
        bank_controller_step(&st, cmd);
        assert_true(st.bank_rad == cmd && st.bank_cmd_rad == cmd);
    }
    c.mode = FSW_CONTROLLER_PSEUDO; /* pseudo mode needs positive limits */
    assert_int_equal(bank_controller_init(&st, &c), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rest_to_rest_minimum_time),
        cmocka_unit_test(test_limits_never_exceeded),
        cmocka_unit_test(test_direction_modes),
        cmocka_unit_test(test_no_wrong_way),
        cmocka_unit_test(test_no_overshoot),
        cmocka_unit_test(test_perfect_exact),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
