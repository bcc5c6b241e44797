/* SPDX-License-Identifier: Apache-2.0
 * test_gravity_turn.c - cmocka tests of the gravity-turn guidance (report §5.2.3.1-3,
 * docs/guidance/theoretical.md, gravity turn): the predictor against the notes' constant-T/W
 * stopping formulas, against an independent fine RK4 integration of the flat-planet equations for a
 * non-zero target speed, and the linear profile against the vertical closed form; the execute-mode
 * throttle against the root of the notes' quadratic; and a closed loop on the flat planet that must
 * reach GT_HTARG at GT_VTARG with ETA <= 1.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "gravity_turn.h"

#define PI     3.14159265358979323846
#define G_MARS 3.7114 /* m/s^2, Mars surface gravity (IAU / JPL) */

/* Stopping (V_f = 0): closed forms of the notes, to 1e-10 relative (the bisection is not
 * involved for V_f = 0; only rounding). */
static void test_stop_formulas(void **state)
{
    (void)state;
    const double v0 = 480.0, g = G_MARS;
    const double psis[] = {0.3, 0.9, 1.4, 2.0};
    const double ns[] = {1.5, 2.5, 4.0};
    for (size_t i = 0; i < 4; i++) {
        for (size_t j = 0; j < 3; j++) {
            double psi = psis[i], n = ns[j], u0 = tan(psi / 2);
            gt_prediction_t p = gt_predict(v0, psi, 0.0, g, n, 0.0);
            double dh = v0 * v0 * (3 + 4 * n * cos(psi) + cos(2 * psi)) / (8 * g * (n * n - 1));
            double t = v0 / (g * (1 + u0 * u0)) * (1 / (n - 1) + u0 * u0 / (n + 1));
            double x = 2 * v0 * v0 / (g * pow(1 + u0 * u0, 2)) *
                       (u0 / (2 * n - 1) + pow(u0, 3) / (2 * n + 1));
            assert_true(p.ok);
            assert_true(fabs(p.alt_loss_m - dh) < 1e-10 * fabs(dh)); /* < 0: climbing */
            assert_true(fabs(p.time_s - t) < 1e-10 * t);
            assert_true(fabs(p.distance_m - x) < 1e-10 * x);
        }
    }
    gt_prediction_t v = gt_predict(v0, 0.0, 0.0, g, 2.0, 0.0); /* vertical: V0^2/(2g(n-1)) */
    assert_true(fabs(v.alt_loss_m - v0 * v0 / (2 * g)) < 1e-9);
    assert_false(gt_predict(v0, 0.5, 0.0, g, 0.9, 0.0).ok); /* n < 1 cannot stop */
}

typedef struct {
    double v, psi, h, x, t;
} flat_t;

/* Reference: fine fixed-step RK4 of the flat-planet equations with constant n until V = vf
 * (step 1 ms, end interpolated); independent of the guidance code. */
static flat_t reference(double v0, double psi0, double vf, double g, double n)
{
    flat_t s = {v0, psi0, 0, 0, 0};
    const double dt = 1e-3;
    for (int i = 0; i < 10000000; i++) {
        double k[4][4];
        flat_t y = s;
        const double c[4] = {0, 0.5, 0.5, 1};
        for (int st = 0; st < 4; st++) {
            if (st > 0) {
                y.v = s.v + c[st] * dt * k[st - 1][0];
                y.psi = s.psi + c[st] * dt * k[st - 1][1];
            }
            k[st][0] = g * cos(y.psi) - n * g;
            k[st][1] = -(g / y.v) * sin(y.psi);
            k[st][2] = y.v * cos(y.psi);
            k[st][3] = y.v * sin(y.psi);
        }
        flat_t nx = s;
        nx.v += dt / 6 * (k[0][0] + 2 * k[1][0] + 2 * k[2][0] + k[3][0]);
        nx.psi += dt / 6 * (k[0][1] + 2 * k[1][1] + 2 * k[2][1] + k[3][1]);
        nx.h += dt / 6 * (k[0][2] + 2 * k[1][2] + 2 * k[2][2] + k[3][2]);
        nx.x += dt / 6 * (k[0][3] + 2 * k[1][3] + 2 * k[2][3] + k[3][3]);
        nx.t += dt;
        if (nx.v <= vf) {
            double f = (s.v - vf) / (s.v - nx.v);
            flat_t e = {vf, s.psi + f * (nx.psi - s.psi), s.h + f * (nx.h - s.h),
                        s.x + f * (nx.x - s.x), s.t + f * dt};
            return e;
        }
        s = nx;
    }
    fail_msg("reference did not reach vf");
    return s;
}

/* V_f = 20 m/s from 480 m/s at 50 deg off vertical, n = 2.5: closed form vs reference. The
 * reference's linear end interpolation over 1 ms is good to ~1e-6 relative. */
static void test_closed_form_vs_integration(void **state)
{
    (void)state;
    const double v0 = 480.0, psi0 = 50.0 * PI / 180.0, vf = 20.0, g = G_MARS;
    const double ns[] = {2.5, 6.0};
    for (size_t j = 0; j < 2; j++) {
        gt_prediction_t p = gt_predict(v0, psi0, vf, g, ns[j], 0.0);
        flat_t r = reference(v0, psi0, vf, g, ns[j]);
        print_message("  n %.1f: dh %.3f m (ref %.3f), t %.4f s (ref %.4f), x %.3f m (ref %.3f)\n",
                      ns[j], p.alt_loss_m, r.h, p.time_s, r.t, p.distance_m, r.x);
        assert_true(fabs(p.alt_loss_m - r.h) < 1e-5 * r.h);
        assert_true(fabs(p.time_s - r.t) < 1e-5 * r.t);
        assert_true(fabs(p.distance_m - r.x) < 1e-5 * r.x);
    }
}

/* Linear profile, vertical: V = V0 - (n0-1) g t - n1 g t^2/2 and h = integral of V dt.
 * 400 RK4 steps of a polynomial right-hand side are exact to rounding; the end interpolation
 * over one step (~0.1 s) leaves < 1e-4 relative. */
static void test_linear_profile_vertical(void **state)
{
    (void)state;
    const double v0 = 300.0, vf = 5.0, g = G_MARS, n0 = 2.0, n1 = 0.05;
    gt_prediction_t p = gt_predict(v0, 0.0, vf, g, n0, n1);
    double a = 0.5 * n1 * g, b = (n0 - 1) * g, c = vf - v0; /* a t^2 + b t + c = 0 */
    double t = (-b + sqrt(b * b - 4 * a * c)) / (2 * a);
    double h = v0 * t - 0.5 * b * t * t - n1 * g * t * t * t / 6.0;
    assert_true(p.ok);
    assert_true(fabs(p.time_s - t) < 1e-4 * t);
    assert_true(fabs(p.alt_loss_m - h) < 1e-4 * h);
    assert_true(fabs(p.distance_m) < 1e-9);
}

#define G0 9.80665 /* standard gravity of Isp (CGPM 1901) */

static gravity_turn_config_t gt_table(uint32_t mode, double vtarg)
{
    gravity_turn_config_t c;
    memset(&c, 0, sizeof c);
    c.mode = mode;
    c.g_mps2 = G_MARS;
    c.htarg_m = 20.0;
    c.vtarg_mps = vtarg;
    c.isp_s = 360.0;
    c.min_thrust_n = 0.0;
    c.max_thrust_n = 3.0e6;
    c.profile_c0 = 3.0; /* T/W */
    c.thrust_type = (uint32_t)FSW_GT_TYPE_THRUST_TO_WEIGHT;
    c.arm_velocity_mps = 1000.0;
    return c;
}

static nav_state_t flat_nav(double v, double psi, double h, double m)
{
    nav_state_t n;
    memset(&n, 0, sizeof n);
    n.velocity_mps = v;
    n.fpa_rad = psi - PI / 2;
    n.altitude_rate_mps = -v * cos(psi);
    n.geodetic.alt_m = h;
    n.mass_kg = m;
    n.vel_pcpf_mps = vec3_make(v * sin(psi), 0.0, -v * cos(psi));
    return n;
}

/* Execute with V_f = 0: thrust / (m g) is the positive root of
 * 8 g H n^2 - 4 V^2 cos(psi) n - [8 g H + V^2 (3 + cos 2 psi)] = 0 (bisection to 2^-60). */
static void test_execute_matches_quadratic(void **state)
{
    (void)state;
    gravity_turn_config_t c = gt_table(FSW_GT_EXECUTE, 0.0);
    gravity_turn_state_t st;
    assert_int_equal(gravity_turn_init(&st, &c, G0), 0);
    const double v = 400.0, psi = 0.8, h = 2520.0, m = 50000.0, g = G_MARS;
    gravity_turn_output_t out;
    nav_state_t nav = flat_nav(v, psi, h, m);
    gravity_turn_step(&st, &nav, 0.1, &out);
    double hh = h - c.htarg_m;
    double qa = 8 * g * hh, qb = -4 * v * v * cos(psi),
           qc = -(8 * g * hh + v * v * (3 + cos(2 * psi)));
    double n = (-qb + sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
    assert_true(out.engine_on && out.mode == FSW_GT_EXECUTE);
    print_message("  n %.12f, quadratic root %.12f\n", out.thrust_cmd_n / (m * g), n);
    assert_true(fabs(out.thrust_cmd_n / (m * g) - n) < 1e-9 * n);
    assert_true(fabs(out.eta - n * m * g / c.max_thrust_n) < 1e-12);
    /* GT_THRUST_TYPE thrust-to-mass: the profile value 3 g [m/s^2] is the same nominal
     * profile as thrust-to-weight 3, so the nominal prediction is identical. */
    gravity_turn_output_t tw = out;
    c.thrust_type = (uint32_t)FSW_GT_TYPE_THRUST_TO_MASS;
    c.profile_c0 = 3.0 * G_MARS;
    assert_int_equal(gravity_turn_init(&st, &c, G0), 0);
    gravity_turn_step(&st, &nav, 0.1, &out);
    assert_true(fabs(out.alt_loss_m - tw.alt_loss_m) < 1e-9 * tw.alt_loss_m);
}

/* Closed loop on the flat planet (the guidance's own model, with mass flow and a 10 Hz
 * zero-order hold): predict mode ignites, execute flies to GT_HTARG = 20 m at GT_VTARG =
 * 2.5 m/s. At the hold transition |h - 20| < 1 m and |V - 2.5| < 0.5 m/s (one 0.1 s cycle
 * of ~3 m/s^2 closing speed bounds the overshoot); ETA <= 1 throughout. */
static void test_closed_loop_flat(void **state)
{
    (void)state;
    gravity_turn_config_t c = gt_table(FSW_GT_PREDICT, 2.5);
    gravity_turn_state_t st;
    assert_int_equal(gravity_turn_init(&st, &c, G0), 0);
    double v = 480.0, psi = 70.0 * PI / 180.0, h = 12000.0, m = 50000.0, g = G_MARS, dt = 0.1;
    double eta_max = 0.0, ignition_h = 0.0;
    gravity_turn_output_t out = {0};
    for (int k = 0; k < 20000 && out.mode != FSW_GT_HOLD; k++) {
        nav_state_t nav = flat_nav(v, psi, h, m);
        gravity_turn_step(&st, &nav, dt, &out);
        if (out.mode == FSW_GT_HOLD) {
            break;
        }
        if (ignition_h == 0.0 && out.engine_on) {
            ignition_h = h;
        }
        eta_max = fmax(eta_max, out.eta);
        double a_t = out.engine_on ? out.thrust_cmd_n / m : 0.0;
        const int sub = 100;
        for (int i = 0; i < sub; i++) { /* Euler at 1 ms: fine against the tolerances */
            double hs = dt / sub;
            double dv = g * cos(psi) - a_t * (m / m);
            double dpsi = -(g / v) * sin(psi);
            h -= v * cos(psi) * hs;
            v += dv * hs;
            psi += dpsi * hs;
            m -= a_t * m / (G0 * c.isp_s) * hs;
            a_t = out.engine_on ? out.thrust_cmd_n / m : 0.0;
        }
    }
    print_message("  ignition at %.1f m; hold at h %.3f m, V %.3f m/s; max ETA %.3f\n", ignition_h,
                  h, v, eta_max);
    assert_int_equal(out.mode, FSW_GT_HOLD);
    assert_true(ignition_h > 1000.0);
    assert_true(fabs(h - 20.0) < 1.0);
    assert_true(fabs(v - 2.5) < 0.5);
    assert_true(eta_max <= 1.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_stop_formulas),
        cmocka_unit_test(test_closed_form_vs_integration),
        cmocka_unit_test(test_linear_profile_vertical),
        cmocka_unit_test(test_execute_matches_quadratic),
        cmocka_unit_test(test_closed_loop_flat),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
