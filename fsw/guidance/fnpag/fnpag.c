/* SPDX-License-Identifier: Apache-2.0
 *
 * FNPAG aerocapture guidance (see fnpag.h for the law, the models and the sources).
 * Embedded-safe: no heap, no stdio, every loop bounded (FNPAG_STEPS_MAX, iter_max <=
 * FNPAG_ITER_MAX, the table's rows).
 */
#include "fnpag.h"

#include <math.h>
#include <stddef.h>

#include "frames.h"
#include "lut.h"
#include "orbit.h"

static double clampd(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* The table's density at alt_m, the search from the interval *row (lut_bracket_from). */
static double table_density(const fnpag_config_t *c, double alt_m, uint32_t *row)
{
    return exp(lut_interp_extrap_hi_from(c->atm_alt_m, c->atm_ln_rho, c->n_atmos, alt_m, row));
}

double fnpag_density(const fnpag_config_t *c, double alt_m)
{
    uint32_t row = 0u; /* from the bottom row */
    return table_density(c, alt_m, &row);
}

double fnpag_energy(const fnpag_config_t *c, vec3_t r_m, vec3_t v_mps)
{
    return 0.5 * vec3_dot(v_mps, v_mps) - c->gm_m3s2 / vec3_norm(r_m);
}

/* Point mass + J2..J4, in the Legendre form of plant/gravity/gravity.c: with u = z/r, the
 * gradient of -GM J_n R^n r^-(n+1) P_n(u) is GM J_n R^n / r^(n+2) [((n+1) P_n + u P_n') r^ -
 * P_n' z^], P_2..P_4 and their derivatives in closed form. *r_hat gets r^ (the lift geometry
 * needs it too). */
static vec3_t gravity(const fnpag_models_t *m, vec3_t r_m, vec3_t *r_hat_out)
{
    const fnpag_config_t *c = &m->cfg;
    double r = vec3_norm(r_m);
    vec3_t r_hat = vec3_scale(r_m, 1.0 / r);
    *r_hat_out = r_hat;
    double u = r_hat.z, u2 = u * u;
    double mu_r2 = c->gm_m3s2 / (r * r);
    double q = m->ell.eq_radius_m / r;
    double k2 = mu_r2 * c->j2 * q * q;
    double p2 = 0.5 * (3.0 * u2 - 1.0), dp2 = 3.0 * u;
    double radial = -mu_r2 + k2 * (3.0 * p2 + u * dp2);
    double axial = k2 * dp2;
    if (c->j3 != 0.0 || c->j4 != 0.0) { /* J3, J4 only with the zonal field (module.toml) */
        double k3 = mu_r2 * c->j3 * q * q * q, k4 = mu_r2 * c->j4 * q * q * q * q;
        double p3 = 0.5 * (5.0 * u2 - 3.0) * u, dp3 = 0.5 * (15.0 * u2 - 3.0);
        double p4 = (35.0 * u2 * u2 - 30.0 * u2 + 3.0) / 8.0, dp4 = 0.5 * (35.0 * u2 - 15.0) * u;
        radial += k3 * (4.0 * p3 + u * dp3); /* the sums in the order of the full form */
        radial += k4 * (5.0 * p4 + u * dp4);
        axial += k3 * dp3;
        axial += k4 * dp4;
    }
    vec3_t a = vec3_scale(r_hat, radial);
    a.z -= axial;
    return a;
}

/* The aerodynamic settings of one step: the bank held over it (its cosine and sine), the
 * density factor and L/D. */
typedef struct {
    double cos_bank, sin_bank, k_rho, lift_drag;
} aero_t;

/* What an evaluation leaves behind: the table interval it used (the next look-up searches from
 * there), and at its point the altitude (and whether geodesy found one) and the drag. */
typedef struct {
    uint32_t row;
    double alt_m, drag_mps2;
    bool alt_ok;
} eval_t;

static aero_t aero_of(double bank_rad, double k_rho, double lift_drag)
{
    aero_t ae = {cos(bank_rad), sin(bank_rad), k_rho, lift_drag};
    return ae;
}

/* fnpag_accel's models; ev carries the table interval in and the altitude and drag out. */
static vec3_t accel(const fnpag_models_t *m, vec3_t r_m, vec3_t v_mps, aero_t ae, eval_t *ev)
{
    const fnpag_config_t *c = &m->cfg;
    vec3_t r_hat;
    vec3_t a = gravity(m, r_m, &r_hat);
    ev->alt_m = 0.0;
    /* the ellipsoid is one of revolution: the altitude of the inertial position is that of the
     * planet-fixed one */
    ev->alt_ok = geodesy_altitude_fast_m(&m->ell, r_m, &ev->alt_m) == GEODESY_OK;
    vec3_t v_rel = frames_relative_velocity(r_m, v_mps, m->omega_radps);
    double v2 = vec3_dot(v_rel, v_rel);
    double drag = ae.k_rho * table_density(c, ev->alt_m, &ev->row) * v2 / (2.0 * c->beta_kgm2);
    ev->drag_mps2 = drag;
    if (!(v2 > 0.0)) {
        return a;
    }
    vec3_t v_hat = vec3_scale(v_rel, 1.0 / sqrt(v2));
    vec3_t up = vec3_unit(vec3_sub(r_hat, vec3_scale(v_hat, vec3_dot(r_hat, v_hat))));
    vec3_t right = vec3_cross(v_hat, up);
    vec3_t lift_dir = vec3_add(vec3_scale(up, ae.cos_bank), vec3_scale(right, ae.sin_bank));
    a = vec3_add(a, vec3_scale(v_hat, -drag));
    return vec3_add(a, vec3_scale(lift_dir, ae.lift_drag * drag));
}

vec3_t fnpag_accel(const fnpag_models_t *m, vec3_t r_m, vec3_t v_mps, double bank_rad, double k_rho,
                   double lift_drag, double *drag_mps2)
{
    eval_t ev = {0u, 0.0, 0.0, false};
    vec3_t a = accel(m, r_m, v_mps, aero_of(bank_rad, k_rho, lift_drag), &ev);
    if (drag_mps2 != NULL) {
        *drag_mps2 = ev.drag_mps2;
    }
    return a;
}

typedef struct {
    vec3_t r, v;
} pv_t;

static pv_t deriv(const fnpag_models_t *m, pv_t x, aero_t ae, eval_t *ev)
{
    pv_t d = {x.v, accel(m, x.r, x.v, ae, ev)};
    return d;
}

static pv_t add_scaled(pv_t x, pv_t d, double h)
{
    pv_t y = {vec3_add(x.r, vec3_scale(d.r, h)), vec3_add(x.v, vec3_scale(d.v, h))};
    return y;
}

/* A step's length and what follows from it, computed once a prediction: RK4's h, h/2, h/6, the
 * bank's largest move over it, the density memory's fade over it (fnpag.h), its length in
 * step_s. */
typedef struct {
    double h_s, half_s, sixth_s, max_move_rad, fade;
    uint32_t units;
} step_t;

static step_t step_of(const fnpag_config_t *c, uint32_t units)
{
    double h_s = (double)units * c->step_s;
    step_t st = {h_s,
                 0.5 * h_s,
                 h_s / 6.0,
                 c->bank_rate_radps * h_s,
                 c->density_memory_s > 0.0 ? exp(-h_s / c->density_memory_s) : 1.0,
                 units};
    return st;
}

/* One RK4 step from x, whose derivative k1 the caller has (evaluated with ae). */
static pv_t rk4(const fnpag_models_t *m, pv_t x, pv_t k1, aero_t ae, const step_t *st, eval_t *ev)
{
    pv_t k2 = deriv(m, add_scaled(x, k1, st->half_s), ae, ev);
    pv_t k3 = deriv(m, add_scaled(x, k2, st->half_s), ae, ev);
    pv_t k4 = deriv(m, add_scaled(x, k3, st->h_s), ae, ev);
    pv_t s = {vec3_add(vec3_add(k1.r, k4.r), vec3_scale(vec3_add(k2.r, k3.r), 2.0)),
              vec3_add(vec3_add(k1.v, k4.v), vec3_scale(vec3_add(k2.v, k3.v), 2.0))};
    return add_scaled(x, s, st->sixth_s);
}

double fnpag_apoapsis_error(const fnpag_config_t *c, double eq_radius_m, uint32_t end,
                            double apo_radius_m)
{
    if (end != (uint32_t)FNPAG_END_EXIT) {
        return c->target_apo_radius_m / eq_radius_m - 1.0;
    }
    return c->target_apo_radius_m / apo_radius_m - 1.0;
}

/* The end of a prediction (fnpag.h): its state, time and the apoapsis of the exit orbit. */
static void predict_end(const fnpag_models_t *m, pv_t x, uint32_t n, uint32_t units,
                        fnpag_prediction_t *out)
{
    const fnpag_config_t *c = &m->cfg;
    out->r_m = x.r;
    out->v_mps = x.v;
    out->steps = n;
    out->time_s = (double)units * c->step_s;
    out->apo_radius_m = 0.0;
    if (out->end == (uint32_t)FNPAG_END_EXIT) {
        orbit_elements_t o;
        /* a (1 + e): negative for an open orbit, so that f is continuous across e = 1 */
        out->apo_radius_m = orbit_from_state(c->gm_m3s2, x.r, x.v, &o) == 0
                                ? o.semi_major_axis_m * (1.0 + o.eccentricity)
                                : INFINITY;
    }
    out->f = fnpag_apoapsis_error(c, m->ell.eq_radius_m, out->end, out->apo_radius_m);
}

/* The limits of the end tests (fnpag.h), once a prediction. */
typedef struct {
    double exit_drag_mps2, floor_m, exit_energy_jpkg;
} end_limits_t;

static end_limits_t end_limits(const fnpag_models_t *m)
{
    const fnpag_config_t *c = &m->cfg;
    end_limits_t l = {FNPAG_EXIT_DRAG_FRAC * c->start_decel_mps2, (double)c->atm_alt_m[0],
                      -c->gm_m3s2 / (m->ell.eq_radius_m + c->exit_alt_m)};
    return l;
}

/* The end tests after a step at the state x whose energy, altitude and drag the next step's
 * first evaluation gave: FNPAG_END_LIMIT to go on. */
static uint32_t end_test(const fnpag_config_t *c, const end_limits_t *l, pv_t x, double energy,
                         const eval_t *ev)
{
    bool climbing = vec3_dot(x.r, x.v) > 0.0;
    if (climbing && (ev->alt_m >= c->exit_alt_m || ev->drag_mps2 < l->exit_drag_mps2)) {
        return (uint32_t)FNPAG_END_EXIT;
    }
    /* drag only lowers the energy: below that of rest at the exit altitude (above the
     * equator) the vehicle never leaves */
    if (!ev->alt_ok || ev->alt_m < l->floor_m || energy < l->exit_energy_jpkg) {
        return (uint32_t)FNPAG_END_IMPACT;
    }
    return (uint32_t)FNPAG_END_LIMIT;
}

fnpag_prediction_t fnpag_predict(const fnpag_models_t *m, vec3_t r_m, vec3_t v_mps,
                                 const fnpag_profile_t *p)
{
    const fnpag_config_t *c = &m->cfg;
    fnpag_prediction_t out = {0};
    out.switch_time_s = -1.0;
    out.end = (uint32_t)FNPAG_END_LIMIT;
    pv_t x = {r_m, v_mps};
    /* time counts in step_s: a step is 1 of them, or coarse where the drag is low (fnpag.h) */
    step_t fine = step_of(c, 1u);
    step_t coarse = step_of(c, c->coarse_step_factor > 1u ? c->coarse_step_factor : 1u);
    uint32_t units_max = (uint32_t)fmin((double)FNPAG_STEPS_MAX, ceil(c->max_time_s / c->step_s));
    uint32_t n = 0u, units = 0u;
    double mag = p->bank_now_rad;
    double k_fast = p->k_rho - p->k_bias; /* fades over density_memory_s (fnpag.h) */
    end_limits_t lim = end_limits(m);
    /* a step's first derivative is evaluated at the end of the step before: it gives that
     * step's end tests their altitude and drag (the drag does not depend on the bank) */
    eval_t ev = {0u, 0.0, 0.0, false};
    aero_t ae = aero_of(p->sign * mag, p->k_bias + k_fast, p->lift_drag);
    pv_t k1 = deriv(m, x, ae, &ev);
    double energy = fnpag_energy(c, x.r, x.v);
    while (n < FNPAG_STEPS_MAX && units < units_max) {
        bool before = energy > p->e_switch_jpkg;
        if (!before && out.switch_time_s < 0.0) {
            out.switch_time_s = (double)units * c->step_s;
        }
        const step_t *st = ev.drag_mps2 < c->coarse_decel_mps2 ? &coarse : &fine;
        double want = before ? p->bank_0_rad : p->bank_d_rad;
        mag = clampd(want, mag - st->max_move_rad, mag + st->max_move_rad); /* the next step's */
        k_fast *= st->fade;
        x = rk4(m, x, k1, ae, st, &ev);
        n++;
        units += st->units;
        ae = aero_of(p->sign * mag, p->k_bias + k_fast, p->lift_drag);
        k1 = deriv(m, x, ae, &ev);
        energy = fnpag_energy(c, x.r, x.v);
        out.end = end_test(c, &lim, x, energy, &ev);
        if (out.end != (uint32_t)FNPAG_END_LIMIT) {
            break;
        }
    }
    predict_end(m, x, n, units, &out);
    return out;
}

void fnpag_solver_start(fnpag_solver_t *s, double x_guess, double lo, double hi, double step,
                        double tol, double x_tol, uint32_t n_max)
{
    *s = (fnpag_solver_t){0};
    s->lo = lo;
    s->hi = hi;
    s->step = step;
    s->tol = tol;
    s->x_tol = x_tol;
    s->n_max = n_max;
    s->x = clampd(x_guess, lo, hi);
    s->root = s->x;
}

double fnpag_solver_x(const fnpag_solver_t *s)
{
    return s->x;
}

/* The Illinois (modified regula falsi) point of the bracket. */
static double falsi(const fnpag_solver_t *s)
{
    double den = s->f_b - s->f_a;
    double x =
        fabs(den) > 0.0 ? s->x_a - s->f_a * (s->x_b - s->x_a) / den : 0.5 * (s->x_a + s->x_b);
    return clampd(x, fmin(s->x_a, s->x_b), fmax(s->x_a, s->x_b));
}

bool fnpag_solver_feed(fnpag_solver_t *s, double f)
{
    s->n++;
    if (fabs(f) < s->tol) {
        s->root = s->x;
        s->converged = true;
        return false;
    }
    if (!s->bracketed) {
        if (s->n > 1u && (f > 0.0) != (s->f_a > 0.0)) {
            s->bracketed = true;
            s->x_b = s->x;
            s->f_b = f;
            s->side = 0;
        } else { /* march against the sign of f, doubling the step */
            s->x_a = s->x;
            s->f_a = f;
            double next = clampd(s->x - (f > 0.0 ? s->step : -s->step), s->lo, s->hi);
            s->step *= 2.0;
            s->root = next;
            if (next == s->x) { /* at a bound with no sign change: that bound */
                return false;
            }
            s->x = next;
            return s->n < s->n_max;
        }
    } else if ((f > 0.0) == (s->f_a > 0.0)) { /* the new point replaces a */
        s->x_a = s->x;
        s->f_a = f;
        if (s->side == -1) {
            s->f_b *= 0.5; /* a retained twice in a row: Illinois */
        }
        s->side = -1;
    } else {
        s->x_b = s->x;
        s->f_b = f;
        if (s->side == 1) {
            s->f_a *= 0.5;
        }
        s->side = 1;
    }
    s->x = falsi(s);
    s->root = s->x;
    return s->n < s->n_max && !(fabs(s->x_b - s->x_a) < s->x_tol);
}

int fnpag_init(fnpag_state_t *st, const fnpag_config_t *cfg, const ellipsoid_t *ell,
               double omega_radps, double cycle_s)
{
    if (st == NULL || cfg == NULL || ell == NULL || !(cycle_s > 0.0)) {
        return -1;
    }
    *st = (fnpag_state_t){0};
    st->mod.cfg = *cfg;
    st->mod.ell = *ell;
    st->mod.omega_radps = omega_radps;
    st->cycle_s = cycle_s;
    st->phase = (uint32_t)FNPAG_PHASE_PRE;
    st->k_rho = 1.0;
    st->k_bias = 1.0;
    st->k_valid = false;
    st->lift_drag = cfg->lift_drag;
    /* no switch solved yet: correct() starts halfway between never and now */
    st->e_switch_jpkg = NAN;
    st->bank_final_rad = cfg->bank_d_rad;
    st->step_energy_jpkg = cfg->trust_energy_jpkg;
    st->step_bank_rad = cfg->trust_bank_rad;
    st->rev = bank_reversal_init(cfg->bnkdir, 0u);
    st->bank_cmd_rad = st->rev.sign * cfg->bank_0_rad;
    st->bank_model_rad = cfg->bank_0_rad;
    return 0;
}

bool fnpag_density_update(fnpag_state_t *st, vec3_t r_m, vec3_t v_mps, vec3_t accel_mps2,
                          double alt_m)
{
    const fnpag_config_t *c = &st->mod.cfg;
    vec3_t v_rel = frames_relative_velocity(r_m, v_mps, st->mod.omega_radps);
    double v = vec3_norm(v_rel);
    if (!(v > 1.0)) {
        return false;
    }
    double drag = -vec3_dot(accel_mps2, v_rel) / v;
    if (!(drag >= c->start_decel_mps2)) {
        return false;
    }
    double rho = 2.0 * c->beta_kgm2 * drag / (v * v);
    double k = clampd(rho / fnpag_density(c, alt_m), c->density_min, c->density_max);
    st->k_rho = st->k_valid ? clampd(st->k_rho + c->density_gain * (k - st->k_rho), c->density_min,
                                     c->density_max)
                            : k;
    /* the slow factor starts at the first sample too: a persistent offset of the whole
     * atmosphere (the low3 / high3 modes) is then not faded away */
    st->k_bias = st->k_valid ? st->k_bias + c->density_bias_gain * (k - st->k_bias) : k;
    st->k_valid = true;
    /* the sensed lift: what is left of the aerodynamic acceleration without the drag */
    double lift = vec3_norm(vec3_add(accel_mps2, vec3_scale(v_rel, drag / v)));
    double ld = clampd(lift / drag, 0.5 * c->lift_drag, 2.0 * c->lift_drag);
    st->lift_drag += c->lift_drag_gain * (ld - st->lift_drag);
    return true;
}

/* The first step of the next call's search: twice the bracket this call ended with (the
 * solution moves little between calls), within [trust / 256, trust]; trust without a bracket. */
static double next_step(const fnpag_solver_t *s, double trust)
{
    double w = s->bracketed ? 2.0 * fabs(s->x_b - s->x_a) : trust;
    return s->converged ? trust / 256.0 : clampd(w, trust / 256.0, trust);
}

/* Lowest switch energy considered: below every energy of a pass that ends on the target (the
 * exit energy -mu / (r_a + r_exit) with r_exit >= R_eq): a switch there never happens. */
static double energy_floor(const fnpag_models_t *m)
{
    return -m->cfg.gm_m3s2 / (m->cfg.target_apo_radius_m + m->ell.eq_radius_m);
}

/* The bank reserve of the final phase's prediction at the bank x: none up to
 * final_reserve_knee, growing linearly to final_reserve_deg at sigma_d (fnpag.h). */
static double final_reserve_rad(const fnpag_config_t *c, double x_rad)
{
    double span = c->bank_d_rad - c->final_reserve_knee_rad;
    return span > 0.0
               ? c->final_reserve_rad * clampd((x_rad - c->final_reserve_knee_rad) / span, 0.0, 1.0)
               : 0.0;
}

/* One corrector call: phase 1 solves the switch energy of the profile sigma_0 -> sigma_plan
 * (unknown *x in [lo, hi], first step *step), the final phase the constant bank (E_s = +inf:
 * switched), or with a reserve the bank flown before it; *x and *step are updated for the next
 * call (trust: the step without a bracket). */
static fnpag_prediction_t solve(fnpag_state_t *st, vec3_t r, vec3_t v, bool final, double *x,
                                double lo, double hi, double *step, double trust, uint32_t *evals)
{
    const fnpag_config_t *c = &st->mod.cfg;
    fnpag_profile_t p = {INFINITY,     c->bank_0_rad, c->bank_plan_rad, st->bank_model_rad,
                         st->rev.sign, st->k_rho,     st->k_bias,       st->lift_drag};
    double *unknown = final ? &p.bank_d_rad : &p.e_switch_jpkg;
    /* the final phase's reserve: the bank x for the first final_reserve_frac of the energy
     * still to lose (to that of the target orbit), x less the reserve after it (fnpag.h) */
    bool reserve = final && c->final_reserve_rad > 0.0;
    if (reserve) {
        double e_now = fnpag_energy(c, r, v);
        p.e_switch_jpkg = e_now - c->final_reserve_frac * (e_now - energy_floor(&st->mod));
        unknown = &p.bank_0_rad;
    }
    fnpag_solver_t s;
    fnpag_solver_start(&s, *x, lo, hi, *step, c->tol, final ? 0.0 : c->switch_tol_jpkg,
                       c->iter_max);
    fnpag_prediction_t pr;
    bool more = true;
    while (more) {
        *unknown = fnpag_solver_x(&s);
        if (reserve) {
            p.bank_d_rad = fmax(*unknown - final_reserve_rad(c, *unknown), c->bank_0_rad);
        }
        pr = fnpag_predict(&st->mod, r, v, &p);
        more = fnpag_solver_feed(&s, pr.f);
    }
    *x = s.root;
    *step = next_step(&s, trust);
    *evals = s.n;
    return pr;
}

/* The phases' correctors, the reversal logic in the atmosphere; *o gets the wedge and the
 * predictions run; true when a prediction was made (*pr). */
static bool correct(fnpag_state_t *st, vec3_t r_m, vec3_t v_mps, fnpag_prediction_t *pr,
                    fnpag_output_t *o)
{
    const fnpag_config_t *c = &st->mod.cfg;
    o->wedge_rad = bank_reversal_wedge_rad(r_m, v_mps, c->target_inc_rad);
    bool pre = st->phase == (uint32_t)FNPAG_PHASE_PRE;
    if (!(pre && c->start_at == 1) && st->phase != (uint32_t)FNPAG_PHASE_BEFORE_SWITCH &&
        st->phase != (uint32_t)FNPAG_PHASE_FINAL) {
        return false;
    }
    vec3_t v_rel = frames_relative_velocity(r_m, v_mps, st->mod.omega_radps);
    double aimax =
        bank_reversal_corridor_rad(c->corridor_c0_rad, c->corridor_c1_radpmps, vec3_norm(v_rel));
    bank_reversal_update(&st->rev, o->wedge_rad, aimax, v_mps.z);
    double e_now = fnpag_energy(c, r_m, v_mps);
    uint32_t n = 0u;
    if (pre || st->phase == (uint32_t)FNPAG_PHASE_BEFORE_SWITCH) {
        double lo = energy_floor(&st->mod);
        if (isnan(st->e_switch_jpkg)) { /* first guess: halfway to never switching */
            st->e_switch_jpkg = 0.5 * (lo + e_now);
        }
        *pr = solve(st, r_m, v_mps, false, &st->e_switch_jpkg, lo, e_now, &st->step_energy_jpkg,
                    c->trust_energy_jpkg, &n);
        if (e_now <= st->e_switch_jpkg) { /* the switch: the final phase from the plan's bank */
            st->phase = (uint32_t)FNPAG_PHASE_FINAL;
            st->bank_final_rad = c->bank_plan_rad;
            st->step_bank_rad = c->trust_bank_rad;
        }
    }
    o->iterations = n;
    if (st->phase == (uint32_t)FNPAG_PHASE_FINAL) {
        *pr = solve(st, r_m, v_mps, true, &st->bank_final_rad, c->bank_0_rad, c->bank_d_rad,
                    &st->step_bank_rad, c->trust_bank_rad, &n);
        o->iterations += n;
    }
    return true;
}

void fnpag_step(fnpag_state_t *st, vec3_t r_m, vec3_t v_mps, vec3_t accel_mps2, double alt_m,
                fnpag_output_t *out)
{
    const fnpag_config_t *c = &st->mod.cfg;
    fnpag_output_t o = {0};
    bool sensed = fnpag_density_update(st, r_m, v_mps, accel_mps2, alt_m);
    bool climbing = vec3_dot(r_m, v_mps) > 0.0;
    if (st->phase == (uint32_t)FNPAG_PHASE_PRE && sensed) {
        st->phase = (uint32_t)FNPAG_PHASE_BEFORE_SWITCH;
    }
    if (st->phase != (uint32_t)FNPAG_PHASE_PRE && !sensed && climbing) {
        st->phase = (uint32_t)FNPAG_PHASE_EXIT;
    }
    fnpag_prediction_t pr = {0};
    bool predicted = correct(st, r_m, v_mps, &pr, &o);
    double mag = fabs(st->bank_cmd_rad); /* held out of the atmosphere */
    if (st->phase == (uint32_t)FNPAG_PHASE_PRE ||
        st->phase == (uint32_t)FNPAG_PHASE_BEFORE_SWITCH) {
        mag = c->bank_0_rad;
    } else if (st->phase == (uint32_t)FNPAG_PHASE_FINAL) {
        mag = st->bank_final_rad;
    }
    st->bank_cmd_rad = st->rev.sign * mag;
    double move = c->bank_rate_radps * st->cycle_s;
    st->bank_model_rad =
        clampd(fabs(st->bank_cmd_rad), st->bank_model_rad - move, st->bank_model_rad + move);
    o.phase = st->phase;
    o.bank_cmd_rad = st->bank_cmd_rad;
    o.e_switch_jpkg = isnan(st->e_switch_jpkg) ? 0.0 : st->e_switch_jpkg;
    o.switch_time_s = st->phase == (uint32_t)FNPAG_PHASE_BEFORE_SWITCH ? pr.switch_time_s : 0.0;
    o.bank_final_rad = st->bank_final_rad;
    if (predicted) {
        o.pred_apo_alt_m = pr.apo_radius_m - st->mod.ell.eq_radius_m;
        o.pred_err = pr.f;
        o.pred_steps = pr.steps;
    }
    o.k_rho = st->k_rho;
    o.bnk_sum = st->rev.bnk_sum;
    *out = o;
}
