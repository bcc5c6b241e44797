/* SPDX-License-Identifier: Apache-2.0
 *
 * Trial draws (plant/mc/mc_sample.h) over 20 000 trials: each distribution's sample moments
 * within 5 standard errors of its own, truncation and bounds never crossed, a correlated
 * block's sample covariance near the one given, choice frequencies near their weights, and
 * the properties that make campaigns reproducible: the same trial gives the same values, and
 * adding a dispersion leaves the others' values unchanged.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "mc_sample.h"
#include "mc_test_files.h"

#define MER    EDL_SOURCE_DIR "/scenarios/mer_ballistic.yaml"
#define TRIALS 20000u

static const char *const BASE = "dispersions:\n"
                                "  initial.fpa_deg: {normal: {sigma: 0.1}}\n"
                                "  vehicle.aero.cd: {normal: {sigma: 0.03, relative: true, "
                                "truncate: 1}}\n"
                                "  vehicle.mass_kg: {uniform: {delta: 10}}\n"
                                "  initial.azimuth_deg: {uniform: {min: 94, max: 96}}\n"
                                "  initial.trial_seed: per_trial\n"
                                "  plant.dt_s: {choice: {values: [0.01, 0.005], weights: [3, 1]}}\n"
                                "correlated:\n"
                                "  - keys: [initial.altitude_m, initial.velocity_mps]\n"
                                "    sigma: [100, 2]\n"
                                "    correlation: [[1, 0.5], [0.5, 1]]\n";

typedef struct {
    scenario_source_t src;
    mc_spec_t spec, wider;
    mc_draw_t draw;
    char dir[64];
} fixture_t;

static void load(fixture_t *f, const char *text, mc_spec_t *out)
{
    char path[128];
    scenario_errors_t errs;
    mc_test_file(f->dir, "d.yaml", text, path, sizeof path);
    if (mc_spec_load(path, &f->src, out, &errs) != 0) {
        fail_msg("%s", errs.text);
    }
}

static int setup(void **state)
{
    fixture_t *f = calloc(1u, sizeof *f);
    char err[256];
    if (f == NULL || scenario_source_read(MER, &f->src, err, sizeof err) != 0) {
        free(f);
        return -1;
    }
    mc_test_dir(f->dir, sizeof f->dir);
    load(f, BASE, &f->spec);
    char wider[2048];
    snprintf(wider, sizeof wider,
             "%s  - keys: [vehicle.nose_radius_m, vehicle.ref_area_m2]\n"
             "    covariance: [[0.0001, 0], [0, 0.01]]\n",
             BASE);
    static const char first[] = "  vehicle.ref_length_m: {normal: {sigma: 1}}\n";
    char *d = strstr(wider, "dispersions:\n") + strlen("dispersions:\n");
    memmove(d + strlen(first), d, strlen(d) + 1u); /* a new first dispersion: every index shifts */
    memcpy(d, first, strlen(first));
    load(f, wider, &f->wider);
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

typedef struct {
    double s, ss;
    double min, max;
} moments_t;

static void add(moments_t *m, double x)
{
    m->s += x;
    m->ss += x * x;
    m->min = fmin(m->min, x);
    m->max = fmax(m->max, x);
}

static double mean(const moments_t *m)
{
    return m->s / TRIALS;
}

static double sd(const moments_t *m)
{
    return sqrt(m->ss / TRIALS - mean(m) * mean(m));
}

static void test_distributions(void **state)
{
    fixture_t *f = *state;
    moments_t m[8] = {{0}};
    for (int i = 0; i < 8; i++) {
        m[i].min = INFINITY;
        m[i].max = -INFINITY;
    }
    double sxy = 0.0;
    uint32_t fine = 0u;
    for (uint32_t k = 0u; k < TRIALS; k++) {
        assert_int_equal(mc_sample(&f->spec, 5u, k, &f->draw), 0);
        for (int i = 0; i < 8; i++) {
            add(&m[i], f->draw.value[i]);
        }
        sxy += (f->draw.value[6] - 125000.0) * (f->draw.value[7] - 5630.0);
        fine += f->draw.value[5] == 0.005 ? 1u : 0u;
        assert_string_equal(f->draw.override[0].path, "initial.fpa_deg");
        double back = strtod(f->draw.text[0], NULL);
        assert_true(back == f->draw.value[0]); /* %.17g reads back to the same double */
    }
    const double se = 5.0 / sqrt(TRIALS);               /* 5 standard errors of a mean, per sigma */
    const double se_sd = 5.0 / sqrt(2.0 * TRIALS);      /* ... of a normal's sample sd */
    const double se_sd_u = 5.0 * 0.4472 / sqrt(TRIALS); /* ... of a uniform's (kurtosis 9/5) */
    assert_true(fabs(mean(&m[0]) + 11.49) < 0.1 * se);
    assert_true(fabs(sd(&m[0]) - 0.1) < 0.1 * se_sd);
    /* truncated at 1 sigma: cd within 1.68 (1 +- 0.03), sd of a normal cut at 1: 0.5377 */
    assert_true(m[1].min >= 1.68 * 0.97 && m[1].max <= 1.68 * 1.03);
    assert_true(fabs(sd(&m[1]) - 1.68 * 0.03 * 0.53956) < 1.68 * 0.03 * 0.53956 * se_sd);
    assert_true(m[2].min >= 817.0 && m[2].max <= 837.0);
    assert_true(fabs(sd(&m[2]) - 20.0 / sqrt(12.0)) < 20.0 / sqrt(12.0) * se_sd_u);
    assert_true(m[3].min >= 94.0 && m[3].max < 96.0);
    assert_true(fabs(mean(&m[3]) - 95.0) < 2.0 / sqrt(12.0) * se);
    assert_true(m[4].min >= 1.0 && m[4].max <= MC_SEED_MAX);
    double p = 0.25;
    assert_true(fabs((double)fine / TRIALS - p) < 5.0 * sqrt(p * (1.0 - p) / TRIALS));
    assert_true(fabs(sd(&m[6]) - 100.0) < 100.0 * se_sd);
    assert_true(fabs(sd(&m[7]) - 2.0) < 2.0 * se_sd);
    /* the sample covariance of a correlated normal pair: sd of x y is s1 s2 sqrt(1 + r^2) */
    assert_true(fabs(sxy / TRIALS - 0.5 * 100.0 * 2.0) < 100.0 * 2.0 * sqrt(1.25) * se);
}

/* A new dispersion (first in the file) and a new correlated block change nothing else. */
static void test_reproducible(void **state)
{
    fixture_t *f = *state;
    mc_draw_t again;
    for (uint32_t k = 0u; k < 100u; k++) {
        assert_int_equal(mc_sample(&f->spec, 5u, k, &f->draw), 0);
        assert_int_equal(mc_sample(&f->spec, 5u, k, &again), 0);
        assert_int_equal(mc_sample(&f->wider, 5u, k, &f->draw), 0);
        for (size_t i = 0u; i < f->spec.n; i++) {
            assert_string_equal(again.override[i].path, f->wider.disp[i + 1u].path);
            assert_string_equal(again.text[i], f->draw.text[i + 1u]);
        }
        assert_int_equal(again.trial_seed, f->draw.trial_seed);
    }
    mc_draw_t other;
    assert_int_equal(mc_sample(&f->spec, 6u, 0u, &other), 0);
    assert_int_equal(mc_sample(&f->spec, 5u, 0u, &again), 0);
    assert_true(other.value[0] != again.value[0]); /* another seed, other values */
}

/* Two lists make a grid: every pair of values once in 6 trials, in order. */
static void test_grid(void **state)
{
    fixture_t *f = *state;
    mc_spec_t grid;
    load(f,
         "dispersions:\n"
         "  initial.fpa_deg: {list: [-11, -12, -13]}\n"
         "  vehicle.mass_kg: {list: {values: [800, 900], every: 3}}\n"
         "  fsw.controller: {list: [{mode: perfect}]}\n",
         &grid);
    static const double fpa[] = {-11, -12, -13, -11, -12, -13};
    static const double mass[] = {800, 800, 800, 900, 900, 900};
    for (uint32_t k = 0u; k < 6u; k++) {
        assert_int_equal(mc_sample(&grid, 1u, k, &f->draw), 0);
        assert_true(f->draw.value[0] == fpa[k] && f->draw.value[1] == mass[k]);
        assert_false(f->draw.override[0].yaml_value);
        assert_true(f->draw.override[2].yaml_value); /* replaces the scenario's controller map */
        assert_string_equal(f->draw.override[2].text, "{mode: perfect}");
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_distributions, setup, teardown),
        cmocka_unit_test_setup_teardown(test_reproducible, setup, teardown),
        cmocka_unit_test_setup_teardown(test_grid, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
