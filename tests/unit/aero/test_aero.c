/* SPDX-License-Identifier: Apache-2.0
 *
 * plant/aero: constant coefficients and the C_A/C_N table. Checks the body-to-wind rotation
 * (C_D = C_A cos a + C_N sin a, C_L = C_N cos a - C_A sin a) both ways, bilinear
 * interpolation against a grid that is linear in Mach and alpha (exact), clipping at the
 * edges with the envelope counter, and file errors as "path:line: message".
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "aero.h"

#define FIXTURES EDL_SOURCE_DIR "/tests/unit/aero/fixtures/"
#define DEG      (3.14159265358979323846 / 180.0)
#define EXACT    1e-12 /* interpolation of linear data is exact up to rounding */

static aero_model_t model;

static void eval(const aero_model_t *m, aero_envelope_t *count, double mach, double alpha_rad,
                 aero_coeffs_t *c)
{
    aero_query_t q = {mach, 0.0, alpha_rad, 0.0, 0.0, 0.0};
    aero_eval(m, &q, count, c);
}

static void test_constant_rotation(void **state)
{
    (void)state;
    aero_coeffs_t c;
    aero_init_constant(&model, AERO_CONSTANT_CDCL, 1.5, 0.4);
    eval(&model, NULL, 10.0, 20.0 * DEG, &c);
    assert_true(fabs(c.cd - 1.5) < EXACT && fabs(c.cl - 0.4) < EXACT);
    assert_true(fabs(c.ca - (1.5 * cos(20 * DEG) - 0.4 * sin(20 * DEG))) < EXACT);
    assert_true(fabs(c.cn - (0.4 * cos(20 * DEG) + 1.5 * sin(20 * DEG))) < EXACT);
    aero_init_constant(&model, AERO_CONSTANT_CACN, c.ca, c.cn);
    aero_coeffs_t back;
    eval(&model, NULL, 10.0, 20.0 * DEG, &back);
    assert_true(fabs(back.cd - 1.5) < EXACT && fabs(back.cl - 0.4) < EXACT);
    /* A pure axial force at alpha 90 deg is all lift, pointing down: C_L = -C_A. */
    eval(&model, NULL, 10.0, 90.0 * DEG, &back);
    assert_true(fabs(back.cl - (-c.ca)) < EXACT);
}

/* NPC(8) = 1 input tables may carry C_Y as a fifth column. */
static void test_table_side_force(void **state)
{
    (void)state;
    char err[256] = "";
    assert_int_equal(aero_load_table(&model, FIXTURES "grid_cy.txt", err, sizeof err), 0);
    aero_coeffs_t c;
    eval(&model, NULL, 3.0, 5.0 * DEG, &c);
    assert_true(fabs(c.ca - 1.3) < EXACT && fabs(c.cn - 0.1) < EXACT && fabs(c.cy + 0.05) < EXACT);
}

static void test_table_interpolation(void **state)
{
    (void)state;
    char err[256] = "";
    assert_int_equal(aero_load_table(&model, FIXTURES "grid.txt", err, sizeof err), 0);
    assert_int_equal(model.n_mach, 3);
    assert_int_equal(model.n_alpha, 2);
    aero_envelope_t count = {0u, {{0u}}};
    const double mach[] = {2.0, 3.0, 5.5, 8.0};
    const double alpha_deg[] = {0.0, 2.5, 10.0};
    for (size_t i = 0; i < 4; i++) {
        for (size_t j = 0; j < 3; j++) {
            aero_coeffs_t c;
            eval(&model, &count, mach[i], alpha_deg[j] * DEG, &c);
            assert_true(fabs(c.ca - (1.0 + 0.1 * mach[i] + 0.01 * alpha_deg[j])) < EXACT);
            assert_true(fabs(c.cn - 0.02 * alpha_deg[j]) < EXACT);
        }
    }
    assert_int_equal(count.table_clipped, 0);
}

static void test_table_clips_and_counts(void **state)
{
    (void)state;
    char err[256] = "";
    assert_int_equal(aero_load_table(&model, FIXTURES "grid.txt", err, sizeof err), 0);
    aero_envelope_t count = {0u, {{0u}}};
    aero_coeffs_t c;
    eval(&model, &count, 20.0, 5.0 * DEG, &c); /* Mach above the table: the Mach 8 row */
    assert_true(fabs(c.ca - (1.8 + 0.05)) < EXACT);
    eval(&model, &count, 1.0, -5.0 * DEG, &c); /* both below: the corner (Mach 2, alpha 0) */
    assert_true(fabs(c.ca - 1.2) < EXACT && fabs(c.cn) < EXACT);
    assert_int_equal(count.table_clipped, 2);
    assert_int_equal(aero_envelope_total(&count), 2);
    eval(&model, NULL, 20.0, 5.0 * DEG, &c); /* not counted */
    assert_int_equal(count.table_clipped, 2);
}

static void expect_error(const char *file, const char *message)
{
    char err[256] = "";
    assert_int_equal(aero_load_table(&model, file, err, sizeof err), -1);
    if (strstr(err, message) == NULL) {
        fail_msg("error '%s' lacks '%s'", err, message);
    }
}

static void test_table_errors(void **state)
{
    (void)state;
    expect_error(FIXTURES "short_row.txt", "short_row.txt:3: expected four or five numbers");
    expect_error(FIXTURES "descending.txt", "descending.txt:4: Mach must be ascending");
    expect_error(FIXTURES "alpha_mismatch.txt",
                 "alpha_mismatch.txt:5: alpha list differs from the first Mach block");
    expect_error(FIXTURES "missing.txt", "missing.txt: cannot open");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_constant_rotation), cmocka_unit_test(test_table_interpolation),
        cmocka_unit_test(test_table_side_force),  cmocka_unit_test(test_table_clips_and_counts),
        cmocka_unit_test(test_table_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
