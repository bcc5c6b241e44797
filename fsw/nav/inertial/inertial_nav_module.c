/* SPDX-License-Identifier: Apache-2.0
 *
 * Inertial navigation over the module contract (see inertial_nav_module.h): the strapdown and
 * EKF of fsw/nav (equations in docs/navigation.md) fed from Sensors, their state turned into
 * guidance's nav_state_t. Embedded-safe: no heap, no OS, bounded loops.
 */
#include "inertial_nav_module.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "frames.h"

static void ekf_config(const inertial_nav_config_t *c, nav_ekf_config_t *e)
{
    nav_ekf_config_default(e);
    e->sigma0_pos_m = c->init_sigma_pos_m;
    e->sigma0_vel_mps = c->init_sigma_vel_mps;
    e->sigma0_att_rad = c->init_sigma_att_rad;
    e->sigma0_accel_bias_mps2 = c->init_sigma_accel_bias_mps2;
    e->sigma0_gyro_bias_radps = c->init_sigma_gyro_bias_radps;
    e->accel_vrw_mps_rts = c->accel_vrw_mps_per_rts;
    e->gyro_arw_rad_rts = c->gyro_arw_rad_per_rts;
    e->accel_bias_sigma_mps2 = c->accel_bias_gm_sigma_mps2;
    e->accel_bias_tau_s = c->accel_bias_gm_tau_s;
    e->gyro_bias_sigma_radps = c->gyro_bias_gm_sigma_radps;
    e->gyro_bias_tau_s = c->gyro_bias_gm_tau_s;
    e->accel_sf = c->accel_sf;
    e->gyro_sf = c->gyro_sf;
    e->sf_corr_time_s = c->sf_corr_time_s;
    e->radar_range_noise_frac = c->radar_range_noise_frac;
    e->radar_vel_sigma_mps = c->radar_vel_sigma_mps;
    e->gate_chi2 = c->gate_chi2;
    e->use_range = c->radar_updates != 0u;
    e->use_velocity = c->radar_updates != 0u;
}

int inertial_nav_module_init(inertial_nav_module_t *m, const inertial_nav_config_t *cfg,
                             const fsw_core_config_t *core)
{
    if (m == NULL || cfg == NULL || core == NULL) {
        return -1;
    }
    memset(m, 0, sizeof *m);
    m->cfg = *cfg;
    m->nav_cfg.ellipsoid.eq_radius_m = core->eq_radius_m;
    m->nav_cfg.ellipsoid.polar_radius_m = core->polar_radius_m;
    m->nav_cfg.g0_mps2 = core->g0_mps2;
    m->omega_radps = core->omega_radps;
    ekf_config(cfg, &m->ekf_cfg);
    zonal_gravity_t *g = &m->ekf_cfg.gravity;
    memset(g, 0, sizeof *g);
    g->gm_m3s2 = cfg->gm_m3s2;
    g->j_coeff[2] = cfg->j2;
    g->j_coeff[3] = cfg->j3;
    g->j_coeff[4] = cfg->j4;
    for (int n = 2; n <= ZONAL_GRAVITY_J_MAX; n++) {
        g->j_ref_radius_m[n] = core->eq_radius_m;
    }
    return nav_ekf_init(&m->ekf, &m->ekf_cfg) == NAV_EKF_OK ? 0 : -1;
}

void inertial_nav_module_reset(inertial_nav_module_t *m)
{
    inertial_nav_config_t cfg = m->cfg;
    nav_config_t nav_cfg = m->nav_cfg;
    nav_ekf_config_t e = m->ekf_cfg;
    memset(m, 0, sizeof *m);
    m->cfg = cfg;
    m->nav_cfg = nav_cfg;
    m->ekf_cfg = e;
    (void)nav_ekf_init(&m->ekf, &m->ekf_cfg); /* accepted at init: cannot fail now */
    beam_check_init(&m->beam_check);
}

static vec3_t from_array(const double a[3])
{
    return vec3_make(a[0], a[1], a[2]);
}

static bool finite3(const double a[3])
{
    return isfinite(a[0]) && isfinite(a[1]) && isfinite(a[2]);
}

/* The initial knowledge: position, velocity and a unit attitude quaternion. */
static bool take_initial(inertial_nav_module_t *m, const fsw_sensors_t *s)
{
    const double *q = s->q_pci_from_body;
    double qn = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!finite3(s->pos_pci_m) || !finite3(s->vel_pci_mps) || !(fabs(qn - 1.0) < 1e-6)) {
        return false;
    }
    m->sd.r_pci_m = from_array(s->pos_pci_m);
    m->sd.v_pci_mps = from_array(s->vel_pci_mps);
    m->sd.q_pci_from_body = quat_normalize(quat_make(q[0], q[1], q[2], q[3]));
    (void)nav_ekf_init(&m->ekf, &m->ekf_cfg);
    m->t_ns = s->t_ns;
    m->initialised = true;
    return true;
}

/* The cross-beam check of this frame's ranges (beam_check.h), at the navigated state before
 * any update. A newly excluded beam that had been used: the position covariance is reopened by
 * the range error it implies (its deviation times its range), so that the other beams can
 * correct what it pulled in. */
static void check_beams(inertial_nav_module_t *m, const fsw_sensors_t *s, double t_s)
{
    double q[RADAR_BEAM_COUNT] = {0};
    double range_pred_m[RADAR_BEAM_COUNT] = {0};
    uint32_t mask = 0u;
    for (int b = 0; b < RADAR_BEAM_COUNT; b++) {
        double hr[NAV_EKF_N], hv[NAV_EKF_N], vel_pred_mps;
        if ((s->radar_valid_mask & (1u << (unsigned)b)) == 0u ||
            nav_ekf_radar_rows(&m->sd, &m->nav_cfg.ellipsoid, m->omega_radps, t_s, b, hr,
                               &range_pred_m[b], hv, &vel_pred_mps) != NAV_EKF_OK ||
            !(range_pred_m[b] > 0.0)) {
            continue;
        }
        q[b] = s->radar_range_m[b] / range_pred_m[b] - 1.0;
        mask |= 1u << (unsigned)b;
    }
    uint32_t newly = beam_check_update(&m->beam_check, q, mask);
    for (int b = 0; b < RADAR_BEAM_COUNT; b++) {
        if ((newly & (1u << (unsigned)b)) != 0u && m->range_used[b] > 0u) {
            nav_ekf_inflate_position(&m->ekf, fabs(m->beam_check.dev_frac[b]) * range_pred_m[b]);
        }
    }
}

/* The radar beams of this frame (mode imu_radar): a range (unless the cross-beam check has
 * excluded the beam) and a velocity update each. */
static void radar_updates(inertial_nav_module_t *m, const fsw_sensors_t *s)
{
    double t_s = (double)s->t_ns * 1.0e-9;
    check_beams(m, s, t_s);
    for (int b = 0; b < RADAR_BEAM_COUNT; b++) {
        uint32_t bit = 1u << (unsigned)b;
        if ((s->radar_valid_mask & bit) == 0u) {
            continue;
        }
        bool excluded = (m->beam_check.excluded_mask & bit) != 0u;
        double range_m = excluded ? NAN : s->radar_range_m[b];
        nav_radar_result_t res;
        if (nav_ekf_update_radar(&m->ekf, &m->sd, &m->nav_cfg.ellipsoid, m->omega_radps, t_s, b,
                                 range_m, s->radar_vel_mps[b], &res) != NAV_EKF_OK) {
            continue; /* the navigated beam misses the ellipsoid: no prediction to compare */
        }
        m->range_excluded += excluded ? 1u : 0u;
        m->range_used[b] += res.range_accepted ? 1u : 0u;
        m->radar_updated_mask |= bit;
        m->range_innov_norm[b] =
            res.range_sigma_m > 0.0 ? res.range_innov_m / res.range_sigma_m : 0.0;
        double v = res.vel_sigma_mps > 0.0 ? fabs(res.vel_innov_mps / res.vel_sigma_mps) : 0.0;
        m->vel_innov_norm_max = fmax(m->vel_innov_norm_max, v);
    }
}

/* One frame of IMU increments: bias correction, covariance propagation from the frame-start
 * state, strapdown, then the radar. *sensed_pci is the frame's mean sensed acceleration. */
static bool take_imu(inertial_nav_module_t *m, const fsw_sensors_t *s, vec3_t *sensed_pci)
{
    double dt_s = (double)(s->t_ns - m->t_ns) * 1.0e-9;
    if (!finite3(s->imu_dv_body_mps) || !finite3(s->imu_dtheta_body_rad) || !(dt_s > 0.0)) {
        return false;
    }
    vec3_t dv = from_array(s->imu_dv_body_mps), dth = from_array(s->imu_dtheta_body_rad);
    nav_ekf_correct_imu(&m->ekf, &dv, &dth, dt_s);
    if (nav_ekf_propagate(&m->ekf, &m->sd, dv, dth, dt_s) != NAV_EKF_OK) {
        return false;
    }
    *sensed_pci = vec3_scale(strapdown_dv_pci(m->sd.q_pci_from_body, dv, dth), 1.0 / dt_s);
    strapdown_step(&m->sd, &m->ekf_cfg.gravity, dv, dth, dt_s);
    m->t_ns = s->t_ns;
    if (m->cfg.radar_updates != 0u && s->radar_valid_mask != 0u) {
        radar_updates(m, s);
    }
    return true;
}

void inertial_nav_module_step(inertial_nav_module_t *m, const fsw_navigation_in_t *in,
                              fsw_navigation_out_t *out)
{
    const fsw_sensors_t *s = in->sensors;
    out->ok = 0u;
    memset(m->range_innov_norm, 0, sizeof m->range_innov_norm);
    m->vel_innov_norm_max = 0.0;
    m->radar_updated_mask = 0u;
    vec3_t sensed_pci = vec3_make(0.0, 0.0, 0.0);
    bool ok = false;
    if ((s->status_flags & FSW_SENSORS_NAV_INIT) != 0u) {
        ok = take_initial(m, s);
    } else if (m->initialised && (s->status_flags & FSW_SENSORS_IMU) != 0u) {
        ok = take_imu(m, s, &sensed_pci);
    }
    if (!ok) {
        return;
    }
    out->ok = nav_from_pci(&m->nav_cfg, m->sd.r_pci_m, m->sd.v_pci_mps, m->omega_radps,
                           (double)m->t_ns * 1.0e-9, sensed_pci, s->mass_kg, &out->nav) == NAV_OK
                  ? 1u
                  : 0u;
}

static void put3(double out[3], vec3_t v)
{
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
}

static void sigma3(const nav_ekf_t *f, int first, double out[3])
{
    for (int i = 0; i < 3; i++) {
        out[i] = nav_ekf_sigma(f, first + i);
    }
}

/* Root-sum-square of the three 1 sigmas of a block. */
static double sigma_rss(const nav_ekf_t *f, int first)
{
    double s[3];
    sigma3(f, first, s);
    return sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
}

void inertial_nav_module_telemetry(const inertial_nav_module_t *m, const fsw_tlm_in_t *in,
                                   inertial_nav_tlm_t *tlm)
{
    (void)in;
    put3(tlm->pos_pci_m, m->sd.r_pci_m);
    put3(tlm->vel_pci_mps, m->sd.v_pci_mps);
    tlm->sigma_pos_m = sigma_rss(&m->ekf, NAV_EKF_IR);
    tlm->radar_accepted = m->ekf.range_accepted + m->ekf.vel_accepted;
    tlm->radar_rejected = m->ekf.range_rejected + m->ekf.vel_rejected + m->range_excluded;
}

int32_t inertial_nav_config_check(const inertial_nav_config_t *cfg, const fsw_core_config_t *core)
{
    /* every rule of the filter's configuration (finite, sigmas >= 0, gate > 0) is a range of
     * the block's description */
    (void)cfg;
    (void)core;
    return -1;
}
