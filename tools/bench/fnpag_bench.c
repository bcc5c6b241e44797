/* SPDX-License-Identifier: Apache-2.0
 *
 * edl-fnpag-bench: the cost and the integration error of the FNPAG predictor (fnpag_predict,
 * fsw/guidance/fnpag/fnpag.h; docs/guidance/fnpag.md#cost) on a scenario's own FSW table and
 * initial state. Cases: the states of a flight of the predictor's own models (k = 1) guided
 * by FNPAG's law every 20 s, from the scenario's initial state to the exit, each with the
 * law's solution there (the switch energy, then the final bank), solved on a reference
 * predictor at step_s / 2 without the coarse step (RK4's error falls 16-fold: the difference is
 * 15/16 of the setting's own). Prints thread CPU us per prediction of the solutions (median of
 * 11 passes over the cases), RK4 steps per prediction, and the final phase's integration error
 * in the corrector's function f.
 * usage: edl-fnpag-bench [SCENARIO] [--step S] [--coarse K] [--coarse-decel-g G]
 *   SCENARIO: default tests/pil/fixtures/fnpag_short.yaml (the PIL cost fixture, Venus, in the
 *   pass); the options replace the table's step_s, coarse_step_factor and coarse_decel_g.
 * Figures, not assertions (a shared machine is noisy: quote medians).
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_stats.h"
#include "fnpag.h"
#include "run_common.h"

#define N_PASSES 11
#define N_CASES  40
#define G0_MPS2  9.80665 /* the unit of coarse_decel_g (module.toml: unit "g") */
#define DEG2RAD  (3.14159265358979323846 / 180.0)

typedef struct {
    vec3_t r_m, v_mps;
    fnpag_profile_t p; /* the reference's solution there */
    double f_ref;      /* its f on the reference */
} bench_case_t;

/* The unknown (the constant bank of the final phase, or the switch energy of sigma_0 ->
 * bank_plan_deg) that reaches the target on the models m, by FNPAG's own corrector to 1e-7
 * (the predictor's error is what is measured, not the corrector's tolerance); *p gets its
 * profile, from |sigma| = bank_now_rad. */
static void solve(const fnpag_models_t *m, vec3_t r, vec3_t v, bool final, double bank_now_rad,
                  fnpag_profile_t *p)
{
    const fnpag_config_t *c = &m->cfg;
    double e_lo = -c->gm_m3s2 / (c->target_apo_radius_m + m->ell.eq_radius_m);
    double e_now = fnpag_energy(c, r, v);
    *p = (fnpag_profile_t){final ? INFINITY : 0.5 * (e_lo + e_now),
                           c->bank_0_rad,
                           final ? c->bank_plan_rad : c->bank_plan_rad,
                           bank_now_rad,
                           1.0,
                           1.0,
                           1.0,
                           c->lift_drag};
    double *x = final ? &p->bank_d_rad : &p->e_switch_jpkg;
    fnpag_solver_t s;
    fnpag_solver_start(&s, *x, final ? c->bank_0_rad : e_lo, final ? c->bank_d_rad : e_now,
                       final ? 0.1 : 1e6, 1e-7, 0.0, 60u);
    bool more = true;
    while (more) {
        *x = fnpag_solver_x(&s);
        more = fnpag_solver_feed(&s, fnpag_predict(m, r, v, p).f);
    }
    *x = s.root;
}

/* The states of a flight on the reference models guided by FNPAG's law every 20 s (a perfect
 * atmosphere, k = 1): the first phase's switch energy until the energy falls below it, then
 * the final phase's constant bank; at most N_CASES, until the exit. Each case is a state and
 * its phase; the count. */
static int build_cases(const fnpag_models_t *ref, vec3_t r0, vec3_t v0, bench_case_t *cases)
{
    int n = 0;
    vec3_t r = r0, v = v0;
    bool final = false;
    double bank_s = ref->cfg.bank_0_rad;
    fnpag_models_t cut = *ref;
    cut.cfg.max_time_s = 20.0;
    while (n < N_CASES) {
        fnpag_profile_t p;
        solve(ref, r, v, final, bank_s, &p);
        if (!final && fnpag_energy(&ref->cfg, r, v) <= p.e_switch_jpkg) {
            final = true;
            solve(ref, r, v, final, bank_s, &p);
        }
        cases[n++] = (bench_case_t){r, v, p, fnpag_predict(ref, r, v, &p).f};
        fnpag_prediction_t pr = fnpag_predict(&cut, r, v, &p);
        if (pr.end != (uint32_t)FNPAG_END_LIMIT) {
            break;
        }
        bank_s = final || pr.switch_time_s >= 0.0 ? p.bank_d_rad : p.bank_0_rad;
        r = pr.r_m;
        v = pr.v_mps;
    }
    return n;
}

/* One pass over the cases' solution profiles: ns per prediction; adds the steps to *steps. */
static double one_pass(const fnpag_models_t *m, const bench_case_t *cases, int n, double *steps)
{
    double t0 = bench_thread_cpu_ns();
    for (int i = 0; i < n; i++) {
        fnpag_prediction_t pr = fnpag_predict(m, cases[i].r_m, cases[i].v_mps, &cases[i].p);
        *steps += (double)pr.steps;
    }
    return (bench_thread_cpu_ns() - t0) / (double)n;
}

typedef struct {
    const char *path;
    double step_s, coarse_decel_g; /* NAN: the table's */
    int coarse;                    /* 0: the table's */
} options_t;

static int parse(int argc, char **argv, options_t *o)
{
    *o = (options_t){"tests/pil/fixtures/fnpag_short.yaml", NAN, NAN, 0};
    for (int i = 1; i < argc; i++) {
        if (i + 1 < argc && strcmp(argv[i], "--step") == 0) {
            o->step_s = atof(argv[++i]);
        } else if (i + 1 < argc && strcmp(argv[i], "--coarse") == 0) {
            o->coarse = atoi(argv[++i]);
        } else if (i + 1 < argc && strcmp(argv[i], "--coarse-decel-g") == 0) {
            o->coarse_decel_g = atof(argv[++i]);
        } else if (argv[i][0] != '-') {
            o->path = argv[i];
        } else {
            return -1;
        }
    }
    return (isnan(o->step_s) || o->step_s > 0.0) && o->coarse >= 0 ? 0 : -1;
}

/* The integrator's error in the final phase: at each of its cases the prediction of the
 * reference's solution against the reference's, |f - f_ref| (f = r_a,target / r_a - 1: 1e-7 is
 * 0.6 m of Venus's target radius); its median and largest value; *n_first the first phase's
 * cases, not scored: they sit on the switch's knife edge (docs/guidance/fnpag.md), where the
 * least difference of the trajectory turns an exit into an impact. */
static void prediction_error(const fnpag_models_t *m, const bench_case_t *cases, int n,
                             double *median, double *worst, int *n_first)
{
    static double d[N_CASES];
    size_t k = 0u;
    *n_first = 0;
    for (int i = 0; i < n; i++) {
        if (!isinf(cases[i].p.e_switch_jpkg)) {
            (*n_first)++;
            continue;
        }
        fnpag_prediction_t a = fnpag_predict(m, cases[i].r_m, cases[i].v_mps, &cases[i].p);
        d[k++] = fabs(a.f - cases[i].f_ref);
    }
    *median = k > 0u ? bench_median(d, k) : NAN;
    *worst = k > 0u ? d[k - 1u] : NAN;
}

int main(int argc, char **argv)
{
    options_t o;
    if (parse(argc, argv, &o) != 0) {
        fprintf(stderr, "usage: edl-fnpag-bench [SCENARIO] [--step S > 0] [--coarse K >= 1] "
                        "[--coarse-decel-g G]\n");
        return 2;
    }
    int rc;
    run_loaded_t *l = run_load_new(o.path, &rc);
    if (l == NULL) {
        return 2;
    }
    const plant_setup_t *ps = &l->ps;
    const fsw_table_t *t = &ps->scenario.fsw.table;
    if (t->module[EDL_SLOT_GUIDANCE] != EDL_MODULE_FNPAG) {
        fprintf(stderr, "edl-fnpag-bench: %s: fsw.guidance.mode is not fnpag\n", o.path);
        free(l);
        return 2;
    }
    /* the FSW's models: its block, the core's ellipsoid and rotation (fnpag_module.c) */
    fnpag_models_t m = {
        t->guidance.fnpag, {t->core.eq_radius_m, t->core.polar_radius_m}, t->core.omega_radps};
    m.cfg.step_s = isnan(o.step_s) ? m.cfg.step_s : o.step_s;
    m.cfg.coarse_step_factor = o.coarse > 0 ? (uint32_t)o.coarse : m.cfg.coarse_step_factor;
    m.cfg.coarse_decel_mps2 =
        isnan(o.coarse_decel_g) ? m.cfg.coarse_decel_mps2 : o.coarse_decel_g * G0_MPS2;
    fnpag_models_t ref = m;
    ref.cfg.step_s = m.cfg.step_s / 2.0;
    ref.cfg.coarse_step_factor = 1u;
    static bench_case_t cases[N_CASES];
    int n = build_cases(&ref, ps->initial.r_m, ps->initial.v_mps, cases);
    double ns[N_PASSES], steps = 0.0;
    for (int k = 0; k < N_PASSES; k++) {
        ns[k] = one_pass(&m, cases, n, &steps);
    }
    double median, worst;
    int n_first;
    prediction_error(&m, cases, n, &median, &worst, &n_first);
    printf("edl-fnpag-bench: %s, %d predictions x %d passes (thread CPU time)\n", o.path, n,
           N_PASSES);
    printf("  step_s %.3g s, coarse_step_factor %u below %.3g g\n", m.cfg.step_s,
           m.cfg.coarse_step_factor, m.cfg.coarse_decel_mps2 / G0_MPS2);
    printf("  per prediction: median %.1f us, %.0f RK4 steps\n", bench_median(ns, N_PASSES) * 1e-3,
           steps / (N_PASSES * n));
    printf("  final phase, |f - f(step_s / 2)|: median %.1e, max %.1e (apoapsis_tol %.1e; %d "
           "first-phase cases not scored)\n",
           median, worst, m.cfg.tol, n_first);
    free(l);
    return 0;
}
