/* SPDX-License-Identifier: Apache-2.0
 *
 * FNPAG aerocapture guidance (fsw/guidance/fnpag): the predictor against the plant's own
 * dynamics when the FSW models equal the plant's (and its J2..J4 gravity against the plant's) (Mars
 * oblate ellipsoid, J2 gravity, rotation, exponential atmosphere, constant aero:
 * plant/dynamics/dynamics.c), the corrector on a synthetic apoapsis function with a known root, the
 * density scale factor from a sensed drag (its slow bias part and its fading memory in the
 * predictor), the L/D estimate from the sensed lift and drag, the density spread and the
 * final-phase reserve it scales, and the table's range checks (fnpag_config_check).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>

#define EDL_TEST_WITH_PLANET

#include "dyn_test_util.h"
#include "edl_test_support.h"
#include "fnpag.h"
#include "fnpag_module.h"
#include "gravity.h"
#include "initial_state.h"
#include "orbit.h"

#define RHO0   0.0158  /* Mars-like surface density, kg/m^3 */
#define H_M    11100.0 /* scale height */
#define CD     1.45
#define CL     0.348
#define AREA   15.588
#define MASS   3300.0
#define EXIT_M 125000.0
#define ROWS   (sizeof((fnpag_config_t *)0)->atm_alt_m / sizeof(float))

/* Block whose models equal the plant of plant_env() on planet p. */
static fnpag_config_t table_of(const planet_t *p)
{
    fnpag_config_t c = {0};
    c.gm_m3s2 = p->gm_m3s2;
    c.j2 = p->j_coeff[2] * pow(p->j_ref_radius_m[2] / p->eq_radius_m, 2.0);
    c.lift_drag = CL / CD;
    c.beta_kgm2 = MASS / (CD * AREA);
    c.target_apo_radius_m = p->eq_radius_m + 2000e3;
    c.target_inc_rad = 0.5;
    c.bank_0_rad = 15.0 * DYN_TEST_DEG2RAD;
    c.bank_d_rad = 165.0 * DYN_TEST_DEG2RAD;
    c.bank_plan_rad = c.bank_d_rad;
    c.bank_rate_radps = 1000.0; /* the plant flies the bank at once */
    c.bnkdir = 1;
    c.corridor_c0_rad = DYN_TEST_PI;
    c.start_decel_mps2 = 0.02;
    c.exit_alt_m = EXIT_M;
    c.step_s = 1.0;
    c.max_time_s = 1500.0;
    c.iter_max = 8u;
    c.tol = 1e-3;
    c.trust_energy_jpkg = 1e6;
    c.trust_bank_rad = 0.3;
    c.density_gain = 0.5;
    c.density_min = 0.2;
    c.density_max = 5.0;
    c.n_atmos = ROWS; /* 0 .. 155 km */
    dyn_test_exponential_table(c.atm_alt_m, c.atm_ln_rho, ROWS, RHO0, H_M);
    return c;
}

static const initial_conditions_t ENTRY = {
    INITIAL_FRAME_INERTIAL, EXIT_M, 0.1, 0.3, 4800.0, -8.0 * DYN_TEST_DEG2RAD,
    60.0 * DYN_TEST_DEG2RAD};

/* The plant flown at constant bank (10 ms RK4) from ENTRY until it climbs back through
 * exit_alt_m: the PCI state there (interpolated), the time; false if it never does. */
static bool plant_fly(const planet_t *p, double bank_rad, double exit_alt_m, vec3_t *r, vec3_t *v,
                      double *t_s)
{
    atmos_model_t atmos;
    aero_model_t aero;
    dyn_env_t env;
    dyn_test_vacuum_env(&env, p, GRAVITY_J2, &atmos, &aero);
    dyn_test_exponential_atmos(&atmos, RHO0, H_M);
    aero_init_constant(&aero, AERO_CONSTANT_CDCL, CD, CL);
    env.ref_area_m2 = AREA;
    env.omega_radps = p->omega_radps;
    dyn_state_t s = {.mass_kg = MASS};
    assert_int_equal(initial_state_build(&env.ellipsoid, env.omega_radps, &ENTRY, &s.r_m, &s.v_mps),
                     0);
    const dyn_controls_t u = {.bank_rad = bank_rad};
    return dyn_test_fly_to_exit(&env, NULL, &u, s, exit_alt_m, INFINITY, 0.0, r, v, t_s);
}

/* Predictor == plant (same models): lift up and 60 deg right, both leave; at 150 deg left, both
 * stay in. The plant is flown to the altitude where the prediction ended (its first step end
 * above EXIT_M: up to a step later, where the drag still acts, 0.02 m/s^2 at 125 km, worth
 * 130 m of apoapsis over a 4-s step), and compared there: the apoapsis of the orbit and the
 * time. With the fine step alone and with module.toml's coarse step (4 x step_s below 0.1 g:
 * here above ~79 km on the way down and ~72 km on the way up). Measured (1-s predictor step
 * against the plant's 10 ms): the apoapsis 0.9 m and 0.5 m apart (of 3448 and 1390 km) with
 * either step, the time 2.5e-5 s (the plant's interpolation between its steps); the bounds are
 * about twice that. And the prediction ends within the step after the plant's EXIT_M. */
static void test_predictor_reproduces_plant(void **state)
{
    (void)state;
    planet_t p;
    edl_test_load_planet("mars", &p);
    fnpag_models_t m = {table_of(&p), planet_ellipsoid(&p), p.omega_radps};
    vec3_t r0, v0;
    assert_int_equal(initial_state_build(&m.ell, m.omega_radps, &ENTRY, &r0, &v0), 0);
    const double banks[] = {0.0, 60.0 * DYN_TEST_DEG2RAD, -150.0 * DYN_TEST_DEG2RAD};
    for (uint32_t coarse = 1u; coarse <= 4u; coarse += 3u) {
        m.cfg.coarse_step_factor = coarse;
        m.cfg.coarse_decel_mps2 = 0.1 * 9.80665; /* 0.1 g (the unit of the g keys) */
        for (int k = 0; k < 3; k++) {
            double mag = fabs(banks[k]);
            fnpag_profile_t prof = {
                INFINITY, mag, mag, mag, banks[k] < 0.0 ? -1.0 : 1.0, 1.0, 1.0, m.cfg.lift_drag};
            /* the plant's exit is at EXIT_M exactly; the predictor's exit criterion alone here */
            m.cfg.start_decel_mps2 = 1e-12;
            fnpag_prediction_t pr = fnpag_predict(&m, r0, v0, &prof);
            double end_alt_m = EXIT_M;
            if (pr.end == FNPAG_END_EXIT) {
                assert_int_equal(geodesy_altitude_m(&m.ell, pr.r_m, &end_alt_m), GEODESY_OK);
            }
            vec3_t r, v;
            double t_s;
            bool left = plant_fly(&p, banks[k], end_alt_m, &r, &v, &t_s);
            if (!left) {
                print_message("bank %6.1f deg: plant stays in, predictor end %u\n",
                              banks[k] / DYN_TEST_DEG2RAD, pr.end);
                assert_int_equal(pr.end, FNPAG_END_IMPACT);
                continue;
            }
            orbit_elements_t o;
            assert_int_equal(orbit_from_state(p.gm_m3s2, r, v, &o), 0);
            double ra_plant = o.semi_major_axis_m * (1.0 + o.eccentricity);
            print_message("coarse x%u, bank %6.1f deg: apoapsis plant %.1f km, predictor - plant "
                          "%.1f m; at %.1f m, time %.2f s, predictor - plant %.2e s, %u steps\n",
                          coarse, banks[k] / DYN_TEST_DEG2RAD, (ra_plant - p.eq_radius_m) * 1e-3,
                          pr.apo_radius_m - ra_plant, end_alt_m, t_s, pr.time_s - t_s, pr.steps);
            assert_int_equal(pr.end, FNPAG_END_EXIT);
            assert_true(fabs(pr.apo_radius_m - ra_plant) < 2.0);
            assert_true(fabs(pr.time_s - t_s) < 5e-5);
            /* the prediction ends within the step after the plant's climb through EXIT_M */
            assert_true(plant_fly(&p, banks[k], EXIT_M, &r, &v, &t_s));
            assert_true(pr.time_s - t_s >= 0.0 && pr.time_s - t_s <= coarse * m.cfg.step_s);
        }
    }
}

/* Synthetic apoapsis: exit at radius R with flight-path angle 0 and the speed V(x) = V0 - k x
 * (the unknown sheds speed), r_a = a (1 + e) from vis-viva; below V_min the vehicle "does not
 * leave" (the impact plateau). f = r_t / r_a - 1 with the root where r_a = r_t; an open orbit
 * gives r_a < 0. */
#define SYN_MU 4.2828e13
#define SYN_R  3.5e6
static double syn_f(double x, double r_t)
{
    double v = 4800.0 - 0.002 * x;
    double v_min = 2900.0;
    if (v < v_min) {
        return r_t / SYN_R - 1.0;
    }
    double a = 1.0 / (2.0 / SYN_R - v * v / SYN_MU);
    double e = fabs(1.0 - SYN_R / a); /* periapsis or apoapsis at R (fpa 0) */
    return r_t / (a * (1.0 + e)) - 1.0;
}

static void test_corrector_synthetic(void **state)
{
    (void)state;
    double r_t = SYN_R + 1.0e6;
    /* root: V^2 = mu (2/R - 2/(R + r_t)) */
    double v_root = sqrt(SYN_MU * (2.0 / SYN_R - 2.0 / (SYN_R + r_t)));
    double x_root = (4800.0 - v_root) / 0.002;
    const double guesses[] = {0.0, 2.0e5, 5.0e5, 9.9e5};
    for (int k = 0; k < 4; k++) {
        fnpag_solver_t s;
        fnpag_solver_start(&s, guesses[k], 0.0, 1.0e6, 5.0e4, 1e-4, 0.0, 40u);
        bool more = true;
        while (more) {
            more = fnpag_solver_feed(&s, syn_f(fnpag_solver_x(&s), r_t));
        }
        print_message("guess %.0f: root %.2f (analytic %.2f) after %u evaluations, f %.2e\n",
                      guesses[k], s.root, x_root, s.n, syn_f(s.root, r_t));
        assert_true(s.converged);
        assert_true(fabs(syn_f(s.root, r_t)) < 1e-4);
        assert_true(fabs(s.root - x_root) < 20.0);
        assert_true(s.n <= 14u);
    }
    /* no root inside [lo, hi]: the search ends at the bound it marches to */
    fnpag_solver_t s;
    fnpag_solver_start(&s, 1.0e5, 0.0, 2.0e5, 5.0e4, 1e-4, 0.0, 40u);
    bool more = true;
    while (more) {
        more = fnpag_solver_feed(&s, syn_f(fnpag_solver_x(&s), r_t));
    }
    assert_false(s.bracketed);
    assert_true(s.root == 2.0e5);
    /* the per-call bound: at most n_max evaluations */
    fnpag_solver_start(&s, 0.0, 0.0, 1.0e6, 5.0e4, 1e-12, 0.0, 3u);
    more = true;
    while (more) {
        more = fnpag_solver_feed(&s, syn_f(fnpag_solver_x(&s), r_t));
    }
    assert_int_equal(s.n, 3);
    /* a knife edge (a step of f at 3.3e5, |f| < tol never met): it stops once the bracket is
     * narrower than x_tol, the edge inside it, well before n_max */
    fnpag_solver_start(&s, 1.0e5, 0.0, 1.0e6, 5.0e4, 1e-3, 1.0e3, 40u);
    more = true;
    while (more) {
        more = fnpag_solver_feed(&s, fnpag_solver_x(&s) < 3.3e5 ? -0.5 : 0.5);
    }
    print_message("knife edge: root %.1f after %u evaluations, bracket [%.1f, %.1f]\n", s.root, s.n,
                  s.x_a, s.x_b);
    assert_true(s.bracketed && !s.converged);
    assert_true(fabs(s.x_b - s.x_a) < 1.0e3);
    assert_true(fmin(s.x_a, s.x_b) < 3.3e5 && fmax(s.x_a, s.x_b) >= 3.3e5);
    assert_true(fabs(s.root - 3.3e5) < 1.0e3);
    assert_true(s.n < 40u);
}

/* The density scale factor: the sensed drag of an atmosphere k times the table's gives k at
 * the first sample, then the first-order filter; below start_decel nothing is used. */
static void test_density_factor(void **state)
{
    (void)state;
    planet_t p;
    edl_test_load_planet("mars", &p);
    fnpag_config_t c = table_of(&p);
    ellipsoid_t ell = planet_ellipsoid(&p);
    fnpag_state_t st;
    assert_int_equal(fnpag_init(&st, &c, &ell, p.omega_radps, 1.0), 0);
    vec3_t r = {p.eq_radius_m + 50000.0, 0.0, 0.0}, v = {0.0, 5000.0, 0.0};
    vec3_t v_rel = {0.0, 5000.0 - p.omega_radps * r.x, 0.0};
    double alt_m = 50000.0;
    double k_true = 1.3;
    double rho = k_true * fnpag_density(&c, alt_m);
    double drag = rho * v_rel.y * v_rel.y / (2.0 * c.beta_kgm2);
    vec3_t a = {0.0, -drag, 0.0};
    assert_true(fnpag_density_update(&st, r, v, a, alt_m));
    assert_true(fabs(st.k_rho - k_true) < 1e-12);
    vec3_t a_low = {0.0, -drag * 0.5, 0.0}; /* k 0.65: filtered half-way with gain 0.5 */
    double k_prev = st.k_rho;
    assert_true(fnpag_density_update(&st, r, v, a_low, alt_m));
    assert_true(fabs(st.k_rho - (k_prev + 0.5 * (0.5 * k_true - k_prev))) < 1e-12);
    vec3_t a_tiny = {0.0, -0.001, 0.0};
    k_prev = st.k_rho;
    assert_false(fnpag_density_update(&st, r, v, a_tiny, alt_m));
    assert_true(st.k_rho == k_prev);
}

/* The predictor's gravity against the plant's zonal field (plant/gravity/gravity.c) on
 * Neptune, J2..J4 referred to the equatorial radius: equal to rounding at several latitudes. */
static void test_zonal_gravity(void **state)
{
    (void)state;
    planet_t p;
    edl_test_load_planet("neptune", &p);
    fnpag_models_t m = {table_of(&p), planet_ellipsoid(&p), 0.0};
    double j[5] = {0};
    for (int n = 2; n <= 4; n++) {
        double ref = p.j_ref_radius_m[n] > 0.0 ? p.j_ref_radius_m[n] : p.eq_radius_m;
        j[n] = p.j_coeff[n] * pow(ref / p.eq_radius_m, (double)n);
    }
    assert_true(fabs(j[4]) > 0.0);
    m.cfg.j2 = j[2];
    m.cfg.j3 = j[3];
    m.cfg.j4 = j[4];
    vec3_t v = {0.0, 0.0, 0.0};
    const double lat_deg[] = {-70.0, -20.0, 0.0, 35.0, 80.0};
    for (int k = 0; k < 5; k++) {
        double lat = lat_deg[k] * DYN_TEST_DEG2RAD, rad = p.eq_radius_m + 300e3;
        vec3_t r = {rad * cos(lat) * 0.6, rad * cos(lat) * 0.8, rad * sin(lat)};
        vec3_t a = fnpag_accel(&m, r, v, 0.0, 0.0, 0.0, NULL);
        vec3_t g = gravity_accel_pci(GRAVITY_ZONAL, &p, r);
        assert_true(vec3_norm(vec3_sub(a, g)) < 1e-13 * vec3_norm(g));
    }
    m.cfg.j4 = 0.0; /* the J4 term is seen: ~1e-5 of g there */
    vec3_t r = {p.eq_radius_m + 300e3, 0.0, 0.0};
    vec3_t d = vec3_sub(fnpag_accel(&m, r, v, 0.0, 0.0, 0.0, NULL),
                        gravity_accel_pci(GRAVITY_ZONAL, &p, r));
    assert_true(vec3_norm(d) > 1e-7 * vec3_norm(gravity_accel_pci(GRAVITY_ZONAL, &p, r)));
}

/* The slow (bias) density factor: the first sample, then its own filter; the L/D estimate: the
 * sensed lift over the sensed drag, filtered with its gain, clamped to [1/2, 2] x nominal. */
static void test_bias_and_lift_drag(void **state)
{
    (void)state;
    planet_t p;
    edl_test_load_planet("mars", &p);
    fnpag_config_t c = table_of(&p);
    c.density_bias_gain = 0.25;
    c.lift_drag_gain = 0.5;
    ellipsoid_t ell = planet_ellipsoid(&p);
    fnpag_state_t st;
    assert_int_equal(fnpag_init(&st, &c, &ell, p.omega_radps, 1.0), 0);
    assert_true(st.k_bias == 1.0 && st.lift_drag == c.lift_drag);
    vec3_t r = {p.eq_radius_m + 50000.0, 0.0, 0.0}, v = {0.0, 5000.0, 0.0};
    double v_rel = 5000.0 - p.omega_radps * r.x;
    double k_true = 1.6, alt_m = 50000.0;
    double drag = k_true * fnpag_density(&c, alt_m) * v_rel * v_rel / (2.0 * c.beta_kgm2);
    double ld_true = 0.9 * c.lift_drag; /* lift up (+x) and to the side (+z) */
    vec3_t a = {0.6 * ld_true * drag, -drag, 0.8 * ld_true * drag};
    assert_true(fnpag_density_update(&st, r, v, a, alt_m));
    assert_true(fabs(st.k_bias - k_true) < 1e-12); /* the first sample */
    assert_true(fabs(st.lift_drag - (c.lift_drag + 0.5 * (ld_true - c.lift_drag))) < 1e-12);
    vec3_t a_half = {0.6 * ld_true * 0.5 * drag, -0.5 * drag, 0.8 * ld_true * 0.5 * drag};
    assert_true(fnpag_density_update(&st, r, v, a_half, alt_m)); /* k 0.8: a quarter of the way */
    assert_true(fabs(st.k_bias - (k_true + 0.25 * (0.5 * k_true - k_true))) < 1e-12);
    vec3_t a_big = {10.0 * drag, -drag, 0.0}; /* L/D 10: clamped to twice the nominal */
    double ld_prev = st.lift_drag;
    assert_true(fnpag_density_update(&st, r, v, a_big, alt_m));
    assert_true(fabs(st.lift_drag - (ld_prev + 0.5 * (2.0 * c.lift_drag - ld_prev))) < 1e-12);
}

/* The fading memory of the density factor in the predictor: held (density_memory_s = 0) it is
 * the factor itself; with a memory the apoapsis lies between those of the factor held and of
 * the bias held, nearer the bias the shorter the memory; the L/D flown is the profile's. */
static void test_density_memory(void **state)
{
    (void)state;
    planet_t p;
    edl_test_load_planet("mars", &p);
    fnpag_models_t m = {table_of(&p), planet_ellipsoid(&p), p.omega_radps};
    m.cfg.start_decel_mps2 = 1e-12;
    vec3_t r0, v0;
    assert_int_equal(initial_state_build(&m.ell, m.omega_radps, &ENTRY, &r0, &v0), 0);
    double mag = 60.0 * DYN_TEST_DEG2RAD;
    fnpag_profile_t held = {INFINITY, mag, mag, mag, 1.0, 1.3, 1.3, m.cfg.lift_drag};
    fnpag_profile_t bias = held;
    bias.k_rho = 1.0;
    bias.k_bias = 1.0;
    fnpag_profile_t fading = held;
    fading.k_bias = 1.0;
    double apo_held = fnpag_predict(&m, r0, v0, &held).apo_radius_m;
    double apo_bias = fnpag_predict(&m, r0, v0, &bias).apo_radius_m;
    assert_true(fnpag_predict(&m, r0, v0, &fading).apo_radius_m == apo_held);
    assert_true(apo_held < apo_bias - 100e3); /* 30 % more drag: a lower apoapsis */
    m.cfg.density_memory_s = 60.0;
    double apo_60 = fnpag_predict(&m, r0, v0, &fading).apo_radius_m;
    m.cfg.density_memory_s = 10.0;
    double apo_10 = fnpag_predict(&m, r0, v0, &fading).apo_radius_m;
    m.cfg.density_memory_s = 1e-3; /* the factor flies the first step only, at 125 km */
    double apo_0 = fnpag_predict(&m, r0, v0, &fading).apo_radius_m;
    assert_true(apo_held < apo_60 && apo_60 < apo_10 && apo_10 < apo_0);
    assert_true(fabs(apo_0 - apo_bias) < 1e-4 * apo_bias);
    m.cfg.density_memory_s = 0.0;
    fnpag_profile_t more_lift = held;
    more_lift.lift_drag = 1.2 * m.cfg.lift_drag; /* more lift up at 60 deg: a higher apoapsis */
    assert_true(fnpag_predict(&m, r0, v0, &more_lift).apo_radius_m > apo_held + 10e3);
}

/* Final-phase bank solved from the entry state (start of the final phase, the density factor
 * 1), after at most five guidance calls; its corrector function in *err. */
static double final_bank(const planet_t *p, const fnpag_config_t *c, double *err)
{
    ellipsoid_t ell = planet_ellipsoid(p);
    fnpag_state_t st;
    assert_int_equal(fnpag_init(&st, c, &ell, p->omega_radps, 1.0), 0);
    st.phase = (uint32_t)FNPAG_PHASE_FINAL;
    st.k_valid = true;
    st.bank_final_rad = 100.0 * DYN_TEST_DEG2RAD;
    st.bank_model_rad = st.bank_final_rad;
    vec3_t r0, v0, no_drag = {0.0, 0.0, 0.0};
    assert_int_equal(initial_state_build(&ell, p->omega_radps, &ENTRY, &r0, &v0), 0);
    fnpag_output_t o = {0};
    for (int i = 0; i < 5 && !(fabs(o.pred_err) < c->tol && i > 0); i++) {
        fnpag_step(&st, r0, v0, no_drag, EXIT_M, &o);
        assert_int_equal(o.phase, FNPAG_PHASE_FINAL);
    }
    *err = o.pred_err;
    return st.bank_final_rad;
}

/* The final-phase reserve: the bank solved to the target (|f| < tol) with the profile x, then
 * x - R(x) for the second half of the energy left. With the knee at 0 (R = 30 deg x / 165 deg)
 * it lies above the constant bank's solution (less lift down later: more now), by less than R;
 * with the knee above every bank the corrector tries it is the constant bank's solution bit for
 * bit; a reserve steeper than the bank (R' > 1) is refused by the check. */
static void test_final_reserve(void **state)
{
    (void)state;
    planet_t p;
    edl_test_load_planet("mars", &p);
    fnpag_config_t c = table_of(&p);
    double err = 1.0;
    double x_const = final_bank(&p, &c, &err);
    assert_true(fabs(err) < c.tol);
    c.final_reserve_rad = 30.0 * DYN_TEST_DEG2RAD;
    c.final_reserve_frac = 0.5;
    double x_res = final_bank(&p, &c, &err);
    assert_true(fabs(err) < c.tol);
    /* measured 50.9 deg constant, 52.7 with the reserve */
    assert_true(x_res > x_const + 0.9 * DYN_TEST_DEG2RAD);
    assert_true(x_res < x_const + 3.6 * DYN_TEST_DEG2RAD); /* R(x_res) itself is 9.6 deg */
    c.final_reserve_knee_rad = c.bank_d_rad - c.final_reserve_rad - 1e-6;
    assert_true(final_bank(&p, &c, &err) == x_const);
    fsw_core_config_t core = {100000000, 10u, 10u, p.eq_radius_m, p.polar_radius_m, 0.0, 9.80665};
    assert_int_equal(fnpag_config_check(&c, &core), -1);
    c.final_reserve_knee_rad += 2e-6;
    assert_int_equal(fnpag_config_check(&c, &core), FNPAG_F_FINAL_RESERVE_RAD);
}

static void test_config_check(void **state)
{
    (void)state;
    planet_t p;
    edl_test_load_planet("mars", &p);
    fnpag_config_t c = table_of(&p);
    fsw_core_config_t core = {100000000, 10u, 10u, p.eq_radius_m, p.polar_radius_m, 0.0, 9.80665};
    assert_int_equal(fnpag_config_check(&c, &core), -1);
    fnpag_config_t bad = c;
    bad.target_apo_radius_m = p.eq_radius_m - 1.0;
    assert_int_equal(fnpag_config_check(&bad, &core), FNPAG_F_TARGET_APO_RADIUS_M);
    bad = c;
    bad.max_time_s = 1501.0;
    assert_int_equal(fnpag_config_check(&bad, &core), FNPAG_F_MAX_TIME_S);
    bad = c;
    bad.atm_alt_m[3] = bad.atm_alt_m[2];
    assert_int_equal(fnpag_config_check(&bad, &core), FNPAG_F_ATM_ALT_M);
    fnpag_module_t m;
    assert_int_equal(fnpag_module_init(&m, &bad, &core), -1);
    assert_int_equal(fnpag_module_init(&m, &c, &core), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_predictor_reproduces_plant),
        cmocka_unit_test(test_corrector_synthetic),
        cmocka_unit_test(test_zonal_gravity),
        cmocka_unit_test(test_density_factor),
        cmocka_unit_test(test_bias_and_lift_drag),
        cmocka_unit_test(test_density_memory),
        cmocka_unit_test(test_final_reserve),
        cmocka_unit_test(test_config_check),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
