/* SPDX-License-Identifier: Apache-2.0
 * test_range.c - cmocka tests of fsw/lib/range: Vincenty's inverse geodesic against the
 * published Flinders Peak - Buninyong example (GRS80; Geoscience Australia GDA94 technical
 * manual: 54 972.271 m, azimuth 306 deg 52' 05.37"), the sphere (distance = R * central
 * angle exactly), and the downrange/crossrange split on a known geometry.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "range.h"

#define PI  3.14159265358979323846
#define D2R (PI / 180.0)

static double dms(double d, double m, double s)
{
    double sign = d < 0.0 ? -1.0 : 1.0;
    return sign * (fabs(d) + m / 60.0 + s / 3600.0) * D2R;
}

/* 1 mm and 0.01 arcsec: the published values are given to those digits. */
static void test_vincenty_published(void **state)
{
    (void)state;
    const ellipsoid_t grs80 = {6378137.0, 6378137.0 * (1.0 - 1.0 / 298.257222101)};
    geodesic_t g = range_inverse(&grs80, dms(-37, 57, 3.72030), dms(144, 25, 29.52440),
                                 dms(-37, 39, 10.15610), dms(143, 55, 35.38390));
    assert_true(g.converged);
    assert_true(fabs(g.distance_m - 54972.271) < 1e-3);
    assert_true(fabs(g.azimuth_rad - dms(306, 52, 5.37)) < 0.01 / 3600.0 * D2R);
}

static void test_sphere_central_angle(void **state)
{
    (void)state;
    const ellipsoid_t s = {3389500.0, 3389500.0};
    geodesic_t g = range_inverse(&s, 10.0 * D2R, 20.0 * D2R, -35.0 * D2R, 77.0 * D2R);
    double c =
        acos(sin(10 * D2R) * sin(-35 * D2R) + cos(10 * D2R) * cos(-35 * D2R) * cos(57 * D2R));
    assert_true(fabs(g.distance_m - 3389500.0 * c) < 1e-6);
    g = range_inverse(&s, 0.0, 0.0, 0.0, 30.0 * D2R); /* due east on the equator */
    assert_true(fabs(g.azimuth_rad - PI / 2) < 1e-12);
}

/* Track due east along the equator from lon 0 to the target at lon 10 deg on a sphere: a
 * vehicle at lat +1 deg (north: left of the track), lon 4 deg has crossrange -R*1deg and
 * downrange R*6deg to go (spherical right triangle, cos c = cos a cos b, to 1e-6 relative). */
static void test_split(void **state)
{
    (void)state;
    const double r = 3389500.0;
    const ellipsoid_t s = {r, r};
    geodetic_t ref = {0.0, 0.0, 0.0}, target = {0.0, 10.0 * D2R, 0.0}, cur = {D2R, 4.0 * D2R, 0.0};
    range_split_t x = range_split(&s, &ref, &target, &cur);
    assert_true(fabs(x.crossrange_m + r * D2R) < 1e-6 * r * D2R);
    assert_true(fabs(x.downrange_m - r * 6.0 * D2R) < 1e-6 * r * 6.0 * D2R);
    assert_true(cos(x.total_range_m / r) - cos(D2R) * cos(6.0 * D2R) < 1e-12);
    cur.lat_rad = -D2R;       /* south: right of the track */
    cur.lon_rad = 12.0 * D2R; /* past the target: overflown */
    x = range_split(&s, &ref, &target, &cur);
    assert_true(x.crossrange_m > 0.0 && x.downrange_m < 0.0);
    assert_true(fabs(x.downrange_m + r * 2.0 * D2R) < 1e-6 * r * 2.0 * D2R);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_vincenty_published),
        cmocka_unit_test(test_sphere_central_angle),
        cmocka_unit_test(test_split),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
