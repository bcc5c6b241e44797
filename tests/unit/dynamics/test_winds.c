/* SPDX-License-Identifier: Apache-2.0
 * test_winds.c - winds in the plant's air-relative velocity (dynamics.h): a vehicle at rest
 * relative to the rotating planet sees an airspeed equal to the wind and a drag along the
 * wind, v_air = v - omega z x r - W; the planet-relative state (speed, angles) is untouched.
 * (a) Venus mean wind at 65 km on the equator: -100 m/s east -> drag q S C_D / m towards west,
 *     q = rho (100 m/s)^2 / 2. (b) A north and east wind from an auxiliary profile at 10.5 N
 *     20 E on Mars (10 m/s east, -5 m/s north): v_air . east = -10, v_air . north = +5 and no
 *     vertical part, with east = z x r / |z x r| and north = up x east, up = the geodetic
 *     normal (cos lat cos lon, cos lat sin lon, sin lat).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#define EDL_TEST_WITH_PLANET
#include "edl_test_support.h"

#include "dyn_test_util.h"

#define MASS_KG 500.0
#define AREA_M2 2.0
#define CD      1.2

typedef struct {
    planet_t planet;
    atmos_model_t atmos;
    aero_model_t aero;
    dyn_env_t env;
} wind_fixture_t;

static const char *data_dir(void)
{
    const char *d = getenv("EDL_DATA_DIR");
    return d != NULL && d[0] != '\0' ? d : EDL_SOURCE_DIR "/data";
}

static wind_fixture_t *fixture(const char *body, const atmos_config_t *cfg)
{
    wind_fixture_t *f = calloc(1, sizeof *f);
    assert_non_null(f);
    char err[512];
    edl_test_load_planet(body, &f->planet);
    dyn_test_vacuum_env(&f->env, &f->planet, GRAVITY_POINT, &f->atmos, &f->aero);
    if (atmos_init(&f->atmos, cfg, data_dir(), err, sizeof err) != 0) {
        print_error("%s\n", err);
        fail();
    }
    aero_init_constant(&f->aero, AERO_CONSTANT_CDCL, CD, 0.0);
    f->env.omega_radps = f->planet.omega_radps;
    f->env.ref_area_m2 = AREA_M2;
    f->env.nose_radius_m = 1.0;
    return f;
}

/* At rest relative to the planet at geodetic (lat, lon, alt), t = 0 (PCI = PCPF). */
static dyn_state_t at_rest(const wind_fixture_t *f, double lat_deg, double lon_deg, double alt_m)
{
    const geodetic_t g = {lat_deg * DYN_TEST_DEG2RAD, lon_deg * DYN_TEST_DEG2RAD, alt_m};
    const vec3_t r = geodesy_to_pcpf(&f->env.ellipsoid, &g);
    const dyn_state_t s = {r, vec3_cross(vec3_make(0.0, 0.0, f->env.omega_radps), r), MASS_KG};
    return s;
}

static void test_venus_superrotation(void **state)
{
    (void)state;
    const atmos_config_t cfg = {.kind = ATMOS_VENUS_MEAN, .winds = ATMOS_WINDS_MEAN};
    wind_fixture_t *f = fixture("venus", &cfg);
    const dyn_state_t s = at_rest(f, 0.0, 0.0, 65000.0);
    const dyn_controls_t u = {0};
    dyn_deriv_t d;
    dyn_aux_t aux;
    assert_int_equal(dyn_eval(&f->env, NULL, 0, &s, &u, &d, &aux), 0);
    assert_true(fabs(aux.atmos.wind_east_mps + 100.0) < 1e-9);
    assert_true(fabs(aux.airspeed_mps - 100.0) < 1e-6);
    assert_true(aux.relative.speed_mps < 1e-6);
    const double q = 0.5 * aux.atmos.density_kgm3 * 100.0 * 100.0;
    assert_true(fabs(aux.dynamic_pressure_pa / q - 1.0) < 1e-9);
    /* East at lon 0 is +y: a westward wind pushes the vehicle west (-y). */
    const double a = q * AREA_M2 * CD / MASS_KG;
    assert_true(fabs(aux.sensed_accel_mps2.y + a) < 1e-9 * a);
    assert_true(fabs(aux.sensed_accel_mps2.x) < 1e-6 * a &&
                fabs(aux.sensed_accel_mps2.z) < 1e-6 * a);
    free(f);
}

static void test_profile_east_and_north(void **state)
{
    (void)state;
    atmos_config_t cfg = {.kind = ATMOS_MARS_MEAN,
                          .winds = ATMOS_WINDS_MEAN,
                          .aux_near_rad = 1.0 * DYN_TEST_DEG2RAD,
                          .aux_far_rad = 3.0 * DYN_TEST_DEG2RAD};
    (void)snprintf(cfg.aux_profile, sizeof cfg.aux_profile, "%s",
                   EDL_SOURCE_DIR "/tests/unit/atmos/fixtures/aux/site.txt");
    wind_fixture_t *f = fixture("mars", &cfg);
    const double lat = 10.5 * DYN_TEST_DEG2RAD, lon = 20.0 * DYN_TEST_DEG2RAD;
    const dyn_state_t s = at_rest(f, 10.5, 20.0, 5000.0);
    const dyn_controls_t u = {0};
    dyn_deriv_t d;
    dyn_aux_t aux;
    assert_int_equal(dyn_eval(&f->env, NULL, 0, &s, &u, &d, &aux), 0);
    const vec3_t up = vec3_make(cos(lat) * cos(lon), cos(lat) * sin(lon), sin(lat));
    const vec3_t east = vec3_unit(vec3_cross(vec3_make(0.0, 0.0, 1.0), s.r_m));
    const vec3_t north = vec3_cross(up, east);
    assert_true(fabs(vec3_dot(aux.v_air_pci_mps, east) + 10.0) < 1e-9);
    assert_true(fabs(vec3_dot(aux.v_air_pci_mps, north) - 5.0) < 1e-9);
    assert_true(fabs(vec3_dot(aux.v_air_pci_mps, up)) < 1e-9);
    assert_true(fabs(aux.airspeed_mps - sqrt(125.0)) < 1e-9);
    free(f);
}

/* A step whose first stage reuses a dyn_eval of its start (dyn_rk4_step_from) is the plain
 * step, bit for bit, with winds (a position-dependent atmosphere) and without, at a bank. */
static void test_step_from_known_start(void **state)
{
    (void)state;
    const atmos_config_t cfgs[2] = {{.kind = ATMOS_VENUS_MEAN, .winds = ATMOS_WINDS_MEAN},
                                    {.kind = ATMOS_VENUS_MEAN}};
    for (int i = 0; i < 2; i++) {
        wind_fixture_t *f = fixture("venus", &cfgs[i]);
        dyn_state_t s = at_rest(f, 10.0, 30.0, 80000.0);
        s.v_mps = vec3_add(s.v_mps, vec3_make(-3000.0, 6000.0, -200.0));
        const dyn_controls_t u = {.bank_rad = 0.7};
        dyn_deriv_t d;
        dyn_aux_t known, a1, a2;
        assert_int_equal(dyn_eval(&f->env, NULL, 5000000, &s, &u, &d, &known), 0);
        dyn_state_t plain = s, from = s;
        assert_int_equal(dyn_rk4_step(&f->env, NULL, 5000000, 10000000, &u, &plain, &a1), 0);
        assert_int_equal(
            dyn_rk4_step_from(&f->env, NULL, 5000000, 10000000, &u, &from, &a2, &known), 0);
        assert_memory_equal(&plain, &from, sizeof plain);
        assert_memory_equal(&a1.sensed_accel_mps2, &a2.sensed_accel_mps2, sizeof(vec3_t));
        assert_memory_equal(&a1.geodetic, &a2.geodetic, sizeof(geodetic_t));
        free(f);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_venus_superrotation),
        cmocka_unit_test(test_profile_east_and_north),
        cmocka_unit_test(test_step_from_known_start),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
