/* SPDX-License-Identifier: Apache-2.0
 *
 * Gravity-turn terminal descent guidance (report §5.2.3.1-3, Tables 5.2.3.3-4;
 * docs/guidance/theoretical.md, gravity turn). Flat planet, drag neglected, thrust anti-parallel to
 * the planet-relative velocity; psi = angle of the velocity from the downward vertical, n = T/(m
 * g): V' = g cos psi - n g,  psi' = -(g/V) sin psi,  h' = -V cos psi,  x' = V sin psi. Constant n,
 * u = tan(psi/2): V = V0 (u/u0)^(n-1) (1+u^2)/(1+u0^2), and from it, in closed form between u0 and
 * the u_f where V = GT_VTARG (found by bisection), dh = w^2/g [1/(2n-2) - u^4/(2n+2)],  t = w/g
 * [1/(n-1) + u^2/(n+1)], x = 2 w^2/g [u/(2n-1) + u^3/(2n+1)],  w = K u^(n-1), each evaluated u0
 * minus u_f (for V_f = 0 these are the notes' stopping formulas). A linear profile n(t) = n0 + n1 t
 * (GT_THRUST_PROFILE 1) is integrated (RK4, bounded steps). GT_THRUST_TYPE selects whether the
 * profile value is thrust-to-mass [m/s^2] or thrust-to-weight [-] (they differ by GT_G).
 * Modes (GT_MODE): 0 predict - altitude loss of the nominal profile each cycle, ignition when
 * it reaches h - GT_HTARG; 1 execute - the profile scale that meets GT_HTARG at GT_VTARG
 * (bisection; for V_f = 0 and constant n the root of the notes' quadratic
 * 8 g H n^2 - 4 V^2 cos(psi) n - [8 g H + V^2 (3 + cos 2psi)] = 0), thrust clamped to
 * [GT_MIN_THRUST, max], ETA = T/T_max <= 1; 2 hold - constant velocity to touchdown: thrust
 * cancels gravity and steers the velocity to a vertical descent at GT_VTARG (first-order,
 * time constant GT_HOLD_TAU_S), no longer along -V.
 */
#ifndef EDL_GRAVITY_TURN_H
#define EDL_GRAVITY_TURN_H

#include <stdbool.h>
#include <stdint.h>

#include "edl_blocks.h"
#include "nav.h"

/* GT_MODE, GT_THRUST_PROFILE, GT_THRUST_TYPE (report Table 5.2.3.3). */
typedef enum { FSW_GT_PREDICT = 0, FSW_GT_EXECUTE = 1, FSW_GT_HOLD = 2 } fsw_gt_mode_t;
typedef enum { FSW_GT_PROFILE_CONSTANT = 0, FSW_GT_PROFILE_LINEAR = 1 } fsw_gt_profile_t;
typedef enum { FSW_GT_TYPE_THRUST_TO_MASS = 0, FSW_GT_TYPE_THRUST_TO_WEIGHT = 1 } fsw_gt_type_t;

#define GT_BISECT_ITERS  60u  /* bisections of u_f: 2^-60 of the bracket */
#define GT_SCALE_ITERS   44u  /* bisections of the profile scale: 2^-44 (6e-14) of the bracket */
#define GT_PREDICT_STEPS 400u /* RK4 steps of a linear-profile prediction */
#define GT_HOLD_TAU_S    2.0  /* hold mode: speed error time constant */

typedef struct {
    double alt_loss_m;   /* altitude lost to reach V_f */
    double time_s;       /* burn time */
    double distance_m;   /* ground distance */
    double n_integral_s; /* integral of n dt (propellant: m0 (1 - exp(-g int n / (g0 Isp)))) */
    bool ok;             /* false: the profile cannot slow the vehicle to V_f */
} gt_prediction_t;

/* Prediction from speed v0 and off-vertical angle psi0 to speed vf with n(t) = n0 + n1 t. */
gt_prediction_t gt_predict(double v0_mps, double psi0_rad, double vf_mps, double g_mps2, double n0,
                           double n1_per_s);

typedef struct {
    gravity_turn_config_t cfg; /* its table block (GT_* inputs) */
    double g0_mps2;            /* standard gravity of the propellant prediction (Isp) */
    fsw_gt_mode_t mode;
    double t_burn_s;       /* time since ignition */
    double n0_nom, n1_nom; /* nominal profile as thrust-to-weight in GT_G */
} gravity_turn_state_t;

typedef struct {
    fsw_gt_mode_t mode; /* GT_MODE after this cycle */
    bool engine_on;
    double eta;            /* ETA */
    double thrust_cmd_n;   /* GT_THRUST_CMD */
    double accel_cmd_mps2; /* GT_ACCEL_CMD */
    double alt_loss_m;     /* GT_ALT_LOSS (nominal profile, from here) */
    double time_to_go_s;
    double prop_pred_kg;
    double thrust_dir_pcpf[3];
} gravity_turn_output_t;

/* 0 ok; -1 on bad configuration. */
int gravity_turn_init(gravity_turn_state_t *st, const gravity_turn_config_t *cfg, double g0_mps2);

/* One guidance cycle of dt_s. In predict mode the predictor runs only once armed (below the
 * arm velocity, descending); GT_ALT_LOSS is 0 before. */
void gravity_turn_step(gravity_turn_state_t *st, const nav_state_t *nav, double dt_s,
                       gravity_turn_output_t *out);

#endif
