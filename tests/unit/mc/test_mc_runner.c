/* SPDX-License-Identifier: Apache-2.0
 *
 * The parallel trial runner (plant/mc/mc_runner.h): the records of 3 worker threads are those
 * of 1, in index order, byte for byte (also built under ThreadSanitizer by scripts/test), a
 * stride picks every other trial (an MPI rank's share), and a campaign of trials whose drawn
 * scenario is refused records them as errors and goes on.
 */
#define _POSIX_C_SOURCE 200809L

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "mc_campaign.h"
#include "mc_runner.h"
#include "mc_test_files.h"

#define SHORT  EDL_SOURCE_DIR "/tests/integration/fixtures/mer_short.yaml"
#define TRIALS 8u

static mc_campaign_t *prepare(const char *dispersions_text)
{
    static char dir[64], path[128], err[4096];
    mc_test_dir(dir, sizeof dir);
    mc_test_file(dir, "d.yaml", dispersions_text, path, sizeof path);
    mc_options_t o = {
        SHORT, path,  NULL, EDL_SOURCE_DIR "/data", true, false, false, TRIALS, 0u, 0u, 0u, 1u,
        false, false, NULL};
    mc_campaign_t *c = calloc(1u, sizeof *c);
    assert_non_null(c);
    if (mc_campaign_prepare(c, &o, err, sizeof err) != MC_OK) {
        fail_msg("%s", err);
    }
    return c;
}

/* The records of trials first, first + step, ... below TRIALS with `jobs` workers. */
static size_t fly(mc_campaign_t *c, uint32_t first, uint32_t step, uint32_t jobs, mc_record_t *out)
{
    char err[256];
    mc_runner_t *r = mc_runner_start(&c->ctx, first, step, TRIALS, jobs);
    assert_non_null(r);
    size_t n = 0u;
    while (mc_runner_next(r, &out[n], err, sizeof err) == 1) {
        n++;
    }
    mc_runner_stop(r);
    return n;
}

static void test_jobs_and_strides(void **state)
{
    (void)state;
    mc_campaign_t *c = prepare("dispersions:\n  initial.fpa_deg: {normal: {sigma: 0.5}}\n"
                               "  vehicle.mass_kg: {uniform: {delta: 50}}\n");
    mc_record_t *one = calloc(TRIALS, sizeof *one), *three = calloc(TRIALS, sizeof *three);
    mc_record_t *odd = calloc(TRIALS, sizeof *odd);
    assert_int_equal(fly(c, 0u, 1u, 1u, one), TRIALS);
    assert_int_equal(fly(c, 0u, 1u, 3u, three), TRIALS);
    assert_int_equal(fly(c, 1u, 2u, 2u, odd), TRIALS / 2u);
    for (uint32_t k = 0u; k < TRIALS; k++) {
        assert_int_equal(three[k].index, k);
        assert_true(one[k].completed);
        assert_int_equal(one[k].row_len, three[k].row_len);
        assert_memory_equal(one[k].row, three[k].row, one[k].row_len);
        assert_memory_equal(one[k].traj, three[k].traj, MC_TRAJ_RECORD_BYTES);
    }
    for (uint32_t k = 0u; k < TRIALS / 2u; k++) {
        assert_int_equal(odd[k].index, 2u * k + 1u);
        assert_memory_equal(odd[k].row, one[2u * k + 1u].row, odd[k].row_len);
    }
    free(one);
    free(three);
    free(odd);
    mc_campaign_free(c);
    free(c);
}

/* A latitude beyond 90 deg for some trials: those are errors, the others fly. */
static void test_refused_trials_are_recorded(void **state)
{
    (void)state;
    mc_campaign_t *c = prepare("dispersions:\n  initial.latitude_deg: {list: [10, 95]}\n");
    mc_record_t *rec = calloc(TRIALS, sizeof *rec);
    assert_int_equal(fly(c, 0u, 1u, 2u, rec), TRIALS);
    for (uint32_t k = 0u; k < TRIALS; k++) {
        assert_int_equal(rec[k].completed, k % 2u == 0u);
        if (k % 2u == 1u) {
            assert_non_null(strstr(rec[k].row, ",error,scenario,95,"));
            assert_non_null(strstr(rec[k].row, "initial.latitude_deg: must be in [-90, 90]"));
        }
    }
    free(rec);
    mc_campaign_free(c);
    free(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_jobs_and_strides),
        cmocka_unit_test(test_refused_trials_are_recorded),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
