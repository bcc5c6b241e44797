/* SPDX-License-Identifier: Apache-2.0
 * test_fsw_gnc.c - cmocka tests of the FSW table fields of the pseudo-controller,
 * theoretical and gravity-turn guidance (fsw/core/fsw_config: bit-exact round trip, range
 * checks) and of the sequencer (fsw/core/fsw_sequencer: the phase order entry -> decel hold
 * -> lift up -> heading alignment -> powered descent -> terminal hold -> touchdown, driven by
 * its conditions, never backwards) and one partition frame at gravity-turn ignition.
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

#include "fsw_partition.h"
#include "fsw_sequencer.h"
#include "geodesy.h"

#define PI 3.14159265358979323846

static fsw_config_t gnc_table(void)
{
    fsw_config_t c = edl_test_constant_bank_table(20000000, 5u, 0.0, 0.0);
    c.guidance_mode = (uint32_t)FSW_GUIDANCE_THEORETICAL;
    c.controller_mode = (uint32_t)FSW_CONTROLLER_PSEUDO;
    c.ctrl_dt_ns = 10000000;
    c.ctrl_maxaccel_radps2 = 5.0 * PI / 180.0;
    c.ctrl_maxrate_radps = 20.0 * PI / 180.0;
    c.ctrl_idir = -2;
    c.th_bank_init_rad = 70.0 * PI / 180.0;
    c.th_decel_target_mps2 = 19.6133;
    c.th_capture_decel_mps2 = 9.80665;
    c.th_omega_n_radps = 0.06;
    c.th_zeta = 0.7;
    c.th_scale_height_m = 10500.0;
    c.th_lift_drag = 0.5375;
    c.th_vel_liftup_mps = 2000.0;
    c.th_vel_ha_mps = 900.0;
    c.th_bank_gain_ha = 2.0;
    c.th_bank_limit_ha_rad = 0.35;
    c.th_target_lat_rad = 0.005;
    c.th_target_lon_rad = 0.39;
    c.th_crrng_offset_m = -1.0 / 3.0;
    c.th_delaz_deadband_rad = 0.035;
    c.th_gm_m3s2 = 4.282837e13;
    c.th_bnkdir = -1;
    c.terminal_mode = (uint32_t)FSW_TERMINAL_GRAVITY_TURN;
    c.gt_thrust_type = 1u;
    c.gt_g_mps2 = 3.7114;
    c.gt_htarg_m = 20.0;
    c.gt_vtarg_mps = 2.5;
    c.gt_isp_s = 360.0;
    c.gt_min_thrust_n = 1.0e5;
    c.gt_max_thrust_n = 2.0e6;
    c.gt_profile_c0 = 7.0;
    c.gt_arm_velocity_mps = 900.0;
    c.gt_staging_mask = 1u;
    return c;
}

static void test_round_trip(void **state)
{
    (void)state;
    fsw_config_t in = gnc_table(), out;
    uint8_t image[FSW_CONFIG_IMAGE_MAX], again[FSW_CONFIG_IMAGE_MAX];
    size_t len = fsw_config_encode(&in, image, sizeof image);
    assert_true(len > 0u);
    assert_int_equal(fsw_config_decode(image, len, &out), FSW_CONFIG_OK);
    assert_int_equal(fsw_config_encode(&out, again, sizeof again), len);
    assert_memory_equal(image, again, len); /* every field survives bit for bit */
    assert_true(out.th_crrng_offset_m == -1.0 / 3.0 && out.ctrl_idir == -2 && out.th_bnkdir == -1);
}

static void expect_range(const fsw_config_t *c)
{
    assert_int_equal(fsw_config_validate(c), FSW_CONFIG_E_RANGE);
}

static void test_range_checks(void **state)
{
    (void)state;
    const fsw_config_t base = gnc_table();
    assert_int_equal(fsw_config_validate(&base), FSW_CONFIG_OK);
    fsw_config_t c = base;
    c.ctrl_dt_ns = 3000000; /* does not divide 20 ms */
    expect_range(&c);
    c = base;
    c.ctrl_idir = 3;
    expect_range(&c);
    c = base;
    c.ctrl_osmode = 3u;
    expect_range(&c);
    c = base;
    c.th_bnkdir = 0;
    expect_range(&c);
    c = base;
    c.th_scale_height_m = NAN;
    expect_range(&c);
    c = base;
    c.gt_min_thrust_n = 3.0e6; /* above the maximum */
    expect_range(&c);
    c = base;
    c.gt_mode = 3u;
    expect_range(&c);
    c = base;
    c.terminal_mode = 2u;
    expect_range(&c);
}

static fsw_phase_t step(sequencer_state_t *s, double v, double h, double a, uint32_t gt)
{
    sequencer_input_t in = {v, h, a, gt};
    return sequencer_step(s, &in);
}

static void test_sequencer_order(void **state)
{
    (void)state;
    fsw_config_t c = gnc_table();
    sequencer_state_t s;
    sequencer_init(&s, &c);
    assert_int_equal(step(&s, 4500, 120e3, 0.1, 0), FSW_PHASE_ENTRY);
    assert_int_equal(step(&s, 4400, 40e3, 9.9, 0), FSW_PHASE_DECEL_HOLD); /* capture 1 g */
    assert_int_equal(step(&s, 3000, 30e3, 5.0, 0), FSW_PHASE_DECEL_HOLD); /* no way back */
    assert_int_equal(step(&s, 1999, 20e3, 19.0, 0), FSW_PHASE_LIFT_UP);
    assert_int_equal(step(&s, 899, 15e3, 5.0, 0), FSW_PHASE_HEADING_ALIGN);
    assert_int_equal(step(&s, 1500, 15e3, 5.0, 0), FSW_PHASE_HEADING_ALIGN); /* forward only */
    assert_int_equal(step(&s, 500, 2e3, 5.0, FSW_GT_EXECUTE), FSW_PHASE_POWERED_DESCENT);
    assert_int_equal(step(&s, 3, 20, 5.0, FSW_GT_HOLD), FSW_PHASE_TERMINAL_HOLD);
    assert_int_equal(step(&s, 2.5, 0.0, 5.0, FSW_GT_HOLD), FSW_PHASE_TOUCHDOWN);
    /* other guidance modes stay in entry */
    c.guidance_mode = (uint32_t)FSW_GUIDANCE_CONSTANT_BANK;
    sequencer_init(&s, &c);
    assert_int_equal(step(&s, 500, 2e3, 30.0, FSW_GT_EXECUTE), FSW_PHASE_ENTRY);
    /* TH_HA_INIT: heading alignment from the first frame */
    c = gnc_table();
    c.th_ha_init = 1u;
    sequencer_init(&s, &c);
    assert_int_equal(step(&s, 4500, 120e3, 0.1, 0), FSW_PHASE_HEADING_ALIGN);
}

/* One partition frame low and slow (1500 m, 300 m/s, 60 deg below the horizon): the
 * nominal profile's altitude loss (T/W 7 in Mars g: > 1480 m available) commands ignition on
 * the first frame: phase powered descent, engines on, 0 < throttle <= 1, thrust along -V
 * (planet-fixed), the ignition staging bit raised and latched, the pseudo-controller started
 * at rest on the first command, GT_* telemetry filled. */
static void test_partition_ignition_frame(void **state)
{
    (void)state;
    fsw_config_t c = gnc_table();
    static fsw_partition_t p;
    assert_int_equal(fsw_init(&p, &c), FSW_OK);
    const ellipsoid_t mars = {c.eq_radius_m, c.polar_radius_m};
    geodetic_t g = {0.0, 0.0, 1500.0};
    vec3_t r = geodesy_to_pcpf(&mars, &g);
    double v[3] = {-300.0 * sin(PI / 3), 300.0 * cos(PI / 3), 0.0}; /* up = +x, east = +y */
    fsw_sensors_t in;
    memset(&in, 0, sizeof in);
    in.pos_pcpf_m[0] = in.pos_pci_m[0] = r.x;
    memcpy(in.vel_pcpf_mps, v, sizeof v);
    memcpy(in.vel_pci_mps, v, sizeof v);
    in.sensed_accel_pci_mps2[0] = 5.0;
    in.mass_kg = 50000.0;
    fsw_commands_t cmd;
    fsw_telemetry_t tlm;
    bool due = false;
    assert_int_equal(fsw_step(&p, &in, &cmd, &tlm, &due), FSW_OK);
    assert_true(due);
    assert_int_equal(cmd.phase, FSW_PHASE_POWERED_DESCENT);
    assert_int_equal(cmd.engine_on, 1u);
    assert_true(cmd.throttle > 0.0 && cmd.throttle <= 1.0);
    assert_int_equal(cmd.staging_request, 1u);
    for (int i = 0; i < 3; i++) {
        assert_true(fabs(cmd.thrust_dir_pcpf[i] + v[i] / 300.0) < 1e-12);
    }
    assert_int_equal(tlm.gt_mode, FSW_GT_EXECUTE);
    assert_true(tlm.gt_alt_loss_m > 1480.0 && tlm.eta == cmd.throttle);
    assert_true(cmd.bank_rate_radps == 0.0 && cmd.bank_rad == p.guidance_out.bank_cmd_rad);
    in.pos_pcpf_m[0] = in.pos_pci_m[0] = r.x + 1.0e4; /* higher: still powered, bit latched */
    assert_int_equal(fsw_step(&p, &in, &cmd, &tlm, &due), FSW_OK);
    assert_int_equal(cmd.phase, FSW_PHASE_POWERED_DESCENT);
    assert_int_equal(cmd.staging_request, 1u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_range_checks),
        cmocka_unit_test(test_sequencer_order),
        cmocka_unit_test(test_partition_ignition_frame),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
