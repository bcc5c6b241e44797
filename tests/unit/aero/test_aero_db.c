/* SPDX-License-Identifier: Apache-2.0
 *
 * The five vehicle databases (plant/aero/aero_db.c), their generator's panel methods
 * (plant/aero/aero_panels.c) and the trim solver (plant/trim/aero_trim.c), against:
 *  - Newtonian closed forms: sharp cone C_A, C_N vs alpha; blunted cone C_A at alpha 0
 *    (environment facts §3; Wells & Armstrong NASA TR R-127); free-molecular sharp cone at
 *    alpha 0: C_A = 2 + sqrt(pi) sin(theta_c) / s_w (hyperthermal diffuse);
 *  - the blend rules (continuity at every boundary, midpoint = mean of the two sets), the
 *    Knudsen bridge limits and midpoint, the Knudsen number from its definition;
 *  - the §5.1.6 dispersion arithmetic per IDISP_AERO mode and regime, with the moment
 *    transfer checked against the scalar formula C_m,cg = C_m,ref + (z C_A + x C_N) / d;
 *  - ellipsled clipping with per-variable envelope counts;
 *  - trim roots checked independently (C_m = 0 by a fine scan), the MSL-like 70 deg case,
 *    limits, yaw and combined trim;
 *  - bad input.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "aero_db.h"
#include "aero_panels.h"
#include "aero_trim.h"

#define DATA     EDL_SOURCE_DIR "/data"
#define FIXTURES EDL_SOURCE_DIR "/tests/unit/aero/fixtures/"
#define PI       3.14159265358979323846
#define DEG      (PI / 180.0)

static aero_db_t db;
static meridian_t mer;

static void load(aero_db_id_t id, const aero_db_config_t *cfg)
{
    char err[512] = "";
    if (aero_db_load(&db, id, DATA, cfg, err, sizeof err) != 0) {
        fail_msg("%s", err);
    }
}

static void load_default(aero_db_id_t id)
{
    aero_db_config_t cfg;
    aero_db_default_config(&cfg, 1.0, true);
    load(id, &cfg);
}

static aero_db_query_t query(double mach, double alpha_deg)
{
    aero_db_query_t q = {mach, mach * 207.65, alpha_deg * DEG, 0.0, 1e-6, 1e4};
    return q;
}

static aero_db_result_t eval(const aero_db_query_t *q)
{
    aero_db_result_t r;
    aero_db_eval_pure(&db, q, &r);
    return r;
}

/* ------------------------------------------------------------- Newtonian closed forms */

static void sharp_cone(double theta, panel_set_t *s)
{
    double rb = 0.5;
    meridian_start(&mer, 0.0, 0.0);
    meridian_line(&mer, rb / tan(theta), rb, 200);
    meridian_line(&mer, rb / tan(theta), 0.0, 20);
    memset(s, 0, sizeof *s);
    assert_int_equal(panels_revolution(s, &mer, 360), 0);
}

static void test_sharp_cone_newtonian(void **state)
{
    (void)state;
    const double cones_deg[] = {20.0, 70.0}, cp = 1.84, ref[3] = {0.0, 0.0, 0.0};
    for (size_t k = 0; k < 2; k++) {
        double th = cones_deg[k] * DEG, s2 = sin(th) * sin(th);
        panel_set_t s;
        sharp_cone(th, &s);
        for (double a_deg = 0.0; a_deg < cones_deg[k] - 1.0; a_deg += 4.0) {
            double v[3], a = a_deg * DEG;
            panel_coeffs_t c;
            panels_velocity(a, 0.0, v);
            panels_newtonian(&s, cp, v, ref, PI * 0.25, 1.0, &c);
            double ca = cp * (s2 + 0.5 * sin(a) * sin(a) * (1.0 - 3.0 * s2));
            double cn = cp * 0.5 * cos(th) * cos(th) * sin(2.0 * a);
            assert_true(fabs(c.ca - ca) < 1e-6 * ca);
            assert_true(fabs(c.cn - cn) < 1e-6 + 1e-6 * fabs(cn));
            assert_true(fabs(c.cy) < 1e-12);
        }
        panels_free(&s);
    }
}

static void test_blunted_cone_axial(void **state)
{
    (void)state;
    const double cp = 1.9, ref[3] = {0.0, 0.0, 0.0};
    const double cases[][2] = {{70.0, 0.5}, {60.0, 0.572}, {45.0, 0.5}};
    for (size_t k = 0; k < 3; k++) {
        double th = cases[k][0] * DEG, ratio = cases[k][1], s2 = sin(th) * sin(th);
        panel_set_t s = {0};
        meridian_sphere_cone(&mer, 0.5 * ratio, 0.5, th, 40.0 * DEG, 0.3, 800);
        assert_int_equal(panels_revolution(&s, &mer, 90), 0);
        double v[3];
        panel_coeffs_t c;
        panels_velocity(0.0, 0.0, v);
        panels_newtonian(&s, cp, v, ref, PI * 0.25, 1.0, &c);
        double ca = cp * ((1.0 - s2 * s2) * ratio * ratio / 2.0 +
                          s2 * (1.0 - ratio * ratio * cos(th) * cos(th)));
        assert_true(fabs(c.ca - ca) < 2e-5 * ca); /* polygonal cap: O(h^2) */
        panels_free(&s);
    }
}

static void test_free_molecular_cone(void **state)
{
    (void)state;
    panel_set_t s;
    const double th = 70.0 * DEG, sw = 16.0, ref[3] = {0.0, 0.0, 0.0};
    sharp_cone(th, &s);
    double v[3];
    panel_coeffs_t c;
    panels_velocity(0.0, 0.0, v);
    panels_free_molecular(&s, sw, v, ref, PI * 0.25, 1.0, &c);
    assert_true(fabs(c.ca - (2.0 + sqrt(PI) * sin(th) / sw)) < 1e-9);
    panels_free(&s);
}

static void test_pitot(void **state)
{
    (void)state;
    /* gamma 1.4: Cp,max -> 1.8394 hypersonically, 1 + M^2/4 + ... subsonically, continuous */
    assert_true(fabs(pitot_cp_max(1.4, 1e4) - 1.8394) < 1e-3);
    assert_true(fabs(pitot_cp_max(1.4, 0.05) - (1.0 + 0.05 * 0.05 / 4.0)) < 1e-5);
    assert_true(fabs(pitot_cp_max(1.4, 1.0 - 1e-9) - pitot_cp_max(1.4, 1.0)) < 1e-6);
}

/* ------------------------------------------------------------- characteristic values */

static void test_characteristic_values(void **state)
{
    (void)state;
    /* published: MER hypersonic C_A 1.65-1.7, free molecular 2.0-2.1; 60 deg C_D ~1.45 (we
     * reach 1.40, 4 % low: pure modified Newtonian); 45 deg C_D 1.0-1.05 */
    load_default(AERO_DB_MER);
    aero_db_query_t q = query(26.0, 0.0);
    q.velocity_mps = 5400.0;
    double ca = eval(&q).nom.ca;
    assert_true(ca > 1.65 && ca < 1.70);
    q.knudsen = 100.0;
    ca = eval(&q).nom.ca;
    assert_true(ca > 2.0 && ca < 2.15);
    load_default(AERO_DB_GENESIS);
    q = query(20.0, 0.0);
    assert_true(fabs(eval(&q).nom.ca - 1.45) < 0.06);
    load_default(AERO_DB_MICROPROBE);
    q = query(20.0, 0.0);
    ca = eval(&q).nom.ca;
    assert_true(ca > 1.0 && ca < 1.05);
}

/* ------------------------------------------------------------- continuity and blends */

static void expect_continuous(aero_db_id_t id, double mach, double alpha_deg, double tol)
{
    aero_db_query_t lo = query(mach - 1e-9, alpha_deg), hi = query(mach + 1e-9, alpha_deg);
    aero_db_result_t a = eval(&lo), b = eval(&hi);
    double jump = fmax(fmax(fabs(a.nom.ca - b.nom.ca), fabs(a.nom.cn - b.nom.cn)),
                       fmax(fabs(a.nom.cm - b.nom.cm), fabs(a.nom.cmq - b.nom.cmq)));
    if (jump > tol) {
        fail_msg("model %d jumps %g at Mach %g alpha %g", (int)id, jump, mach, alpha_deg);
    }
}

static void test_blend_continuity(void **state)
{
    (void)state;
    const double tol = 1e-6;
    struct {
        aero_db_id_t id;
        double mach[4];
    } cases[] = {{AERO_DB_MER, {8.0, 12.0, 1.48, 1.0}},
                 {AERO_DB_GENESIS, {12.0, 5.0, 1.0, 0.5}},
                 {AERO_DB_MICROPROBE, {5.0, 10.0, 1.24, 1.4}},
                 {AERO_DB_ELLIPSLED, {1.3, 5.0, 10.0, 50.0}},
                 {AERO_DB_HIAD, {0.95, 1.3, 5.0, 10.0}}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        load_default(cases[k].id);
        for (int i = 0; i < 4; i++) {
            for (double a = 0.0; a <= 20.0; a += 5.0) {
                expect_continuous(cases[k].id, cases[k].mach[i], a, tol);
            }
        }
    }
}

static void test_blend_midpoints(void **state)
{
    (void)state;
    /* MER at Mach 10: half the Mach-indexed set at Mach 10, half the velocity set */
    load_default(AERO_DB_MER);
    aero_db_query_t q = query(10.0, 10.0), m8 = query(8.0, 10.0), m12 = query(12.0, 10.0);
    q.velocity_mps = m8.velocity_mps = m12.velocity_mps = 2500.0;
    /* grid rows: Mach set row 9 is Mach 10, velocity set row 2 is 2500 m/s, column 5 alpha 10 */
    assert_true(fabs(db.grid[0].x[9] - 10.0) < 1e-12 && fabs(db.grid[1].x[2] - 2500.0) < 1e-12);
    double row10 = db.grid[0].v[9][5][0], row2500 = db.grid[1].v[2][5][0];
    double row8 = db.grid[0].v[8][5][0];
    /* at Mach <= 8 only the Mach set counts, at >= 12 only the velocity set, half-half at 10 */
    assert_true(fabs(eval(&m8).nom.ca - row8) < 1e-12);
    assert_true(fabs(eval(&m12).nom.ca - row2500) < 1e-12);
    assert_true(fabs(eval(&q).nom.ca - 0.5 * (row10 + row2500)) < 1e-12);
    /* Microprobe damping at Mach 1.32: mean of the Pioneer-Venus-like and Viking-like sets */
    load_default(AERO_DB_MICROPROBE);
    q = query(1.32, 0.0);
    double viking = db.grid[3].v[0][0][0] +
                    (db.grid[3].v[1][0][0] - db.grid[3].v[0][0][0]) * (1.32 - 1.24) / (1.4 - 1.24);
    double pv = db.grid[4].v[4][0][0] +
                (db.grid[4].v[5][0][0] - db.grid[4].v[4][0][0]) * (1.32 - 1.24) / (1.4 - 1.24);
    assert_true(fabs(eval(&q).nom.cmq - 0.5 * (viking + pv)) < 1e-12);
    /* MER damping below Mach 1 is extrapolated from the first two points */
    load_default(AERO_DB_MER);
    q = query(0.8, 0.0);
    const aero_grid_t *d = &db.grid[3];
    double slope = (d->v[1][0][0] - d->v[0][0][0]) / (d->x[1] - d->x[0]);
    assert_true(fabs(eval(&q).nom.cmq - (d->v[0][0][0] + slope * (0.8 - 1.0))) < 1e-12);
    /* MER static data floored at Mach 1.48 */
    aero_db_query_t low = query(0.9, 10.0), floor_q = query(1.48, 10.0);
    assert_true(fabs(eval(&low).nom.ca - eval(&floor_q).nom.ca) < 1e-15);
}

static void test_knudsen_bridge(void **state)
{
    (void)state;
    load_default(AERO_DB_GENESIS);
    aero_db_query_t q = query(20.0, 10.0);
    q.knudsen = 1e-4;
    double cont = eval(&q).nom.ca;
    q.knudsen = 1e-3;
    assert_true(fabs(eval(&q).nom.ca - cont) < 1e-15);
    q.knudsen = 1e-3 * (1.0 + 1e-9);
    assert_true(fabs(eval(&q).nom.ca - cont) < 1e-9);
    q.knudsen = 1e3;
    double fm = eval(&q).nom.ca;
    assert_true(fabs(fm - (db.grid[1].v[0][2][0])) < 1e-12); /* fm grid, alpha 10 */
    q.knudsen = 10.0 * (1.0 - 1e-9);
    assert_true(fabs(eval(&q).nom.ca - fm) < 1e-9);
    q.knudsen = 0.1; /* sin^2(pi/4) = 1/2 */
    assert_true(fabs(eval(&q).nom.ca - 0.5 * (cont + fm)) < 1e-12);
}

static void test_knudsen_number(void **state)
{
    (void)state;
    aero_db_config_t cfg;
    aero_db_default_config(&cfg, 2.0, false);
    /* lambda = M / (N_A sqrt(2) pi d^2 rho); sea level (1.225 kg/m^3): 6.2e-8 m with the
     * report's 3.78e-10 m diameter (US76 tabulates 6.63e-8 m with 3.65e-10 m) */
    double d = 3.78e-10;
    double lambda = 0.02897 / (6.02214076e23 * sqrt(2.0) * PI * d * d * 1.225);
    assert_true(fabs(aero_db_knudsen(&cfg, 1.225) - lambda / 2.0) < 1e-12 * lambda);
    assert_true(fabs(lambda - 6.63e-8 * (3.65 * 3.65) / (3.78 * 3.78)) < 0.01 * lambda);
    assert_true(aero_db_knudsen(&cfg, 0.0) > 1e20);
}

/* ------------------------------------------------------------- dispersions */

static void test_disp_weights(void **state)
{
    (void)state;
    double wf, wh;
    aero_disp_weights(1e-4, 20.0, false, &wf, &wh);
    assert_true(wf == 0.0 && wh == 1.0);
    aero_disp_weights(1.0, 7.5, false, &wf, &wh); /* log10 Kn = 0: half way from -3 to 3 */
    assert_true(fabs(wf - 0.5) < 1e-15 && fabs(wh - 0.5) < 1e-15);
    aero_disp_weights(2000.0, 4.0, false, &wf, &wh);
    assert_true(wf == 1.0 && wh == 0.0);
    aero_disp_weights(1e-5, 4.5, true, &wf, &wh); /* dynamic: Mach 3 .. 6 */
    assert_true(wf == 0.0 && fabs(wh - 0.5) < 1e-15);
}

static void disp_config(aero_db_config_t *cfg, int idisp)
{
    aero_db_default_config(cfg, 1.0, true);
    cfg->xcg_m = 0.3;
    cfg->zcg_m = 0.02;
    cfg->disp.idisp = idisp;
    for (int r = 0; r < 3; r++) {
        for (int k = 0; k < AERO_UNC_N; k++) {
            cfg->disp.mult[r][k] = 0.01 * (r + 1) * (k + 1);
            cfg->disp.add[r][k] = 0.001 * (r + 1) * (k + 2);
        }
        cfg->disp.cmq_cwr_add[r] = 0.05 * (r + 1);
    }
    cfg->disp.cmq_cwr_unc3_mult = 0.2;
}

static double expected_disp(const aero_disp_t *d, int k, double c, double wf, double wh)
{
    double mc = d->mult[2][k] + wh * (d->mult[1][k] - d->mult[2][k]);
    double ac = d->add[2][k] + wh * (d->add[1][k] - d->add[2][k]);
    double m = mc + wf * (d->mult[0][k] - mc), a = ac + wf * (d->add[0][k] - ac);
    return c * (1.0 + m) + a;
}

static void test_dispersion_modes(void **state)
{
    (void)state;
    const double machs[] = {20.0, 7.5, 3.0}, kns[] = {1e-5, 1.0, 1e4};
    for (int mode = 1; mode <= 2; mode++) {
        aero_db_config_t cfg;
        disp_config(&cfg, mode);
        load(AERO_DB_GENESIS, &cfg);
        for (int i = 0; i < 3; i++) {
            aero_db_query_t q = query(machs[i], 12.0);
            q.beta_rad = 3.0 * DEG;
            q.knudsen = kns[i];
            aero_db_result_t r = eval(&q);
            double wf, wh, wfd, whd;
            aero_disp_weights(q.knudsen, q.mach, false, &wf, &wh);
            aero_disp_weights(q.knudsen, q.mach, true, &wfd, &whd);
            const aero_disp_t *d = &cfg.disp;
            /* scalar transfer: C_m,cg = C_m,ref + (z C_A + x C_N) / d */
            double cm_nom = r.total_nom.cm + (0.02 * r.total_nom.ca + 0.3 * r.total_nom.cn);
            assert_true(fabs(r.nom.cm - cm_nom) < 1e-14);
            if (mode == 1) {
                double ca = expected_disp(d, AERO_UNC_CA, r.total_nom.ca, wf, wh);
                double cn = expected_disp(d, AERO_UNC_CN, r.total_nom.cn, wf, wh);
                double cmt = expected_disp(d, AERO_UNC_CM, r.total_nom.cm, wf, wh);
                assert_true(fabs(r.dis.ca - ca) < 1e-14 && fabs(r.dis.cn - cn) < 1e-14);
                assert_true(fabs(r.total_dis.cm - cmt) < 1e-14);
                assert_true(fabs(r.dis.cm - (cmt + 0.02 * ca + 0.3 * cn)) < 1e-14);
                assert_true(r.dis.cy == r.nom.cy); /* CY, CW: IDISP_AERO = 2 only */
            } else {
                assert_true(fabs(r.dis.cm - expected_disp(d, AERO_UNC_CM, r.nom.cm, wf, wh)) <
                            1e-14);
                assert_true(fabs(r.dis.cy - expected_disp(d, AERO_UNC_CY, r.nom.cy, wf, wh)) <
                            1e-14);
                assert_true(fabs(r.dis.cw - expected_disp(d, AERO_UNC_CW, r.nom.cw, wf, wh)) <
                            1e-14);
                assert_true(fabs(r.dis.ca - expected_disp(d, AERO_UNC_CA, r.nom.ca, wf, wh)) <
                            1e-14);
            }
            /* damping: adders in all regimes, the multiplier in the supersonic one only */
            double add = d->cmq_cwr_add[2] + whd * (d->cmq_cwr_add[1] - d->cmq_cwr_add[2]);
            add += wfd * (d->cmq_cwr_add[0] - add);
            double mult = (1.0 - whd) * 0.2 * (1.0 - wfd);
            assert_true(fabs(r.dis.cmq - (r.nom.cmq * (1.0 + mult) + add)) < 1e-14);
        }
    }
    aero_db_config_t none;
    aero_db_default_config(&none, 1.0, true);
    load(AERO_DB_GENESIS, &none);
    aero_db_query_t q = query(5.0, 10.0);
    aero_db_result_t r = eval(&q);
    assert_memory_equal(&r.dis, &r.nom, sizeof r.dis);
}

/* ------------------------------------------------------------- clipping and envelope */

static void test_ellipsled_clipping(void **state)
{
    (void)state;
    aero_db_config_t cfg;
    aero_db_default_config(&cfg, 30.0, true);
    load(AERO_DB_ELLIPSLED, &cfg);
    aero_db_query_t in = query(50.0, 90.0), out = query(80.0, 120.0);
    in.dynamic_pressure_pa = 0.75e5;
    out.dynamic_pressure_pa = 2e5;
    aero_db_result_t a, b;
    aero_db_envelope_t count = {{0u}};
    aero_db_eval(&db, &in, &count, &a);
    assert_int_equal(aero_db_envelope_total(&count), 0);
    aero_db_eval(&db, &out, &count, &b);
    assert_true(a.nom.ca == b.nom.ca && a.nom.cn == b.nom.cn && a.nom.cm == b.nom.cm);
    assert_int_equal(count.n[AERO_ENV_MACH], 1);
    assert_int_equal(count.n[AERO_ENV_ALPHA], 1);
    assert_int_equal(count.n[AERO_ENV_DYNAMIC_PRESSURE], 1);
    assert_int_equal(count.n[AERO_ENV_DEFLECTION], 0);
    aero_db_query_t low = query(1.0, -5.0), edge = query(1.3, 0.0);
    low.dynamic_pressure_pa = edge.dynamic_pressure_pa = 1e-3; /* 1e-8 bar */
    aero_db_eval(&db, &low, &count, &a);
    aero_db_eval(&db, &edge, &count, &b);
    assert_true(a.nom.ca == b.nom.ca);
    assert_int_equal(count.n[AERO_ENV_MACH], 2);
    assert_int_equal(count.n[AERO_ENV_ALPHA], 2);
    assert_int_equal(count.n[AERO_ENV_DYNAMIC_PRESSURE], 3);
    db.cfg.body_flap_deg = 60.0;
    assert_true(aero_db_check_envelope(&db, &in, NULL) == (1u << AERO_ENV_DEFLECTION));
}

static void test_envelope_rules(void **state)
{
    (void)state;
    load_default(AERO_DB_MER);
    aero_db_query_t q = query(20.0, 18.0);
    q.velocity_mps = 6000.0;
    assert_true(aero_db_check_envelope(&db, &q, NULL) ==
                ((1u << AERO_ENV_VELOCITY) | (1u << AERO_ENV_ALPHA)));
    q.knudsen = 0.01; /* transitional: alpha to 26 deg */
    q.velocity_mps = 5000.0;
    assert_true(aero_db_check_envelope(&db, &q, NULL) == 0u);
    load_default(AERO_DB_MICROPROBE);
    q = query(0.8, 15.0); /* Mach 0.65-1: 13.5 deg */
    assert_true(aero_db_check_envelope(&db, &q, NULL) == (1u << AERO_ENV_ALPHA));
    q = query(12.0, 170.0); /* Newtonian set: 180 deg sweep */
    assert_true(aero_db_check_envelope(&db, &q, NULL) == 0u);
    load_default(AERO_DB_HIAD);
    q = query(0.2, 35.0);
    q.dynamic_pressure_pa = 1e5; /* 1 bar */
    assert_true(
        aero_db_check_envelope(&db, &q, NULL) ==
        ((1u << AERO_ENV_MACH) | (1u << AERO_ENV_ALPHA) | (1u << AERO_ENV_DYNAMIC_PRESSURE)));
}

/* ------------------------------------------------------------- trim */

static double cm_at(const aero_db_query_t *base, double alpha)
{
    aero_db_query_t q = *base;
    q.alpha_rad = alpha;
    return eval(&q).dis.cm;
}

static void test_trim_pitch_independent(void **state)
{
    (void)state;
    aero_db_config_t cfg;
    aero_db_default_config(&cfg, 1.0, true);
    cfg.xcg_m = 0.27;
    cfg.zcg_m = 0.0285; /* MSL-like radial offset (per unit D) */
    load(AERO_DB_MER, &cfg);
    aero_db_query_t q = query(25.0, 2.0);
    q.velocity_mps = 5400.0;
    aero_trim_config_t tc;
    aero_trim_default_config(&tc, AERO_TRIM_PITCH);
    aero_trim_result_t t;
    aero_trim_solve(&db, &tc, &q, &t);
    assert_true(t.stable && fabs(t.cm) < AERO_TRIM_TOL);
    /* independent: the sign change of C_m on a 0.01 deg scan */
    double root = NAN;
    for (double a = 0.0; a < 30.0; a += 0.01) {
        if (cm_at(&q, a * DEG) > 0.0 && cm_at(&q, (a + 0.01) * DEG) <= 0.0) {
            root = a + 0.005;
        }
    }
    assert_true(fabs(t.alpha_rad / DEG - root) < 0.006);
    /* published MSL: trim ~16 deg, L/D ~0.24; tolerance 1 deg and 0.02 */
    q.alpha_rad = t.alpha_rad;
    aero_db_result_t r = eval(&q);
    double a = t.alpha_rad, cd = r.dis.ca * cos(a) + r.dis.cn * sin(a);
    double cl = r.dis.cn * cos(a) - r.dis.ca * sin(a);
    assert_true(fabs(t.alpha_rad / DEG - 16.0) < 1.0);
    assert_true(fabs(fabs(cl / cd) - 0.24) < 0.02);
    /* the same from a far start uses the bisection fallback or converges: same root */
    q.alpha_rad = -80.0 * DEG;
    aero_trim_result_t far;
    aero_trim_solve(&db, &tc, &q, &far);
    assert_true(fabs(far.alpha_rad - t.alpha_rad) < 1e-5);
    /* no root inside the limits: the limit with the smaller moment */
    tc.alpha_lower_rad = 20.0 * DEG;
    tc.alpha_upper_rad = 30.0 * DEG;
    aero_trim_solve(&db, &tc, &q, &far);
    assert_int_equal(far.method, AERO_TRIM_LIMIT);
    assert_true(far.alpha_rad == 20.0 * DEG);
}

static void test_trim_prefers_stable_root(void **state)
{
    (void)state;
    /* Microprobe, Newtonian 180 deg sweep, cg 0.3 D: stable roots (alpha 0, and near-neutral
     * ones on the backshell side, whose sphere is centred on the cg) and an unstable one near
     * 135 deg. Started on the unstable root, the gradient search converges there; the solver
     * must fall back to the bisection search and return a stable root instead. */
    aero_db_config_t cfg;
    aero_db_default_config(&cfg, 1.0, true);
    cfg.xcg_m = 0.3;
    load(AERO_DB_MICROPROBE, &cfg);
    aero_db_query_t q = query(20.0, 0.0);
    double unstable = NAN;
    for (double a = 90.0; a < 175.0; a += 0.05) {
        if (cm_at(&q, a * DEG) < 0.0 && cm_at(&q, (a + 0.05) * DEG) >= 0.0) {
            unstable = a;
            break;
        }
    }
    assert_true(isfinite(unstable));
    aero_trim_config_t tc = {AERO_TRIM_PITCH, -10.0 * DEG, 175.0 * DEG, -DEG, DEG};
    q.alpha_rad = unstable * DEG;
    aero_trim_result_t t;
    aero_trim_solve(&db, &tc, &q, &t);
    assert_true(t.stable);
    assert_int_equal(t.method, AERO_TRIM_BISECTION);
    assert_true(fabs(t.alpha_rad / DEG - unstable) > 1.0 && fabs(t.cm) < AERO_TRIM_TOL);
    /* independently: C_m falls through the returned root */
    assert_true(cm_at(&q, t.alpha_rad - 0.01 * DEG) > cm_at(&q, t.alpha_rad + 0.01 * DEG));
}

static void test_trim_yaw_and_both(void **state)
{
    (void)state;
    aero_db_config_t cfg;
    aero_db_default_config(&cfg, 1.0, false);
    cfg.xcg_m = 0.26;
    cfg.ycg_m = 0.02;
    cfg.zcg_m = 0.015;
    load(AERO_DB_GENESIS, &cfg);
    aero_db_query_t q = query(15.0, 0.0);
    aero_trim_config_t tc;
    aero_trim_default_config(&tc, AERO_TRIM_YAW);
    aero_trim_result_t t;
    aero_trim_solve(&db, &tc, &q, &t);
    assert_true(t.alpha_rad == 0.0 && fabs(t.cw) < AERO_TRIM_TOL && t.stable);
    assert_true(t.beta_rad > 0.0); /* a +y cg offset trims at beta > 0 as +z does at alpha > 0 */
    aero_trim_default_config(&tc, AERO_TRIM_BOTH);
    aero_trim_solve(&db, &tc, &q, &t);
    assert_true(fabs(t.cm) < AERO_TRIM_TOL && fabs(t.cw) < AERO_TRIM_TOL && t.stable);
    /* axisymmetric: the total trim angle is the pitch trim of the combined offset */
    aero_db_config_t one;
    aero_db_default_config(&one, 1.0, false);
    one.xcg_m = 0.26;
    one.zcg_m = hypot(0.02, 0.015);
    aero_db_t both = db;
    load(AERO_DB_GENESIS, &one);
    aero_trim_default_config(&tc, AERO_TRIM_PITCH);
    aero_trim_result_t p;
    aero_trim_solve(&db, &tc, &q, &p);
    aero_db_query_t tq = q;
    tq.alpha_rad = t.alpha_rad;
    tq.beta_rad = t.beta_rad;
    aero_db_result_t r;
    aero_db_eval_pure(&both, &tq, &r);
    assert_true(fabs(r.alpha_total_rad - p.alpha_rad) < 1e-5);
}

/* ------------------------------------------------------------- bad input */

static void expect_load_error(const char *file, const char *message)
{
    char err[512] = "";
    assert_int_equal(aero_db_load_file(&db, AERO_DB_GENESIS, file, err, sizeof err), -1);
    if (strstr(err, message) == NULL) {
        fail_msg("error '%s' lacks '%s'", err, message);
    }
}

static void test_bad_input(void **state)
{
    (void)state;
    assert_int_equal(aero_db_lookup("apollo"), -1);
    assert_int_equal(aero_db_lookup("hiad"), AERO_DB_HIAD);
    expect_load_error(FIXTURES "missing_db.txt", "missing_db.txt: cannot open");
    expect_load_error(FIXTURES "db_descending.txt", "db_descending.txt:5: x axis not strictly");
    expect_load_error(FIXTURES "db_wrong_grid.txt", "expected grid 'static_mach', found 'static'");
    expect_load_error(DATA "/aero/mer.txt", "expected 'model <name>' naming this model first");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sharp_cone_newtonian),
        cmocka_unit_test(test_blunted_cone_axial),
        cmocka_unit_test(test_free_molecular_cone),
        cmocka_unit_test(test_pitot),
        cmocka_unit_test(test_characteristic_values),
        cmocka_unit_test(test_blend_continuity),
        cmocka_unit_test(test_blend_midpoints),
        cmocka_unit_test(test_knudsen_bridge),
        cmocka_unit_test(test_knudsen_number),
        cmocka_unit_test(test_disp_weights),
        cmocka_unit_test(test_dispersion_modes),
        cmocka_unit_test(test_ellipsled_clipping),
        cmocka_unit_test(test_envelope_rules),
        cmocka_unit_test(test_trim_pitch_independent),
        cmocka_unit_test(test_trim_prefers_stable_root),
        cmocka_unit_test(test_trim_yaw_and_both),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
