/* SPDX-License-Identifier: Apache-2.0
 *
 * Bank-angle controller between every guidance and the Commands (report §5.4.1).
 * Mode 'perfect': the bank follows the command exactly each frame; CTRL_BNKDOT is the
 * frame-to-frame rate. Mode 'pseudo' (the report's bank pseudo-controller, BPC): second-order
 * bank dynamics, |bank_ddot| <= CTRL_MAXACCEL and |bank_dot| <= CTRL_MAXRATE, with its own
 * states integrated at CTRL_DT (several steps per base frame), overshoot modes normal / no
 * overshoot / no wrong way (CTRL_OSMODE 0/1/2) and direction modes under / left / shortest /
 * right / over (CTRL_IDIR_FLAG -2..2). Equations: docs/guidance/bank-controller.md (time-optimal
 * bang-bang towards the command, braking at the constant deceleration that stops on the command).
 */
#ifndef EDL_BANK_CONTROLLER_H
#define EDL_BANK_CONTROLLER_H

#include <stdbool.h>
#include <stdint.h>

#define FSW_CTRL_SUBSTEPS_MAX 1000u /* controller steps per base frame (loop bound) */

typedef enum {
    FSW_CONTROLLER_PERFECT = 0, /* the bank follows the command each frame */
    FSW_CONTROLLER_PSEUDO = 1   /* bank pseudo-controller, report §5.4.1 */
} fsw_controller_mode_t;

/* CTRL_OSMODE 0/1/2 (the report's -1 "perfect" is FSW_CONTROLLER_PERFECT). */
typedef enum {
    FSW_CTRL_OS_NORMAL = 0,
    FSW_CTRL_OS_NO_OVERSHOOT = 1,
    FSW_CTRL_OS_NO_WRONG_WAY = 2
} fsw_ctrl_osmode_t;

typedef struct {
    fsw_controller_mode_t mode;
    double frame_s;    /* base frame */
    double dt_s;       /* CTRL_DT (pseudo mode) */
    uint32_t substeps; /* CTRL_DT steps per base frame */
    double max_accel_radps2;
    double max_rate_radps;
    fsw_ctrl_osmode_t osmode;
    int32_t idir;
} bank_controller_config_t;

typedef struct {
    bank_controller_config_t cfg;
    double bank_rad;        /* CTRL_BNKANG, in (-pi, pi] */
    double bank_rate_radps; /* CTRL_BNKDOT */
    double bank_cmd_rad;    /* CTRL_BNKCMD */
    bool started;
} bank_controller_state_t;

/* 0 ok; -1 on an unknown mode, a non-positive period or bad pseudo-controller limits. */
int bank_controller_init(bank_controller_state_t *st, const bank_controller_config_t *cfg);

/* One base frame towards bank_cmd_rad (radians, any value: wrapped to (-pi, pi]). */
void bank_controller_step(bank_controller_state_t *st, double bank_cmd_rad);

/* Start (or restart) from a known attitude at rest, e.g. the entry interface bank. */
void bank_controller_reset(bank_controller_state_t *st, double bank_rad);

/* The signed angle the controller will turn through to reach cmd from bank under the
 * direction flag idir: the flag applies to reversals (command and bank on opposite sides
 * of the 0/180 deg line); any other move takes the shortest way. */
double bank_controller_error_rad(double bank_rad, double cmd_rad, int32_t idir);

#endif
