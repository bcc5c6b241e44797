/* SPDX-License-Identifier: Apache-2.0
 *
 * Aerodynamic trim (see aero_trim.h; report §5.4.2). Moments are the dispersed standard
 * coefficients at the cg (what the vehicle flies). Derivatives by central differences.
 */
#include "aero_trim.h"

#include <math.h>

#define DIFF_RAD   1e-4 /* finite-difference step */
#define NEWTON_MAX 30
#define SCAN_STEPS 72 /* bisection search: intervals over the limit range */
#define BISECT_MAX 60

void aero_trim_default_config(aero_trim_config_t *cfg, aero_trim_mode_t mode)
{
    const double l = 90.0 * 0.017453292519943295;
    cfg->mode = mode;
    cfg->alpha_lower_rad = cfg->beta_lower_rad = -l;
    cfg->alpha_upper_rad = cfg->beta_upper_rad = l;
}

typedef struct {
    const aero_db_t *db;
    aero_db_query_t q;
} trim_ctx_t;

/* Moments at (alpha, beta): cm and cw at the cg. */
static void moments(const trim_ctx_t *c, double alpha, double beta, double *cm, double *cw)
{
    aero_db_query_t q = c->q;
    aero_db_result_t r;
    q.alpha_rad = alpha;
    q.beta_rad = beta;
    aero_db_eval_pure(c->db, &q, &r);
    *cm = r.dis.cm;
    *cw = r.dis.cw;
}

/* One trimmed axis: axis 0 pitch (x = alpha, f = C_m, stable if df/dx < 0), 1 yaw (x = beta,
 * f = C_n, stable if df/dx > 0); `other` is the fixed angle. */
typedef struct {
    const trim_ctx_t *c;
    int axis;
    double other;
} axis_t;

static double f_axis(const axis_t *a, double x)
{
    double cm, cw;
    if (a->axis == 0) {
        moments(a->c, x, a->other, &cm, &cw);
        return cm;
    }
    moments(a->c, a->other, x, &cm, &cw);
    return cw;
}

static double slope(const axis_t *a, double x)
{
    return (f_axis(a, x + DIFF_RAD) - f_axis(a, x - DIFF_RAD)) / (2.0 * DIFF_RAD);
}

static bool is_stable(const axis_t *a, double dfdx)
{
    return a->axis == 0 ? dfdx < 0.0 : dfdx > 0.0;
}

static double clampd(double x, double lo, double hi)
{
    return fmin(hi, fmax(lo, x));
}

/* Newton from x0 with the step limit; true with *x on a converged root. */
static bool gradient_search(const axis_t *a, double x0, double lo, double hi, double *x)
{
    double v = clampd(x0, lo, hi);
    for (int i = 0; i < NEWTON_MAX; i++) {
        double f = f_axis(a, v);
        if (fabs(f) < AERO_TRIM_TOL) {
            *x = v;
            return true;
        }
        double d = slope(a, v);
        if (d == 0.0 || !isfinite(d)) {
            return false;
        }
        v = clampd(v - clampd(f / d, -AERO_TRIM_STEP_MAX, AERO_TRIM_STEP_MAX), lo, hi);
    }
    return false;
}

/* Bisection over every sign change of the range; stable roots first, then nearest x0. */
static bool bisection_search(const axis_t *a, double x0, double lo, double hi, double *x,
                             bool *stable)
{
    bool found = false;
    double best = 0.0, best_dist = INFINITY;
    bool best_stable = false;
    double xa = lo, fa = f_axis(a, lo);
    for (int i = 1; i <= SCAN_STEPS; i++) {
        double xb = lo + (hi - lo) * i / SCAN_STEPS, fb = f_axis(a, xb);
        if ((fa <= 0.0) != (fb <= 0.0)) {
            double l = xa, h = xb, fl = fa;
            for (int k = 0; k < BISECT_MAX; k++) {
                double m = 0.5 * (l + h), fm = f_axis(a, m);
                if ((fm <= 0.0) == (fl <= 0.0)) {
                    l = m;
                    fl = fm;
                } else {
                    h = m;
                }
            }
            double root = 0.5 * (l + h);
            bool st = is_stable(a, fb - fa);
            double dist = fabs(root - x0);
            if (!found || (st && !best_stable) || (st == best_stable && dist < best_dist)) {
                best = root;
                best_dist = dist;
                best_stable = st;
                found = true;
            }
        }
        xa = xb;
        fa = fb;
    }
    *x = best;
    *stable = best_stable;
    return found;
}

static aero_trim_method_t solve_axis(const axis_t *a, double x0, double lo, double hi, double *x,
                                     bool *stable)
{
    if (gradient_search(a, x0, lo, hi, x)) {
        *stable = is_stable(a, slope(a, *x));
        if (*stable) {
            return AERO_TRIM_GRADIENT;
        }
    }
    if (bisection_search(a, x0, lo, hi, x, stable)) {
        return AERO_TRIM_BISECTION;
    }
    *x = fabs(f_axis(a, lo)) < fabs(f_axis(a, hi)) ? lo : hi;
    *stable = false;
    return AERO_TRIM_LIMIT;
}

/* Both planes: 2-D Newton with the step limit from the last solution. */
static bool newton2(const trim_ctx_t *c, const aero_trim_config_t *cfg, double *al, double *be)
{
    double a = clampd(*al, cfg->alpha_lower_rad, cfg->alpha_upper_rad);
    double b = clampd(*be, cfg->beta_lower_rad, cfg->beta_upper_rad);
    for (int i = 0; i < NEWTON_MAX; i++) {
        double m, n, m1, n1, m2, n2, m3, n3, m4, n4;
        moments(c, a, b, &m, &n);
        if (fabs(m) < AERO_TRIM_TOL && fabs(n) < AERO_TRIM_TOL) {
            *al = a;
            *be = b;
            return true;
        }
        moments(c, a + DIFF_RAD, b, &m1, &n1);
        moments(c, a - DIFF_RAD, b, &m2, &n2);
        moments(c, a, b + DIFF_RAD, &m3, &n3);
        moments(c, a, b - DIFF_RAD, &m4, &n4);
        double j11 = (m1 - m2) / (2 * DIFF_RAD), j21 = (n1 - n2) / (2 * DIFF_RAD);
        double j12 = (m3 - m4) / (2 * DIFF_RAD), j22 = (n3 - n4) / (2 * DIFF_RAD);
        double det = j11 * j22 - j12 * j21;
        if (det == 0.0 || !isfinite(det)) {
            return false;
        }
        double da = (j22 * m - j12 * n) / det, db = (j11 * n - j21 * m) / det;
        a = clampd(a - clampd(da, -AERO_TRIM_STEP_MAX, AERO_TRIM_STEP_MAX), cfg->alpha_lower_rad,
                   cfg->alpha_upper_rad);
        b = clampd(b - clampd(db, -AERO_TRIM_STEP_MAX, AERO_TRIM_STEP_MAX), cfg->beta_lower_rad,
                   cfg->beta_upper_rad);
    }
    return false;
}

void aero_trim_solve(const aero_db_t *db, const aero_trim_config_t *cfg, const aero_db_query_t *q,
                     aero_trim_result_t *out)
{
    trim_ctx_t c = {db, *q};
    double al = q->alpha_rad, be = q->beta_rad;
    bool st_a = true, st_b = true, done = false;
    aero_trim_method_t ma = AERO_TRIM_GRADIENT, mb = AERO_TRIM_GRADIENT;
    if (cfg->mode == AERO_TRIM_BOTH && newton2(&c, cfg, &al, &be)) {
        axis_t pa = {&c, 0, be}, ya = {&c, 1, al};
        st_a = is_stable(&pa, slope(&pa, al));
        st_b = is_stable(&ya, slope(&ya, be));
        done = st_a && st_b;
    }
    if (!done) {
        /* one plane at a time (both: alternate, a few sweeps) */
        int sweeps = cfg->mode == AERO_TRIM_BOTH ? 4 : 1;
        al = q->alpha_rad;
        be = q->beta_rad;
        for (int s = 0; s < sweeps; s++) {
            if (cfg->mode != AERO_TRIM_YAW) {
                axis_t pa = {&c, 0, be};
                ma = solve_axis(&pa, al, cfg->alpha_lower_rad, cfg->alpha_upper_rad, &al, &st_a);
            }
            if (cfg->mode != AERO_TRIM_PITCH) {
                axis_t ya = {&c, 1, al};
                mb = solve_axis(&ya, be, cfg->beta_lower_rad, cfg->beta_upper_rad, &be, &st_b);
            }
        }
    }
    out->alpha_rad = al;
    out->beta_rad = be;
    moments(&c, al, be, &out->cm, &out->cw);
    out->method = ma > mb ? ma : mb;
    out->stable = st_a && st_b;
}
