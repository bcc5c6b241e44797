/* SPDX-License-Identifier: Apache-2.0
 *
 * The database keys of vehicle.aero (tools/scenario/scenario_aero.c): every key lands in its
 * field in SI units (dispersions in the right [regime][coefficient] slot, trim limits in
 * radians), and bad values give their "file:line:col: key: message" errors.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "scenario.h"

#define DIR EDL_SOURCE_DIR "/tests/unit/scenario/aero/"
#define DEG (3.14159265358979323846 / 180.0)

static scenario_t s;
static scenario_errors_t errs;

static void test_all_keys(void **state)
{
    (void)state;
    if (scenario_load(DIR "db_full.yaml", &s, &errs) != 0) {
        fail_msg("%s", errs.text);
    }
    const aero_db_config_t *c = &s.vehicle.aero_db_cfg;
    assert_int_equal(s.vehicle.aero, SCN_AERO_DATABASE);
    assert_int_equal(s.vehicle.aero_db, AERO_DB_ELLIPSLED);
    assert_true(c->xcg_m == 1.5 && c->ycg_m == -0.01 && c->zcg_m == 0.02);
    assert_true(c->xcg_offset_m == 0.25 && c->drefr_m == 2.0 && c->drefp_m == 2.1);
    assert_true(c->drefy_m == 2.2 && c->lref_m == 2.3);
    assert_true(c->molecular_weight_kgmol == 0.044 && c->molecule_diameter_m == 4.5e-10);
    assert_true(c->body_flap_deg == 12.0 && c->speed_brake_deg == 30.0);
    const aero_disp_t *d = &c->disp;
    assert_int_equal(d->idisp, 2);
    assert_true(d->mult[0][AERO_UNC_CA] == 0.11 && d->add[1][AERO_UNC_CA] == 0.12);
    assert_true(d->mult[2][AERO_UNC_CN] == -0.13 && d->mult[1][AERO_UNC_CM] == 0.14);
    assert_true(d->add[0][AERO_UNC_CY] == 0.15 && d->add[2][AERO_UNC_CW] == -0.16);
    assert_true(d->cmq_cwr_add[0] == 0.17 && d->cmq_cwr_add[1] == 0.18);
    assert_true(d->cmq_cwr_add[2] == 0.19 && d->cmq_cwr_unc3_mult == 0.2);
    double sum = 0.0; /* nothing else was set */
    for (int r = 0; r < 3; r++) {
        for (int k = 0; k < AERO_UNC_N; k++) {
            sum += fabs(d->mult[r][k]) + fabs(d->add[r][k]);
        }
    }
    assert_true(fabs(sum - (0.11 + 0.12 + 0.13 + 0.14 + 0.15 + 0.16)) < 1e-12);
    const aero_trim_config_t *t = &s.vehicle.aero_trim;
    assert_int_equal(t->mode, AERO_TRIM_BOTH);
    assert_true(fabs(t->alpha_lower_rad - 10 * DEG) < 1e-15 &&
                fabs(t->alpha_upper_rad - 70 * DEG) < 1e-15);
    assert_true(fabs(t->beta_lower_rad + 5 * DEG) < 1e-15 &&
                fabs(t->beta_upper_rad - 5 * DEG) < 1e-15);
    assert_int_equal(s.fsw.table.guidance.constant_bank.use_trim, 1u);
}

static void test_bad_values(void **state)
{
    (void)state;
    assert_int_equal(scenario_load(DIR "bad_trim.yaml", &s, &errs), -1);
    assert_int_equal(errs.n_errors, 3);
    const char *want[] = {
        "bad_trim.yaml:12:5: vehicle.aero.body_flap_deg: only valid with model: ellipsled",
        "bad_trim.yaml:13:26: vehicle.aero.dispersions.idisp: must be 0, 1 or 2",
        "bad_trim.yaml:14:11: vehicle.aero.trim: each lower limit must be below its upper limit"};
    for (size_t i = 0; i < 3; i++) {
        if (strstr(errs.text, want[i]) == NULL) {
            fail_msg("errors lack '%s':\n%s", want[i], errs.text);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_all_keys),
        cmocka_unit_test(test_bad_values),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
