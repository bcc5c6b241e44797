/* SPDX-License-Identifier: Apache-2.0
 * test_timing_hist.c - cmocka tests of rt/timing_hist: bucket arithmetic (every value inside
 * its bucket, buckets contiguous, relative width <= 1/16), percentiles of known distributions
 * (uniform and exponential, against the exact order statistics, within the 1/32 resolution),
 * exact small values, and merge == histogram of the combined samples.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "timing_hist.h"

static int compare_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return (x > y) - (x < y);
}

/* xorshift64*: a fixed stream, so the test is deterministic. */
static uint64_t next_random(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 2685821657736338717ull;
}

static void test_buckets_cover_values(void **state)
{
    (void)state;
    uint64_t prev_end = 0u;
    for (uint32_t b = 0u; b < TIMING_HIST_BUCKETS; b++) {
        uint64_t low, width;
        timing_hist_bucket_range(b, &low, &width);
        assert_true(low == prev_end); /* contiguous, starting at 0 */
        assert_int_equal(timing_hist_bucket(low), b);
        assert_int_equal(timing_hist_bucket(low + width - 1u), b);
        if (low >= 32u) {
            assert_true((double)width / (double)low <= 1.0 / 16.0);
        }
        prev_end = low + width; /* wraps to 0 after the last bucket */
    }
    assert_true(prev_end == 0u);
    assert_int_equal(timing_hist_bucket(UINT64_MAX), TIMING_HIST_BUCKETS - 1u);
}

static void test_small_values_exact(void **state)
{
    (void)state;
    timing_hist_t h;
    timing_hist_reset(&h);
    for (uint64_t v = 1u; v <= 20u; v++) {
        timing_hist_add(&h, v);
    }
    assert_int_equal(timing_hist_percentile(&h, 50.0), 10u);
    assert_int_equal(timing_hist_percentile(&h, 90.0), 18u);
    assert_int_equal(timing_hist_percentile(&h, 100.0), 20u);
    assert_int_equal(timing_hist_percentile(&h, 0.0), 1u);
    assert_true(fabs(timing_hist_mean(&h) - 10.5) < 1e-12);
}

/* Percentiles of n samples against the exact order statistic, within 1/32 relative. */
static void check_against_sorted(uint64_t *v, size_t n)
{
    timing_hist_t h;
    timing_hist_reset(&h);
    for (size_t i = 0u; i < n; i++) {
        timing_hist_add(&h, v[i]);
    }
    qsort(v, n, sizeof v[0], compare_u64);
    const double ps[] = {1.0, 10.0, 50.0, 90.0, 99.0, 99.9, 100.0};
    for (size_t i = 0u; i < sizeof ps / sizeof ps[0]; i++) {
        size_t rank = (size_t)ceil(ps[i] / 100.0 * (double)n);
        double exact = (double)v[rank - 1u];
        double got = (double)timing_hist_percentile(&h, ps[i]);
        assert_true(fabs(got - exact) <= exact / 32.0 + 0.5);
    }
    assert_int_equal(h.min_ns, v[0]);
    assert_int_equal(h.max_ns, v[n - 1u]);
}

static void test_uniform_distribution(void **state)
{
    (void)state;
    enum { N = 100000 };
    static uint64_t v[N];
    uint64_t s = 88172645463325252ull;
    for (size_t i = 0u; i < N; i++) {
        v[i] = 10000u + next_random(&s) % 90000u; /* 10..100 us */
    }
    check_against_sorted(v, N);
}

static void test_exponential_distribution(void **state)
{
    (void)state;
    enum { N = 100000 };
    static uint64_t v[N];
    uint64_t s = 1234567ull;
    for (size_t i = 0u; i < N; i++) {
        double u = ((double)(next_random(&s) >> 11) + 0.5) / 9007199254740992.0;
        v[i] = (uint64_t)(-50000.0 * log(u)); /* mean 50 us, long tail */
    }
    check_against_sorted(v, N);
}

static void test_merge_equals_combined(void **state)
{
    (void)state;
    timing_hist_t a, b, all;
    timing_hist_reset(&a);
    timing_hist_reset(&b);
    timing_hist_reset(&all);
    uint64_t s = 42u;
    for (int i = 0; i < 5000; i++) {
        uint64_t x = next_random(&s) % 1000000u, y = 500000u + next_random(&s) % 9000000u;
        timing_hist_add(&a, x);
        timing_hist_add(&b, y);
        timing_hist_add(&all, x);
        timing_hist_add(&all, y);
    }
    timing_hist_merge(&a, &b);
    assert_memory_equal(a.count, all.count, sizeof a.count);
    assert_true(a.n == all.n && a.min_ns == all.min_ns && a.max_ns == all.max_ns);
    assert_true(fabs(a.sum_ns - all.sum_ns) <= 1e-9 * all.sum_ns);
    timing_hist_t empty;
    timing_hist_reset(&empty);
    assert_int_equal(timing_hist_percentile(&empty, 50.0), 0u);
    timing_hist_merge(&empty, &all);
    assert_int_equal(timing_hist_percentile(&empty, 99.0), timing_hist_percentile(&all, 99.0));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_buckets_cover_values),
        cmocka_unit_test(test_small_values_exact),
        cmocka_unit_test(test_uniform_distribution),
        cmocka_unit_test(test_exponential_distribution),
        cmocka_unit_test(test_merge_equals_combined),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
