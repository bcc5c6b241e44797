/* SPDX-License-Identifier: Apache-2.0
 *
 * Gravity-turn terminal descent guidance (see gravity_turn.h for the equations and their
 * sources). Embedded-safe: bounded bisections and integration, no heap.
 */
#include "gravity_turn.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#define PI         3.14159265358979323846
#define U_VERTICAL 1e-6 /* below this tan(psi/2) the descent is treated as vertical */

static gt_prediction_t failed(void)
{
    gt_prediction_t p = {0.0, 0.0, 0.0, 0.0, false};
    return p;
}

/* Constant-n closed form; w(u) = K u^(n-1) = v0 (u/u0)^(n-1) / (1 + u0^2). */
static gt_prediction_t closed_form(double v0, double psi0, double vf, double g, double n)
{
    if (!(n > 1.0)) {
        return failed();
    }
    gt_prediction_t p = {0.0, 0.0, 0.0, 0.0, true};
    if (vf >= v0) {
        return p;
    }
    double u0 = tan(0.5 * psi0);
    if (u0 < U_VERTICAL) { /* vertical: constant deceleration (n - 1) g */
        p.alt_loss_m = (v0 * v0 - vf * vf) / (2.0 * g * (n - 1.0));
        p.time_s = (v0 - vf) / (g * (n - 1.0));
        p.n_integral_s = n * p.time_s;
        return p;
    }
    double lo = 0.0, hi = u0, uf = 0.0;
    for (uint32_t i = 0u; vf > 0.0 && i < GT_BISECT_ITERS; i++) {
        uf = 0.5 * (lo + hi); /* V(u) increases with u for n > 1 */
        double v = v0 * pow(uf / u0, n - 1.0) * (1.0 + uf * uf) / (1.0 + u0 * u0);
        if (v > vf) {
            hi = uf;
        } else {
            lo = uf;
        }
    }
    double w0 = v0 / (1.0 + u0 * u0), wf = w0 * pow(uf / u0, n - 1.0);
    double f0 = w0 * w0 * (1.0 / (2 * n - 2) - pow(u0, 4) / (2 * n + 2));
    double ff = wf * wf * (1.0 / (2 * n - 2) - pow(uf, 4) / (2 * n + 2));
    p.alt_loss_m = (f0 - ff) / g;
    p.time_s =
        (w0 * (1.0 / (n - 1) + u0 * u0 / (n + 1)) - wf * (1.0 / (n - 1) + uf * uf / (n + 1))) / g;
    p.distance_m = 2.0 *
                   (w0 * w0 * (u0 / (2 * n - 1) + pow(u0, 3) / (2 * n + 1)) -
                    wf * wf * (uf / (2 * n - 1) + pow(uf, 3) / (2 * n + 1))) /
                   g;
    p.n_integral_s = n * p.time_s;
    return p;
}

typedef struct {
    double v, psi, h, x, nint;
} gt_point_t;

static gt_point_t deriv(const gt_point_t *s, double t, double g, double n0, double n1)
{
    double v = fmax(s->v, 1e-9);
    double n = n0 + n1 * t;
    gt_point_t d = {g * cos(s->psi) - n * g, -(g / v) * sin(s->psi), v * cos(s->psi),
                    v * sin(s->psi), n};
    return d;
}

static gt_point_t axpy(const gt_point_t *s, const gt_point_t *d, double h)
{
    gt_point_t o = {s->v + h * d->v, s->psi + h * d->psi, s->h + h * d->h, s->x + h * d->x,
                    s->nint + h * d->nint};
    return o;
}

/* Linear profile: RK4 over a time grid sized from the constant-n0 estimate; the crossing of
 * V = vf is interpolated linearly within the last step. h accumulates altitude LOST. */
static gt_prediction_t integrated(double v0, double psi0, double vf, double g, double n0, double n1)
{
    gt_prediction_t est = closed_form(v0, psi0, vf, g, fmax(n0, 1.2));
    double dt = fmax(est.time_s, 1.0) * 3.0 / (double)GT_PREDICT_STEPS;
    gt_point_t s = {v0, psi0, 0.0, 0.0, 0.0};
    double t = 0.0;
    for (uint32_t i = 0u; i < GT_PREDICT_STEPS; i++) {
        gt_point_t k1 = deriv(&s, t, g, n0, n1);
        gt_point_t s2 = axpy(&s, &k1, 0.5 * dt), k2 = deriv(&s2, t + 0.5 * dt, g, n0, n1);
        gt_point_t s3 = axpy(&s, &k2, 0.5 * dt), k3 = deriv(&s3, t + 0.5 * dt, g, n0, n1);
        gt_point_t s4 = axpy(&s, &k3, dt), k4 = deriv(&s4, t + dt, g, n0, n1);
        gt_point_t sum = {k1.v + 2 * k2.v + 2 * k3.v + k4.v,
                          k1.psi + 2 * k2.psi + 2 * k3.psi + k4.psi,
                          k1.h + 2 * k2.h + 2 * k3.h + k4.h, k1.x + 2 * k2.x + 2 * k3.x + k4.x,
                          k1.nint + 2 * k2.nint + 2 * k3.nint + k4.nint};
        gt_point_t next = axpy(&s, &sum, dt / 6.0);
        if (next.v <= vf) {
            double f = (s.v - vf) / (s.v - next.v);
            gt_prediction_t p = {s.h + f * (next.h - s.h), t + f * dt, s.x + f * (next.x - s.x),
                                 s.nint + f * (next.nint - s.nint), true};
            return p;
        }
        s = next;
        t += dt;
    }
    return failed();
}

gt_prediction_t gt_predict(double v0_mps, double psi0_rad, double vf_mps, double g_mps2, double n0,
                           double n1_per_s)
{
    if (!(v0_mps > 0.0) || !(g_mps2 > 0.0) || !isfinite(psi0_rad) || !(vf_mps >= 0.0)) {
        return failed();
    }
    if (n1_per_s == 0.0) {
        return closed_form(v0_mps, psi0_rad, vf_mps, g_mps2, n0);
    }
    return integrated(v0_mps, psi0_rad, fmax(vf_mps, 1e-3), g_mps2, n0, n1_per_s);
}

int gravity_turn_init(gravity_turn_state_t *st, const gravity_turn_config_t *cfg, double g0_mps2)
{
    if (st == NULL || cfg == NULL || !(g0_mps2 > 0.0) || !(cfg->g_mps2 > 0.0) ||
        !(cfg->max_thrust_n > 0.0) || !(cfg->profile_c0 > 0.0)) {
        return -1;
    }
    memset(st, 0, sizeof *st);
    st->cfg = *cfg;
    st->g0_mps2 = g0_mps2;
    st->mode = (fsw_gt_mode_t)cfg->mode;
    double scale =
        cfg->thrust_type == (uint32_t)FSW_GT_TYPE_THRUST_TO_MASS ? 1.0 / cfg->g_mps2 : 1.0;
    st->n0_nom = cfg->profile_c0 * scale;
    st->n1_nom =
        cfg->thrust_profile == (uint32_t)FSW_GT_PROFILE_LINEAR ? cfg->profile_c1 * scale : 0.0;
    return 0;
}

/* Profile scale s (n(t) = s (n0 + n1 (t_burn + t))) whose altitude loss is h_avail. */
static double solve_scale(const gravity_turn_state_t *st, double v, double psi, double h_avail,
                          double s_lo, double s_hi)
{
    const gravity_turn_config_t *c = &st->cfg;
    double n0 = st->n0_nom + st->n1_nom * st->t_burn_s;
    for (uint32_t i = 0u; i < GT_SCALE_ITERS; i++) {
        double s = 0.5 * (s_lo + s_hi);
        gt_prediction_t p = gt_predict(v, psi, c->vtarg_mps, c->g_mps2, s * n0, s * st->n1_nom);
        if (!p.ok || p.alt_loss_m > h_avail) {
            s_lo = s; /* too little thrust: loses too much altitude */
        } else {
            s_hi = s;
        }
    }
    return s_hi * n0;
}

static void thrust_along_minus_v(const nav_state_t *nav, gravity_turn_output_t *out)
{
    vec3_t d = vec3_scale(vec3_unit(nav->vel_pcpf_mps), -1.0);
    out->thrust_dir_pcpf[0] = d.x;
    out->thrust_dir_pcpf[1] = d.y;
    out->thrust_dir_pcpf[2] = d.z;
}

/* Hold mode: the thrust acceleration that cancels gravity and brings the velocity to a
 * vertical descent at GT_VTARG with time constant GT_HOLD_TAU_S (planet-fixed axes, local
 * geocentric vertical). */
static vec3_t hold_accel(const gravity_turn_state_t *st, const nav_state_t *nav)
{
    vec3_t up = vec3_unit(nav->pos_pcpf_m);
    vec3_t v_des = vec3_scale(up, -st->cfg.vtarg_mps);
    vec3_t dv = vec3_sub(v_des, nav->vel_pcpf_mps);
    return vec3_add(vec3_scale(up, st->cfg.g_mps2), vec3_scale(dv, 1.0 / GT_HOLD_TAU_S));
}

/* Thrust-to-weight ratio wanted in execute mode. */
static double wanted_ratio(gravity_turn_state_t *st, const nav_state_t *nav, double psi,
                           double n_max)
{
    const gravity_turn_config_t *c = &st->cfg;
    double h_avail = nav->geodetic.alt_m - c->htarg_m;
    double n_lo = 1.0 + 1e-9;
    double n_hi = fmax(n_max, n_lo * 2.0);
    double n0 = st->n0_nom + st->n1_nom * st->t_burn_s;
    return solve_scale(st, nav->velocity_mps, psi, fmax(h_avail, 0.0), n_lo / n0, n_hi / n0);
}

void gravity_turn_step(gravity_turn_state_t *st, const nav_state_t *nav, double dt_s,
                       gravity_turn_output_t *out)
{
    const gravity_turn_config_t *c = &st->cfg;
    memset(out, 0, sizeof *out);
    double psi = 0.5 * PI + nav->fpa_rad;
    double m = nav->mass_kg, g = c->g_mps2;
    bool armed = nav->velocity_mps < c->arm_velocity_mps && nav->altitude_rate_mps < 0.0;
    if (armed || st->mode != FSW_GT_PREDICT) { /* the predictor is not needed before arming */
        gt_prediction_t nominal = gt_predict(nav->velocity_mps, psi, c->vtarg_mps, g,
                                             st->n0_nom + st->n1_nom * st->t_burn_s, st->n1_nom);
        out->alt_loss_m = nominal.alt_loss_m;
        out->time_to_go_s = nominal.time_s;
        out->prop_pred_kg = m * (1.0 - exp(-g * nominal.n_integral_s / (st->g0_mps2 * c->isp_s)));
        if (st->mode == FSW_GT_PREDICT && nominal.ok &&
            nominal.alt_loss_m >= nav->geodetic.alt_m - c->htarg_m) {
            st->mode = FSW_GT_EXECUTE; /* ignition */
        }
    }
    if (st->mode == FSW_GT_EXECUTE &&
        (nav->geodetic.alt_m <= c->htarg_m || nav->velocity_mps <= c->vtarg_mps)) {
        st->mode = FSW_GT_HOLD;
    }
    out->mode = st->mode;
    if (st->mode == FSW_GT_PREDICT) {
        return;
    }
    double thrust;
    if (st->mode == FSW_GT_HOLD) {
        vec3_t a = hold_accel(st, nav);
        vec3_t d = vec3_unit(a);
        thrust = vec3_norm(a) * m;
        out->thrust_dir_pcpf[0] = d.x;
        out->thrust_dir_pcpf[1] = d.y;
        out->thrust_dir_pcpf[2] = d.z;
    } else {
        thrust = wanted_ratio(st, nav, psi, c->max_thrust_n / (m * g)) * m * g;
        thrust_along_minus_v(nav, out);
    }
    out->thrust_cmd_n = fmax(c->min_thrust_n, fmin(c->max_thrust_n, thrust));
    out->accel_cmd_mps2 = out->thrust_cmd_n / m;
    out->eta = out->thrust_cmd_n / c->max_thrust_n;
    out->engine_on = true;
    st->t_burn_s += dt_s;
}
