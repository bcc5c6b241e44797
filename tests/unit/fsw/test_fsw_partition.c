/* SPDX-License-Identifier: Apache-2.0
 * test_fsw_partition.c - cmocka tests of the FSW partition (fsw/core/fsw_partition) with
 * perfect navigation (fsw/nav), constant-bank guidance and the perfect bank controller
 * (report §5.2, §5.4.1): readiness, commanded values, the telemetry rate group, the
 * navigated altitude against fsw/lib/geodesy, bad-input handling and the wrapped bank rate.
 * Mars ellipsoid: IAU WGCCRE 2015 (3396.19 km, 3376.20 km); g0 = 9.80665 m/s^2.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#define EDL_TEST_WITH_FSW_CONFIG
#include "edl_test_support.h"

#include "bank_controller.h"
#include "fsw_partition.h"
#include "geodesy.h"

#define PI      3.14159265358979323846
#define DEG2RAD (PI / 180.0)

#define PERIOD_NS 100000000 /* 10 Hz base frame */
#define TLM_DIV   4u
#define BANK_RAD  (60.0 * DEG2RAD)
#define ALPHA_RAD (-16.0 * DEG2RAD)
#define G0_MPS2   9.80665

static const ellipsoid_t MARS = {3396190.0, 3376200.0};

static fsw_table_t table(void)
{
    return edl_test_constant_bank_table(PERIOD_NS, TLM_DIV, BANK_RAD, ALPHA_RAD);
}

/* A sample at a known geodetic point. PCI is PCPF turned 30 deg about the pole (a rotation
 * about z leaves the geodetic altitude unchanged, as it must). Velocity (3, 4, 12) m/s has
 * norm 13; sensed acceleration (0, 3 g0, 4 g0) has norm 5 g0. */
static fsw_sensors_t sample_at(double lat_rad, double lon_rad, double alt_m)
{
    fsw_sensors_t s;
    memset(&s, 0, sizeof s);
    geodetic_t g = {lat_rad, lon_rad, alt_m};
    vec3_t r = geodesy_to_pcpf(&MARS, &g);
    double c = cos(30.0 * DEG2RAD), sn = sin(30.0 * DEG2RAD);
    s.pos_pcpf_m[0] = r.x;
    s.pos_pcpf_m[1] = r.y;
    s.pos_pcpf_m[2] = r.z;
    s.pos_pci_m[0] = c * r.x - sn * r.y;
    s.pos_pci_m[1] = sn * r.x + c * r.y;
    s.pos_pci_m[2] = r.z;
    s.vel_pcpf_mps[0] = 3.0;
    s.vel_pcpf_mps[1] = 4.0;
    s.vel_pcpf_mps[2] = 12.0;
    s.vel_pci_mps[0] = 3000.0;
    s.sensed_accel_pci_mps2[1] = 3.0 * G0_MPS2;
    s.sensed_accel_pci_mps2[2] = 4.0 * G0_MPS2;
    s.mass_kg = 3300.0;
    s.status_flags = FSW_SENSORS_NAV_PERFECT;
    return s;
}

static void init_ok(fsw_partition_t *p)
{
    fsw_table_t c = table();
    assert_int_equal(fsw_init(p, &c), FSW_OK);
}

static void step_ok(fsw_partition_t *p, const fsw_sensors_t *s, fsw_commands_t *cmd,
                    fsw_telemetry_t *tlm, bool *due)
{
    assert_int_equal(fsw_step(p, s, cmd, tlm, due), FSW_OK);
}

static void test_step_before_init(void **state)
{
    (void)state;
    fsw_partition_t p;
    memset(&p, 0, sizeof p);
    fsw_sensors_t s = sample_at(0.0, 0.0, 1.0e5);
    fsw_commands_t cmd;
    fsw_telemetry_t tlm;
    bool due = false;
    assert_int_equal(fsw_step(&p, &s, &cmd, &tlm, &due), FSW_E_NOT_READY);
    /* A rejected table leaves the partition unconfigured as well. */
    fsw_table_t bad = table();
    bad.core.frame_period_ns = 0;
    assert_int_equal(fsw_init(&p, &bad), FSW_E_CONFIG);
    assert_int_equal(fsw_step(&p, &s, &cmd, &tlm, &due), FSW_E_NOT_READY);
    init_ok(&p);
    assert_int_equal(fsw_step(&p, &s, &cmd, &tlm, &due), FSW_OK);
    assert_int_equal(fsw_step(NULL, &s, &cmd, &tlm, &due), FSW_E_NOT_READY);
    assert_int_equal(fsw_init(NULL, &bad), FSW_E_CONFIG);
}

static void test_constant_bank_commands(void **state)
{
    (void)state;
    fsw_partition_t p;
    init_ok(&p);
    fsw_sensors_t s = sample_at(10.0 * DEG2RAD, 20.0 * DEG2RAD, 1.2e5);
    for (int k = 0; k < 10; k++) {
        fsw_commands_t cmd;
        fsw_telemetry_t tlm;
        bool due;
        step_ok(&p, &s, &cmd, &tlm, &due);
        /* Copied values, so exact equality; a constant command means zero rate throughout. */
        assert_true(cmd.bank_rad == BANK_RAD);
        assert_true(cmd.alpha_rad == ALPHA_RAD);
        assert_true(cmd.bank_rate_radps == 0.0);
        assert_int_equal(cmd.use_trim, 0u);
        assert_int_equal(cmd.phase, (uint32_t)FSW_PHASE_ENTRY);
        assert_int_equal(cmd.health, 0u);
    }
    assert_int_equal(p.frame, 10u);
}

static void test_telemetry_rate_group(void **state)
{
    (void)state;
    fsw_partition_t p;
    init_ok(&p);
    fsw_sensors_t s = sample_at(-5.0 * DEG2RAD, 100.0 * DEG2RAD, 8.0e4);
    unsigned count = 0u;
    for (uint32_t k = 0u; k < 5u * TLM_DIV + 1u; k++) {
        fsw_commands_t cmd;
        fsw_telemetry_t tlm;
        bool due = false;
        step_ok(&p, &s, &cmd, &tlm, &due);
        assert_int_equal(due, k % TLM_DIV == 0u); /* frames 0, 4, 8, ... */
        if (due) {
            count++;
            assert_int_equal(tlm.frame, k);
            assert_true(tlm.ctrl_bnkcmd_rad == BANK_RAD);
            assert_true(tlm.ctrl_bnkang_rad == BANK_RAD);
            assert_true(tlm.guidance_bank_cmd_rad == BANK_RAD);
        }
    }
    assert_int_equal(count, 6u); /* frames 0, 4, 8, 12, 16, 20 of 0..20 */
}

static void test_nav_altitude_matches_geodesy(void **state)
{
    (void)state;
    static const double lat_deg[] = {0.0, 30.0, -45.0, 89.0};
    static const double alt_m[] = {0.0, 1.25e5, 7.5e3, 3.0e5};
    for (size_t i = 0u; i < sizeof lat_deg / sizeof lat_deg[0]; i++) {
        fsw_partition_t p;
        init_ok(&p);
        fsw_sensors_t s = sample_at(lat_deg[i] * DEG2RAD, 137.4 * DEG2RAD, alt_m[i]);
        fsw_commands_t cmd;
        fsw_telemetry_t tlm;
        bool due = false;
        step_ok(&p, &s, &cmd, &tlm, &due);
        assert_true(due); /* frame 0 is a telemetry frame */
        /* geodesy_from_pcpf inverts geodesy_to_pcpf to < 1e-9 m here (measured); 1e-6 m
         * still catches a spherical altitude (~km away from the equator). */
        assert_true(fabs(tlm.nav_altitude_m - alt_m[i]) < 1e-6);
        /* Longitude proves PCPF, not PCI (turned 30 deg), was navigated: 1e-9 rad ~ 3 mm. */
        assert_true(fabs(p.nav.geodetic.lon_rad - 137.4 * DEG2RAD) < 1e-9);
        assert_true(fabs(p.nav.geodetic.lat_rad - lat_deg[i] * DEG2RAD) < 1e-9);
        /* |(3, 4, 12)| = 13 and |(0, 3, 4)| g0 / g0 = 5: exact up to a rounding or two. */
        assert_true(fabs(tlm.nav_velocity_mps - 13.0) < 1e-12);
        assert_true(fabs(tlm.nav_sensed_accel_g - 5.0) < 1e-12);
        assert_int_equal(tlm.health, 0u);
    }
}

static void expect_bad_input_held(const fsw_sensors_t *bad)
{
    fsw_partition_t p;
    init_ok(&p);
    fsw_sensors_t good = sample_at(20.0 * DEG2RAD, 0.0, 5.0e4);
    fsw_commands_t before, cmd;
    fsw_telemetry_t tlm;
    bool due;
    step_ok(&p, &good, &before, &tlm, &due);
    step_ok(&p, bad, &cmd, &tlm, &due);
    assert_int_equal(cmd.health, FSW_HEALTH_BAD_INPUT);
    assert_true(cmd.bank_rad == before.bank_rad);
    assert_true(cmd.bank_rate_radps == before.bank_rate_radps);
    assert_true(cmd.alpha_rad == before.alpha_rad);
    assert_int_equal(cmd.use_trim, before.use_trim);
    assert_int_equal(p.bad_input_frames, 1u);
    assert_int_equal(p.frame, 2u); /* a bad frame still counts as a frame run */
    /* The navigated state is held too: the last good altitude, not NaN. */
    assert_true(fabs(p.nav.geodetic.alt_m - 5.0e4) < 1e-6);
    /* The fault is per frame: the next good sample clears it. */
    step_ok(&p, &good, &cmd, &tlm, &due);
    assert_int_equal(cmd.health, 0u);
}

static void test_nan_input_holds_commands(void **state)
{
    (void)state;
    fsw_sensors_t s = sample_at(20.0 * DEG2RAD, 0.0, 5.0e4);
    s.pos_pcpf_m[1] = NAN;
    expect_bad_input_held(&s);
    s = sample_at(20.0 * DEG2RAD, 0.0, 5.0e4);
    s.sensed_accel_pci_mps2[2] = INFINITY;
    expect_bad_input_held(&s);
    s = sample_at(20.0 * DEG2RAD, 0.0, 5.0e4);
    s.vel_pci_mps[0] = NAN;
    expect_bad_input_held(&s);
    s = sample_at(20.0 * DEG2RAD, 0.0, 5.0e4);
    s.mass_kg = 0.0;
    expect_bad_input_held(&s);
}

static void test_nan_first_frame_reports_fault(void **state)
{
    (void)state;
    fsw_partition_t p;
    init_ok(&p);
    fsw_sensors_t s = sample_at(0.0, 0.0, 1.0e5);
    s.vel_pcpf_mps[0] = NAN;
    fsw_commands_t cmd;
    fsw_telemetry_t tlm;
    bool due = false;
    step_ok(&p, &s, &cmd, &tlm, &due);
    assert_true(due);
    assert_int_equal(cmd.health, FSW_HEALTH_BAD_INPUT);
    assert_int_equal(tlm.health, FSW_HEALTH_BAD_INPUT);
    assert_true(isfinite(cmd.bank_rad) && isfinite(cmd.bank_rate_radps));
}

static bank_controller_config_t perfect_config(double frame_s)
{
    bank_controller_config_t c;
    memset(&c, 0, sizeof c);
    c.mode = FSW_CONTROLLER_PERFECT;
    c.frame_s = frame_s;
    c.dt_s = frame_s;
    c.substeps = 1u;
    return c;
}

/* Perfect controller: bank follows the command, rate = wrap(cmd_k - cmd_{k-1}) / dt. The
 * differences carry ~1e-15 rad of rounding (fmod is exact), ~1e-14 rad/s after / 0.1 s, so
 * 1e-9 rad/s is loose; an unwrapped -340 deg step would be off by 62.8 rad/s. */
static void test_perfect_controller_wraps(void **state)
{
    (void)state;
    const double dt_s = 0.1;
    bank_controller_state_t bc;
    bank_controller_config_t cc = perfect_config(dt_s);
    assert_int_equal(bank_controller_init(&bc, &cc), 0);
    bank_controller_step(&bc, 170.0 * DEG2RAD);
    assert_true(bc.bank_rate_radps == 0.0); /* no previous frame: no rate */
    assert_true(bc.bank_rad == 170.0 * DEG2RAD);
    bank_controller_step(&bc, -170.0 * DEG2RAD);
    assert_true(fabs(bc.bank_rate_radps - 20.0 * DEG2RAD / dt_s) < 1e-9); /* not -340 */
    assert_true(bc.bank_rad == -170.0 * DEG2RAD);
    assert_true(bc.bank_cmd_rad == -170.0 * DEG2RAD);
    bank_controller_step(&bc, 170.0 * DEG2RAD);
    assert_true(fabs(bc.bank_rate_radps + 20.0 * DEG2RAD / dt_s) < 1e-9);
    bank_controller_step(&bc, 20.0 * DEG2RAD);
    assert_true(fabs(bc.bank_rate_radps + 150.0 * DEG2RAD / dt_s) < 1e-9); /* no wrap */
    bank_controller_step(&bc, -30.0 * DEG2RAD);
    assert_true(fabs(bc.bank_rate_radps + 50.0 * DEG2RAD / dt_s) < 1e-9);
    bank_controller_step(&bc, -30.0 * DEG2RAD);
    assert_true(bc.bank_rate_radps == 0.0);
    cc.frame_s = 0.0;
    assert_int_equal(bank_controller_init(&bc, &cc), -1);
    cc = perfect_config(dt_s);
    cc.mode = (fsw_controller_mode_t)7;
    assert_int_equal(bank_controller_init(&bc, &cc), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_step_before_init),
        cmocka_unit_test(test_constant_bank_commands),
        cmocka_unit_test(test_telemetry_rate_group),
        cmocka_unit_test(test_nav_altitude_matches_geodesy),
        cmocka_unit_test(test_nan_input_holds_commands),
        cmocka_unit_test(test_nan_first_frame_reports_fault),
        cmocka_unit_test(test_perfect_controller_wraps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
