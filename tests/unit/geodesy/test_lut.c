/* SPDX-License-Identifier: Apache-2.0
 * test_lut.c - cmocka tests of fsw/lib/lut: interpolation of a linear function is exact inside
 * the table and clamped below it, the ln(density) variant continues the top slope above it,
 * and the searches from a remembered interval (lut_bracket_from, lut_interp_extrap_hi_from)
 * return bit for bit what the search from the bottom returns, from every starting interval
 * (the out-of-range ones too), on a non-uniform axis, at the rows themselves and between them.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "lut.h"

#define N 9u

/* a non-uniform axis (the rows are floats, as the FSW tables carry them) */
static const float X[N] = {-5.0f, 0.0f, 1.0f, 2.5f, 7.0f, 7.5f, 20.0f, 21.0f, 40.0f};

/* y = 3 - 0.5 x at the rows: exactly representable, so the interpolation is exact to rounding */
static void rows_of_line(float *y)
{
    for (uint32_t i = 0u; i < N; i++) {
        y[i] = 3.0f - 0.5f * X[i];
    }
}

/* A linear function is reproduced inside (1e-14: a few roundings of numbers of order 10), held
 * at the first row below, continued along the top slope above. */
static void test_linear_function(void **state)
{
    (void)state;
    float y[N];
    rows_of_line(y);
    for (double v = -4.9; v < 40.0; v += 0.37) {
        assert_true(fabs(lut_interp_extrap_hi(X, y, N, v) - (3.0 - 0.5 * v)) < 1e-14);
    }
    assert_true(lut_interp_extrap_hi(X, y, N, -100.0) == (double)y[0]);
    assert_true(fabs(lut_interp_extrap_hi(X, y, N, 140.0) - (3.0 - 0.5 * 140.0)) < 1e-12);
    double w = -1.0;
    assert_int_equal(lut_bracket(X, N, -100.0, &w), 0u);
    assert_true(w == 0.0);
    assert_int_equal(lut_bracket(X, N, 100.0, &w), N - 2u);
    assert_true(w == 1.0);
}

/* Every starting interval 0..N+2 (beyond the last one: clamped), values at each row, between
 * rows and beyond both ends: the same interval and weight as lut_bracket, bit for bit, and the
 * interval comes back in *hint. */
static void test_search_from_hint_is_the_same(void **state)
{
    (void)state;
    float y[N];
    rows_of_line(y);
    double values[4 * N + 2];
    uint32_t nv = 0u;
    for (uint32_t i = 0u; i < N; i++) {
        values[nv++] = (double)X[i];
        values[nv++] = (double)X[i] + 0.25;
        values[nv++] = (double)X[i] - 0.25;
        values[nv++] = nextafter((double)X[i], 1e9);
    }
    values[nv++] = -1e9;
    values[nv++] = 1e9;
    for (uint32_t k = 0u; k < nv; k++) {
        double w0 = 0.0;
        uint32_t i0 = lut_bracket(X, N, values[k], &w0);
        double y0 = lut_interp_extrap_hi(X, y, N, values[k]);
        for (uint32_t h = 0u; h < N + 3u; h++) {
            uint32_t hint = h;
            double w = -1.0;
            assert_int_equal(lut_bracket_from(X, N, values[k], &hint, &w), i0);
            assert_memory_equal(&w, &w0, sizeof w);
            assert_int_equal(hint, i0);
            hint = h;
            double y1 = lut_interp_extrap_hi_from(X, y, N, values[k], &hint);
            assert_memory_equal(&y1, &y0, sizeof y1);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_function),
        cmocka_unit_test(test_search_from_hint_is_the_same),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
