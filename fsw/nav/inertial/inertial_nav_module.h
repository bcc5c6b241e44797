/* SPDX-License-Identifier: Apache-2.0
 *
 * The inertial navigation module of the navigation slot (fsw/core/fsw_module.h, module.toml):
 * modes imu and imu_radar. Frame 0's Sensors carry the initial knowledge (FSW_SENSORS_NAV_INIT:
 * position, velocity, attitude); every later frame its IMU increments (FSW_SENSORS_IMU), which
 * the strapdown (fsw/nav/strapdown.h) integrates with the block's zonal J2-J4 gravity while the
 * error-state EKF (fsw/nav/ekf.h) propagates its covariance; in imu_radar each valid TDS beam
 * is a range and a velocity update, chi-square gated, its range also checked against the other
 * beams' (fsw/nav/beam_check.h: a beam that departs from them is excluded, and if it had been
 * steering the estimate the position covariance is reopened). Guidance gets nav_state_t built from
 * the navigated PCI state by nav_from_pci (fsw/nav/nav.h), its sensed acceleration the bias-
 * corrected IMU velocity increment / dt rotated to PCI. Embedded rules (docs/design.md §5).
 */
#ifndef EDL_INERTIAL_NAV_MODULE_H
#define EDL_INERTIAL_NAV_MODULE_H

#include <stdbool.h>
#include <stdint.h>

#include "beam_check.h"
#include "ekf.h"
#include "fsw_module.h"
#include "radar_beams.h"
#include "strapdown.h"

typedef struct {
    inertial_nav_config_t cfg;
    nav_config_t nav_cfg;     /* the navigation ellipsoid and g0 */
    double omega_radps;       /* the planet's rotation known to navigation (core block) */
    nav_ekf_config_t ekf_cfg; /* with the zonal J2-J4 gravity the strapdown integrates too */
    nav_ekf_t ekf;
    strapdown_state_t sd;
    bool initialised; /* the initial knowledge has arrived */
    int64_t t_ns;     /* time of the navigated state */
    /* this frame's radar updates (zeroed at each frame) */
    double range_innov_norm[RADAR_BEAM_COUNT]; /* nu / sqrt(S) of each beam's range */
    double vel_innov_norm_max;                 /* largest |nu / sqrt(S)| of the velocities */
    uint32_t radar_updated_mask;
    beam_check_t beam_check;
    uint32_t range_used[RADAR_BEAM_COUNT]; /* each beam's accepted range updates */
    uint32_t range_excluded;               /* ranges of excluded beams not used */
} inertial_nav_module_t;

int inertial_nav_module_init(inertial_nav_module_t *m, const inertial_nav_config_t *cfg,
                             const fsw_core_config_t *core);
void inertial_nav_module_reset(inertial_nav_module_t *m);
void inertial_nav_module_step(inertial_nav_module_t *m, const fsw_navigation_in_t *in,
                              fsw_navigation_out_t *out);
void inertial_nav_module_telemetry(const inertial_nav_module_t *m, const fsw_tlm_in_t *in,
                                   inertial_nav_tlm_t *tlm);
int32_t inertial_nav_config_check(const inertial_nav_config_t *cfg, const fsw_core_config_t *core);

#endif
