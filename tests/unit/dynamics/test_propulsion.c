/* SPDX-License-Identifier: Apache-2.0
 * test_propulsion.c - cmocka tests of the plant engines (plant/dynamics): propellant
 * bookkeeping (mass lost = integral of T / (g0 Isp) dt over a zero-order-hold throttle
 * history), the rocket equation (Tsiolkovsky: dv = g0 Isp ln(m0/m1)) in gravity-free vacuum,
 * the throttle range clamp and the thrust direction given in planet-fixed axes.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#define EDL_TEST_WITH_PLANET
#include "dyn_test_util.h"
#include "edl_test_support.h"

typedef struct {
    planet_t planet;
    atmos_model_t atmos;
    aero_model_t aero;
    dyn_env_t env;
} rig_t;

static void rig(rig_t *r)
{
    edl_test_load_planet("mars", &r->planet);
    dyn_test_vacuum_env(&r->env, &r->planet, GRAVITY_NONE, &r->atmos, &r->aero);
    r->env.engines = (dyn_engines_t){8.0e5, 360.0, 0.2, 1.0};
}

/* Throttle changes every 20 ms frame (ZOH), 4 RK4 steps per frame, 60 s: the mass state must
 * equal m0 - sum(T_k dt / (g0 Isp)) to 2e-7 kg: the flow is constant over a frame, so RK4 is
 * exact up to rounding, and 12000 additions to a 6e4 kg state round by up to 12000 ulp
 * (7.3e-12 kg each) = 8.7e-8 kg. A throttle below the 0.2 minimum is raised to it. */
static void test_mass_lost_equals_flow_integral(void **state)
{
    (void)state;
    static rig_t r;
    rig(&r);
    dyn_state_t s = {vec3_make(4.0e6, 0.0, 0.0), vec3_make(0.0, 0.0, 0.0), 60000.0};
    double integral_kg = 0.0;
    int64_t t = 0, frame = 20000000, dt = 5000000;
    for (int k = 0; k < 3000; k++) {
        dyn_controls_t u = {.engine_on = true,
                            .throttle = 0.5 + 0.5 * sin(0.01 * k) - (k % 7 == 0 ? 0.6 : 0.0),
                            .thrust_dir_pcpf = vec3_make(0.0, 0.0, 1.0)};
        double thrust = dyn_thrust_n(&r.env.engines, &u);
        assert_true(thrust >= 0.2 * 8.0e5 && thrust <= 8.0e5);
        integral_kg += thrust * (double)frame * 1e-9 / (DYN_G0_MPS2 * 360.0);
        for (int i = 0; i < 4; i++) {
            dyn_aux_t aux;
            assert_int_equal(dyn_rk4_step(&r.env, NULL, t, dt, &u, &s, &aux), 0);
            assert_true(aux.thrust_n == thrust);
            t += dt;
        }
    }
    print_message("  mass lost %.9f kg, integral %.9f kg\n", 60000.0 - s.mass_kg, integral_kg);
    assert_true(fabs((60000.0 - s.mass_kg) - integral_kg) < 2e-7);
}

/* Constant full thrust along +z for 30 s from rest: m1 to 1e-7 kg (3000 roundings of the
 * mass), dv = g0 Isp ln(m0/m1) to 1e-9 relative (RK4 at 10 ms on the smooth 1/m
 * acceleration), and the motion is along +z only. */
static void test_rocket_equation(void **state)
{
    (void)state;
    static rig_t r;
    rig(&r);
    dyn_state_t s = {vec3_make(4.0e6, 0.0, 0.0), vec3_make(0.0, 0.0, 0.0), 60000.0};
    dyn_controls_t u = {
        .engine_on = true, .throttle = 1.0, .thrust_dir_pcpf = vec3_make(0.0, 0.0, 2.0)};
    for (int64_t t = 0; t < 30000000000; t += 10000000) {
        dyn_aux_t aux;
        assert_int_equal(dyn_rk4_step(&r.env, NULL, t, 10000000, &u, &s, &aux), 0);
    }
    double m1 = 60000.0 - 8.0e5 * 30.0 / (DYN_G0_MPS2 * 360.0);
    double dv = DYN_G0_MPS2 * 360.0 * log(60000.0 / m1);
    assert_true(fabs(s.mass_kg - m1) < 1e-7);
    assert_true(fabs(s.v_mps.z - dv) < 1e-9 * dv);
    assert_true(fabs(s.v_mps.x) < 1e-12 && fabs(s.v_mps.y) < 1e-12);
    u.engine_on = false; /* off: no thrust, no flow */
    assert_true(dyn_thrust_n(&r.env.engines, &u) == 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mass_lost_equals_flow_integral),
        cmocka_unit_test(test_rocket_equation),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
