/* SPDX-License-Identifier: Apache-2.0
 *
 * Scenario sources with overrides (plant/scenario/scenario_source.h): a value replaced at its
 * dotted path loads as if it had been written in the file, lists are indexed, an absent key
 * is added only where allowed, and a bad replaced value is reported at the nominal's line.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "scenario_source.h"

#define MER EDL_SOURCE_DIR "/scenarios/mer_ballistic.yaml"
#define D2R (3.14159265358979323846 / 180.0)

typedef struct {
    scenario_source_t src;
    scenario_t scn;
    scenario_errors_t errs;
} fixture_t;

static int setup(void **state)
{
    fixture_t *f = calloc(1u, sizeof *f);
    char err[256];
    if (f == NULL || scenario_source_read(MER, &f->src, err, sizeof err) != 0) {
        free(f);
        return -1;
    }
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

static int load(fixture_t *f, const scenario_override_t *ov, size_t n)
{
    return scenario_load_source(&f->src, ov, n, &f->scn, &f->errs);
}

static void test_no_override_is_the_file(void **state)
{
    fixture_t *f = *state;
    scenario_t direct;
    assert_int_equal(scenario_load(MER, &direct, NULL), 0);
    assert_int_equal(load(f, NULL, 0u), 0);
    assert_true(f->scn.initial.fpa_rad == direct.initial.fpa_rad);
    assert_int_equal(f->scn.digest_crc32, direct.digest_crc32);
    assert_string_equal(f->scn.source_path, direct.source_path);
}

static void test_values_replaced(void **state)
{
    fixture_t *f = *state;
    scenario_override_t ov[] = {{"initial.fpa_deg", "-12.25", false, false},
                                {"vehicle.aero.cd", "1.7", false, false},
                                {"events[1].mach_below", "4.5", false, false},
                                {"vehicle.mass_kg", "830.5", false, false}};
    assert_int_equal(load(f, ov, 4u), 0);
    assert_true(fabs(f->scn.initial.fpa_rad - -12.25 * D2R) < 1e-15);
    assert_true(f->scn.vehicle.cd == 1.7);
    assert_true(f->scn.events[1].value == 4.5);
    assert_true(f->scn.vehicle.mass_kg == 830.5);
    assert_true(fabs(f->scn.initial.azimuth_rad - 95.0 * D2R) < 1e-15); /* untouched */
}

static void test_lookup(void **state)
{
    fixture_t *f = *state;
    char text[64];
    scn_path_kind_t kind;
    assert_int_equal(
        scenario_source_lookup(&f->src, NULL, 0u, "initial.fpa_deg", &kind, text, sizeof text), 0);
    assert_int_equal(kind, SCN_PATH_SCALAR);
    assert_string_equal(text, "-11.49");
    assert_int_equal(
        scenario_source_lookup(&f->src, NULL, 0u, "events[0].name", &kind, text, sizeof text), 0);
    assert_int_equal(kind, SCN_PATH_SCALAR);
    assert_string_equal(text, "peak_heating_region");
    assert_int_equal(
        scenario_source_lookup(&f->src, NULL, 0u, "vehicle.aero", &kind, text, sizeof text), 0);
    assert_int_equal(kind, SCN_PATH_NOT_VALUE);
    assert_int_equal(
        scenario_source_lookup(&f->src, NULL, 0u, "initial.seed", &kind, text, sizeof text), 0);
    assert_int_equal(kind, SCN_PATH_ADDABLE);
    assert_int_equal(
        scenario_source_lookup(&f->src, NULL, 0u, "nosuch.key", &kind, text, sizeof text), 0);
    assert_int_equal(kind, SCN_PATH_NONE);
    assert_int_equal(
        scenario_source_lookup(&f->src, NULL, 0u, "events[7].mach_below", &kind, text, 64), 0);
    assert_int_equal(kind, SCN_PATH_NONE);
}

static void test_missing_key(void **state)
{
    fixture_t *f = *state;
    scenario_override_t strict = {"atmosphere.density_scale", "1.1", false, false};
    assert_int_equal(load(f, &strict, 1u), -1);
    assert_non_null(strstr(f->errs.text, "atmosphere.density_scale: not in the scenario"));
    /* added where the mapping exists: then the loader judges the key like a written one */
    scenario_override_t added = {"atmosphere.no_such_key", "1", true, false};
    assert_int_equal(load(f, &added, 1u), -1);
    assert_non_null(strstr(f->errs.text, "atmosphere.no_such_key: unknown key"));
    scenario_override_t nowhere = {"nosuch.key", "1", true, false};
    assert_int_equal(load(f, &nowhere, 1u), -1);
    assert_non_null(strstr(f->errs.text, "nosuch.key: not in the scenario"));
}

/* A replaced value out of range: the message is the loader's, at the nominal's line. */
static void test_bad_value_at_nominal_line(void **state)
{
    fixture_t *f = *state;
    scenario_override_t ov = {"initial.latitude_deg", "95", false, false};
    assert_int_equal(load(f, &ov, 1u), -1);
    if (strstr(f->errs.text, "mer_ballistic.yaml:26:17: initial.latitude_deg: must be in") ==
        NULL) {
        fail_msg("%s", f->errs.text);
    }
    scenario_override_t map = {"vehicle.aero", "1", false, false};
    assert_int_equal(load(f, &map, 1u), -1);
    assert_non_null(strstr(f->errs.text, "vehicle.aero: is a mapping in the scenario"));
}

/* A YAML value in place of a whole mapping: a HYPAS aerocapture flown at constant bank with
 * the perfect controller (the corridor probes of edl corridor). */
static void test_mapping_replaced(void **state)
{
    (void)state;
    scenario_source_t src;
    scenario_t scn;
    scenario_errors_t errs;
    char err[256];
    assert_int_equal(scenario_source_read(EDL_SOURCE_DIR "/scenarios/venus_aerocapture.yaml", &src,
                                          err, sizeof err),
                     0);
    scenario_override_t ov[] = {
        {"fsw.guidance", "{mode: constant_bank, bank_deg: 180}", false, true},
        {"fsw.controller", "{mode: perfect}", true, true},
        {"initial.fpa_deg", "-6.5", false, false}};
    if (scenario_load_source(&src, ov, 3u, &scn, &errs) != 0) {
        fail_msg("%s", errs.text);
    }
    assert_int_equal(scn.fsw.table.module[EDL_SLOT_GUIDANCE], EDL_MODULE_CONSTANT_BANK);
    assert_true(fabs(scn.fsw.table.guidance.constant_bank.bank_rad - 3.14159265358979323846) <
                1e-15);
    assert_int_equal(scn.fsw.table.module[EDL_SLOT_CONTROL], 0);
    assert_true(fabs(scn.initial.fpa_rad - -6.5 * D2R) < 1e-15);
    scenario_override_t bad = {"fsw.guidance", "{mode: [", false, true};
    assert_int_equal(scenario_load_source(&src, &bad, 1u, &scn, &errs), -1);
    assert_non_null(strstr(errs.text, "fsw.guidance: '{mode: [' is not a YAML value"));
    scenario_override_t wrong = {"fsw.guidance", "{mode: constant_bank, bank_deg: 400}", false,
                                 true};
    assert_int_equal(scenario_load_source(&src, &wrong, 1u, &scn, &errs), -1);
    assert_non_null(strstr(errs.text, "fsw.guidance.bank_deg: must be in"));
    scenario_source_free(&src);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_no_override_is_the_file, setup, teardown),
        cmocka_unit_test_setup_teardown(test_values_replaced, setup, teardown),
        cmocka_unit_test_setup_teardown(test_lookup, setup, teardown),
        cmocka_unit_test_setup_teardown(test_missing_key, setup, teardown),
        cmocka_unit_test_setup_teardown(test_bad_value_at_nominal_line, setup, teardown),
        cmocka_unit_test(test_mapping_replaced),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
