/* SPDX-License-Identifier: Apache-2.0
 *
 * Campaign statistics (plant/mc/mc_stats.h): percentiles between order statistics,
 * Clopper-Pearson intervals against binomial tail sums solved independently (exact closed
 * forms for 0 and n successes), and campaign.json from a hand-made trials.csv: the
 * statistics over completed trials only, text counts, success fractions over all trials, the
 * footprint of four landing points whose covariance is known, and the aerocapture fractions.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cjson/cJSON.h>
#include <cmocka.h>

#include "mc_stats.h"
#include "mc_test_files.h"

static void test_percentile(void **state)
{
    (void)state;
    const double x[] = {1.0, 2.0, 3.0, 4.0};
    assert_true(mc_percentile(x, 4u, 50.0) == 2.5);
    assert_true(fabs(mc_percentile(x, 4u, 1.0) - 1.03) < 1e-15);
    assert_true(mc_percentile(x, 4u, 0.0) == 1.0 && mc_percentile(x, 4u, 100.0) == 4.0);
    assert_true(mc_percentile(x, 1u, 99.0) == 1.0);
    assert_true(isnan(mc_percentile(x, 0u, 50.0)));
}

static void test_clopper_pearson(void **state)
{
    (void)state;
    double lo, hi;
    mc_clopper_pearson(0u, 10u, 0.05, &lo, &hi);
    assert_true(lo == 0.0 && fabs(hi - (1.0 - pow(0.025, 0.1))) < 1e-12);
    mc_clopper_pearson(10u, 10u, 0.05, &lo, &hi);
    assert_true(hi == 1.0 && fabs(lo - pow(0.025, 0.1)) < 1e-12);
    mc_clopper_pearson(5u, 10u, 0.05, &lo, &hi); /* binomial sums: 0.18708603, 0.81291397 */
    assert_true(fabs(lo - 0.18708603) < 1e-8 && fabs(hi - 0.81291397) < 1e-8);
    mc_clopper_pearson(1u, 20u, 0.05, &lo, &hi); /* binomial sums: 0.00126509, 0.24873276 */
    assert_true(fabs(lo - 0.00126509) < 1e-8 && fabs(hi - 0.24873276) < 1e-8);
    mc_clopper_pearson(1997u, 2000u, 0.05, &lo, &hi); /* binomial sums: 0.99562268, 0.99969056 */
    assert_true(fabs(lo - 0.99562268) < 1e-8 && fabs(hi - 0.99969056) < 1e-8);
}

static const char *const TRIALS_CSV =
    "index,seed,status,stop_reason,initial.fpa_deg,peak.g,aerocapture.outcome,"
    "aerocapture.dv_total_mps,target.downrange_error_m,target.crossrange_error_m,message\n"
    "0,11,completed,stop,-11.4,5,captured,80,1,0,ok\n"
    "1,12,completed,stop,-11.5,7,captured,95,-1,0,ok\n"
    "2,13,completed,stop,-11.6,9,escape,,0,2,ok\n"
    "3,14,completed,stop,-11.7,6,captured,85,0,-2,\"a, quoted \"\"message\"\"\"\n"
    "4,15,failed,timeout,-11.8,100,,,,,it failed\n";

static const cJSON *at(const cJSON *root, const char *a, const char *b, const char *c)
{
    const cJSON *x = cJSON_GetObjectItemCaseSensitive(root, a);
    x = b != NULL ? cJSON_GetObjectItemCaseSensitive(x, b) : x;
    x = c != NULL ? cJSON_GetObjectItemCaseSensitive(x, c) : x;
    assert_non_null(x);
    return x;
}

static double num(const cJSON *root, const char *a, const char *b, const char *c)
{
    const cJSON *x = at(root, a, b, c);
    assert_true(cJSON_IsNumber(x));
    return x->valuedouble;
}

static void test_campaign_json(void **state)
{
    (void)state;
    char dir[64], path[128];
    mc_test_dir(dir, sizeof dir);
    mc_test_file(dir, "trials.csv", TRIALS_CSV, path, sizeof path);
    mc_spec_t spec;
    memset(&spec, 0, sizeof spec);
    spec.n = 1u; /* one input column */
    snprintf(spec.path, sizeof spec.path, "d.yaml");
    spec.n_success = 2u;
    snprintf(spec.success[0].metric, MC_PATH_MAX, "peak.g");
    snprintf(spec.success[0].text, sizeof spec.success[0].text, "peak.g < 8");
    spec.success[0].op = MC_LT;
    spec.success[0].is_number = true;
    spec.success[0].number = 8.0;
    snprintf(spec.success[1].metric, MC_PATH_MAX, "aerocapture.outcome");
    snprintf(spec.success[1].word, MC_TEXT_MAX, "captured");
    spec.success[1].op = MC_EQ;
    spec.dv_budget_mps = 90.0;
    mc_stats_input_t in = {dir, &spec, "s.yaml", "0badc0de", 1u, 5u};
    char err[256];
    assert_int_equal(mc_stats_write(&in, err, sizeof err), 0);
    snprintf(path, sizeof path, "%s/campaign.json", dir);
    FILE *f = fopen(path, "r");
    char text[65536];
    size_t n = fread(text, 1, sizeof text - 1u, f);
    fclose(f);
    text[n] = '\0';
    cJSON *j = cJSON_Parse(text);
    assert_non_null(j);
    assert_true(num(j, "trials", "total", NULL) == 5.0 && num(j, "trials", "failed", NULL) == 1.0);
    /* inputs over all 5 trials; metrics over the 4 completed ones */
    assert_true(num(j, "inputs", "initial.fpa_deg", "n") == 5.0);
    assert_true(fabs(num(j, "inputs", "initial.fpa_deg", "mean") + 11.6) < 1e-12);
    assert_true(num(j, "metrics", "peak.g", "n") == 4.0 &&
                num(j, "metrics", "peak.g", "max") == 9.0);
    assert_true(num(j, "metrics", "peak.g", "p50") == 6.5);
    assert_true(fabs(num(j, "metrics", "peak.g", "std") - sqrt(35.0 / 12.0)) < 1e-12);
    const cJSON *counts = at(j, "metrics", "aerocapture.outcome", "counts");
    assert_true(num(counts, "captured", NULL, NULL) == 3.0 &&
                num(counts, "escape", NULL, NULL) == 1.0);
    const cJSON *s0 = cJSON_GetArrayItem(at(j, "success", NULL, NULL), 0);
    assert_true(num(s0, "successes", NULL, NULL) == 3.0 && num(s0, "trials", NULL, NULL) == 5.0);
    const cJSON *s1 = cJSON_GetArrayItem(at(j, "success", NULL, NULL), 1);
    assert_true(num(s1, "successes", NULL, NULL) == 3.0);
    /* footprint: points (1,0) (-1,0) (0,2) (0,-2): variances 2/3 and 8/3, no correlation */
    assert_true(num(j, "footprint", "n", NULL) == 4.0);
    assert_true(fabs(num(j, "footprint", "ellipse_3sigma", "semi_major_m") -
                     3.0 * sqrt(8.0 / 3.0)) < 1e-12);
    assert_true(fabs(num(j, "footprint", "ellipse_3sigma", "semi_minor_m") -
                     3.0 * sqrt(2.0 / 3.0)) < 1e-12);
    assert_true(fabs(fabs(num(j, "footprint", "ellipse_99", "orientation_deg")) - 90.0) < 1e-9);
    assert_true(num(j, "aerocapture", "captured", NULL) == 3.0);
    assert_true(num(j, "aerocapture", "within_budget", NULL) == 2.0);
    assert_true(num(j, "aerocapture", "dv_budget_fraction", NULL) == 0.4);
    cJSON_Delete(j);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_percentile),
        cmocka_unit_test(test_clopper_pearson),
        cmocka_unit_test(test_campaign_json),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
