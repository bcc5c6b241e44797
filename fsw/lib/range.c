/* SPDX-License-Identifier: Apache-2.0
 * range.c - Vincenty inverse geodesic and downrange/crossrange split (see range.h).
 */
#include "range.h"

#include <math.h>

#define PI 3.14159265358979323846

static double wrap_2pi(double a)
{
    double w = fmod(a, 2.0 * PI);
    return w < 0.0 ? w + 2.0 * PI : w;
}

static double mean_radius(const ellipsoid_t *e)
{
    return (2.0 * e->eq_radius_m + e->polar_radius_m) / 3.0;
}

/* Great circle on the mean sphere, with geodetic latitudes taken as spherical ones. */
static geodesic_t great_circle(const ellipsoid_t *e, double p1, double l1, double p2, double l2)
{
    double dl = l2 - l1;
    double c = sin(p1) * sin(p2) + cos(p1) * cos(p2) * cos(dl);
    geodesic_t g;
    g.distance_m = mean_radius(e) * acos(fmax(-1.0, fmin(1.0, c)));
    g.azimuth_rad =
        wrap_2pi(atan2(sin(dl) * cos(p2), cos(p1) * sin(p2) - sin(p1) * cos(p2) * cos(dl)));
    g.back_azimuth_rad =
        wrap_2pi(atan2(sin(dl) * cos(p1), -sin(p1) * cos(p2) + cos(p1) * sin(p2) * cos(dl)));
    g.converged = false;
    return g;
}

geodesic_t range_inverse(const ellipsoid_t *e, double lat1_rad, double lon1_rad, double lat2_rad,
                         double lon2_rad)
{
    double a = e->eq_radius_m, b = e->polar_radius_m, f = (a - b) / a;
    double u1 = atan((1.0 - f) * tan(lat1_rad)), u2 = atan((1.0 - f) * tan(lat2_rad));
    double su1 = sin(u1), cu1 = cos(u1), su2 = sin(u2), cu2 = cos(u2);
    double big_l = lon2_rad - lon1_rad, lambda = big_l;
    double ss = 0.0, cs = 1.0, sigma = 0.0, ca2 = 1.0, c2sm = 1.0, sl = 0.0, cl = 1.0;
    for (int i = 0; i < RANGE_MAX_ITERS; i++) {
        sl = sin(lambda);
        cl = cos(lambda);
        ss = sqrt((cu2 * sl) * (cu2 * sl) +
                  (cu1 * su2 - su1 * cu2 * cl) * (cu1 * su2 - su1 * cu2 * cl));
        if (ss == 0.0) { /* coincident points */
            geodesic_t g = {0.0, 0.0, 0.0, true};
            return g;
        }
        cs = su1 * su2 + cu1 * cu2 * cl;
        sigma = atan2(ss, cs);
        double sa = cu1 * cu2 * sl / ss;
        ca2 = 1.0 - sa * sa;
        c2sm = ca2 != 0.0 ? cs - 2.0 * su1 * su2 / ca2 : 0.0; /* equatorial line: 0 */
        double c = f / 16.0 * ca2 * (4.0 + f * (4.0 - 3.0 * ca2));
        double previous = lambda;
        lambda = big_l + (1.0 - c) * f * sa *
                             (sigma + c * ss * (c2sm + c * cs * (-1.0 + 2.0 * c2sm * c2sm)));
        if (fabs(lambda - previous) < 1e-13) {
            double uu = ca2 * (a * a - b * b) / (b * b);
            double ka = 1.0 + uu / 16384.0 * (4096.0 + uu * (-768.0 + uu * (320.0 - 175.0 * uu)));
            double kb = uu / 1024.0 * (256.0 + uu * (-128.0 + uu * (74.0 - 47.0 * uu)));
            double ds = kb * ss *
                        (c2sm + kb / 4.0 *
                                    (cs * (-1.0 + 2.0 * c2sm * c2sm) -
                                     kb / 6.0 * c2sm * (-3.0 + 4.0 * ss * ss) *
                                         (-3.0 + 4.0 * c2sm * c2sm)));
            geodesic_t g;
            g.distance_m = b * ka * (sigma - ds);
            g.azimuth_rad = wrap_2pi(atan2(cu2 * sl, cu1 * su2 - su1 * cu2 * cl));
            g.back_azimuth_rad = wrap_2pi(atan2(cu1 * sl, -su1 * cu2 + cu1 * su2 * cl));
            g.converged = true;
            return g;
        }
    }
    return great_circle(e, lat1_rad, lon1_rad, lat2_rad, lon2_rad);
}

geodesic_t range_track(const ellipsoid_t *e, const geodetic_t *ref, const geodetic_t *target)
{
    return range_inverse(e, target->lat_rad, target->lon_rad, ref->lat_rad, ref->lon_rad);
}

range_split_t range_split(const ellipsoid_t *e, const geodetic_t *ref, const geodetic_t *target,
                          const geodetic_t *current)
{
    const geodesic_t track = range_track(e, ref, target);
    return range_split_on(e, &track, target, current);
}

range_split_t range_split_on(const ellipsoid_t *e, const geodesic_t *track,
                             const geodetic_t *target, const geodetic_t *current)
{
    range_split_t r;
    geodesic_t to_target =
        range_inverse(e, current->lat_rad, current->lon_rad, target->lat_rad, target->lon_rad);
    /* Azimuths seen from the target: towards the current position and towards ref. */
    geodesic_t t_cur =
        range_inverse(e, target->lat_rad, target->lon_rad, current->lat_rad, current->lon_rad);
    const geodesic_t t_ref = *track;
    double rm = mean_radius(e);
    double d = to_target.distance_m / rm;
    double delta = t_cur.azimuth_rad - t_ref.azimuth_rad;
    if (t_ref.distance_m == 0.0) {
        delta = 0.0; /* no track yet (ref on the target): all range is downrange */
    }
    /* Seen from the target, a point clockwise of the track lies to the left of the traveller. */
    double xr = -asin(fmax(-1.0, fmin(1.0, sin(d) * sin(delta))));
    double ratio = cos(xr) != 0.0 ? cos(d) / cos(xr) : 1.0;
    double dr = acos(fmax(-1.0, fmin(1.0, ratio)));
    r.total_range_m = to_target.distance_m;
    r.target_azimuth_rad = to_target.azimuth_rad;
    r.crossrange_m = xr * rm;
    r.downrange_m = (cos(delta) >= 0.0 ? dr : -dr) * rm;
    return r;
}
