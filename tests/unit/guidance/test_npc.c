/* SPDX-License-Identifier: Apache-2.0
 *
 * NPC guidance (fsw/guidance/npc): the predictor against the plant's own dynamics when the
 * FSW-side models equal the plant's (sphere, point gravity, no rotation, exponential
 * atmosphere, constant C_L/C_D) and against two-body invariants in vacuum; the secant
 * corrector on synthetic miss functions; the estimators on synthetic sensed accelerations
 * with a known density scale and L/D; the reversal rule on constructed crossranges.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>

#define EDL_TEST_WITH_PLANET
#define EDL_TEST_WITH_FSW_CONFIG
#include "edl_test_support.h"

#include "dyn_test_util.h"
#include "initial_state.h"
#include "fsw_partition.h"
#include "npc.h"

#define RHO0   0.0158  /* Mars-like surface density, kg/m^3 */
#define H_M    11100.0 /* scale height */
#define CD     1.45
#define CL     0.348
#define AREA   15.588
#define MASS   3300.0
#define DALT_M 15000.0

#define ATMOS_ROWS (sizeof((npc_config_t *)0)->atm_alt_m / sizeof(float))

/* Table whose models equal the plant set up in plant_env(). */
static npc_config_t sphere_table(const planet_t *p)
{
    npc_config_t c = {0};
    c.gre_m = p->eq_radius_m;
    c.grp_m = p->eq_radius_m;
    c.gmu_m3s2 = p->gm_m3s2;
    c.ggo_mps2 = 9.80665;
    c.mass_kg = MASS;
    c.gsref_m2 = AREA;
    c.seg1_accel_g = 1.25;
    c.seg3_velocity_mps = 0.0;
    c.bank_min_rad = 0.0;
    c.bank_max_rad = DYN_TEST_PI;
    c.dalt_m = DALT_M;
    c.step_s = 1.0;
    c.trust_rad = 0.2;
    c.est_gain = 1.0;
    c.est_min = 0.1;
    c.est_max = 10.0;
    c.pseudo_ctrl_pc = -1;
    c.iter_max = 4u;
    c.bank_sign_init = 1;
    c.n_mach = 2u;
    c.mach[0] = 0.0f;
    c.mach[1] = 50.0f;
    for (int i = 0; i < 2; i++) {
        c.cdt[i] = (float)CD;
        c.clt[i] = (float)CL;
    }
    c.n_atmos = ATMOS_ROWS;
    for (uint32_t i = 0u; i < ATMOS_ROWS; i++) {
        double h = 10000.0 * (double)i;
        c.atm_alt_m[i] = (float)h;
        c.atm_ln_rho[i] = (float)(log(RHO0) - h / H_M);
        c.atm_sound_mps[i] = 230.0f;
    }
    return c;
}

static void sphere_planet(planet_t *p)
{
    edl_test_load_planet("mars", p);
    p->polar_radius_m = p->eq_radius_m;
    for (int n = 0; n <= PLANET_J_MAX; ++n) {
        p->j_coeff[n] = 0.0;
    }
}

/* The plant flown at constant bank to DALT_M: geocentric lat/lon, speed at the crossing. */
static void plant_fly(const planet_t *p, double bank_rad, double *lat, double *lon, double *v)
{
    atmos_model_t atmos;
    aero_model_t aero;
    dyn_env_t env;
    dyn_test_vacuum_env(&env, p, GRAVITY_POINT, &atmos, &aero);
    dyn_test_exponential_atmos(&atmos, RHO0, H_M);
    aero_init_constant(&aero, AERO_CONSTANT_CDCL, CD, CL);
    env.ref_area_m2 = AREA;
    initial_conditions_t ic = {
        INITIAL_FRAME_RELATIVE, 125000.0, -0.07, 2.21, 5900.0, -14.0 * DYN_TEST_DEG2RAD,
        93.0 * DYN_TEST_DEG2RAD};
    dyn_state_t s = {.mass_kg = MASS};
    assert_int_equal(initial_state_build(&env.ellipsoid, 0.0, &ic, &s.r_m, &s.v_mps), 0);
    const dyn_controls_t u = {.bank_rad = bank_rad};
    dyn_aux_t aux;
    int64_t t_ns = 0;
    const int64_t step = 10000000; /* 10 ms */
    dyn_state_t prev = s;
    double h_prev = 125000.0;
    for (int i = 0; i < 100000; i++) {
        prev = s;
        assert_int_equal(dyn_rk4_step(&env, NULL, t_ns, step, &u, &s, &aux), 0);
        t_ns += step;
        double h = vec3_norm(s.r_m) - p->eq_radius_m;
        if (h <= DALT_M) {
            double f = (h_prev - DALT_M) / (h_prev - h);
            vec3_t r = vec3_add(prev.r_m, vec3_scale(vec3_sub(s.r_m, prev.r_m), f));
            vec3_t vv = vec3_add(prev.v_mps, vec3_scale(vec3_sub(s.v_mps, prev.v_mps), f));
            *lat = geodesy_geocentric_lat_rad(r);
            *lon = atan2(r.y, r.x);
            *v = vec3_norm(vv);
            return;
        }
        h_prev = h;
    }
    fail_msg("the plant did not reach the end altitude");
}

static npc_traj_t entry_traj(const planet_t *p)
{
    npc_traj_t x = {p->eq_radius_m + 125000.0, 2.21, -0.07, 5900.0, -14.0 * DYN_TEST_DEG2RAD,
                    93.0 * DYN_TEST_DEG2RAD,   0.0,  0.0};
    return x;
}

/* Predictor == plant (same models): end point within 30 m, speed within 0.1 m/s, for three
 * banks (lift up, 60 deg right, 120 deg left). */
static void test_predictor_reproduces_plant(void **state)
{
    (void)state;
    planet_t p;
    sphere_planet(&p);
    npc_config_t cfg = sphere_table(&p);
    npc_state_t st;
    assert_int_equal(npc_init(&st, &cfg, 1.0), 0);
    const double banks[] = {0.0, 60.0 * DYN_TEST_DEG2RAD, -120.0 * DYN_TEST_DEG2RAD};
    for (int k = 0; k < 3; k++) {
        double lat, lon, v;
        plant_fly(&p, banks[k], &lat, &lon, &v);
        npc_traj_t x = entry_traj(&p);
        npc_profile_t prof = {fabs(banks[k]), fabs(banks[k]), banks[k] < 0.0 ? -1.0 : 1.0, 1.0,
                              1.0};
        npc_prediction_t pr = npc_predict(&st, &x, &prof);
        assert_true(pr.reached);
        double d_m = p.eq_radius_m * hypot(pr.end.lat_rad - lat, (pr.end.lon_rad - lon) * cos(lat));
        print_message("bank %6.1f deg: predictor - plant end point %.2f m, speed %.4f m/s, %u "
                      "steps\n",
                      banks[k] / DYN_TEST_DEG2RAD, d_m, pr.end.v_mps - v, pr.steps);
        assert_true(d_m < 30.0);
        assert_true(fabs(pr.end.v_mps - v) < 0.1);
    }
}

/* Vacuum, point gravity: energy and angular momentum conserved by the RK4 predictor. */
static void test_predictor_two_body_invariants(void **state)
{
    (void)state;
    planet_t p;
    sphere_planet(&p);
    npc_config_t cfg = sphere_table(&p);
    for (uint32_t i = 0u; i < cfg.n_atmos; i++) {
        cfg.atm_ln_rho[i] = -75.0f;
    }
    cfg.dalt_m = 10000.0;
    npc_state_t st;
    assert_int_equal(npc_init(&st, &cfg, 1.0), 0);
    npc_traj_t x = entry_traj(&p);
    npc_profile_t prof = {0.0, 0.0, 1.0, 1.0, 1.0};
    npc_prediction_t pr = npc_predict(&st, &x, &prof);
    double e0 = 0.5 * x.v_mps * x.v_mps - cfg.gmu_m3s2 / x.r_m;
    double e1 = 0.5 * pr.end.v_mps * pr.end.v_mps - cfg.gmu_m3s2 / pr.end.r_m;
    double h0 = x.r_m * x.v_mps * cos(x.fpa_rad);
    double h1 = pr.end.r_m * pr.end.v_mps * cos(pr.end.fpa_rad);
    assert_true(fabs(e1 - e0) / fabs(e0) < 1e-6); /* the end point is interpolated linearly */
    assert_true(fabs(h1 - h0) / h0 < 1e-6);
    assert_true(fabs(pr.end.azi_rad - x.azi_rad) < 0.05); /* no lateral force, equatorial-ish */
}

/* Zonal gravity: J2 term of the radial component against the closed form at the pole. */
static void test_gravity_j2(void **state)
{
    (void)state;
    npc_config_t c = {0};
    c.gre_m = 3396190.0;
    c.gmu_m3s2 = 4.282837e13;
    c.gj2 = 1.96e-3;
    double r = 3.5e6;
    double q = c.gre_m / r;
    double want = c.gmu_m3s2 / (r * r) * (1.0 - 3.0 * c.gj2 * q * q); /* P2(1) = 1 */
    assert_true(fabs(npc_gravity_r(&c, r, DYN_TEST_PI / 2) - want) < 1e-12 * want);
    double eq = c.gmu_m3s2 / (r * r) * (1.0 + 1.5 * c.gj2 * q * q); /* P2(0) = -1/2 */
    assert_true(fabs(npc_gravity_r(&c, r, 0.0) - eq) < 1e-12 * eq);
}

/* Secant: a cubic with a known root converges to 1e-6 within 8 evaluations; the trust region
 * limits every step. */
static double cubic(double x)
{
    return (x - 0.7) * (1.0 + 0.5 * (x - 0.7) * (x - 0.7)) * 1e5;
}

static void test_secant_converges(void **state)
{
    (void)state;
    double x0 = 1.5, f0 = cubic(x0);
    double x1 = npc_secant_next(x0, f0, x0, f0, 0.2, 2.8, 0.1);
    assert_true(fabs(x1 - 1.4) < 1e-12); /* undefined secant: one trust step against f */
    int n = 2;
    while (fabs(cubic(x1)) > 1e-1 && n < 12) {
        double x2 = npc_secant_next(x0, f0, x1, cubic(x1), 0.2, 2.8, 0.3);
        assert_true(fabs(x2 - x1) <= 0.3 + 1e-12);
        x0 = x1;
        f0 = cubic(x1);
        x1 = x2;
        n++;
    }
    print_message("secant: root %.9f after %d evaluations\n", x1, n);
    assert_true(fabs(x1 - 0.7) < 1e-6);
    assert_true(n <= 8);
    /* bounds: a root outside [lo, hi] ends on the bound */
    assert_true(npc_secant_next(1.0, 10.0, 1.1, 5.0, 0.2, 1.2, 10.0) == 1.2);
}

/* Estimators: synthetic sensed acceleration for a density 1.3x the table and an L/D 0.9x the
 * table's; the filtered factors converge to those values (gain 0.2, 60 samples). */
static void test_estimators_recover_scale(void **state)
{
    (void)state;
    planet_t p;
    sphere_planet(&p);
    npc_config_t cfg = sphere_table(&p);
    cfg.est_gain = 0.2;
    cfg.est_accel_min_mps2 = 0.1;
    npc_state_t st;
    assert_int_equal(npc_init(&st, &cfg, 1.0), 0);
    const double h = 40000.0, v = 5000.0;
    double rho = 1.3 * RHO0 * exp(-h / H_M);
    double drag = 0.5 * rho * v * v * CD * AREA / MASS;
    double lift = 0.9 * drag * CL / CD;
    vec3_t vel = vec3_make(v * 0.6, v * 0.8, 0.0);
    vec3_t lift_dir = vec3_make(0.0, 0.0, 1.0);
    vec3_t a = vec3_add(vec3_scale(vel, -drag / v), vec3_scale(lift_dir, lift));
    for (int i = 0; i < 60; i++) {
        assert_true(npc_estimate(&st, h, vel, a, MASS));
    }
    assert_true(fabs(st.k_rho - 1.3) < 1e-4);
    assert_true(fabs(st.k_ld - 0.9) < 1e-4);
    /* bounds: a density 20x the table is clamped to est_max */
    vec3_t a20 = vec3_scale(a, 20.0 / 1.3);
    for (int i = 0; i < 200; i++) {
        (void)npc_estimate(&st, h, vel, a20, MASS);
    }
    assert_true(st.k_rho <= cfg.est_max);
    assert_true(st.k_rho > 9.99);
    /* below the acceleration threshold nothing is used */
    assert_false(npc_estimate(&st, h, vel, vec3_make(0.0, 0.0, 0.01), MASS));
}

/* Reversals on constructed crossrange predictions. */
static void test_reversal_logic(void **state)
{
    (void)state;
    const double corridor_rad = 1.0 * DYN_TEST_PI / 180.0; /* 1 deg */
    /* held +20 km, flipped -30 km: a reversal now overshoots: wait; the linear time is
     * 0.6 t_go */
    assert_false(npc_reversal_due(20000.0, -30000.0, 200000.0, corridor_rad));
    assert_true(fabs(npc_reversal_time(20000.0, -30000.0, 100.0) - 60.0) < 1e-9);
    /* flipped crossrange crossed to the held side: reverse now */
    assert_true(npc_reversal_due(20000.0, 500.0, 200000.0, corridor_rad));
    assert_true(npc_reversal_due(-20000.0, -500.0, 200000.0, corridor_rad));
    /* inside the corridor (tan 1 deg * 200 km = 3.5 km): no reversal */
    assert_false(npc_reversal_due(3000.0, 100.0, 200000.0, corridor_rad));
    /* a reversal that would make it worse is never commanded */
    assert_false(npc_reversal_due(20000.0, 25000.0, 200000.0, corridor_rad));
    /* no reversal time when both predictions are on the same side */
    assert_true(npc_reversal_time(20000.0, 5000.0, 100.0) < 0.0);
    /* constructed history: before the reversal the held prediction stays at +20 km while the
     * flipped one sweeps from -40 km up by 1 km a cycle; after it the held prediction is the
     * flipped one at the reversal (inside the corridor) and a further flip would send the
     * vehicle 40 km to the left: exactly one reversal, at the first cycle on the held side */
    int reversals = 0, at = -1;
    double held_after = 0.0;
    for (int k = 0; k <= 50; k++) {
        double held = reversals == 0 ? 20000.0 : held_after;
        double flip = reversals == 0 ? -40000.0 + 1000.0 * k : -40000.0;
        if (npc_reversal_due(held, flip, 200000.0, corridor_rad)) {
            held_after = flip;
            reversals++;
            at = at < 0 ? k : at;
        }
    }
    assert_int_equal(reversals, 1);
    assert_int_equal(at, 40);
}

/* A navigated sample on the equator, flying east at v with sensed drag accel_mps2. */
static double clampd_test(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

static nav_state_t equator_nav(const npc_config_t *c, double lon_rad, double alt_m, double v,
                               double accel_mps2)
{
    nav_config_t nc = {{c->gre_m, c->grp_m}, 9.80665};
    double r = c->gre_m + alt_m;
    fsw_sensors_t in = {0};
    in.pos_pci_m[0] = in.pos_pcpf_m[0] = r * cos(lon_rad);
    in.pos_pci_m[1] = in.pos_pcpf_m[1] = r * sin(lon_rad);
    in.vel_pci_mps[0] = in.vel_pcpf_mps[0] = -v * sin(lon_rad);
    in.vel_pci_mps[1] = in.vel_pcpf_mps[1] = v * cos(lon_rad);
    in.sensed_accel_pci_mps2[0] = accel_mps2 * sin(lon_rad);
    in.sensed_accel_pci_mps2[1] = -accel_mps2 * cos(lon_rad);
    in.mass_kg = MASS;
    nav_state_t nav;
    assert_int_equal(nav_step(&nc, &in, &nav), NAV_OK);
    return nav;
}

/* Segments: 1 (bank 0) until 1.25 g, then 2 with a solved bank inside the limits and at most
 * iter_max + 1 predictions; 3 below seg3_velocity; 4 at PC_DALT: the terminal alpha law,
 * engines and PC_ENG_MULT once the range is PC_ENG_START, latched on. */
static void test_segments(void **state)
{
    (void)state;
    planet_t p;
    sphere_planet(&p);
    npc_config_t c = sphere_table(&p);
    c.seg3_velocity_mps = 2000.0;
    c.bank_min_rad = 15.0 * DYN_TEST_DEG2RAD;
    c.bank_max_rad = 165.0 * DYN_TEST_DEG2RAD;
    c.bank_nominal_rad = 60.0 * DYN_TEST_DEG2RAD;
    c.target_lon_rad = 0.1; /* 340 km east */
    c.dalt_m = 10000.0;
    c.eng_start_m = 5000.0;
    c.rng_res_m = 2000.0;
    c.galpha_rad = 5.0 * DYN_TEST_DEG2RAD;
    c.eng_mult = 0.8;
    c.delzt_rad = 0.02;
    c.tol_m = 100.0;
    npc_state_t st;
    assert_int_equal(npc_init(&st, &c, 1.0), 0);
    npc_output_t o;
    nav_state_t nav = equator_nav(&c, 0.0, 60000.0, 5500.0, 5.0);
    npc_step(&st, &nav, &o);
    assert_int_equal(o.segment, 1u);
    assert_true(o.bank_cmd_rad == 0.0 && o.iterations == 0u);
    nav = equator_nav(&c, 0.001, 45000.0, 5400.0, 1.3 * 9.80665);
    npc_step(&st, &nav, &o);
    assert_int_equal(o.segment, 2u);
    assert_true(fabs(o.bank_cmd_rad) >= c.bank_min_rad && fabs(o.bank_cmd_rad) <= c.bank_max_rad);
    assert_true(o.iterations >= 2u && o.iterations <= c.iter_max + 1u);
    print_message("segment 2: bank %.2f deg, predicted miss %.1f m, %u predictions\n",
                  o.bank_cmd_rad / DYN_TEST_DEG2RAD, o.pred_miss_m, o.iterations);
    nav = equator_nav(&c, 0.05, 20000.0, 1900.0, 1.0 * 9.80665);
    npc_step(&st, &nav, &o);
    assert_int_equal(o.segment, 3u);
    /* terminal descent 3 km before the target, level flight: the flight path never meets the
     * ground, the vehicle is long and alpha goes to -PC_GALPHA (test_terminal_alpha: the law) */
    double lon = c.target_lon_rad - 3000.0 / p.eq_radius_m;
    nav = equator_nav(&c, lon, 9000.0, 500.0, 0.5 * 9.80665);
    npc_step(&st, &nav, &o);
    assert_int_equal(o.segment, 4u);
    assert_true(fabs(o.alpha_cmd_rad - (c.alpha_nom_rad - c.galpha_rad)) < 1e-12);
    assert_true(fabs(o.alpha_cmd_rad -
                     npc_terminal_alpha(&c, o.drange_m, o.alt_lan_m, nav.fpa_rad)) < 1e-15);
    assert_true(o.engine_on == 1u && o.throttle == 0.8);
    assert_true(fabs(o.trange_m - 3000.0) < 5.0);
    /* 6 km past it (range > PC_ENG_START): the engines stay lit */
    lon = c.target_lon_rad + 6000.0 / p.eq_radius_m;
    nav = equator_nav(&c, lon, 7000.0, 300.0, 0.5 * 9.80665);
    npc_step(&st, &nav, &o);
    assert_true(o.trange_m > c.eng_start_m && o.engine_on == 1u && o.throttle == 0.8);
}

/* Segment 4, the AOA required to reach the target: the flight path from h at gamma reaches the
 * ground at R_p = h / tan(-gamma); a vehicle short of the target (downrange > R_p) turns toward
 * more lift, one long of it toward less, proportionally inside PC_RNG_RES and clamped to
 * PC_GALPHA beyond; a nominal alpha below zero (a capsule) gains lift toward more negative
 * alpha. */
static void test_terminal_alpha(void **state)
{
    (void)state;
    planet_t p;
    sphere_planet(&p);
    npc_config_t c = sphere_table(&p);
    c.rng_res_m = 200.0;
    c.galpha_rad = 5.0 * DYN_TEST_DEG2RAD;
    c.alpha_nom_rad = 0.0;
    double fpa = -30.0 * DYN_TEST_DEG2RAD, h = 500.0, rp = h / tan(30.0 * DYN_TEST_DEG2RAD);
    assert_true(fabs(npc_terminal_range_error(3000.0, h, fpa) - (3000.0 - rp)) < 1e-9);
    /* 2134 m short: the full PC_GALPHA toward more lift, never beyond */
    assert_true(fabs(npc_terminal_alpha(&c, 3000.0, h, fpa) - c.galpha_rad) < 1e-15);
    assert_true(fabs(npc_terminal_alpha(&c, 1.0e6, h, fpa) - c.galpha_rad) < 1e-15);
    /* 100 m short, 50 m long: proportional inside PC_RNG_RES (+1/2, -1/4 of PC_GALPHA) */
    assert_true(fabs(npc_terminal_alpha(&c, rp + 100.0, h, fpa) - 0.5 * c.galpha_rad) < 1e-12);
    assert_true(fabs(npc_terminal_alpha(&c, rp - 50.0, h, fpa) + 0.25 * c.galpha_rad) < 1e-12);
    assert_true(fabs(npc_terminal_alpha(&c, rp, h, fpa)) < 1e-12); /* on target: nominal */
    /* long (1232 m), and climbing (never reaches the ground): -PC_GALPHA */
    assert_true(fabs(npc_terminal_alpha(&c, 500.0, 1000.0, fpa) + c.galpha_rad) < 1e-15);
    assert_true(fabs(npc_terminal_alpha(&c, 3000.0, h, 0.01) + c.galpha_rad) < 1e-15);
    /* more range short, more alpha (monotone up to the clamp) */
    double prev = -1.0;
    for (int i = 0; i <= 40; i++) {
        double a = npc_terminal_alpha(&c, rp - 250.0 + 12.5 * i, h, fpa);
        assert_true(a >= prev && fabs(a) <= c.galpha_rad + 1e-15);
        prev = a;
    }
    /* a capsule trimmed at -16 deg: short -> -21 deg (more |alpha|, more lift), long -> -11 */
    c.alpha_nom_rad = -16.0 * DYN_TEST_DEG2RAD;
    assert_true(fabs(npc_terminal_alpha(&c, 3000.0, h, fpa) + 21.0 * DYN_TEST_DEG2RAD) < 1e-12);
    assert_true(fabs(npc_terminal_alpha(&c, 500.0, 1000.0, fpa) + 11.0 * DYN_TEST_DEG2RAD) < 1e-12);
    /* PC_RNG_RES 0: no authority */
    c.rng_res_m = 0.0;
    assert_true(npc_terminal_alpha(&c, 3000.0, h, fpa) == c.alpha_nom_rad);
}

/* The NPC block round-trips the FSW table bit for bit (f64 scalars, f32 tables) and a bad
 * value is rejected by the table check. */
static void test_table_round_trip(void **state)
{
    (void)state;
    planet_t p;
    sphere_planet(&p);
    fsw_table_t t = edl_test_constant_bank_table(20000000, 5u, 0.0, 0.0);
    t.module[EDL_SLOT_GUIDANCE] = EDL_MODULE_NPC;
    npc_config_t *c = &t.guidance.npc;
    *c = sphere_table(&p);
    c->gj2 = 1.96e-3;
    c->dusttau = 0.3;
    c->n_eng = 1u;
    c->gtvac_n[0] = 2.0e6f;
    c->gispv_s[0] = 360.0f;
    c->bnkmode_pc = -2;
    assert_int_equal(fsw_table_check(&t).code, FSW_TABLE_OK);
    fsw_table_t d;
    edl_test_table_round_trip(&t, &d);
    const npc_config_t *e = &d.guidance.npc;
    assert_int_equal(d.module[EDL_SLOT_GUIDANCE], EDL_MODULE_NPC);
    assert_memory_equal(&c->gre_m, &e->gre_m, sizeof(double));
    assert_true(e->gj2 == c->gj2 && e->dusttau == c->dusttau);
    assert_memory_equal(c->atm_ln_rho, e->atm_ln_rho, sizeof c->atm_ln_rho);
    assert_memory_equal(c->cdt, e->cdt, sizeof c->cdt);
    assert_true(e->bnkmode_pc == -2 && e->n_eng == 1u && e->gtvac_n[0] == 2.0e6f);
    c->bank_min_rad = 2.0;
    c->bank_max_rad = 1.0;
    fsw_table_status_t s = fsw_table_check(&t);
    assert_int_equal(s.code, FSW_TABLE_E_RANGE);
    assert_int_equal(s.block_id, EDL_MODULE_NPC);
    t = d;
    c->atm_alt_m[3] = c->atm_alt_m[2]; /* altitude axis not increasing: the module's check */
    s = fsw_table_check(&t);
    assert_int_equal(s.code, FSW_TABLE_E_CHECK);
    assert_int_equal(s.field, NPC_F_ATM_ALT_M);
}

/* Outer loop (npc_outer) on a synthetic history: the vehicle 1 km short of the predicted range
 * at its energy (a range deficit) lowers the bank, d(cos) = K dR sin(phi) / slope exactly;
 * a 1 km surplus raises it; a 100 km deficit is held at outer_dcos_max; nothing outside
 * segments 2-3 or without a secant slope. The predictor's own history: energy decreasing,
 * distance flown lift up equal to the end point's great-circle distance (0.1 %). */
static void test_outer_loop(void **state)
{
    (void)state;
    planet_t p;
    sphere_planet(&p);
    npc_config_t c = sphere_table(&p);
    c.target_lon_rad = 0.1;
    c.bank_min_rad = 15.0 * DYN_TEST_DEG2RAD;
    c.bank_max_rad = 165.0 * DYN_TEST_DEG2RAD;
    c.outer_gain = 0.5;
    c.outer_dcos_max = 0.1;
    npc_state_t st;
    assert_int_equal(npc_init(&st, &c, 1.0), 0);
    nav_state_t nav = equator_nav(&c, 0.05, 30000.0, 3000.0, 2.0);
    const double r_go = c.gre_m * 0.05; /* downrange to go on the equator */
    const double e = npc_energy(&c, nav.radius_m, nav.velocity_mps);
    st.have_ref = true;
    st.ref = (geodetic_t){0.0, 0.0, 0.0};
    st.segment = 3u;
    st.bank_mag_rad = 60.0 * DYN_TEST_DEG2RAD;
    st.sign = -1.0;
    st.slope_m_per_rad = 50000.0;
    st.n_hist = 3u;
    const double eh[3] = {e + 2.0e5, e + 1.0e5, e - 3.0e5};
    const double sh[3] = {0.0, 40000.0, 200000.0}; /* s(e) = 80 km */
    for (int i = 0; i < 3; i++) {
        st.hist_energy_jpkg[i] = eh[i];
        st.hist_dist_m[i] = sh[i];
    }
    const double deficits[3] = {1000.0, -1000.0, 100000.0};
    for (int k = 0; k < 3; k++) {
        st.hist_drange0_m = r_go - deficits[k] + 80000.0;
        npc_output_t o = {0};
        o.bank_cmd_rad = -1.0; /* the cycle's command, replaced */
        npc_outer(&st, &nav, &o);
        double want = clampd_test(0.5 * deficits[k] * sin(st.bank_mag_rad) / 50000.0, -0.1, 0.1);
        print_message("deficit %8.0f m: error %.3f m, d(cos) %+.5f, bank %.3f deg\n", deficits[k],
                      o.outer_err_m, o.outer_dcos, o.bank_cmd_rad / DYN_TEST_DEG2RAD);
        assert_true(fabs(o.outer_err_m - deficits[k]) < 1.0);
        assert_true(fabs(o.outer_dcos - want) < 1e-6);
        assert_true(fabs(cos(o.bank_cmd_rad) - (0.5 + want)) < 1e-6);
        assert_true(o.bank_cmd_rad < 0.0); /* the sign is kept */
        assert_true((fabs(o.bank_cmd_rad) < st.bank_mag_rad) == (deficits[k] > 0.0));
    }
    npc_output_t o = {0};
    o.bank_cmd_rad = -1.0;
    st.slope_m_per_rad = 0.0;
    npc_outer(&st, &nav, &o);
    assert_true(o.bank_cmd_rad == -1.0 && o.outer_dcos == 0.0);
    st.slope_m_per_rad = 50000.0;
    st.segment = 4u;
    npc_outer(&st, &nav, &o);
    assert_true(o.bank_cmd_rad == -1.0 && o.outer_dcos == 0.0);
    /* the predictor's history, lift up: the ground track is a great circle */
    npc_traj_t x = entry_traj(&p);
    npc_profile_t prof = {0.0, 0.0, 1.0, 1.0, 1.0};
    npc_prediction_t pr = npc_predict(&st, &x, &prof);
    assert_true(pr.reached && pr.n_hist >= 2u && pr.n_hist <= FSW_NPC_HIST_MAX);
    for (uint32_t i = 1u; i < pr.n_hist; i++) {
        assert_true(pr.hist_energy_jpkg[i] < pr.hist_energy_jpkg[i - 1u]);
        assert_true(pr.hist_dist_m[i] > pr.hist_dist_m[i - 1u]);
    }
    double gc =
        c.gre_m * acos(sin(x.lat_rad) * sin(pr.end.lat_rad) +
                       cos(x.lat_rad) * cos(pr.end.lat_rad) * cos(pr.end.lon_rad - x.lon_rad));
    double s_end = pr.hist_dist_m[pr.n_hist - 1u];
    print_message("history: %u samples over %u steps, distance flown %.1f m, great circle %.1f m\n",
                  pr.n_hist, pr.steps, s_end, gc);
    assert_true(fabs(s_end - gc) < 1e-3 * gc);
    assert_true(fabs(pr.hist_energy_jpkg[pr.n_hist - 1u] -
                     npc_energy(&c, pr.end.r_m, pr.end.v_mps)) < 1e-6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_predictor_reproduces_plant),
        cmocka_unit_test(test_predictor_two_body_invariants),
        cmocka_unit_test(test_gravity_j2),
        cmocka_unit_test(test_secant_converges),
        cmocka_unit_test(test_estimators_recover_scale),
        cmocka_unit_test(test_reversal_logic),
        cmocka_unit_test(test_table_round_trip),
        cmocka_unit_test(test_segments),
        cmocka_unit_test(test_terminal_alpha),
        cmocka_unit_test(test_outer_loop),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
