/* SPDX-License-Identifier: Apache-2.0
 * test_geodesy.c - cmocka tests of fsw/lib/geodesy: geodetic <-> PCPF round trips on the
 * Earth (WGS84) and Mars (IAU 2015) ellipsoids, the analytic point at 45 deg, the
 * geocentric/geodetic latitude difference and the degenerate inputs (poles, centre, NaN).
 * WGS84: a = 6378137 m, 1/f = 298.257223563 (NIMA TR8350.2).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "geodesy.h"

#define PI      3.14159265358979323846
#define DEG2RAD (PI / 180.0)

static const ellipsoid_t WGS84 = {6378137.0, 6378137.0 * (1.0 - 1.0 / 298.257223563)};
static const ellipsoid_t MARS = {3396190.0, 3376200.0};

/* Tolerances: 1e-9 rad is ~6 mm on the Earth's surface, 1e-4 m is 1e-11 of a 1e7 m
 * radius; the solver converges to a few ulps (~1e-15 rad), so either would catch an
 * error in the formulae or a premature stop of the iteration. */
#define LAT_TOL_RAD 1e-9
#define ALT_TOL_M   1e-4

static double wrap_pi(double a)
{
    return atan2(sin(a), cos(a));
}

static void check_round_trip(const ellipsoid_t *e, double lat_rad, double lon_rad, double alt_m)
{
    geodetic_t g = {lat_rad, lon_rad, alt_m};
    vec3_t r = geodesy_to_pcpf(e, &g);
    geodetic_t back;
    assert_int_equal(geodesy_from_pcpf(e, r, &back), GEODESY_OK);
    assert_true(fabs(back.lat_rad - lat_rad) < LAT_TOL_RAD);
    assert_true(fabs(back.alt_m - alt_m) < ALT_TOL_M);
    /* Longitude is undefined on the axis; elsewhere it must come back modulo 2 pi. */
    if (fabs(fabs(lat_rad) - PI / 2.0) > 1e-12) {
        assert_true(fabs(wrap_pi(back.lon_rad - lon_rad)) < LAT_TOL_RAD);
    }
}

static void round_trip_grid(const ellipsoid_t *e)
{
    static const double lats_deg[] = {-90.0, -89.999, -60.0, -45.0, -10.0, 0.0,
                                      1e-7,  10.0,    45.0,  60.0,  89.99, 90.0};
    static const double lons_deg[] = {-180.0, -135.0, -1.0, 0.0, 37.5, 90.0, 179.9};
    static const double alts_m[] = {-10000.0, 0.0, 1.0, 12345.6, 125000.0, 1e6, 1e7, 1e8};
    for (size_t i = 0; i < sizeof lats_deg / sizeof lats_deg[0]; ++i) {
        for (size_t j = 0; j < sizeof lons_deg / sizeof lons_deg[0]; ++j) {
            for (size_t k = 0; k < sizeof alts_m / sizeof alts_m[0]; ++k) {
                check_round_trip(e, lats_deg[i] * DEG2RAD, lons_deg[j] * DEG2RAD, alts_m[k]);
            }
        }
    }
}

static void test_round_trip_earth(void **state)
{
    (void)state;
    round_trip_grid(&WGS84);
}

static void test_round_trip_mars(void **state)
{
    (void)state;
    round_trip_grid(&MARS);
}

/* Sphere (Venus-like, a == b): geodetic == geocentric latitude, alt = |r| - R. */
static void test_sphere(void **state)
{
    (void)state;
    ellipsoid_t sphere = {6051800.0, 6051800.0};
    check_round_trip(&sphere, 0.3, -2.0, 150000.0);
    geodetic_t g;
    vec3_t r = vec3_make(1e6, 2e6, 7e6);
    assert_int_equal(geodesy_from_pcpf(&sphere, r, &g), GEODESY_OK);
    assert_true(fabs(g.lat_rad - geodesy_geocentric_lat_rad(r)) < 1e-15);
    assert_true(fabs(g.alt_m - (vec3_norm(r) - 6051800.0)) < 1e-8);
}

/* Known point: lat 45 deg, h 0 on WGS84: N = a/sqrt(1-e^2 sin^2), x = N cos, z = N(1-e^2)
 * sin, evaluated independently here; the code must agree to rounding (1e-6 m). */
static void test_known_point(void **state)
{
    (void)state;
    double a = WGS84.eq_radius_m;
    double f = 1.0 / 298.257223563;
    double e2 = f * (2.0 - f);
    double s = sin(45.0 * DEG2RAD);
    double c = cos(45.0 * DEG2RAD);
    double n = a / sqrt(1.0 - e2 * s * s);
    geodetic_t g = {45.0 * DEG2RAD, 0.0, 0.0};
    vec3_t r = geodesy_to_pcpf(&WGS84, &g);
    assert_true(fabs(r.x - n * c) < 1e-6);
    assert_true(fabs(r.y) < 1e-6);
    assert_true(fabs(r.z - n * (1.0 - e2) * s) < 1e-6);
    /* The same formulae evaluated outside C (Python, binary64): x = 4517590.8788 m,
     * z = 4487348.4089 m; guards against a shared mistake in e^2 above. */
    assert_true(fabs(r.x - 4517590.8788) < 1e-3);
    assert_true(fabs(r.z - 4487348.4089) < 1e-3);
}

/* Geodetic minus geocentric latitude at 45 deg on the surface: tan(gc) = (1-e^2) tan(gd),
 * so the difference is 0.19242 deg on WGS84 (11.55 arcmin, the textbook maximum). */
static void test_geocentric_latitude(void **state)
{
    (void)state;
    geodetic_t g = {45.0 * DEG2RAD, 0.7, 0.0};
    vec3_t r = geodesy_to_pcpf(&WGS84, &g);
    double diff_deg = (g.lat_rad - geodesy_geocentric_lat_rad(r)) / DEG2RAD;
    double f = 1.0 / 298.257223563;
    double expected_deg = (45.0 * DEG2RAD - atan((1.0 - f) * (1.0 - f))) / DEG2RAD;
    assert_true(fabs(diff_deg - expected_deg) < 1e-12);
    assert_true(fabs(diff_deg - 0.19242) < 1e-4);
    assert_true(geodesy_geocentric_lat_rad(vec3_make(0.0, 0.0, 0.0)) == 0.0);
}

/* Poles, centre and points inside the evolute: always converge and round-trip. */
static void test_degenerate_positions(void **state)
{
    (void)state;
    geodetic_t g;
    assert_int_equal(geodesy_from_pcpf(&WGS84, vec3_make(0.0, 0.0, 6356752.3), &g), GEODESY_OK);
    assert_true(fabs(g.lat_rad - PI / 2.0) < 1e-15);
    assert_true(fabs(g.alt_m - (6356752.3 - WGS84.polar_radius_m)) < 1e-8);
    assert_int_equal(geodesy_from_pcpf(&WGS84, vec3_make(0.0, 0.0, -7e6), &g), GEODESY_OK);
    assert_true(fabs(g.lat_rad + PI / 2.0) < 1e-15);
    assert_int_equal(geodesy_from_pcpf(&WGS84, vec3_make(0.0, 0.0, 0.0), &g), GEODESY_OK);
    assert_true(fabs(g.alt_m + WGS84.eq_radius_m) < 1e-8);
    static const vec3_t inner[] = {
        {1.0, 0.0, 0.0}, {3e4, 1e3, 2e3}, {1e3, -2e3, 4e4}, {5.0, 5.0, -5.0}};
    for (size_t i = 0; i < sizeof inner / sizeof inner[0]; ++i) {
        assert_int_equal(geodesy_from_pcpf(&WGS84, inner[i], &g), GEODESY_OK);
        vec3_t r = geodesy_to_pcpf(&WGS84, &g);
        assert_true(vec3_norm(vec3_sub(r, inner[i])) < 1e-6);
    }
}

/* The height alone is the full conversion's, to the bit, on a grid of latitudes, longitudes
 * and heights from the surface to 1e7 m, near the centre (the iteration's domain) too. */
static void test_altitude_only_is_the_same(void **state)
{
    (void)state;
    const ellipsoid_t *bodies[] = {&WGS84, &MARS};
    for (int b = 0; b < 2; b++) {
        for (int i = -9; i <= 9; i++) {
            for (int k = 0; k < 12; k++) {
                geodetic_t g = {i * 0.17, k * 0.5, pow(10.0, (double)k * 0.6) - 1.0};
                vec3_t r = geodesy_to_pcpf(bodies[b], &g);
                geodetic_t full;
                double alt = -1.0;
                assert_int_equal(geodesy_from_pcpf(bodies[b], r, &full), GEODESY_OK);
                assert_int_equal(geodesy_altitude_m(bodies[b], r, &alt), GEODESY_OK);
                assert_memory_equal(&alt, &full.alt_m, sizeof alt);
            }
        }
        vec3_t centre = {1000.0, 2000.0, 500.0};
        geodetic_t full;
        double alt = 0.0;
        assert_int_equal(geodesy_from_pcpf(bodies[b], centre, &full), GEODESY_OK);
        assert_int_equal(geodesy_altitude_m(bodies[b], centre, &alt), GEODESY_OK);
        assert_memory_equal(&alt, &full.alt_m, sizeof alt);
    }
    double alt = 0.0;
    vec3_t bad = {NAN, 0.0, 0.0};
    assert_int_equal(geodesy_altitude_m(&MARS, bad, &alt), GEODESY_EINVAL);
}

/* Bowring's one-iteration height against the exact one (Vermeille's closed form) on a grid of
 * geodetic latitudes (every degree, poles included), longitudes and heights from -10 to 1000 km
 * (the predictors' range: the highest exit altitude shipped is 1000 km). Measured largest
 * differences: Mars 2.6e-9 m, Earth 4.1e-9 m, Neptune 1.5e-8 m, Saturn 6.6e-6 m (its flattening,
 * 0.098, the largest of data/planets.txt: the one iteration's error grows as e^4); the bounds
 * are about twice that. Near the centre it is the exact function's result, bit for bit. */
static void test_altitude_fast(void **state)
{
    (void)state;
    static const ellipsoid_t NEPTUNE = {24764000.0, 24341000.0};
    static const ellipsoid_t SATURN = {60268000.0, 54364000.0};
    const ellipsoid_t *bodies[] = {&MARS, &WGS84, &NEPTUNE, &SATURN};
    const double bound_m[] = {5e-9, 8e-9, 3e-8, 1.5e-5};
    for (int b = 0; b < 4; b++) {
        double worst_m = 0.0;
        for (int i = -90; i <= 90; i++) {
            for (int k = 0; k <= 50; k++) {
                geodetic_t g = {i * DEG2RAD, (i + k) * 0.37, -10e3 + k * 20.2e3};
                vec3_t r = geodesy_to_pcpf(bodies[b], &g);
                double exact_m = 0.0, fast_m = 0.0;
                assert_int_equal(geodesy_altitude_m(bodies[b], r, &exact_m), GEODESY_OK);
                assert_int_equal(geodesy_altitude_fast_m(bodies[b], r, &fast_m), GEODESY_OK);
                worst_m = fmax(worst_m, fabs(fast_m - exact_m));
            }
        }
        print_message("ellipsoid %d: fast - exact altitude at most %.2e m\n", b, worst_m);
        assert_true(worst_m < bound_m[b]);
        vec3_t centre = {1000.0, 2000.0, 500.0};
        double exact_m = 0.0, fast_m = 1.0;
        assert_int_equal(geodesy_altitude_m(bodies[b], centre, &exact_m), GEODESY_OK);
        assert_int_equal(geodesy_altitude_fast_m(bodies[b], centre, &fast_m), GEODESY_OK);
        assert_memory_equal(&fast_m, &exact_m, sizeof fast_m);
    }
    double alt = 0.0;
    vec3_t bad = {NAN, 0.0, 0.0};
    assert_int_equal(geodesy_altitude_fast_m(&MARS, bad, &alt), GEODESY_EINVAL);
    ellipsoid_t prolate = {1000.0, 2000.0};
    assert_int_equal(geodesy_altitude_fast_m(&prolate, vec3_make(3000.0, 0.0, 0.0), &alt),
                     GEODESY_EINVAL);
}

static void test_bad_input(void **state)
{
    (void)state;
    geodetic_t g;
    ellipsoid_t prolate = {1000.0, 2000.0};
    assert_int_not_equal(geodesy_from_pcpf(&prolate, vec3_make(1e3, 0, 0), &g), GEODESY_OK);
    assert_int_not_equal(geodesy_from_pcpf(NULL, vec3_make(1e3, 0, 0), &g), GEODESY_OK);
    assert_int_not_equal(geodesy_from_pcpf(&WGS84, vec3_make(NAN, 0, 0), &g), GEODESY_OK);
    assert_int_not_equal(geodesy_from_pcpf(&WGS84, vec3_make(1e3, 0, 0), NULL), GEODESY_OK);
    vec3_t r = geodesy_to_pcpf(NULL, &g);
    assert_true(r.x == 0.0 && r.y == 0.0 && r.z == 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip_earth),
        cmocka_unit_test(test_round_trip_mars),
        cmocka_unit_test(test_sphere),
        cmocka_unit_test(test_known_point),
        cmocka_unit_test(test_geocentric_latitude),
        cmocka_unit_test(test_degenerate_positions),
        cmocka_unit_test(test_altitude_only_is_the_same),
        cmocka_unit_test(test_altitude_fast),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
