/* SPDX-License-Identifier: Apache-2.0
 * test_fsw_gnc.c - cmocka tests of the table blocks of the pseudo-controller, theoretical and
 * gravity-turn guidance (idl/edl_table.c: bit-exact round trip, the ranges of their
 * module.toml, the modules' own checks), of the entry phases of theoretical guidance
 * (theoretical_module.c: entry -> decel hold -> lift up -> heading alignment, then the floor the
 * terminal slot sets: powered descent -> terminal hold -> touchdown, driven by their conditions,
 * never backwards) and of one partition frame at gravity-turn ignition.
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
#include "geodesy.h"

#define PI 3.14159265358979323846

static fsw_table_t gnc_table(void)
{
    fsw_table_t t = edl_test_constant_bank_table(20000000, 5u, 0.0, 0.0);
    t.module[EDL_SLOT_GUIDANCE] = EDL_MODULE_THEORETICAL;
    theoretical_config_t *c = &t.guidance.theoretical;
    memset(c, 0, sizeof *c);
    c->bank_init_rad = 70.0 * PI / 180.0;
    c->decel_target_mps2 = 19.6133;
    c->capture_decel_mps2 = 9.80665;
    c->omega_n_radps = 0.06;
    c->zeta = 0.7;
    c->scale_height_m = 10500.0;
    c->lift_drag = 0.5375;
    c->vel_liftup_mps = 2000.0;
    c->vel_ha_mps = 900.0;
    c->bank_gain_ha = 2.0;
    c->bank_limit_ha_rad = 0.35;
    c->target_lat_rad = 0.005;
    c->target_lon_rad = 0.39;
    c->crrng_offset_m = -1.0 / 3.0;
    c->delaz_deadband_rad = 0.035;
    c->gm_m3s2 = 4.282837e13;
    c->bnkdir = -1;
    t.module[EDL_SLOT_CONTROL] = EDL_MODULE_BANK_PC;
    t.control.bank_pc.dt_ns = 10000000;
    t.control.bank_pc.maxaccel_radps2 = 5.0 * PI / 180.0;
    t.control.bank_pc.maxrate_radps = 20.0 * PI / 180.0;
    t.control.bank_pc.idir = -2;
    t.module[EDL_SLOT_TERMINAL] = EDL_MODULE_GRAVITY_TURN;
    gravity_turn_config_t *g = &t.terminal.gravity_turn;
    g->thrust_type = 1u;
    g->g_mps2 = 3.7114;
    g->htarg_m = 20.0;
    g->vtarg_mps = 2.5;
    g->isp_s = 360.0;
    g->min_thrust_n = 1.0e5;
    g->max_thrust_n = 2.0e6;
    g->profile_c0 = 7.0;
    g->arm_velocity_mps = 900.0;
    g->staging_mask = 1u;
    return t;
}

static void test_round_trip(void **state)
{
    (void)state;
    fsw_table_t in = gnc_table(), out;
    uint8_t image[FSW_TABLE_IMAGE_MAX], again[FSW_TABLE_IMAGE_MAX];
    size_t len = fsw_table_encode(&in, image, sizeof image);
    assert_true(len > 0u);
    assert_int_equal(fsw_table_decode(image, len, &out).code, FSW_TABLE_OK);
    assert_int_equal(fsw_table_encode(&out, again, sizeof again), len);
    assert_memory_equal(image, again, len); /* every field survives bit for bit */
    assert_true(out.guidance.theoretical.crrng_offset_m == -1.0 / 3.0 &&
                out.control.bank_pc.idir == -2 && out.guidance.theoretical.bnkdir == -1);
}

/* The check refuses the table with this code, naming this block and field. */
static void expect(const fsw_table_t *t, fsw_table_code_t code, uint16_t block, int32_t field)
{
    fsw_table_status_t s = fsw_table_check(t);
    assert_int_equal(s.code, code);
    assert_int_equal(s.block_id, block);
    assert_int_equal(s.field, field);
}

static void test_range_checks(void **state)
{
    (void)state;
    const fsw_table_t base = gnc_table();
    assert_int_equal(fsw_table_check(&base).code, FSW_TABLE_OK);
    fsw_table_t c = base;
    c.control.bank_pc.dt_ns = 3000000; /* does not divide 20 ms: the module's own check */
    expect(&c, FSW_TABLE_E_CHECK, EDL_MODULE_BANK_PC, BANK_PC_F_DT_NS);
    c = base;
    c.control.bank_pc.idir = 3;
    expect(&c, FSW_TABLE_E_RANGE, EDL_MODULE_BANK_PC, BANK_PC_F_IDIR);
    c = base;
    c.control.bank_pc.osmode = 3;
    expect(&c, FSW_TABLE_E_RANGE, EDL_MODULE_BANK_PC, BANK_PC_F_OSMODE);
    c = base;
    c.guidance.theoretical.bnkdir = 0; /* -1 or 1: an enumeration, not a range */
    expect(&c, FSW_TABLE_E_RANGE, EDL_MODULE_THEORETICAL, THEORETICAL_F_BNKDIR);
    c = base;
    c.guidance.theoretical.scale_height_m = NAN;
    expect(&c, FSW_TABLE_E_RANGE, EDL_MODULE_THEORETICAL, THEORETICAL_F_SCALE_HEIGHT_M);
    c = base;
    c.terminal.gravity_turn.min_thrust_n = 3.0e6; /* above the maximum */
    expect(&c, FSW_TABLE_E_RANGE, EDL_MODULE_GRAVITY_TURN, GRAVITY_TURN_F_MIN_THRUST_N);
    c = base;
    c.terminal.gravity_turn.mode = 3u;
    expect(&c, FSW_TABLE_E_RANGE, EDL_MODULE_GRAVITY_TURN, GRAVITY_TURN_F_MODE);
    c = base;
    c.module[EDL_SLOT_TERMINAL] = EDL_MODULE_HYPAS; /* a guidance module in the terminal slot */
    expect(&c, FSW_TABLE_E_BLOCK_UNKNOWN, EDL_MODULE_HYPAS, -1);
    c = base;
    c.core.polar_radius_m = 0.4 * c.core.eq_radius_m; /* the core's own check */
    expect(&c, FSW_TABLE_E_CHECK, EDL_MODULE_CORE, CORE_F_POLAR_RADIUS_M);
}

/* One theoretical guidance cycle at speed v, altitude h, sensed deceleration a, under the
 * floor the terminal slot sets; returns the phase reported. */
static uint32_t step(theoretical_module_t *m, double v, double h, double a, uint32_t floor)
{
    fsw_guidance_in_t in;
    memset(&in, 0, sizeof in);
    in.nav.velocity_mps = v;
    in.nav.geodetic.alt_m = h;
    in.nav.radius_m = 3396190.0 + h;
    in.nav.sensed_accel_mps2 = a;
    in.phase_floor = floor;
    fsw_guidance_out_t out;
    theoretical_module_step(m, &in, &out);
    return out.phase;
}

static void test_phase_order(void **state)
{
    (void)state;
    fsw_table_t t = gnc_table();
    static theoretical_module_t m;
    assert_int_equal(theoretical_module_init(&m, &t.guidance.theoretical, &t.core), 0);
    assert_int_equal(step(&m, 4500, 120e3, 0.1, 0), FSW_PHASE_ENTRY);
    assert_int_equal(step(&m, 4400, 40e3, 9.9, 0), FSW_PHASE_DECEL_HOLD); /* capture 1 g */
    assert_int_equal(step(&m, 3000, 30e3, 5.0, 0), FSW_PHASE_DECEL_HOLD); /* no way back */
    assert_int_equal(step(&m, 1999, 20e3, 19.0, 0), FSW_PHASE_LIFT_UP);
    assert_int_equal(step(&m, 899, 15e3, 5.0, 0), FSW_PHASE_HEADING_ALIGN);
    assert_int_equal(step(&m, 1500, 15e3, 5.0, 0), FSW_PHASE_HEADING_ALIGN); /* forward only */
    assert_int_equal(step(&m, 500, 2e3, 5.0, FSW_PHASE_POWERED_DESCENT), FSW_PHASE_POWERED_DESCENT);
    assert_int_equal(step(&m, 3, 20, 5.0, FSW_PHASE_TERMINAL_HOLD), FSW_PHASE_TERMINAL_HOLD);
    assert_int_equal(step(&m, 2.5, 0.0, 5.0, FSW_PHASE_TOUCHDOWN), FSW_PHASE_TOUCHDOWN);
    assert_int_equal(step(&m, 2.5, 1.0, 5.0, FSW_PHASE_TERMINAL_HOLD), FSW_PHASE_TOUCHDOWN);
    /* reset: back to the start, the same table */
    theoretical_module_reset(&m);
    assert_int_equal(m.phase, FSW_PHASE_INIT);
    assert_int_equal(step(&m, 4500, 120e3, 0.1, 0), FSW_PHASE_ENTRY);
    /* TH_HA_INIT: heading alignment from the first frame */
    t.guidance.theoretical.ha_init = 1u;
    assert_int_equal(theoretical_module_init(&m, &t.guidance.theoretical, &t.core), 0);
    assert_int_equal(step(&m, 4500, 120e3, 0.1, 0), FSW_PHASE_HEADING_ALIGN);
}

/* One partition frame low and slow (1500 m, 300 m/s, 60 deg below the horizon): the
 * nominal profile's altitude loss (T/W 7 in Mars g: > 1480 m available) commands ignition on
 * the first frame: phase powered descent, engines on, 0 < throttle <= 1, thrust along -V
 * (planet-fixed), the ignition staging bit raised and latched, the pseudo-controller started
 * at rest on the first command, GT_* telemetry filled. */
static void test_partition_ignition_frame(void **state)
{
    (void)state;
    fsw_table_t c = gnc_table();
    static fsw_partition_t p;
    assert_int_equal(fsw_init(&p, &c), FSW_OK);
    const ellipsoid_t mars = {c.core.eq_radius_m, c.core.polar_radius_m};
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
    assert_int_equal(tlm.gravity_turn.gt_mode, FSW_GT_EXECUTE);
    assert_true(tlm.gravity_turn.gt_alt_loss_m > 1480.0 && tlm.gravity_turn.eta == cmd.throttle);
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
        cmocka_unit_test(test_phase_order),
        cmocka_unit_test(test_partition_ignition_frame),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
