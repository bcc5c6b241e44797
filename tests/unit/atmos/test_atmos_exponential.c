/* SPDX-License-Identifier: Apache-2.0
 *
 * Exponential atmosphere and ATMOS_NONE against their analytic forms: rho = rho0 exp(-h/H),
 * isothermal T = H g0 M / R* (so P = rho g0 H), speed of sound sqrt(gamma R* T / M), the
 * hydrostatic balance dP/dh = -rho g0, the clamp below ATMOS_MIN_ALT_M, and config errors.
 */
#include "atmos_test_util.h"

#include <string.h>

#define RSTAR 8314.46

static atmos_config_t earth_like(void)
{
    const atmos_config_t cfg = {.kind = ATMOS_EXPONENTIAL,
                                .rho0_kgm3 = 1.225,
                                .scale_height_m = 7200.0,
                                .temperature_k = 0.0,
                                .surface_gravity_mps2 = 9.80665,
                                .gamma = 1.4,
                                .mol_weight_kgkmol = 28.9644};
    return cfg;
}

/* Exact formulas: 1e-12 relative is round-off. */
static void test_density_and_derived_temperature(void **state)
{
    (void)state;
    const atmos_config_t cfg = earth_like();
    atmos_model_t *m = atmos_test_model(&cfg);
    const double t_k = 7200.0 * 9.80665 * 28.9644 / RSTAR; /* 245.97 K */
    static const double k_h_m[] = {-5000.0, 0.0, 7200.0, 21600.0, 50000.0, 120000.0};
    for (size_t i = 0; i < sizeof k_h_m / sizeof k_h_m[0]; i++) {
        atmos_point_t p;
        atmos_eval(m, k_h_m[i], 0.0, 0.0, &p);
        const double rho = 1.225 * exp(-k_h_m[i] / 7200.0);
        assert_true(rel_err(p.density_kgm3, rho) < 1e-12);
        assert_true(rel_err(p.temperature_k, t_k) < 1e-12);
        assert_true(rel_err(p.pressure_pa, rho * 9.80665 * 7200.0) < 1e-12); /* P = rho g0 H */
        assert_true(rel_err(p.speed_of_sound_mps, sqrt(1.4 * 9.80665 * 7200.0)) < 1e-12);
    }
    atmos_point_t p;
    atmos_eval(m, 7200.0, 0.0, 0.0, &p);
    assert_true(rel_err(p.density_kgm3, 1.225 / exp(1.0)) < 1e-12);
    assert_true(fabs(t_k - 245.97) < 0.01);
    free(m);
}

/* Given temperature: P = rho R* T / M; a = sqrt(1.4 * 8314.46 * 250 / 28.9644) = 316.970 m/s. */
static void test_given_temperature(void **state)
{
    (void)state;
    atmos_config_t cfg = earth_like();
    cfg.temperature_k = 250.0;
    cfg.surface_gravity_mps2 = 0.0; /* not needed when T is given */
    atmos_model_t *m = atmos_test_model(&cfg);
    atmos_point_t p;
    atmos_eval(m, 10000.0, 0.0, 0.0, &p);
    assert_true(rel_err(p.pressure_pa, p.density_kgm3 * RSTAR * 250.0 / 28.9644) < 1e-12);
    assert_true(fabs(p.speed_of_sound_mps - 316.970) < 1e-3);
    free(m);
}

/* Isothermal hydrostatic: dP/dh = -rho g0 when T is derived from H (central difference over
 * +-1 m: truncation ~(1/H)^2 / 6 = 3e-9). */
static void test_hydrostatic(void **state)
{
    (void)state;
    const atmos_config_t cfg = earth_like();
    atmos_model_t *m = atmos_test_model(&cfg);
    atmos_point_t lo, mid, hi;
    atmos_eval(m, 30000.0 - 1.0, 0.0, 0.0, &lo);
    atmos_eval(m, 30000.0, 0.0, 0.0, &mid);
    atmos_eval(m, 30000.0 + 1.0, 0.0, 0.0, &hi);
    const double dpdh = (hi.pressure_pa - lo.pressure_pa) / 2.0;
    assert_true(rel_err(dpdh, -mid.density_kgm3 * 9.80665) < 1e-7);
    free(m);
}

static void test_clamp_below_floor(void **state)
{
    (void)state;
    const atmos_config_t cfg = earth_like();
    atmos_model_t *m = atmos_test_model(&cfg);
    atmos_point_t floor_pt, below;
    atmos_eval(m, ATMOS_MIN_ALT_M, 0.0, 0.0, &floor_pt);
    atmos_eval(m, -1.0e6, 0.0, 0.0, &below);
    assert_memory_equal(&floor_pt, &below, sizeof below);
    assert_true(rel_err(below.density_kgm3, 1.225 * exp(10000.0 / 7200.0)) < 1e-12);
    free(m);
}

/* ATMOS_NONE and a NaN altitude give all zeros (callers read speed of sound 0 as Mach 0). */
static void test_none_and_nan(void **state)
{
    (void)state;
    static const atmos_point_t zero = {0};
    const atmos_config_t none = {.kind = ATMOS_NONE};
    atmos_model_t *m = atmos_test_model(&none);
    atmos_point_t p;
    atmos_eval(m, 0.0, 0.0, 0.0, &p);
    assert_memory_equal(&p, &zero, sizeof p);
    free(m);
    const atmos_config_t cfg = earth_like();
    m = atmos_test_model(&cfg);
    atmos_eval(m, NAN, 0.0, 0.0, &p);
    assert_memory_equal(&p, &zero, sizeof p);
    free(m);
}

static void expect_config_error(const atmos_config_t *cfg, const char *expected)
{
    char err[256];
    atmos_model_t *m = malloc(sizeof *m);
    assert_non_null(m);
    assert_int_equal(atmos_init(m, cfg, NULL, err, sizeof err), -1);
    assert_string_equal(err, expected);
    assert_int_equal(m->cfg.kind, ATMOS_NONE); /* a failed model is zeroed */
    free(m);
}

static void test_config_errors(void **state)
{
    (void)state;
    atmos_config_t cfg = earth_like();
    cfg.scale_height_m = 0.0;
    expect_config_error(&cfg, "atmos: exponential: scale_height_m must be > 0");
    cfg = earth_like();
    cfg.rho0_kgm3 = -1.0;
    expect_config_error(&cfg, "atmos: exponential: rho0_kgm3 must be > 0");
    cfg = earth_like();
    cfg.surface_gravity_mps2 = 0.0;
    expect_config_error(&cfg, "atmos: exponential: temperature_k must be > 0, or 0 with "
                              "surface_gravity_mps2 > 0 to derive it from the scale height");
    cfg = earth_like();
    cfg.mol_weight_kgkmol = 0.0;
    expect_config_error(&cfg, "atmos: exponential: gamma and mol_weight_kgkmol must be > 0");
    const atmos_config_t us76 = {.kind = ATMOS_EARTH_US76};
    expect_config_error(&us76, "atmos: data_dir is required for this model");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_density_and_derived_temperature),
        cmocka_unit_test(test_given_temperature),
        cmocka_unit_test(test_hydrostatic),
        cmocka_unit_test(test_clamp_below_floor),
        cmocka_unit_test(test_none_and_nan),
        cmocka_unit_test(test_config_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
