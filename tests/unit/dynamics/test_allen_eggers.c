/* SPDX-License-Identifier: Apache-2.0
 * test_allen_eggers.c - ballistic entry of plant/dynamics against the Allen-Eggers solution
 * (H. J. Allen & A. J. Eggers, NACA Report 1381, 1958): no gravity, no lift, constant C_D,
 * exponential atmosphere rho0 exp(-h/H), constant flight-path angle gamma:
 *   V = V_e exp(-rho H / (2 beta sin|gamma|)),  beta = m / (C_D S),
 *   peak deceleration a_max = V_e^2 sin|gamma| / (2 e H) at V = V_e / sqrt(e) and at
 *   h = H ln(rho0 H / (beta sin|gamma|)).
 * Spherical, non-rotating Earth-sized body so altitude is height above a sphere. With no
 * gravity the path is a straight line in inertial space; over a sphere its local
 * flight-path angle shallows as it descends, which is the model error measured here.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#define EDL_TEST_WITH_PLANET
#include "edl_test_support.h"

#include "dyn_test_util.h"
#include "initial_state.h"

#define RHO0_KGM3      1.225
#define SCALE_HEIGHT_M 7200.0
#define MASS_KG        1000.0
#define CD             1.0
#define AREA_M2        1.0 /* beta = 1000 kg/m^2 */
#define ENTRY_ALT_M    120000.0
#define ENTRY_SPEED    7500.0
#define EULER_E        2.71828182845904523536
#define STEP_NS        2000000LL /* 2 ms: ~500 samples across the deceleration pulse */
#define MAX_STEPS      200000

typedef struct {
    double accel_g, speed_mps, alt_m, density_kgm3, fpa_rad;
} peak_t;

/* Flies from 120 km until the deceleration has fallen below a tenth of its peak; returns
 * the sample with the largest sensed acceleration (aux at the start of each step). */
static void fly_to_peak(double fpa_rad, peak_t *peak)
{
    planet_t sphere;
    edl_test_load_planet("earth", &sphere);
    sphere.polar_radius_m = sphere.eq_radius_m;
    for (int n = 0; n <= PLANET_J_MAX; ++n) {
        sphere.j_coeff[n] = 0.0;
    }
    atmos_model_t atmos;
    aero_model_t aero;
    dyn_env_t env;
    dyn_test_vacuum_env(&env, &sphere, GRAVITY_NONE, &atmos, &aero);
    dyn_test_exponential_atmos(&atmos, RHO0_KGM3, SCALE_HEIGHT_M);
    aero_init_constant(&aero, AERO_CONSTANT_CDCL, CD, 0.0);
    env.ref_area_m2 = AREA_M2;
    initial_conditions_t ic = {INITIAL_FRAME_INERTIAL, ENTRY_ALT_M, 0.0, 0.0, ENTRY_SPEED, fpa_rad,
                               90.0 * DYN_TEST_DEG2RAD};
    dyn_state_t s = {.mass_kg = MASS_KG};
    assert_int_equal(initial_state_build(&env.ellipsoid, 0.0, &ic, &s.r_m, &s.v_mps), 0);
    const dyn_controls_t u = {.bank_rad = 0.0, .alpha_rad = 0.0};
    dyn_aux_t aux;
    *peak = (peak_t){0};
    int64_t t_ns = 0;
    for (int i = 0; i < MAX_STEPS; ++i) {
        assert_int_equal(dyn_rk4_step(&env, NULL, t_ns, STEP_NS, &u, &s, &aux), 0);
        t_ns += STEP_NS;
        if (aux.sensed_accel_g > peak->accel_g) {
            *peak = (peak_t){aux.sensed_accel_g, aux.relative.speed_mps, aux.geodetic.alt_m,
                             aux.atmos.density_kgm3, aux.relative.fpa_rad};
        } else if (aux.sensed_accel_g < 0.1 * peak->accel_g) {
            return;
        }
    }
    fail_msg("the deceleration pulse did not end within %d steps", MAX_STEPS);
}

typedef struct {
    double accel_g, speed_mps, alt_m; /* Allen-Eggers peak values */
} allen_eggers_t;

static allen_eggers_t allen_eggers_peak(double sin_gamma)
{
    double beta = MASS_KG / (CD * AREA_M2);
    allen_eggers_t ae = {ENTRY_SPEED * ENTRY_SPEED * sin_gamma / (2.0 * EULER_E * SCALE_HEIGHT_M) /
                             DYN_G0_MPS2,
                         ENTRY_SPEED / sqrt(EULER_E),
                         SCALE_HEIGHT_M * log(RHO0_KGM3 * SCALE_HEIGHT_M / (beta * sin_gamma))};
    return ae;
}

static double rel(double sim, double ref)
{
    return sim / ref - 1.0;
}

/* Compares the simulated peak with Allen-Eggers at the entry angle (tolerance tol_entry)
 * and at the local flight-path angle the straight path has at the peak (tol_local), which
 * removes the first-order effect of the sphere's curvature. */
static void check_entry(double fpa_deg, double tol_entry, double tol_local)
{
    double fpa = fpa_deg * DYN_TEST_DEG2RAD;
    peak_t p;
    fly_to_peak(fpa, &p);
    allen_eggers_t ae = allen_eggers_peak(sin(fabs(fpa)));
    allen_eggers_t al = allen_eggers_peak(sin(fabs(p.fpa_rad)));
    print_message("gamma %.0f deg (local at peak %.3f): a_max %.3f g vs AE %.3f (%+.2e), local "
                  "%.3f (%+.2e); V %.1f m/s vs AE %.1f (%+.2e); h %.1f m vs AE %.1f (%+.2e), "
                  "local %.1f (%+.2e)\n",
                  fpa_deg, p.fpa_rad / DYN_TEST_DEG2RAD, p.accel_g, ae.accel_g,
                  rel(p.accel_g, ae.accel_g), al.accel_g, rel(p.accel_g, al.accel_g), p.speed_mps,
                  ae.speed_mps, rel(p.speed_mps, ae.speed_mps), p.alt_m, ae.alt_m,
                  rel(p.alt_m, ae.alt_m), al.alt_m, rel(p.alt_m, al.alt_m));
    assert_true(fabs(rel(p.accel_g, ae.accel_g)) < tol_entry);
    assert_true(fabs(rel(p.speed_mps, ae.speed_mps)) < tol_entry);
    assert_true(fabs(rel(p.alt_m, ae.alt_m)) < tol_entry);
    assert_true(fabs(rel(p.accel_g, al.accel_g)) < tol_local);
    assert_true(fabs(rel(p.speed_mps, al.speed_mps)) < tol_local);
    assert_true(fabs(rel(p.alt_m, al.alt_m)) < tol_local);
}

/* gamma_e = -45 deg: the path turns 0.92 deg shallower by the peak (100 km downrange on a
 * 6378 km sphere), sin gamma drops 1.6 %, so a_max comes out 1.5 % low and h 0.65 % high;
 * V at the peak is V_e/sqrt(e) to 6e-4 (it does not depend on gamma). Entry-angle bound
 * 2.5 % (the curvature effect plus margin); at the local angle the agreement is 1.2e-3
 * (a), 6e-4 (V), 4e-6 (h), bound 0.3 %: the residual is the pulse seeing a range of
 * angles. Step sampling (2 ms, ~1e-5 of the pulse width) and the 120 km start density
 * (V loss 4e-7) are negligible. A drag using rho at the wrong altitude, q without the 1/2
 * or a wrong area/mass scaling all miss by tens of percent. */
static void test_entry_45deg(void **state)
{
    (void)state;
    check_entry(-45.0, 0.025, 0.003);
}

/* gamma_e = -60 deg: curvature matters less (0.54 deg turn): a_max -0.5 %, V +2.4e-4,
 * h +0.24 % against the entry angle (bound 1 %); at the local angle a +3.9e-4, h +4e-5
 * (bound 0.3 %, as above). */
static void test_entry_60deg(void **state)
{
    (void)state;
    check_entry(-60.0, 0.01, 0.003);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_entry_45deg),
        cmocka_unit_test(test_entry_60deg),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
