/* SPDX-License-Identifier: Apache-2.0
 *
 * Bank-angle controller: perfect mode and the bank pseudo-controller (report §5.4.1, Tables
 * 5.4.1.1-2; docs/guidance/bank-controller.md). Time-optimal bang-bang with exact
 * constant-acceleration kinematics inside each CTRL_DT step (the rate limit is hit mid-step, not a
 * step late). Braking starts when one more accelerating step could no longer stop on the command;
 * it then uses the constant deceleration w^2 / (2 |e|) that stops exactly there, which is at most
 * CTRL_MAXACCEL unless the command moved (normal mode then overshoots, no-overshoot mode exceeds
 * the limit, no-wrong-way mode snaps to the command once the rate points away). Embedded-safe.
 */
#include "bank_controller.h"

#include <math.h>
#include <stddef.h>

#include "angle.h"

int bank_controller_init(bank_controller_state_t *st, const bank_controller_config_t *cfg)
{
    if (st == NULL || cfg == NULL || !(cfg->frame_s > 0.0) || !(cfg->dt_s > 0.0)) {
        return -1;
    }
    bool pseudo_ok = cfg->max_accel_radps2 > 0.0 && cfg->max_rate_radps > 0.0 &&
                     isfinite(cfg->max_accel_radps2) && isfinite(cfg->max_rate_radps) &&
                     cfg->substeps >= 1u && cfg->substeps <= FSW_CTRL_SUBSTEPS_MAX &&
                     cfg->osmode <= FSW_CTRL_OS_NO_WRONG_WAY && cfg->idir >= -2 && cfg->idir <= 2;
    if (cfg->mode != FSW_CONTROLLER_PERFECT && !(cfg->mode == FSW_CONTROLLER_PSEUDO && pseudo_ok)) {
        return -1;
    }
    st->cfg = *cfg;
    bank_controller_reset(st, 0.0);
    st->started = false;
    return 0;
}

void bank_controller_reset(bank_controller_state_t *st, double bank_rad)
{
    st->bank_rad = angle_wrap_pi(bank_rad);
    st->bank_cmd_rad = st->bank_rad;
    st->bank_rate_radps = 0.0;
    st->started = true;
}

double bank_controller_error_rad(double bank_rad, double cmd_rad, int32_t idir)
{
    double shortest = angle_wrap_pi(cmd_rad - bank_rad);
    bool reversal = (bank_rad > 0.0 && cmd_rad < 0.0) || (bank_rad < 0.0 && cmd_rad > 0.0);
    if (idir == 0 || !reversal) {
        return shortest;
    }
    double over = cmd_rad - bank_rad; /* both in (-pi, pi]: this arc never crosses 180 deg */
    double under = over - copysign(2.0 * ANGLE_PI, over);
    switch (idir) {
    case -2:
        return under;
    case -1:
        return over < 0.0 ? over : under;
    case 1:
        return over > 0.0 ? over : under;
    default:
        return over;
    }
}

/* Advances bank and rate over dt with acceleration acc, saturating the rate at +-max_rate
 * (exact piecewise kinematics). */
static void integrate(bank_controller_state_t *st, double acc, double dt)
{
    double w = st->bank_rate_radps;
    double wmax = st->cfg.max_rate_radps;
    double w_end = w + acc * dt;
    double dtheta;
    if (fabs(w_end) > wmax && acc != 0.0) {
        double w_lim = copysign(wmax, w_end);
        double t1 = fmax(0.0, fmin(dt, (w_lim - w) / acc));
        dtheta = w * t1 + 0.5 * acc * t1 * t1 + w_lim * (dt - t1);
        w_end = w_lim;
    } else {
        dtheta = w * dt + 0.5 * acc * dt * dt;
    }
    st->bank_rad = angle_wrap_pi(st->bank_rad + dtheta);
    st->bank_rate_radps = w_end;
}

/* True when one more full-acceleration step towards the command (sign dir) would leave
 * too little room to stop on it. */
static bool must_brake(const bank_controller_state_t *st, double e, double dir)
{
    double a = st->cfg.max_accel_radps2, dt = st->cfg.dt_s;
    double w = st->bank_rate_radps * dir; /* speed towards the command */
    double w1 = fmin(w + a * dt, st->cfg.max_rate_radps);
    double t1 = (w1 - w) / a;
    double travel = w * t1 + 0.5 * a * t1 * t1 + w1 * (dt - t1);
    return fabs(e) - travel < w1 * w1 / (2.0 * a);
}

static void pseudo_substep(bank_controller_state_t *st, double cmd)
{
    const bank_controller_config_t *c = &st->cfg;
    double a = c->max_accel_radps2, dt = c->dt_s, w = st->bank_rate_radps;
    double e = bank_controller_error_rad(st->bank_rad, cmd, c->idir);
    double dir = e >= 0.0 ? 1.0 : -1.0;
    bool toward = w * dir > 0.0;
    bool away = w * dir < 0.0;
    bool tiny = fabs(e) <= 0.25 * a * dt * dt && fabs(w) <= 0.5 * a * dt;
    if (tiny || (away && c->osmode == FSW_CTRL_OS_NO_WRONG_WAY)) {
        st->bank_rad = cmd; /* reachable within this step, or no-wrong-way: force */
        st->bank_rate_radps = 0.0;
        return;
    }
    if (!toward || !must_brake(st, e, dir)) {
        integrate(st, dir * a, dt);
        return;
    }
    double need = w * w / (2.0 * fabs(e)); /* stops exactly on the command */
    if (fabs(w) * dt >= 2.0 * fabs(e) &&
        (need <= a * (1.0 + 1e-9) || c->osmode != FSW_CTRL_OS_NORMAL)) {
        st->bank_rad = cmd; /* arrives within this step */
        st->bank_rate_radps = 0.0;
        return;
    }
    double decel = c->osmode == FSW_CTRL_OS_NORMAL ? fmin(need, a) : need;
    integrate(st, -dir * decel, dt);
}

void bank_controller_step(bank_controller_state_t *st, double bank_cmd_rad)
{
    double previous_rad = st->bank_rad;
    bool started = st->started;
    st->started = true;
    if (st->cfg.mode == FSW_CONTROLLER_PERFECT) {
        st->bank_cmd_rad = bank_cmd_rad;
        st->bank_rad = bank_cmd_rad;
        st->bank_rate_radps =
            started ? angle_wrap_pi(bank_cmd_rad - previous_rad) / st->cfg.frame_s : 0.0;
        return;
    }
    double cmd = angle_wrap_pi(bank_cmd_rad);
    st->bank_cmd_rad = cmd;
    for (uint32_t i = 0u; i < st->cfg.substeps; i++) {
        pseudo_substep(st, cmd);
    }
}
