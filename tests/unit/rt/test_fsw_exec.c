/* SPDX-License-Identifier: Apache-2.0
 * test_fsw_exec.c - cmocka test of fsw/app/fsw_exec: the partition's parts run as rate groups
 * by the rt/ executive (sim clock) give exactly what fsw_step gives, frame by frame, bit for
 * bit (Commands and, on telemetry frames, FswTelemetry), with guidance every 3rd and
 * telemetry every 5th frame, the pseudo bank controller, descending Sensors and a rejected
 * (NaN) sample in the middle; the groups ran the expected number of times, in the fixed order,
 * and the telemetry carries the executive's counters (rg_*).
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
#include "fsw_exec.h"

#define FRAMES 100u

static fsw_table_t table(void)
{
    fsw_table_t t = edl_test_constant_bank_table(20000000, 5u, 1.0, 0.1);
    t.core.guidance_divisor = 3u;
    t.module[EDL_SLOT_CONTROL] = EDL_MODULE_BANK_PC;
    t.control.bank_pc.dt_ns = 10000000;
    t.control.bank_pc.maxaccel_radps2 = 0.1;
    t.control.bank_pc.maxrate_radps = 0.3;
    t.control.bank_pc.idir = 1;
    return t;
}

static fsw_sensors_t sensors(uint32_t frame)
{
    fsw_sensors_t s;
    memset(&s, 0, sizeof s);
    double t = (double)frame * 0.02;
    s.t_ns = (int64_t)frame * 20000000;
    s.pos_pci_m[0] = s.pos_pcpf_m[0] = 3396190.0 + 125000.0 - 3000.0 * t;
    s.pos_pci_m[1] = s.pos_pcpf_m[1] = 5500.0 * t;
    s.vel_pci_mps[0] = s.vel_pcpf_mps[0] = -3000.0;
    s.vel_pci_mps[1] = s.vel_pcpf_mps[1] = 5500.0 - 10.0 * t;
    s.sensed_accel_pci_mps2[1] = -10.0;
    s.mass_kg = 800.0;
    s.status_flags = FSW_SENSORS_NAV_PERFECT;
    if (frame == 7u) {
        s.pos_pci_m[0] = NAN; /* rejected: commands held, health raised */
    }
    return s;
}

static void test_executive_equals_fsw_step(void **state)
{
    (void)state;
    fsw_table_t c = table();
    static fsw_partition_t ref, part;
    assert_int_equal(fsw_init(&ref, &c), FSW_OK);
    assert_int_equal(fsw_init(&part, &c), FSW_OK);
    static rt_exec_t ex;
    static fsw_exec_io_t io;
    rt_sim_clock_t sim = {0};
    rt_clock_t clock = rt_sim_clock(&sim);
    assert_int_equal(fsw_exec_init(&ex, &clock, &io, &part, RT_POLICY_SKIP, 0u, NULL), 0);
    uint32_t tlm_frames = 0u;
    double first_alt_m = 0.0, last_alt_m = 0.0;
    for (uint32_t f = 0u; f < FRAMES; f++) {
        fsw_sensors_t s = sensors(f);
        fsw_commands_t cmd;
        fsw_telemetry_t tlm;
        bool due = false;
        assert_int_equal(fsw_step(&ref, &s, &cmd, &tlm, &due), FSW_OK);
        io.sensors = s;
        rt_sim_clock_set_frame(&sim, f, c.core.frame_period_ns);
        rt_exec_run_frame(&ex, f);
        assert_memory_equal(&io.commands, &cmd, sizeof cmd);
        assert_int_equal(io.telemetry_due, due);
        if (due) {
            /* the executive's counters on top of the partition's telemetry (sim clock) */
            assert_int_equal(io.telemetry.rg_frames_run, f);
            assert_int_equal(io.telemetry.rg_cycle_slips, 0u);
            assert_int_equal(io.telemetry.rg_max_frame_us, 0u);
            assert_int_equal(io.telemetry.rg_over_budget, 0u);
            tlm.rg_frames_run = f;
            assert_memory_equal(&io.telemetry, &tlm, sizeof tlm);
            first_alt_m = tlm_frames == 0u ? tlm.nav_altitude_m : first_alt_m;
            last_alt_m = tlm.nav_altitude_m;
            tlm_frames++;
        }
        assert_int_equal(cmd.health, f == 7u ? FSW_HEALTH_BAD_INPUT : 0u);
    }
    assert_true(first_alt_m - last_alt_m > 5000.0); /* 2 s at 3 km/s down: the frames differ */
    assert_int_equal(tlm_frames, FRAMES / 5u);
    const char *names[] = {"nav", "guidance", "control", "telemetry", "commands"};
    uint64_t runs[] = {FRAMES, (FRAMES + 2u) / 3u, FRAMES, FRAMES / 5u, FRAMES};
    assert_int_equal(ex.n_groups, 5u);
    for (uint32_t i = 0u; i < 5u; i++) {
        assert_string_equal(ex.groups[i].name, names[i]);
        assert_int_equal(ex.groups[i].runs, runs[i]);
    }
    assert_int_equal(part.bad_input_frames, 1u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_executive_equals_fsw_step),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
