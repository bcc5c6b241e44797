/* SPDX-License-Identifier: Apache-2.0
 * test_beam_check.c - cmocka tests of the cross-beam consistency check of the radar ranges
 * (fsw/nav/beam_check.h): a beam 6 % off the others is excluded on the frame the filtered
 * deviation's closed form 0.06 (1 - 0.95^n) first exceeds the threshold, and only it; two beams
 * are never judged; the median of an even count; the exclusion is latched and the excluded beam
 * no longer votes; 2 % white range noise on five beams over 200 000 frames excludes none.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "beam_check.h"

/* The first frame n with 0.06 (1 - (1 - gain)^n) > threshold and n >= the minimum samples. */
static uint32_t closed_form_frame(double dev)
{
    for (uint32_t n = 1u;; n++) {
        if (n >= BEAM_CHECK_MIN_SAMPLES &&
            dev * (1.0 - pow(1.0 - BEAM_CHECK_GAIN, (double)n)) > BEAM_CHECK_THRESHOLD) {
            return n;
        }
    }
}

static void test_outlier_excluded_on_time(void **state)
{
    (void)state;
    beam_check_t c;
    beam_check_init(&c);
    double q[RADAR_BEAM_COUNT] = {0.01, 0.07, 0.01, 0.0, 0.0, 0.0}; /* beam 1: 6 % off */
    uint32_t expect = closed_form_frame(0.06);
    assert_int_equal(expect, 11u);
    for (uint32_t n = 1u; n <= 40u; n++) {
        uint32_t newly = beam_check_update(&c, q, 0x7u);
        assert_int_equal(newly, n == expect ? 0x2u : 0u);
    }
    assert_int_equal(c.excluded_mask, 0x2u);
    assert_true(fabs(c.dev_frac[0]) < 1e-15 && fabs(c.dev_frac[2]) < 1e-15);
}

static void test_two_beams_not_judged(void **state)
{
    (void)state;
    beam_check_t c;
    beam_check_init(&c);
    double q[RADAR_BEAM_COUNT] = {0.0, 0.5, 0.0, 0.0, 0.0, 0.0};
    for (int n = 0; n < 100; n++) {
        assert_int_equal(beam_check_update(&c, q, 0x3u), 0u);
    }
    assert_int_equal(c.samples[0] + c.samples[1], 0u);
    /* a beam outside the valid mask is ignored, whatever its value */
    q[5] = NAN;
    assert_int_equal(beam_check_update(&c, q, 0x3u | 0x20u), 0u);
}

static void test_even_median_and_latch(void **state)
{
    (void)state;
    beam_check_t c;
    beam_check_init(&c);
    /* four beams: 0, 0.02, 0.02, 0.2 sorted, median (0.02 + 0.02) / 2; beam 3 is 0.18 off,
     * excluded on the tenth frame (the minimum samples: 0.18 (1 - 0.95^10) = 0.072 is past the
     * threshold) */
    double q[RADAR_BEAM_COUNT] = {0.0, 0.02, 0.0, 0.2, 0.02, 0.0};
    for (int n = 1; n <= 9; n++) {
        assert_int_equal(beam_check_update(&c, q, 0x1Bu), 0u); /* beams 0, 1, 3, 4 */
    }
    assert_true(fabs(c.dev_frac[0] + 0.02 * (1.0 - pow(0.95, 9.0))) < 1e-12);
    assert_int_equal(beam_check_update(&c, q, 0x1Bu), 0x8u);
    /* beam 3 agrees again: it stays excluded, no longer moves and no longer votes (the median
     * of 0, 0.02, 0.02 is 0.02, and it would be 0.015 with beam 3's 0.01) */
    double dev3 = c.dev_frac[3];
    q[3] = 0.01;
    for (int n = 0; n < 100; n++) {
        assert_int_equal(beam_check_update(&c, q, 0x1Bu), 0u);
    }
    assert_int_equal(c.excluded_mask, 0x8u);
    assert_true(c.dev_frac[3] == dev3);
    assert_true(fabs(c.dev_frac[1]) < 1e-15);
    assert_true(fabs(c.dev_frac[0] + 0.02 * (1.0 - pow(0.95, 110.0))) < 1e-12);
}

/* xorshift64* and Box-Muller: the test's own reproducible normal deviates */
static double normal(uint64_t *s)
{
    double u[2];
    for (int i = 0; i < 2; i++) {
        *s ^= *s >> 12;
        *s ^= *s << 25;
        *s ^= *s >> 27;
        u[i] = ((double)((*s * 2685821657736338717ull) >> 11) + 0.5) * 0x1.0p-53;
    }
    return sqrt(-2.0 * log(u[0])) * cos(6.283185307179586 * u[1]);
}

static void test_noise_no_false_exclusion(void **state)
{
    (void)state;
    beam_check_t c;
    beam_check_init(&c);
    uint64_t seed = 0x9E3779B97F4A7C15ull;
    double worst = 0.0;
    for (int n = 0; n < 200000; n++) {
        double q[RADAR_BEAM_COUNT] = {0};
        for (int b = 0; b < 5; b++) {
            q[b] = 0.02 * normal(&seed);
        }
        assert_int_equal(beam_check_update(&c, q, 0x1Fu), 0u);
        for (int b = 0; b < 5; b++) {
            worst = fmax(worst, fabs(c.dev_frac[b]));
        }
    }
    print_message("largest |filtered deviation| over 200000 frames: %.4f (threshold %.3f)\n", worst,
                  BEAM_CHECK_THRESHOLD);
    assert_true(worst < BEAM_CHECK_THRESHOLD);
    assert_true(worst > 0.006); /* the noise did reach the filter: ~5 sigma of 0.003 */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_outlier_excluded_on_time),
        cmocka_unit_test(test_two_beams_not_judged),
        cmocka_unit_test(test_even_median_and_latch),
        cmocka_unit_test(test_noise_no_false_exclusion),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
