/* SPDX-License-Identifier: Apache-2.0
 * ekf.h - the navigation filter: an error-state (indirect, feedback) extended Kalman filter
 * around the strapdown solution of strapdown.h, in the form of Groves, "Principles of GNSS,
 * Inertial, and Multisensor Integrated Navigation Systems" (2nd ed., 2013), ch. 12 and 14, in
 * PCI axes (docs/navigation.md gives the equations).
 * Error state (15): dx = [dr (PCI), dv (PCI), dtheta (attitude error, PCI: C_true =
 * (I + [dtheta x]) C_est), d b_a (accelerometer bias, body), d b_g (gyro bias, body)],
 * true minus estimated. Propagation: F = I + A dt (plus A^2 dt^2 / 2 in the dr row, matching
 * the trapezoid position of strapdown.h) with the point-mass gravity gradient, the
 * specific-force coupling -[f x], the bias couplings -C and first-order Gauss-Markov biases
 * (exact exp(-dt / tau)); F P F^T by 3x3 blocks. Process noise from VRW and ARW densities;
 * the scale factors are not states: they enter as extra white noise of density
 * 2 (sf |f|)^2 tau_sf (the white equivalent of a Gauss-Markov error of sigma sf |f| and
 * correlation time tau_sf, conservative for t < 2 tau_sf).
 * Measurements: the terminal descent sensor's beams (fsw/lib/radar_beams.h): the exact
 * ray-ellipsoid range and the Doppler velocity v_rel . b, analytic partials, scalar sequential
 * updates in Joseph form, chi-square gating on the normalised innovation. After every accepted
 * scalar update the error is fed back into the strapdown state and the bias estimates, and dx
 * is reset to zero (so the next scalar update is linearised at the corrected state).
 * Use per frame: nav_ekf_correct_imu (removes the bias estimates from the increments),
 * nav_ekf_propagate (at the start-of-frame state), strapdown_step, then the radar updates.
 * Embedded-safe: fixed-size arrays, no heap, loops bounded by NAV_EKF_N, NAV_EKF_BLOCKS_MAX
 * or 3, no recursion.
 */
#ifndef EDL_NAV_EKF_H
#define EDL_NAV_EKF_H

#include <stdbool.h>
#include <stdint.h>

#include "geodesy.h"
#include "strapdown.h"
#include "vec3.h"

enum {
    NAV_EKF_N = 15,  /* error-state dimension */
    NAV_EKF_IR = 0,  /* index of dr */
    NAV_EKF_IV = 3,  /* dv */
    NAV_EKF_ITH = 6, /* dtheta */
    NAV_EKF_IBA = 9, /* d b_a */
    NAV_EKF_IBG = 12 /* d b_g */
};

/* chi-square 1 dof at 99.73 % (3 sigma): the default gate on nu^2 / S */
#define NAV_EKF_GATE_CHI2_1DOF_3SIGMA 9.0

typedef enum {
    NAV_EKF_OK = 0,
    NAV_EKF_E_INPUT,     /* NULL pointer, non-finite or out-of-range argument, bad config */
    NAV_EKF_E_NO_SURFACE /* the beam does not meet the ellipsoid: no range update possible */
} nav_ekf_status_t;

typedef struct {
    /* initial 1-sigma per axis of each block */
    double sigma0_pos_m, sigma0_vel_mps, sigma0_att_rad;
    double sigma0_accel_bias_mps2, sigma0_gyro_bias_radps;
    /* white noise densities: velocity random walk [m/s/sqrt(s)], angle random walk
     * [rad/sqrt(s)] */
    double accel_vrw_mps_rts, gyro_arw_rad_rts;
    /* bias Gauss-Markov steady-state sigma and correlation time; tau <= 0: random constant */
    double accel_bias_sigma_mps2, accel_bias_tau_s;
    double gyro_bias_sigma_radps, gyro_bias_tau_s;
    /* scale-factor 1-sigma [-] and the correlation time of their white-noise equivalent */
    double accel_sf, gyro_sf, sf_corr_time_s;
    /* radar: range noise 1-sigma as a fraction of the range, velocity noise 1-sigma */
    double radar_range_noise_frac, radar_vel_sigma_mps;
    double gate_chi2; /* reject when nu^2 / S exceeds this (> 0) */
    /* the field whose (point-mass) gradient enters F; the same one strapdown_step uses */
    zonal_gravity_t gravity;
    bool use_range, use_velocity;
} nav_ekf_config_t;

typedef struct {
    nav_ekf_config_t cfg;
    double p[NAV_EKF_N][NAV_EKF_N]; /* error covariance, kept symmetric */
    double dx[NAV_EKF_N];           /* error estimate, zero after each feedback */
    vec3_t accel_bias_body_mps2;    /* accumulated accelerometer bias estimate */
    vec3_t gyro_bias_body_radps;    /* accumulated gyro bias estimate */
    uint32_t propagations;
    uint32_t range_accepted, range_rejected;
    uint32_t vel_accepted, vel_rejected;
} nav_ekf_t;

typedef struct {
    double range_pred_m;  /* predicted range along the beam [m] */
    double range_innov_m; /* measured - predicted [m] */
    double range_sigma_m; /* sqrt(S) of the range innovation [m] */
    bool range_accepted;  /* passed the gate and was applied */
    double vel_pred_mps;  /* predicted v_rel . b [m/s] */
    double vel_innov_mps; /* measured - predicted [m/s] */
    double vel_sigma_mps; /* sqrt(S) [m/s] */
    bool vel_accepted;
} nav_radar_result_t;

/* The LN-200S-class defaults with the MSL-like TDS noise (values and sources in
 * docs/navigation.md); initial sigmas 933 m, 0.67 m/s, 0.01 deg (the plant's); gravity zero (GM =
 * 0: the caller sets the planet's field). Total: NULL c does nothing. */
void nav_ekf_config_default(nav_ekf_config_t *c);

/* Checks c (finite, sigmas >= 0, gate > 0, GM >= 0) and sets P = diag(sigma0^2), dx = 0, biases 0,
 * counters 0. NAV_EKF_OK or NAV_EKF_E_INPUT (f unchanged). */
nav_ekf_status_t nav_ekf_init(nav_ekf_t *f, const nav_ekf_config_t *c);

/* Removes the bias estimates from one frame's increments: dv -= b_a dt, dtheta -= b_g dt. */
void nav_ekf_correct_imu(const nav_ekf_t *f, vec3_t *dv_body_mps, vec3_t *dtheta_body_rad,
                         double dt_s);

/* P <- F P F^T + Q over dt_s > 0, linearised at s (the start-of-frame state) with the
 * corrected increments of the frame. */
nav_ekf_status_t nav_ekf_propagate(nav_ekf_t *f, const strapdown_state_t *s, vec3_t dv_body_mps,
                                   vec3_t dtheta_body_rad, double dt_s);

/* The range [m] from r_pci_m along the PCI unit vector b_pci to the ellipsoid at time t_s
 * (PCPF = PCI rotated by omega t, fsw/lib/frames.h; fsw/lib/ray_ellipsoid.h), and its partials d
 * range / d r_pci and d range / d b_pci. NAV_EKF_E_NO_SURFACE when the ray misses or starts inside.
 */
nav_ekf_status_t nav_ray_ellipsoid(const ellipsoid_t *e, double omega_radps, double t_s,
                                   vec3_t r_pci_m, vec3_t b_pci, double *range_m, vec3_t *d_dr,
                                   vec3_t *d_db);

/* The measurement rows of beam (0..RADAR_BEAM_COUNT-1) at s: h_range[15] and h_vel[15],
 * with the predictions. Used by the update, exposed for tests. */
nav_ekf_status_t nav_ekf_radar_rows(const strapdown_state_t *s, const ellipsoid_t *e,
                                    double omega_radps, double t_s, int beam, double h_range[15],
                                    double *range_pred_m, double h_vel[15], double *vel_pred_mps);

/* The range (if cfg.use_range and range_m is finite; noise sigma radar_range_noise_frac times
 * the predicted range) and then velocity (if cfg.use_velocity and vel_mps is finite) updates
 * of one beam, each gated and counted, each accepted one fed back into s. out is always filled
 * (zeros for a skipped measurement). */
nav_ekf_status_t nav_ekf_update_radar(nav_ekf_t *f, strapdown_state_t *s, const ellipsoid_t *e,
                                      double omega_radps, double t_s, int beam, double range_m,
                                      double vel_mps, nav_radar_result_t *out);

/* Folds dx into s (r += dr, v += dv, q = q(dtheta) * q) and into the bias estimates, then
 * zeroes dx. The covariance reset Jacobian is taken as identity (first order in dtheta). */
void nav_ekf_feedback(nav_ekf_t *f, strapdown_state_t *s);

/* Adds sigma_m^2 to the variance of each position axis (a PSD addition: P stays a
 * covariance). Used when an excluded radar beam had been steering the estimate, so that the
 * other beams, which the gate would reject against the too-small P, can correct it. */
void nav_ekf_inflate_position(nav_ekf_t *f, double sigma_m);

/* 1-sigma of state i (sqrt P_ii), 0 for i out of range. */
double nav_ekf_sigma(const nav_ekf_t *f, int i);

#endif /* EDL_NAV_EKF_H */
