/* SPDX-License-Identifier: Apache-2.0
 * ekf.c - the error-state navigation EKF (see ekf.h; equations in docs/navigation.md).
 * Embedded-safe: every loop is bounded by NAV_EKF_N, NAV_EKF_BLOCKS_MAX or 3.
 */
#include "ekf.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "frames.h"
#include "radar_beams.h"
#include "ray_ellipsoid.h"

#define DEG_TO_RAD (3.14159265358979323846 / 180.0)

enum { NAV_EKF_BLOCKS_MAX = 12 }; /* nonzero 3x3 blocks of F (build_f) */

/* One nonzero 3x3 block of F at block row bi, block column bj: s I when full is false. */
typedef struct {
    int bi, bj;
    bool full;
    double s;
    double m[3][3];
} f_block_t;

typedef struct {
    f_block_t b[NAV_EKF_BLOCKS_MAX];
    int count;
} f_sparse_t;

void nav_ekf_config_default(nav_ekf_config_t *c)
{
    if (c == NULL) {
        return;
    }
    const double g0_mps2 = 9.80665;
    nav_ekf_config_t d = {0};
    /* the plant's initial knowledge error (plant/sensors/nav_init_error.h): MSL's 2.8 km and
     * 2 m/s 3 sigma per axis, 0.01 deg 1 sigma */
    d.sigma0_pos_m = 2800.0 / 3.0;
    d.sigma0_vel_mps = 2.0 / 3.0;
    d.sigma0_att_rad = 0.01 * DEG_TO_RAD;
    /* the plant's LN-200S-class unit (plant/sensors/imu.c, imu_config_ln200s): one
     * Gauss-Markov state per axis lumps its constant bias (300 ug, 1 deg/h) and its 300 s
     * Gauss-Markov bias (50 ug, 0.5 deg/h): sigma the root sum square, tau 3600 s, so that the
     * filter lets the bias wander somewhat faster than the plant's does */
    d.accel_bias_sigma_mps2 = sqrt(300e-6 * 300e-6 + 50e-6 * 50e-6) * g0_mps2;
    d.gyro_bias_sigma_radps = sqrt(1.0 + 0.25) * DEG_TO_RAD / 3600.0;
    d.sigma0_accel_bias_mps2 = d.accel_bias_sigma_mps2;
    d.sigma0_gyro_bias_radps = d.gyro_bias_sigma_radps;
    d.accel_bias_tau_s = 3600.0;
    d.gyro_bias_tau_s = 3600.0;
    d.accel_vrw_mps_rts = 50e-6 * g0_mps2;         /* 50 ug/sqrt(Hz), as the plant's */
    d.gyro_arw_rad_rts = 0.07 * DEG_TO_RAD / 60.0; /* 0.07 deg/sqrt(h) */
    /* scale factor (300 ppm, 100 ppm) and the two misalignments of each axis (0.1 mrad), root
     * sum square: both are errors proportional to the input */
    d.accel_sf = sqrt(300e-6 * 300e-6 + 2.0 * 1e-4 * 1e-4);
    d.gyro_sf = sqrt(100e-6 * 100e-6 + 2.0 * 1e-4 * 1e-4);
    d.sf_corr_time_s = 300.0; /* about one entry */
    d.radar_range_noise_frac = 0.02;
    d.radar_vel_sigma_mps = 0.1;
    d.gate_chi2 = NAV_EKF_GATE_CHI2_1DOF_3SIGMA;
    d.use_range = true;
    d.use_velocity = true;
    *c = d;
}

static bool config_ok(const nav_ekf_config_t *c)
{
    const double v[] = {c->sigma0_pos_m,
                        c->sigma0_vel_mps,
                        c->sigma0_att_rad,
                        c->sigma0_accel_bias_mps2,
                        c->sigma0_gyro_bias_radps,
                        c->accel_vrw_mps_rts,
                        c->gyro_arw_rad_rts,
                        c->accel_bias_sigma_mps2,
                        c->gyro_bias_sigma_radps,
                        c->accel_sf,
                        c->gyro_sf,
                        c->sf_corr_time_s,
                        c->radar_range_noise_frac,
                        c->radar_vel_sigma_mps};
    bool ok = isfinite(c->accel_bias_tau_s) && isfinite(c->gyro_bias_tau_s) &&
              isfinite(c->gate_chi2) && c->gate_chi2 > 0.0 && isfinite(c->gravity.gm_m3s2) &&
              c->gravity.gm_m3s2 >= 0.0;
    for (size_t i = 0; i < sizeof v / sizeof v[0]; ++i) {
        ok = ok && isfinite(v[i]) && v[i] >= 0.0;
    }
    return ok;
}

nav_ekf_status_t nav_ekf_init(nav_ekf_t *f, const nav_ekf_config_t *c)
{
    if (f == NULL || c == NULL || !config_ok(c)) {
        return NAV_EKF_E_INPUT;
    }
    memset(f, 0, sizeof *f);
    f->cfg = *c;
    const double s0[5] = {c->sigma0_pos_m, c->sigma0_vel_mps, c->sigma0_att_rad,
                          c->sigma0_accel_bias_mps2, c->sigma0_gyro_bias_radps};
    for (int i = 0; i < NAV_EKF_N; ++i) {
        f->p[i][i] = s0[i / 3] * s0[i / 3];
    }
    return NAV_EKF_OK;
}

void nav_ekf_correct_imu(const nav_ekf_t *f, vec3_t *dv_body_mps, vec3_t *dtheta_body_rad,
                         double dt_s)
{
    if (f == NULL || dv_body_mps == NULL || dtheta_body_rad == NULL) {
        return;
    }
    *dv_body_mps = vec3_sub(*dv_body_mps, vec3_scale(f->accel_bias_body_mps2, dt_s));
    *dtheta_body_rad = vec3_sub(*dtheta_body_rad, vec3_scale(f->gyro_bias_body_radps, dt_s));
}

/* Rotation matrix C_pci_from_body of q, row-major: its columns are the body axes in PCI. */
static void quat_to_matrix(quat_t q, double m[3][3])
{
    vec3_t c[3] = {quat_rotate(q, vec3_make(1, 0, 0)), quat_rotate(q, vec3_make(0, 1, 0)),
                   quat_rotate(q, vec3_make(0, 0, 1))};
    for (int j = 0; j < 3; ++j) {
        m[0][j] = c[j].x;
        m[1][j] = c[j].y;
        m[2][j] = c[j].z;
    }
}

/* The next block of F; build_f adds exactly NAV_EKF_BLOCKS_MAX of them. */
static f_block_t *add_block(f_sparse_t *F, int bi, int bj, bool full, double s)
{
    f_block_t *b = &F->b[F->count++];
    b->bi = bi;
    b->bj = bj;
    b->full = full;
    b->s = s;
    return b;
}

/* Gauss-Markov transition exp(-dt / tau) and the discrete variance it adds; tau <= 0 is a
 * random constant. */
static void gauss_markov(double sigma, double tau_s, double dt_s, double *phi, double *q)
{
    if (tau_s > 0.0) {
        *phi = exp(-dt_s / tau_s);
        *q = sigma * sigma * (1.0 - *phi * *phi);
    } else {
        *phi = 1.0;
        *q = 0.0;
    }
}

/* The nonzero blocks of F at the linearisation point (docs/navigation.md): I + A dt, and in
 * the dr row also the A^2 dt^2 / 2 terms (G, -[f x], -C), so that dr follows the strapdown's
 * trapezoid position exactly for a constant error acceleration. */
static void build_f(const nav_ekf_t *f, const double c_pb[3][3], const double grad[3][3],
                    vec3_t f_pci, double dt_s, f_sparse_t *F)
{
    double phi_a, phi_g, q_unused;
    gauss_markov(f->cfg.accel_bias_sigma_mps2, f->cfg.accel_bias_tau_s, dt_s, &phi_a, &q_unused);
    gauss_markov(f->cfg.gyro_bias_sigma_radps, f->cfg.gyro_bias_tau_s, dt_s, &phi_g, &q_unused);
    const double fx[3][3] = {
        {0.0, -f_pci.z, f_pci.y}, {f_pci.z, 0.0, -f_pci.x}, {-f_pci.y, f_pci.x, 0.0}};
    double h2 = 0.5 * dt_s * dt_s;
    F->count = 0;
    f_block_t *rr = add_block(F, 0, 0, true, 0.0);
    (void)add_block(F, 0, 1, false, dt_s);
    f_block_t *rth = add_block(F, 0, 2, true, 0.0);
    f_block_t *ra = add_block(F, 0, 3, true, 0.0);
    f_block_t *vr = add_block(F, 1, 0, true, 0.0);
    (void)add_block(F, 1, 1, false, 1.0);
    f_block_t *vth = add_block(F, 1, 2, true, 0.0);
    f_block_t *va = add_block(F, 1, 3, true, 0.0);
    (void)add_block(F, 2, 2, false, 1.0);
    f_block_t *thg = add_block(F, 2, 4, true, 0.0);
    (void)add_block(F, 3, 3, false, phi_a);
    (void)add_block(F, 4, 4, false, phi_g);
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            rr->m[i][j] = (i == j ? 1.0 : 0.0) + grad[i][j] * h2;
            rth->m[i][j] = -fx[i][j] * h2;
            ra->m[i][j] = -c_pb[i][j] * h2;
            vr->m[i][j] = grad[i][j] * dt_s;
            vth->m[i][j] = -fx[i][j] * dt_s;
            va->m[i][j] = -c_pb[i][j] * dt_s;
            thg->m[i][j] = -c_pb[i][j] * dt_s;
        }
    }
}

/* out = F p (left product), F sparse by blocks. */
static void f_times(const f_sparse_t *F, const double p[NAV_EKF_N][NAV_EKF_N],
                    double out[NAV_EKF_N][NAV_EKF_N])
{
    memset(out, 0, sizeof(double) * NAV_EKF_N * NAV_EKF_N);
    for (int k = 0; k < F->count; ++k) {
        const f_block_t *b = &F->b[k];
        int r0 = 3 * b->bi, c0 = 3 * b->bj;
        for (int i = 0; i < 3; ++i) {
            for (int col = 0; col < NAV_EKF_N; ++col) {
                double acc = b->full ? b->m[i][0] * p[c0][col] + b->m[i][1] * p[c0 + 1][col] +
                                           b->m[i][2] * p[c0 + 2][col]
                                     : b->s * p[c0 + i][col];
                out[r0 + i][col] += acc;
            }
        }
    }
}

/* out = m F^T (right product by the transpose), F sparse by blocks. */
static void times_ft(const double m[NAV_EKF_N][NAV_EKF_N], const f_sparse_t *F,
                     double out[NAV_EKF_N][NAV_EKF_N])
{
    memset(out, 0, sizeof(double) * NAV_EKF_N * NAV_EKF_N);
    for (int k = 0; k < F->count; ++k) {
        const f_block_t *b = &F->b[k];
        int r0 = 3 * b->bi, c0 = 3 * b->bj;
        for (int row = 0; row < NAV_EKF_N; ++row) {
            for (int i = 0; i < 3; ++i) {
                double acc = b->full ? m[row][c0] * b->m[i][0] + m[row][c0 + 1] * b->m[i][1] +
                                           m[row][c0 + 2] * b->m[i][2]
                                     : m[row][c0 + i] * b->s;
                out[row][r0 + i] += acc;
            }
        }
    }
}

/* Adds Q (docs/navigation.md): VRW and the accelerometer scale factor into the dr/dv blocks
 * (white acceleration of density q_a: dt^3/3, dt^2/2, dt), ARW and the gyro scale factor into
 * dtheta, the Gauss-Markov driving noise into the biases. All isotropic, so C Q C^T = Q. */
static void add_q(nav_ekf_t *f, double f_mps2, double w_radps, double dt_s)
{
    const nav_ekf_config_t *c = &f->cfg;
    double sfa = c->accel_sf * f_mps2, sfg = c->gyro_sf * w_radps;
    double q_a = c->accel_vrw_mps_rts * c->accel_vrw_mps_rts + 2.0 * sfa * sfa * c->sf_corr_time_s;
    double q_g = c->gyro_arw_rad_rts * c->gyro_arw_rad_rts + 2.0 * sfg * sfg * c->sf_corr_time_s;
    double phi, q_ba, q_bg;
    gauss_markov(c->accel_bias_sigma_mps2, c->accel_bias_tau_s, dt_s, &phi, &q_ba);
    gauss_markov(c->gyro_bias_sigma_radps, c->gyro_bias_tau_s, dt_s, &phi, &q_bg);
    for (int i = 0; i < 3; ++i) {
        int r = NAV_EKF_IR + i, v = NAV_EKF_IV + i;
        f->p[r][r] += q_a * dt_s * dt_s * dt_s / 3.0;
        f->p[r][v] += q_a * dt_s * dt_s / 2.0;
        f->p[v][r] += q_a * dt_s * dt_s / 2.0;
        f->p[v][v] += q_a * dt_s;
        f->p[NAV_EKF_ITH + i][NAV_EKF_ITH + i] += q_g * dt_s;
        f->p[NAV_EKF_IBA + i][NAV_EKF_IBA + i] += q_ba;
        f->p[NAV_EKF_IBG + i][NAV_EKF_IBG + i] += q_bg;
    }
}

static void symmetrize(double p[NAV_EKF_N][NAV_EKF_N])
{
    for (int i = 0; i < NAV_EKF_N; ++i) {
        for (int j = i + 1; j < NAV_EKF_N; ++j) {
            double m = 0.5 * (p[i][j] + p[j][i]);
            p[i][j] = m;
            p[j][i] = m;
        }
    }
}

static bool vec3_finite(vec3_t a)
{
    return isfinite(a.x) && isfinite(a.y) && isfinite(a.z);
}

nav_ekf_status_t nav_ekf_propagate(nav_ekf_t *f, const strapdown_state_t *s, vec3_t dv_body_mps,
                                   vec3_t dtheta_body_rad, double dt_s)
{
    if (f == NULL || s == NULL || !(dt_s > 0.0) || !isfinite(dt_s) || !vec3_finite(dv_body_mps) ||
        !vec3_finite(dtheta_body_rad)) {
        return NAV_EKF_E_INPUT;
    }
    double c_pb[3][3], grad[3][3];
    quat_to_matrix(s->q_pci_from_body, c_pb);
    zonal_gravity_gradient_point(&f->cfg.gravity, s->r_pci_m, grad);
    vec3_t f_pci =
        vec3_scale(strapdown_dv_pci(s->q_pci_from_body, dv_body_mps, dtheta_body_rad), 1.0 / dt_s);
    f_sparse_t F;
    build_f(f, c_pb, grad, f_pci, dt_s, &F);
    double fp[NAV_EKF_N][NAV_EKF_N];
    f_times(&F, f->p, fp);
    times_ft(fp, &F, f->p);
    add_q(f, vec3_norm(f_pci), vec3_norm(dtheta_body_rad) / dt_s, dt_s);
    symmetrize(f->p);
    f->propagations++;
    return NAV_EKF_OK;
}

nav_ekf_status_t nav_ray_ellipsoid(const ellipsoid_t *e, double omega_radps, double t_s,
                                   vec3_t r_pci_m, vec3_t b_pci, double *range_m, vec3_t *d_dr,
                                   vec3_t *d_db)
{
    if (e == NULL || range_m == NULL || d_dr == NULL || d_db == NULL) {
        return NAV_EKF_E_INPUT;
    }
    double angle_rad = omega_radps * t_s;
    vec3_t dr_pcpf, db_pcpf;
    int rc = ray_ellipsoid_range(e, frames_pci_to_pcpf(r_pci_m, angle_rad),
                                 frames_pci_to_pcpf(b_pci, angle_rad), range_m, &dr_pcpf, &db_pcpf);
    if (rc != RAY_ELLIPSOID_OK) {
        return rc == RAY_ELLIPSOID_NO_HIT ? NAV_EKF_E_NO_SURFACE : NAV_EKF_E_INPUT;
    }
    *d_dr = frames_pcpf_to_pci(dr_pcpf, angle_rad);
    *d_db = frames_pcpf_to_pci(db_pcpf, angle_rad);
    return NAV_EKF_OK;
}

static void set_row3(double h[NAV_EKF_N], int i0, vec3_t a)
{
    h[i0] = a.x;
    h[i0 + 1] = a.y;
    h[i0 + 2] = a.z;
}

nav_ekf_status_t nav_ekf_radar_rows(const strapdown_state_t *s, const ellipsoid_t *e,
                                    double omega_radps, double t_s, int beam, double h_range[15],
                                    double *range_pred_m, double h_vel[15], double *vel_pred_mps)
{
    if (s == NULL || h_range == NULL || h_vel == NULL || range_pred_m == NULL ||
        vel_pred_mps == NULL || beam < 0 || beam >= RADAR_BEAM_COUNT) {
        return NAV_EKF_E_INPUT;
    }
    memset(h_range, 0, sizeof(double) * NAV_EKF_N);
    memset(h_vel, 0, sizeof(double) * NAV_EKF_N);
    vec3_t b = quat_rotate(s->q_pci_from_body, radar_beam_body(beam));
    vec3_t d_dr, d_db;
    nav_ekf_status_t st =
        nav_ray_ellipsoid(e, omega_radps, t_s, s->r_pci_m, b, range_pred_m, &d_dr, &d_db);
    if (st != NAV_EKF_OK) {
        return st;
    }
    /* b_true = b + dtheta x b, so d range = d_db . (dtheta x b) = dtheta . (b x d_db) */
    set_row3(h_range, NAV_EKF_IR, d_dr);
    set_row3(h_range, NAV_EKF_ITH, vec3_cross(b, d_db));
    vec3_t v_rel = frames_relative_velocity(s->r_pci_m, s->v_pci_mps, omega_radps);
    *vel_pred_mps = vec3_dot(v_rel, b);
    /* v_rel = v - omega z x r: d/dr (b . v_rel) = omega z x b; d/d dtheta = b x v_rel */
    set_row3(h_vel, NAV_EKF_IR, vec3_scale(vec3_cross(vec3_make(0.0, 0.0, 1.0), b), omega_radps));
    set_row3(h_vel, NAV_EKF_IV, b);
    set_row3(h_vel, NAV_EKF_ITH, vec3_cross(b, v_rel));
    return NAV_EKF_OK;
}

void nav_ekf_feedback(nav_ekf_t *f, strapdown_state_t *s)
{
    if (f == NULL || s == NULL) {
        return;
    }
    const double *d = f->dx;
    s->r_pci_m = vec3_add(s->r_pci_m, vec3_make(d[0], d[1], d[2]));
    s->v_pci_mps = vec3_add(s->v_pci_mps, vec3_make(d[3], d[4], d[5]));
    s->q_pci_from_body =
        quat_normalize(quat_mul(quat_from_rotvec(vec3_make(d[6], d[7], d[8])), s->q_pci_from_body));
    f->accel_bias_body_mps2 = vec3_add(f->accel_bias_body_mps2, vec3_make(d[9], d[10], d[11]));
    f->gyro_bias_body_radps = vec3_add(f->gyro_bias_body_radps, vec3_make(d[12], d[13], d[14]));
    memset(f->dx, 0, sizeof f->dx);
}

/* One scalar update with row h, innovation nu and noise variance r_var: gate, then the Joseph
 * form (I - K h) P (I - K h)^T + K r K^T expanded for a scalar measurement,
 * P - K u^T - u K^T + (h u + r) K K^T with u = P h^T, which holds for any gain K and is
 * symmetric by construction. Returns whether it was accepted; *sigma = sqrt(S). */
static bool scalar_update(nav_ekf_t *f, const double h[NAV_EKF_N], double nu, double r_var,
                          double *sigma)
{
    double u[NAV_EKF_N];
    double hu = 0.0;
    for (int i = 0; i < NAV_EKF_N; ++i) {
        u[i] = 0.0;
        for (int j = 0; j < NAV_EKF_N; ++j) {
            u[i] += f->p[i][j] * h[j];
        }
        hu += h[i] * u[i];
    }
    double s = hu + r_var;
    *sigma = sqrt(s);
    if (!(s > 0.0) || !isfinite(nu) || nu * nu > f->cfg.gate_chi2 * s) {
        return false;
    }
    double k[NAV_EKF_N];
    for (int i = 0; i < NAV_EKF_N; ++i) {
        k[i] = u[i] / s;
        f->dx[i] += k[i] * nu;
    }
    for (int i = 0; i < NAV_EKF_N; ++i) {
        for (int j = 0; j < NAV_EKF_N; ++j) {
            f->p[i][j] += -k[i] * u[j] - u[i] * k[j] + s * k[i] * k[j];
        }
    }
    return true;
}

static double row_dot(const double h[NAV_EKF_N], const double x[NAV_EKF_N])
{
    double acc = 0.0;
    for (int i = 0; i < NAV_EKF_N; ++i) {
        acc += h[i] * x[i];
    }
    return acc;
}

nav_ekf_status_t nav_ekf_update_radar(nav_ekf_t *f, strapdown_state_t *s, const ellipsoid_t *e,
                                      double omega_radps, double t_s, int beam, double range_m,
                                      double vel_mps, nav_radar_result_t *out)
{
    if (f == NULL || out == NULL) {
        return NAV_EKF_E_INPUT;
    }
    memset(out, 0, sizeof *out);
    double hr[NAV_EKF_N], hv[NAV_EKF_N];
    nav_ekf_status_t st = nav_ekf_radar_rows(s, e, omega_radps, t_s, beam, hr, &out->range_pred_m,
                                             hv, &out->vel_pred_mps);
    if (st != NAV_EKF_OK) {
        return st;
    }
    if (f->cfg.use_range && isfinite(range_m)) {
        /* sigma from the predicted range: one from the measured range would correlate the
         * weight with the noise and bias the estimate short (about 2 frac^2 of the range) */
        double sig_m = f->cfg.radar_range_noise_frac * out->range_pred_m;
        out->range_innov_m = range_m - out->range_pred_m - row_dot(hr, f->dx);
        out->range_accepted =
            scalar_update(f, hr, out->range_innov_m, sig_m * sig_m, &out->range_sigma_m);
        if (out->range_accepted) {
            f->range_accepted++;
            nav_ekf_feedback(f, s);
            /* the velocity row at the corrected state */
            st = nav_ekf_radar_rows(s, e, omega_radps, t_s, beam, hr, &out->range_pred_m, hv,
                                    &out->vel_pred_mps);
        } else {
            f->range_rejected++;
        }
    }
    if (st == NAV_EKF_OK && f->cfg.use_velocity && isfinite(vel_mps)) {
        double sig_mps = f->cfg.radar_vel_sigma_mps;
        out->vel_innov_mps = vel_mps - out->vel_pred_mps - row_dot(hv, f->dx);
        out->vel_accepted =
            scalar_update(f, hv, out->vel_innov_mps, sig_mps * sig_mps, &out->vel_sigma_mps);
        if (out->vel_accepted) {
            f->vel_accepted++;
            nav_ekf_feedback(f, s);
        } else {
            f->vel_rejected++;
        }
    }
    return st;
}

void nav_ekf_inflate_position(nav_ekf_t *f, double sigma_m)
{
    for (int i = NAV_EKF_IR; i < NAV_EKF_IR + 3; i++) {
        f->p[i][i] += sigma_m * sigma_m;
    }
}

double nav_ekf_sigma(const nav_ekf_t *f, int i)
{
    if (f == NULL || i < 0 || i >= NAV_EKF_N || !(f->p[i][i] > 0.0)) {
        return 0.0;
    }
    return sqrt(f->p[i][i]);
}
