/* SPDX-License-Identifier: Apache-2.0
 * test_powered_descent.c - cmocka tests of the E-guidance powered descent
 * (fsw/guidance/powered_descent/powered_descent.h; Cherry 1964, D'Souza 1997): the linear
 * thrust-acceleration profile reaches the target state exactly in uniform gravity (closed form
 * and an independent RK4 of it); D'Souza's time to go against its 1-D closed forms and as the
 * stationary point of Gamma T + 1/2 int |a|^2 dt; the thrust clamps; the ignition test and its
 * backstop; a closed loop in uniform
 * gravity that must land on the target at the final velocity inside the throttle limits; the
 * block round trip and a refused value.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "fsw_partition.h"
#define EDL_TEST_WITH_FSW_CONFIG
#include "edl_test_support.h"
#include "gravity_turn.h"
#include "powered_descent.h"

#define DEG     (3.14159265358979323846 / 180.0)
#define G_MARS  3.7114    /* m/s^2 */
#define G0      9.80665   /* m/s^2, the Isp reference */
#define MARS_A  3396190.0 /* m, Mars equatorial radius (IAU 2015) */
#define MARS_B  3376200.0 /* m, polar */
#define T_MAX_N 2.0e6     /* 8 x 250 kN (scenarios/mars_human_npc_terminal.yaml) */
#define ISP_S   360.0

static vec3_t state_at(vec3_t r, vec3_t v, pd_profile_t p, vec3_t g, double t, vec3_t *v_out)
{
    vec3_t a0 = vec3_add(p.c0_mps2, g);
    *v_out = vec3_add(vec3_add(v, vec3_scale(a0, t)), vec3_scale(p.c1_mps3, 0.5 * t * t));
    return vec3_add(vec3_add(vec3_add(r, vec3_scale(v, t)), vec3_scale(a0, 0.5 * t * t)),
                    vec3_scale(p.c1_mps3, t * t * t / 6.0));
}

/* In uniform gravity the profile reaches (r_f, v_f) at T: the closed-form integral to 1e-9 m
 * and an RK4 of dr/dt = v, dv/dt = c0 + c1 t + g (exact for this cubic, up to rounding). */
static void test_profile_hits_target(void **state)
{
    (void)state;
    const vec3_t g = {0.0, 0.0, -G_MARS};
    const vec3_t r0[] = {{-10000.0, 300.0, 5300.0}, {0.0, 0.0, 1000.0}, {2500.0, -800.0, 40.0}};
    const vec3_t v0[] = {{600.0, 10.0, -140.0}, {0.0, 0.0, -80.0}, {-30.0, 20.0, 5.0}};
    const vec3_t rf = {12.0, -7.0, 0.0}, vf = {0.0, 0.0, -0.75};
    const double ts[] = {50.0, 20.0, 7.5};
    for (size_t i = 0; i < 3; i++) {
        pd_profile_t p = pd_profile(r0[i], v0[i], rf, vf, g, ts[i]);
        vec3_t v;
        vec3_t r = state_at(r0[i], v0[i], p, g, ts[i], &v);
        assert_true(vec3_norm(vec3_sub(r, rf)) < 1e-9 * (1.0 + vec3_norm(r0[i])));
        assert_true(vec3_norm(vec3_sub(v, vf)) < 1e-11 * (1.0 + vec3_norm(v0[i])));
        vec3_t x = r0[i], u = v0[i];
        const int n = 2000;
        double h = ts[i] / n;
        for (int k = 0; k < n; k++) {
            double t = k * h;
            vec3_t a1 = vec3_add(vec3_add(p.c0_mps2, vec3_scale(p.c1_mps3, t)), g);
            vec3_t a2 = vec3_add(vec3_add(p.c0_mps2, vec3_scale(p.c1_mps3, t + 0.5 * h)), g);
            vec3_t a4 = vec3_add(vec3_add(p.c0_mps2, vec3_scale(p.c1_mps3, t + h)), g);
            /* RK4 for x'' = a(t): k1v = a1, k2v = k3v = a2, k4v = a4 */
            vec3_t dx = vec3_add(vec3_scale(u, h),
                                 vec3_scale(vec3_add(a1, vec3_scale(a2, 2.0)), h * h / 6.0));
            x = vec3_add(x, dx);
            u = vec3_add(u, vec3_scale(vec3_add(vec3_add(a1, a4), vec3_scale(a2, 4.0)), h / 6.0));
        }
        assert_true(vec3_norm(vec3_sub(x, rf)) < 1e-6);
        assert_true(vec3_norm(vec3_sub(u, vf)) < 1e-9);
    }
}

/* Time to go: 1-D closed forms (v = v_f: k T^4 = 18 dr^2; r = r_f: k T^2 = 2 dv^2), a root of
 * the quartic that is its largest (positive just beyond it), in few Newton steps. */
static void test_time_to_go(void **state)
{
    (void)state;
    uint32_t it = 0u;
    double k = 20.0 + 0.5 * G_MARS * G_MARS;
    vec3_t z = {0.0, 0.0, 0.0}, dr = {0.0, 0.0, 1500.0}, dv = {0.0, 0.0, -60.0};
    double t1 = pd_time_to_go(dr, z, k, &it);
    assert_true(fabs(t1 - pow(18.0 * 1500.0 * 1500.0 / k, 0.25)) < 1e-10 * t1 && it < 20u);
    double t2 = pd_time_to_go(z, dv, k, &it);
    assert_true(fabs(t2 - sqrt(2.0 * 60.0 * 60.0 / k)) < 1e-10 * t2 && it < 20u);
    assert_true(pd_time_to_go(z, z, k, &it) == 0.0);
    vec3_t r3 = {-11000.0, 200.0, 5300.0}, v3 = {620.0, 5.0, -140.0};
    double t3 = pd_time_to_go(r3, v3, k, &it);
    double a = 2.0 * vec3_dot(v3, v3), b = 12.0 * vec3_dot(v3, r3), c = 18.0 * vec3_dot(r3, r3);
    double f = ((k * t3 * t3 - a) * t3 - b) * t3 - c;
    assert_true(fabs(f) < 1e-9 * c && it < 20u);
    for (double s = 1.001; s < 10.0; s *= 1.5) {
        double t = s * t3;
        assert_true(((k * t * t - a) * t - b) * t - c > 0.0);
    }
    print_message("tgo %.4f s in %u Newton steps\n", t3, it);
}

/* Cost of the profile reaching (0, 0) from (r, v) in T: Gamma T + 1/2 int_0^T |c0 + c1 t|^2
 * dt, with the thrust acceleration only (D'Souza's cost). */
static double cost(vec3_t r, vec3_t v, vec3_t g, double gamma, double t)
{
    vec3_t zero = {0.0, 0.0, 0.0};
    pd_profile_t p = pd_profile(r, v, zero, zero, g, t);
    double c00 = vec3_dot(p.c0_mps2, p.c0_mps2), c01 = vec3_dot(p.c0_mps2, p.c1_mps3);
    double c11 = vec3_dot(p.c1_mps3, p.c1_mps3);
    return gamma * t + 0.5 * (c00 * t + c01 * t * t + c11 * t * t * t / 3.0);
}

/* D'Souza's root is where the cost is stationary in T (independent of the quartic): the
 * central difference of the cost at the root is zero to the difference's own error. */
static void test_time_to_go_optimal(void **state)
{
    (void)state;
    const vec3_t g = {0.0, 0.0, -G_MARS};
    const vec3_t rs[] = {{-11000.0, 200.0, 5300.0}, {300.0, 0.0, 800.0}, {0.0, 50.0, 200.0}};
    const vec3_t vs[] = {{620.0, 5.0, -140.0}, {-20.0, 0.0, -60.0}, {0.0, 0.0, -10.0}};
    const double gammas[] = {0.0, 20.0, 400.0};
    for (size_t i = 0; i < 3; i++) {
        for (size_t j = 0; j < 3; j++) {
            double k = gammas[j] + 0.5 * G_MARS * G_MARS;
            double t = pd_time_to_go(rs[i], vs[i], k, NULL), h = 1e-3 * t;
            double d = (cost(rs[i], vs[i], g, gammas[j], t + h) -
                        cost(rs[i], vs[i], g, gammas[j], t - h)) /
                       (2.0 * h);
            double scale = cost(rs[i], vs[i], g, gammas[j], t) / t;
            assert_true(fabs(d) < 1e-5 * scale);
            assert_true(cost(rs[i], vs[i], g, gammas[j], 0.8 * t) >
                        cost(rs[i], vs[i], g, gammas[j], t));
            assert_true(cost(rs[i], vs[i], g, gammas[j], 1.25 * t) >
                        cost(rs[i], vs[i], g, gammas[j], t));
        }
    }
}

static powered_descent_config_t config(void)
{
    powered_descent_config_t c;
    memset(&c, 0, sizeof c);
    c.target_lat_rad = 0.30356 * DEG;
    c.target_lon_rad = 22.4 * DEG;
    c.target_alt_m = 0.0;
    c.final_descent_mps = 0.75;
    c.g_mps2 = G_MARS;
    c.time_weight_m2ps4 = 100.0;
    c.tgo_min_s = 4.0;
    c.ignition_fraction = 0.7;
    c.arm_altitude_m = 1.0e6;
    c.min_thrust_n = 0.05 * T_MAX_N;
    c.max_thrust_n = T_MAX_N;
    return c;
}

/* The navigated state the law reads, at pcpf position r and velocity v (no rotation). */
static nav_state_t nav_at(const ellipsoid_t *e, vec3_t r, vec3_t v, double mass_kg)
{
    nav_state_t n;
    memset(&n, 0, sizeof n);
    n.pos_pcpf_m = n.pos_pci_m = r;
    n.vel_pcpf_mps = n.vel_pci_mps = v;
    assert_int_equal(geodesy_from_pcpf(e, r, &n.geodetic), GEODESY_OK);
    vec3_t up =
        vec3_make(cos(n.geodetic.lat_rad) * cos(n.geodetic.lon_rad),
                  cos(n.geodetic.lat_rad) * sin(n.geodetic.lon_rad), sin(n.geodetic.lat_rad));
    n.altitude_rate_mps = vec3_dot(v, up);
    n.velocity_mps = vec3_norm(v);
    n.mass_kg = mass_kg;
    return n;
}

/* The thrust command at the state r, v: its direction must be that of c0 at the law's tgo. */
static pd_output_t command_at(const powered_descent_config_t *c, vec3_t r, vec3_t v)
{
    ellipsoid_t e = {MARS_A, MARS_B};
    pd_state_t st;
    assert_int_equal(pd_init(&st, c, &e), 0);
    pd_output_t o;
    nav_state_t n = nav_at(&e, r, v, 60000.0);
    pd_step(&st, &n, 0.0, &o);
    assert_true(o.mode == PD_BURN && o.engine_on);
    pd_profile_t p = pd_profile(r, v, st.target_pcpf_m, vec3_scale(st.up, -c->final_descent_mps),
                                vec3_scale(st.up, -c->g_mps2), o.tgo_s);
    vec3_t d = vec3_make(o.thrust_dir_pcpf[0], o.thrust_dir_pcpf[1], o.thrust_dir_pcpf[2]);
    assert_true(vec3_norm(vec3_sub(d, vec3_unit(p.c0_mps2))) < 1e-12);
    assert_true(fabs(o.accel_req_mps2 - vec3_norm(p.c0_mps2)) < 1e-12 * o.accel_req_mps2);
    return o;
}

/* Thrust limits, direction kept: 600 m/s, 1 km short of the target at 1 km height. With a
 * heavy time weight the law asks for far more than 2 MN and gets throttle 1; with a weight of
 * 20 m^2/s^4 it asks for about 0.96 MN, which a 90 % minimum thrust raises to throttle 0.9. */
static void test_thrust_clamp(void **state)
{
    (void)state;
    powered_descent_config_t c = config();
    ellipsoid_t e = {MARS_A, MARS_B};
    pd_state_t st;
    assert_int_equal(pd_init(&st, &c, &e), 0);
    vec3_t east = {-sin(c.target_lon_rad), cos(c.target_lon_rad), 0.0};
    vec3_t r =
        vec3_add(vec3_add(st.target_pcpf_m, vec3_scale(st.up, 1000.0)), vec3_scale(east, -1000.0));
    vec3_t v = vec3_add(vec3_scale(east, 600.0), vec3_scale(st.up, -100.0));
    c.time_weight_m2ps4 = 1.0e5;
    pd_output_t o = command_at(&c, r, v);
    assert_true(o.accel_req_mps2 * 60000.0 > 5.0 * T_MAX_N && o.throttle == 1.0);
    assert_true(fabs(o.accel_cmd_mps2 - T_MAX_N / 60000.0) < 1e-12);
    c = config();
    c.time_weight_m2ps4 = 20.0;
    c.ignition_fraction = 0.1;
    c.min_thrust_n = 0.9 * T_MAX_N;
    o = command_at(&c, r, v);
    assert_true(o.accel_req_mps2 * 60000.0 < 0.9 * T_MAX_N && o.throttle == 0.9);
    assert_true(fabs(o.accel_cmd_mps2 - 0.9 * T_MAX_N / 60000.0) < 1e-12);
}

/* Ignition: 30 km short of the target, 500 m/s at -20 deg, the law asks for less than 70 % of
 * the maximum thrust. At 6 km it waits; at 2 km, below the altitude a braking burn at 70 %
 * along -V loses (gt_predict, 2368 m here), the backstop lights the engines anyway; and
 * climbing, or above arm_altitude_m, never. */
static void test_ignition(void **state)
{
    (void)state;
    ellipsoid_t e = {MARS_A, MARS_B};
    powered_descent_config_t c = config();
    vec3_t east = {-sin(c.target_lon_rad), cos(c.target_lon_rad), 0.0};
    const double heights[] = {6000.0, 2000.0};
    const bool lit[] = {false, true};
    for (size_t i = 0; i < 2; i++) {
        pd_state_t st;
        assert_int_equal(pd_init(&st, &c, &e), 0);
        vec3_t r = vec3_add(vec3_add(st.target_pcpf_m, vec3_scale(st.up, heights[i])),
                            vec3_scale(east, -30000.0));
        vec3_t v = vec3_add(vec3_scale(east, 500.0 * cos(20.0 * DEG)),
                            vec3_scale(st.up, -500.0 * sin(20.0 * DEG)));
        nav_state_t n = nav_at(&e, r, v, 60000.0);
        n.fpa_rad = -20.0 * DEG;
        pd_output_t o;
        pd_step(&st, &n, 0.0, &o);
        gt_prediction_t b =
            gt_predict(500.0, 70.0 * DEG, 0.0, G_MARS, 0.7 * T_MAX_N / (60000.0 * G_MARS), 0.0);
        print_message("h %.0f m: law asks %.3f of the maximum, braking loss %.0f m, mode %d\n",
                      heights[i], o.accel_req_mps2 * 60000.0 / T_MAX_N, b.alt_loss_m, (int)o.mode);
        assert_true(o.accel_req_mps2 * 60000.0 < 0.7 * T_MAX_N);
        assert_true((o.mode == PD_BURN) == lit[i] && o.engine_on == lit[i]);
        assert_true((n.geodetic.alt_m <= b.alt_loss_m) == lit[i]);
        n.altitude_rate_mps = 1.0; /* climbing: not armed */
        assert_int_equal(pd_init(&st, &c, &e), 0);
        pd_step(&st, &n, 0.0, &o);
        assert_true(o.mode == PD_WAIT && !o.engine_on);
    }
}

/* Closed loop in the law's own uniform gravity (the target's vertical), thrust held over 20 ms
 * frames, mass flow T / (g0 Isp): ignition from coast, then touchdown on the target at the final
 * velocity, the throttle inside [0.05, 1] in every frame. */
static void test_closed_loop(void **state)
{
    (void)state;
    ellipsoid_t e = {MARS_A, MARS_B};
    powered_descent_config_t c = config();
    pd_state_t st;
    assert_int_equal(pd_init(&st, &c, &e), 0);
    vec3_t east = {-sin(c.target_lon_rad), cos(c.target_lon_rad), 0.0};
    vec3_t north = vec3_cross(st.up, east);
    vec3_t g = vec3_scale(st.up, -G_MARS);
    vec3_t r = vec3_add(vec3_add(st.target_pcpf_m, vec3_scale(st.up, 8000.0)),
                        vec3_add(vec3_scale(east, -20000.0), vec3_scale(north, -2000.0)));
    vec3_t v = vec3_add(vec3_add(vec3_scale(east, 640.0), vec3_scale(north, 40.0)),
                        vec3_scale(st.up, -150.0));
    double m = 62000.0, dt = 0.02, t_ign = -1.0, prop = 0.0;
    double thr_min = 1.0, thr_max = 0.0;
    pd_output_t o;
    int i;
    for (i = 0; i < 20000; i++) {
        nav_state_t n = nav_at(&e, r, v, m);
        if (vec3_dot(vec3_sub(r, st.target_pcpf_m), st.up) <= 0.0) {
            break;
        }
        pd_step(&st, &n, i * dt, &o);
        vec3_t a = g;
        if (o.engine_on) {
            if (t_ign < 0.0) {
                t_ign = i * dt;
            }
            thr_min = fmin(thr_min, o.throttle);
            thr_max = fmax(thr_max, o.throttle);
            double thrust = o.throttle * T_MAX_N;
            vec3_t d = vec3_make(o.thrust_dir_pcpf[0], o.thrust_dir_pcpf[1], o.thrust_dir_pcpf[2]);
            a = vec3_add(a, vec3_scale(d, thrust / m));
            double dm = thrust / (G0 * ISP_S) * dt;
            m -= dm;
            prop += dm;
        }
        r = vec3_add(r, vec3_add(vec3_scale(v, dt), vec3_scale(a, 0.5 * dt * dt)));
        v = vec3_add(v, vec3_scale(a, dt));
    }
    vec3_t dr = vec3_sub(r, st.target_pcpf_m);
    double miss = vec3_norm(vec3_sub(dr, vec3_scale(st.up, vec3_dot(dr, st.up))));
    double vz = vec3_dot(v, st.up), vh = vec3_norm(vec3_sub(v, vec3_scale(st.up, vz)));
    print_message("ignition %.2f s, touchdown %.2f s: miss %.3f m, vz %.3f m/s, vh %.4f m/s, "
                  "throttle %.3f-%.3f, propellant %.0f kg\n",
                  t_ign, i * dt, miss, vz, vh, thr_min, thr_max, prop);
    assert_true(t_ign > 0.0 && i < 20000);
    assert_true(thr_min >= 0.05 - 1e-12 && thr_max <= 1.0 + 1e-12);
    /* measured 0.039 m, -0.753 m/s, 0.019 m/s: the 20 ms hold of each command and the
     * ground reached in the hold after the frozen profile, not the profile (exact:
     * test_profile_hits_target) */
    assert_true(miss < 0.08);
    assert_true(fabs(vz + 0.75) < 0.02 && vh < 0.04);
}

/* The block round-trips the FSW table and min_thrust_n > max_thrust_n is refused. */
static void test_table_round_trip(void **state)
{
    (void)state;
    fsw_table_t t = edl_test_constant_bank_table(20000000, 5u, 0.0, 0.0);
    t.module[EDL_SLOT_TERMINAL] = EDL_MODULE_POWERED_DESCENT;
    t.terminal.powered_descent = config();
    assert_int_equal(fsw_table_check(&t).code, FSW_TABLE_OK);
    fsw_table_t d;
    edl_test_table_round_trip(&t, &d);
    assert_memory_equal(&t.terminal.powered_descent, &d.terminal.powered_descent,
                        sizeof t.terminal.powered_descent);
    t.terminal.powered_descent.min_thrust_n = 3.0e6;
    fsw_table_status_t s = fsw_table_check(&t);
    assert_int_not_equal(s.code, FSW_TABLE_OK);
    assert_int_equal(s.block_id, EDL_MODULE_POWERED_DESCENT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_profile_hits_target),
        cmocka_unit_test(test_time_to_go),
        cmocka_unit_test(test_time_to_go_optimal),
        cmocka_unit_test(test_thrust_clamp),
        cmocka_unit_test(test_ignition),
        cmocka_unit_test(test_closed_loop),
        cmocka_unit_test(test_table_round_trip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
