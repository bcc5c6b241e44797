/* SPDX-License-Identifier: Apache-2.0
 * test_hypas_profile.c - cmocka tests of the density profile HYPAS remembers on the way down
 * (hypas_profile.h): the column height of an exponential atmosphere is its scale height at every
 * altitude; of two exponential layers, the closed form; samples are kept only every bin of
 * descent and never beyond the capacity; above and below the samples the exponential
 * continuations, and the scale height given when the top does not fall with height.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "hypas_profile.h"

#define RHO0 1e-3 /* kg/m^3 at 0 m */

/* Two layers: scale height h_lo below 50 km, h_hi above, continuous at 50 km. */
static double layered_rho(double alt_m, double h_lo, double h_hi)
{
    const double knee = 50000.0;
    double rho_knee = RHO0 * exp(-knee / h_lo);
    return alt_m < knee ? RHO0 * exp(-alt_m / h_lo) : rho_knee * exp(-(alt_m - knee) / h_hi);
}

static void descend(hypas_profile_t *p, double top_m, double bottom_m, double h_lo, double h_hi)
{
    for (double alt = top_m; alt >= bottom_m; alt -= 37.0) { /* 37 m per cycle */
        hypas_profile_record(p, alt, layered_rho(alt, h_lo, h_hi));
    }
}

static void test_exponential_column_is_scale_height(void **state)
{
    (void)state;
    static hypas_profile_t p;
    const double hs = 7000.0;
    hypas_profile_init(&p, 1000.0);
    descend(&p, 100000.0, 40000.0, hs, hs);
    for (double alt = 41500.0; alt < 100000.0; alt += 3300.0) {
        double col = hypas_profile_column_height(&p, alt, hs);
        print_message("  %.0f m: column height %.6f m\n", alt, col);
        assert_true(fabs(col - hs) < 1e-6 * hs);
    }
}

/* Below the knee: int_h^knee + the upper layer = h_lo (1 - e^-(knee-h)/h_lo) + h_hi e^-(...). */
static void test_two_layer_column(void **state)
{
    (void)state;
    static hypas_profile_t p;
    const double h_lo = 8000.0, h_hi = 5500.0, knee = 50000.0;
    hypas_profile_init(&p, 500.0);
    descend(&p, 90000.0, 30000.0, h_lo, h_hi);
    for (double alt = 31000.0; alt < 50000.0; alt += 4000.0) {
        double f = exp(-(knee - alt) / h_lo);
        double expect = h_lo * (1.0 - f) + h_hi * f;
        double col = hypas_profile_column_height(&p, alt, h_hi);
        print_message("  %.0f m: column height %.2f m (closed form %.2f)\n", alt, col, expect);
        /* the sample spacing (~500 m) smears the knee over one segment */
        assert_true(fabs(col - expect) < 0.01 * expect);
    }
    /* just below the knee the local scale height is h_lo, but the climb sees the thin layer */
    assert_true(hypas_profile_column_height(&p, 49000.0, h_hi) < 0.8 * h_lo);
}

static void test_sampling_and_fallbacks(void **state)
{
    (void)state;
    static hypas_profile_t p;
    hypas_profile_init(&p, 1000.0);
    assert_true(hypas_profile_column_height(&p, 50000.0, 7000.0) == 0.0); /* empty */
    hypas_profile_record(&p, 80000.0, 1e-6);
    hypas_profile_record(&p, 79500.0, 2e-6); /* less than a bin below: not kept */
    hypas_profile_record(&p, 81000.0, 5e-7); /* climbing: not kept */
    hypas_profile_record(&p, 79000.0, 0.0);  /* no density: not kept */
    assert_int_equal(p.n, 1);
    assert_true(hypas_profile_column_height(&p, 79500.0, 7000.0) == 0.0); /* one sample */
    hypas_profile_record(&p, 79000.0, 1.2e-6);
    assert_int_equal(p.n, 2);
    /* one exponential through both samples, continued above and below them */
    double hs = 1000.0 / log(1.2);
    assert_true(fabs(hypas_profile_column_height(&p, 85000.0, 6500.0) - hs) < 1e-9 * hs);
    assert_true(fabs(hypas_profile_column_height(&p, 79500.0, 6500.0) - hs) < 1e-9 * hs);
    assert_true(fabs(hypas_profile_column_height(&p, 77000.0, 6500.0) - hs) < 1e-9 * hs);
    /* a top that does not fall with height: the scale height given */
    hypas_profile_init(&p, 1000.0);
    hypas_profile_record(&p, 80000.0, 1e-6);
    hypas_profile_record(&p, 79000.0, 1e-6);
    assert_true(hypas_profile_column_height(&p, 85000.0, 6500.0) == 6500.0);
    hypas_profile_init(&p, 1000.0);
    hypas_profile_record(&p, 80000.0, 1e-6);
    hypas_profile_record(&p, 79000.0, 1.2e-6);
    for (int i = 0; i < 2 * HYPAS_PROFILE_SAMPLES; i++) {
        hypas_profile_record(&p, 78000.0 - 1000.0 * i, 1e-6 * exp(i / 7.0));
    }
    assert_int_equal(p.n, HYPAS_PROFILE_SAMPLES);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exponential_column_is_scale_height),
        cmocka_unit_test(test_two_layer_column),
        cmocka_unit_test(test_sampling_and_fallbacks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
