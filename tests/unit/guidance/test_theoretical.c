/* SPDX-License-Identifier: Apache-2.0
 * test_theoretical.c - cmocka tests of the theoretical entry guidance (report §5.2.3,
 * docs/guidance/theoretical.md): the gains against Apollo's published constant-drag gains, and the
 * closed loop of the law with the bank pseudo-controller on a planar entry (exponential
 * atmosphere, Mars gravity): the drag settles on D_ref and the oscillation's damping ratio,
 * measured by the logarithmic decrement of successive peaks, is the designed one.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "bank_controller.h"
#include "theoretical.h"

#define PI      3.14159265358979323846
#define D2R     (PI / 180.0)
#define GM_MARS 4.282837e13 /* m^3/s^2 */
#define R_MARS  3396190.0

static const ellipsoid_t MARS_SPHERE = {R_MARS, R_MARS};

static theoretical_config_t th_table(double omega, double zeta, double h_m, double target_mps2,
                                     double ld)
{
    theoretical_config_t c;
    memset(&c, 0, sizeof c);
    c.decel_target_mps2 = target_mps2;
    c.omega_n_radps = omega;
    c.zeta = zeta;
    c.scale_height_m = h_m;
    c.lift_drag = ld;
    c.target_lon_rad = 10.0 * D2R;
    c.delaz_deadband_rad = PI;
    c.bnkdir = 1;
    c.gm_m3s2 = GM_MARS;
    return c;
}

/* Apollo (Moseley, MSC Internal Note 69-FM-292): C16 = 0.01 per ft/s^2 and C17 = 0.001 per
 * ft/s; the notes say they correspond at Mars (D_ref = 19.6 m/s^2, H = 10 km) to w_n = 0.036
 * rad/s, zeta = 0.9. K_D = w^2 H / D^2 and K_hdot = 2 zeta w / D must then be those gains in
 * SI, to the 2-digit precision of w_n (3 %). Here D_ref is the drag: L/D -> 0 makes g-load = D. */
static void test_gains_match_apollo(void **state)
{
    (void)state;
    theoretical_config_t c = th_table(0.036, 0.9, 10000.0, 19.6, 1e-2);
    theoretical_state_t st;
    assert_int_equal(theoretical_init(&st, &c, &MARS_SPHERE), 0);
    double c16 = 0.01 / 0.3048, c17 = 0.001 / 0.3048; /* per m/s^2, per m/s */
    print_message("  K_D %.5f (C16 %.5f), K_hdot %.6f (C17 %.6f)\n", st.k_d, c16, st.k_hdot, c17);
    assert_true(fabs(st.k_d / c16 - 1.0) < 0.03);
    assert_true(fabs(st.k_hdot / c17 - 1.0) < 0.03);
}

typedef struct {
    double h, v, gamma;
} planar_t;

static nav_state_t planar_nav(const planar_t *s, double accel)
{
    nav_state_t n;
    memset(&n, 0, sizeof n);
    n.velocity_mps = s->v;
    n.fpa_rad = s->gamma;
    n.altitude_rate_mps = s->v * sin(s->gamma);
    n.radius_m = R_MARS + s->h;
    n.geodetic.alt_m = s->h;
    n.azimuth_rad = PI / 2;
    n.sensed_accel_mps2 = accel;
    n.mass_kg = 50000.0;
    return n;
}

/* Planar entry, beta = 400 kg/m^2, L/D 0.5, rho = 0.02 exp(-h/9 km), 3 km/s (sub-circular, so
 * the bank is not saturated), guidance at 10 Hz, bank through the pseudo-controller
 * (5 deg/s^2, 20 deg/s). Returns the drag error history e(t) = D - D_ref, 0.1 s apart, for a
 * start at (1 + offset) D_ref on hdot_ref. */
static double closed_loop(double w, double zeta, double offset, double *e_hist, int n)
{
    const double beta = 400.0, ld = 0.5, rho0 = 0.02, hs = 9000.0, target = 15.0;
    theoretical_config_t c = th_table(w, zeta, hs, target, ld);
    theoretical_state_t st;
    assert_int_equal(theoretical_init(&st, &c, &MARS_SPHERE), 0);
    bank_controller_config_t cc = {FSW_CONTROLLER_PSEUDO, 0.1, 0.02, 5u, 5.0 * D2R, 20.0 * D2R,
                                   FSW_CTRL_OS_NORMAL,    0};
    bank_controller_state_t ctrl;
    assert_int_equal(bank_controller_init(&ctrl, &cc), 0);
    double dref = st.d_star_mps2, v0 = 3000.0;
    double rho_start = (1.0 + offset) * dref * 2.0 * beta / (v0 * v0);
    planar_t s = {hs * log(rho0 / rho_start), v0, asin(-2.0 * hs * dref / (v0 * v0))};
    for (int k = 0; k < n; k++) {
        double drag = rho0 * exp(-s.h / hs) * s.v * s.v / (2.0 * beta);
        nav_state_t nav = planar_nav(&s, drag * sqrt(1.0 + ld * ld));
        theoretical_output_t out;
        theoretical_step(&st, &nav, FSW_PHASE_DECEL_HOLD, &out);
        if (k == 0) {
            bank_controller_reset(&ctrl, out.bank_cmd_rad);
        }
        bank_controller_step(&ctrl, out.bank_cmd_rad);
        e_hist[k] = drag - dref;
        for (int i = 0; i < 10; i++) { /* Euler at 10 ms */
            double dt = 0.01, r = R_MARS + s.h, g = GM_MARS / (r * r);
            double d = rho0 * exp(-s.h / hs) * s.v * s.v / (2.0 * beta);
            double gdot = (d * ld * cos(ctrl.bank_rad) - (g - s.v * s.v / r) * cos(s.gamma)) / s.v;
            s.h += s.v * sin(s.gamma) * dt;
            s.v += (-d - g * sin(s.gamma)) * dt;
            s.gamma += gdot * dt;
        }
    }
    return dref;
}

#define HIST 1000 /* 100 s */

/* Designed w_n = 0.1 rad/s. The law is proportional, so the drag rides a slowly growing forced
 * offset (the hdot_ref model ignores g sin(gamma) and the change of hdot_ref); the free
 * response is isolated as half the difference of runs started at +-3 % (the forced part
 * cancels to first order). Its successive |peaks| are half a period apart, so
 * zeta = d / sqrt(pi^2 + d^2), d = ln(p1/p2). Measured: 0.363 for 0.30 and 0.554 for 0.50:
 * the linearisation behind the gains omits the -D sin(gamma) drag damping (adds
 * D/(2 w_n V) = 0.024 here) and the speed dependence of the drag, which the plant has; the
 * band is +-0.08. The forced offset stays within 3 % of D_ref (measured -1.7 %). */
static void test_closed_loop_damping(void **state)
{
    (void)state;
    const double zetas[] = {0.3, 0.5};
    static double ep[HIST], em[HIST];
    for (size_t z = 0; z < 2; z++) {
        double dref = closed_loop(0.1, zetas[z], 0.03, ep, HIST);
        (void)closed_loop(0.1, zetas[z], -0.03, em, HIST);
        double peaks[2] = {0.0, 0.0};
        int n_peaks = 0;
        for (int k = 1; k + 1 < HIST && n_peaks < 2; k++) {
            double a = fabs(ep[k - 1] - em[k - 1]), b = fabs(ep[k] - em[k]),
                   c = fabs(ep[k + 1] - em[k + 1]);
            if (b > a && b >= c) {
                peaks[n_peaks++] = 0.5 * b;
            }
        }
        assert_int_equal(n_peaks, 2);
        double d = log(peaks[0] / peaks[1]);
        double zeta_meas = d / sqrt(PI * PI + d * d);
        double forced = 0.5 * (ep[HIST - 1] + em[HIST - 1]);
        print_message("  zeta %.2f: peaks %.4f, %.4f m/s^2 -> measured zeta %.3f; forced offset "
                      "%.2f %% of D_ref\n",
                      zetas[z], peaks[0], peaks[1], zeta_meas, 100.0 * forced / dref);
        assert_true(fabs(zeta_meas - zetas[z]) < 0.08);
        assert_true(fabs(forced) < 0.03 * dref);
    }
}

/* Lateral logic on the sphere: target due east on the equator, vehicle heading 80 deg
 * (10 deg left of the target azimuth, TH_DELAZ = -10 deg): guidance picks a right bank;
 * heading alignment commands +gain*10 deg limited to TH_BANK_LIMIT_HA; a 50 km divert to the
 * right moves the aim azimuth by atan(50/range) to the right (larger delaz magnitude); past
 * the target with TH_SET_DELAZ_PAST_TARG, delaz is 0; TH_LOCK_AZIM_PD gives wings level. */
static void test_lateral_and_heading_alignment(void **state)
{
    (void)state;
    theoretical_config_t c = th_table(0.05, 0.7, 10000.0, 19.6, 0.5);
    c.guid_pick_bnkdir = 1u;
    c.bnkdir = -1;
    c.bank_gain_ha = 1.5;
    c.bank_limit_ha_rad = 12.0 * D2R;
    c.bank_init_rad = 60.0 * D2R;
    theoretical_state_t st;
    assert_int_equal(theoretical_init(&st, &c, &MARS_SPHERE), 0);
    planar_t p = {30000.0, 2000.0, -0.05};
    nav_state_t nav = planar_nav(&p, 10.0);
    nav.azimuth_rad = 80.0 * D2R;
    theoretical_output_t out;
    theoretical_step(&st, &nav, FSW_PHASE_ENTRY, &out);
    assert_true(fabs(out.guid.delaz_rad + 10.0 * D2R) < 1e-9);
    assert_true(fabs(out.bank_cmd_rad - 60.0 * D2R) < 1e-15); /* picked: right, towards it */
    theoretical_step(&st, &nav, FSW_PHASE_HEADING_ALIGN, &out);
    assert_true(fabs(out.bank_cmd_rad - 12.0 * D2R) < 1e-15); /* 15 deg limited to 12 */
    theoretical_step(&st, &nav, FSW_PHASE_POWERED_DESCENT, &out);
    assert_true(fabs(out.bank_cmd_rad - 12.0 * D2R) < 1e-15); /* no azimuth lock */
    st.cfg.lock_azim_pd = 1u;
    theoretical_step(&st, &nav, FSW_PHASE_POWERED_DESCENT, &out);
    assert_true(out.bank_cmd_rad == 0.0);
    double range = out.guid.total_range_m;
    st.cfg.crrng_offset_m = 50000.0;
    theoretical_range_t r = theoretical_range(&st, &nav);
    assert_true(fabs(r.targ_az_rad - (PI / 2 + atan2(50000.0, range))) < 1e-9);
    st.cfg.set_delaz_past_targ = 1u;
    nav.geodetic.lon_rad = 11.0 * D2R; /* past the target at 10 deg */
    assert_true(theoretical_range(&st, &nav).delaz_rad == 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_gains_match_apollo),
        cmocka_unit_test(test_closed_loop_damping),
        cmocka_unit_test(test_lateral_and_heading_alignment),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
