/* SPDX-License-Identifier: Apache-2.0
 *
 * Scenario keys of the entry-to-touchdown GN&C (host side, DESIGN §8): the bank
 * pseudo-controller (fsw.controller, report Table 5.4.1.1), theoretical entry guidance
 * (fsw.guidance mode theoretical, Table 5.2.3.1), gravity-turn terminal guidance
 * (fsw.terminal_guidance, Table 5.2.3.3), engines (propulsion) and mass-drop events. The
 * typed values live in scenario_t.gnc; scenario_gnc.c parses and range-checks them.
 */
#ifndef EDL_SCENARIO_GNC_H
#define EDL_SCENARIO_GNC_H

#include <stdbool.h>
#include <stdint.h>

typedef struct {
    /* fsw.controller {mode: bank_pc, ...} */
    bool pseudo;
    double max_accel_radps2; /* max_accel_dps2 (CTRL_MAXACCEL, default 5) */
    double max_rate_radps;   /* max_rate_dps (CTRL_MAXRATE, default 20) */
    int64_t dt_ns;           /* dt_s (CTRL_DT, default the FSW frame) */
    uint32_t osmode; /* overshoot: normal|no_overshoot|no_wrong_way (perfect -> mode perfect) */
    int32_t idir;    /* direction: under|left|shortest|right|over = -2..2 */

    /* fsw.guidance {mode: theoretical, ...} */
    double bank_init_rad, decel_target_mps2, capture_decel_mps2, omega_n_radps, zeta;
    double scale_height_m, lift_drag, vel_liftup_mps, vel_ha_mps, bank_gain_ha;
    double bank_limit_ha_rad, target_lat_rad, target_lon_rad, crossrange_offset_m;
    double delaz_deadband_rad;
    bool has_lift_drag, guid_pick_bnkdir, ha_init, lock_azim_pd, set_delaz_past_targ;
    int32_t bnkdir;

    /* fsw.terminal_guidance {mode: gravity_turn, ...} */
    bool gravity_turn;
    uint32_t gt_mode, gt_profile, gt_type;
    double gt_g_mps2, gt_htarg_m, gt_vtarg_mps, gt_isp_s, gt_min_thrust_n, gt_c0, gt_c1;
    double gt_arm_velocity_mps;
    bool has_gt_g, has_gt_isp, has_gt_min_thrust;
    uint32_t ignition_staging_mask; /* ignition_staging_bit */

    /* propulsion {engines, thrust_per_engine_n, isp_s, throttle_min, throttle_max, propellant_kg}
     */
    bool has_propulsion;
    uint32_t engines;
    double thrust_per_engine_n, isp_s, throttle_min, throttle_max, propellant_kg;
} scenario_gnc_t;

#endif
