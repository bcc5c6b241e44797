/* SPDX-License-Identifier: Apache-2.0
 *
 * Dispersion files (plant/mc/mc_spec.h): what a good file gives (kinds, nominals from the
 * scenario, cumulative weights, the Cholesky factor of a covariance) and the exact message,
 * at its line and column, of each kind of bad input.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "mc_spec.h"
#include "mc_test_files.h"

#define MER EDL_SOURCE_DIR "/scenarios/mer_ballistic.yaml"

typedef struct {
    scenario_source_t src;
    mc_spec_t spec;
    scenario_errors_t errs;
    char dir[64];
} fixture_t;

static int setup(void **state)
{
    fixture_t *f = calloc(1u, sizeof *f);
    char err[256];
    if (f == NULL || scenario_source_read(MER, &f->src, err, sizeof err) != 0) {
        free(f);
        return -1;
    }
    mc_test_dir(f->dir, sizeof f->dir);
    *state = f;
    return 0;
}

static int teardown(void **state)
{
    fixture_t *f = *state;
    scenario_source_free(&f->src);
    free(f);
    return 0;
}

static int load(fixture_t *f, const char *text)
{
    char path[128];
    mc_test_file(f->dir, "d.yaml", text, path, sizeof path);
    return mc_spec_load(path, &f->src, &f->spec, &f->errs);
}

/* The first error line, without the folder. */
static const char *first_error(fixture_t *f)
{
    static char line[512];
    const char *name = strstr(f->errs.text, "d.yaml:");
    snprintf(line, sizeof line, "%.*s", (int)strcspn(name, "\n"), name);
    return line;
}

static void test_good_file(void **state)
{
    fixture_t *f = *state;
    assert_int_equal(load(f, "dispersions:\n"
                             "  initial.fpa_deg: {normal: {sigma: 0.1, truncate: 3}}\n"
                             "  vehicle.aero.cd: {normal: {sigma: 0.03, relative: true}}\n"
                             "  vehicle.mass_kg: {uniform: {delta: 10}}\n"
                             "  initial.azimuth_deg: {uniform: {min: 94, max: 96}}\n"
                             "  initial.trial_seed: per_trial\n"
                             "  plant.dt_s: {choice: {values: [0.01, 0.005], weights: [3, 1]}}\n"
                             "correlated:\n"
                             "  - keys: [initial.altitude_m, initial.velocity_mps]\n"
                             "    sigma: [100, 2]\n"
                             "    correlation: [[1, 0.5], [0.5, 1]]\n"
                             "success: [\"peak.sensed_accel_g < 8\", \"status == completed\"]\n"
                             "trials: 50\n"
                             "seed: 9\n"),
                     0);
    const mc_spec_t *s = &f->spec;
    assert_int_equal(s->n, 8u);
    assert_int_equal(s->disp[0].kind, MC_NORMAL);
    assert_true(s->disp[0].nominal == -11.49 && s->disp[0].truncate_sigmas == 3.0);
    assert_true(s->disp[1].relative && s->disp[1].nominal == 1.68);
    assert_true(s->disp[2].about_nominal && s->disp[2].lo == -10.0 && s->disp[2].hi == 10.0);
    assert_true(!s->disp[3].about_nominal && s->disp[3].lo == 94.0);
    assert_int_equal(s->disp[4].kind, MC_PER_TRIAL);
    assert_true(s->disp[4].add_missing); /* absent from initial: added to it */
    assert_int_equal(s->disp[5].n_choices, 2u);
    assert_true(s->disp[5].cum_weight[0] == 0.75 && s->disp[5].cum_weight[1] == 1.0);
    assert_int_equal(s->n_groups, 1u);
    const mc_group_t *g = &s->group[0];
    /* L L^T = C: C = [[1e4, 100], [100, 4]] */
    assert_true(fabs(g->chol[0][0] - 100.0) < 1e-12);
    assert_true(fabs(g->chol[1][0] - 1.0) < 1e-12);
    assert_true(fabs(g->chol[1][1] * g->chol[1][1] + 1.0 - 4.0) < 1e-12);
    assert_true(s->disp[6].nominal == 125000.0 && s->disp[7].row == 1u);
    assert_int_equal(s->n_success, 2u);
    assert_int_equal(s->success[0].op, MC_LT);
    assert_true(s->success[0].is_number && s->success[0].number == 8.0);
    assert_false(s->success[1].is_number);
    assert_true(s->have_trials && s->trials == 50u && s->seed == 9u);
}

/* list and choice values may be mappings (they replace a whole key), kept as flow YAML. */
static void test_lists_and_yaml_values(void **state)
{
    fixture_t *f = *state;
    assert_int_equal(load(f, "dispersions:\n"
                             "  fsw.controller: {choice: [{mode: perfect}, {mode: bank_pc, "
                             "max_rate_dps: 20}]}\n"
                             "  initial.azimuth_deg: {list: {values: [94, 95.5], every: 3}}\n"
                             "  vehicle.mass_kg: {list: [\"800\", 'x: y']}\n"),
                     0);
    const mc_dispersion_t *d = f->spec.disp;
    assert_int_equal(d[0].kind, MC_CHOICE);
    assert_string_equal(d[0].choices[0], "{mode: perfect}");
    assert_string_equal(d[0].choices[1], "{mode: bank_pc, max_rate_dps: 20}");
    assert_true(d[0].choice_is_yaml[0] && d[0].choice_is_yaml[1]);
    assert_int_equal(d[1].kind, MC_LIST);
    assert_int_equal(d[1].every, 3u);
    assert_string_equal(d[1].choices[1], "95.5");
    assert_false(d[1].choice_is_yaml[1]);
    assert_string_equal(d[2].choices[0], "800");
    assert_string_equal(d[2].choices[1], "\"x: y\""); /* YAML punctuation: quoted again */
}

/* set: values for the whole campaign; keys below them can then be dispersed. */
static void test_sets(void **state)
{
    fixture_t *f = *state;
    assert_int_equal(load(f,
                          "set:\n"
                          "  atmosphere.perturbation: {mode: perturbed, seed: 1}\n"
                          "  atmosphere.winds: perturbed\n"
                          "dispersions:\n"
                          "  atmosphere.perturbation.seed: per_trial\n"
                          "  atmosphere.perturbation.rpscale: {uniform: {min: 0.5, max: 1.5}}\n"),
                     0);
    assert_int_equal(f->spec.n_sets, 2u);
    assert_string_equal(f->spec.set[0].text, "{mode: perturbed, seed: 1}");
    assert_true(f->spec.set[0].is_yaml && !f->spec.set[1].is_yaml);
    assert_false(f->spec.disp[0].add_missing); /* the set: mapping holds it */
    assert_true(f->spec.disp[1].add_missing);  /* new to that mapping */
    scenario_override_t ov[MC_SETS_MAX];
    assert_int_equal(mc_set_overrides(&f->spec, ov), 2u);
    assert_true(ov[0].yaml_value && ov[0].add_missing);
    assert_int_equal(load(f, "set:\n  vehicle.aero.nosuch.x: 1\n"
                             "dispersions: {vehicle.mass_kg: per_trial}\n"),
                     -1);
    assert_non_null(strstr(first_error(f), "d.yaml:2:3: vehicle.aero.nosuch.x: cannot be set in"));
}

static void test_criteria(void **state)
{
    fixture_t *f = *state;
    assert_int_equal(load(f, "dispersions: {vehicle.mass_kg: {uniform: {delta: 1}}}\n"
                             "success: [\"a.b <= 2\", \"outcome != captured\"]\n"),
                     0);
    const mc_criterion_t *le = &f->spec.success[0], *ne = &f->spec.success[1];
    assert_true(mc_criterion_holds(le, 2.0, NULL));
    assert_false(mc_criterion_holds(le, 2.5, NULL));
    assert_false(mc_criterion_holds(le, NAN, NULL));
    assert_true(mc_criterion_holds(ne, 0.0, "escape"));
    assert_false(mc_criterion_holds(ne, 0.0, "captured"));
    assert_false(mc_criterion_holds(ne, 0.0, NULL)); /* a missing text meets nothing */
}

typedef struct {
    const char *text;
    const char *error;
} bad_case_t;

static void test_bad_files(void **state)
{
    fixture_t *f = *state;
    static const bad_case_t cases[] = {
        {"dispersions: {initial.fpa_deg: {normal: {sigma: -1}}}\n",
         "d.yaml:1:49: dispersions.initial.fpa_deg.normal.sigma: must be > 0"},
        {"dispersions:\n  initial.gamma_deg: {normal: {sigma: 1}}\n",
         "d.yaml:2:3: initial.gamma_deg: not in " MER " (give its nominal value there)"},
        {"dispersions:\n  vehicle.aero: {normal: {sigma: 1}}\n",
         "d.yaml:2:3: vehicle.aero: is a mapping or list in " MER ", not a value"},
        {"dispersions:\n  planet: {normal: {sigma: 1}}\n",
         "d.yaml:2:3: planet: its nominal 'mars' in " MER " is not a number"},
        {"dispersions:\n  vehicle.mass_kg: {uniform: {min: 2, max: 1}}\n",
         "d.yaml:2:44: dispersions.vehicle.mass_kg.uniform: max must be greater than min"},
        {"dispersions:\n  vehicle.mass_kg: {lognormal: {sigma: 1}}\n",
         "d.yaml:2:21: dispersions.vehicle.mass_kg.lognormal: unknown key (allowed: normal, "
         "uniform, choice, list)"},
        {"dispersions:\n  vehicle.mass_kg: per_trial\n  vehicle.mass_kg: per_trial\n",
         "d.yaml:3:3: dispersions.vehicle.mass_kg: vehicle.mass_kg is dispersed twice (first at "
         "line 2)"},
        {"dispersions: {}\ncorrelated:\n  - keys: [initial.altitude_m, initial.fpa_deg]\n"
         "    covariance: [[1, 2], [2, 1]]\n",
         "d.yaml:3:5: correlated[0]: the covariance is not positive definite"},
        {"dispersions: {}\ncorrelated:\n  - keys: [initial.altitude_m, initial.fpa_deg]\n"
         "    covariance: [[1, 0.1], [0.2, 1]]\n",
         "d.yaml:4:17: correlated[0].covariance: not symmetric (row 2, column 1)"},
        {"dispersions: {vehicle.mass_kg: per_trial}\nsuccess: [\"peak.g ~ 3\"]\n",
         "d.yaml:2:11: success: expected \"metric op value\" with op one of < <= > >= == != (a "
         "text value only with == or !=)"},
        {"dispersions: {vehicle.mass_kg: per_trial}\ntrials: 0\n",
         "d.yaml:2:9: trials: must be at least 1"},
        {"dispersion: {}\n", "d.yaml:1:1: dispersion: unknown key (allowed: set, dispersions, "
                             "correlated, success, trials, seed, aerocapture)"},
    };
    for (size_t i = 0u; i < sizeof cases / sizeof cases[0]; i++) {
        assert_int_equal(load(f, cases[i].text), -1);
        if (strcmp(first_error(f), cases[i].error) != 0) {
            fail_msg("case %zu:\n got  %s\n want %s", i, first_error(f), cases[i].error);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_good_file, setup, teardown),
        cmocka_unit_test_setup_teardown(test_lists_and_yaml_values, setup, teardown),
        cmocka_unit_test_setup_teardown(test_sets, setup, teardown),
        cmocka_unit_test_setup_teardown(test_criteria, setup, teardown),
        cmocka_unit_test_setup_teardown(test_bad_files, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
