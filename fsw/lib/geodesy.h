/* SPDX-License-Identifier: Apache-2.0
 * geodesy.h - oblate-spheroid geodesy: geodetic <-> planet-centred planet-fixed (PCPF).
 * Geodetic latitude is the angle of the ellipsoid normal to the equator; altitude is
 * measured along that normal. Forward map: the prime-vertical radius of curvature
 * N = a / sqrt(1 - e^2 sin^2 lat) (any geodesy text, e.g. NIMA TR8350.2 §4). Inverse:
 * safeguarded Newton iteration on the parametric latitude of the foot point, with a
 * fixed iteration bound (embedded rules, docs/design.md §5).
 */
#ifndef EDL_GEODESY_H
#define EDL_GEODESY_H

#include <stdbool.h>

#include "vec3.h"

/* Return codes of geodesy_from_pcpf. */
#define GEODESY_OK        0
#define GEODESY_EINVAL    1  /* NULL pointer, non-finite input or bad ellipsoid */
#define GEODESY_ENOCONV   2  /* iteration bound reached without convergence */
#define GEODESY_MAX_ITERS 64 /* bisection alone would bracket the root to 2^-64 rad */

typedef struct {
    double eq_radius_m;    /* a, semi-major axis [m] */
    double polar_radius_m; /* b, semi-minor axis [m]; 0 < b <= a (b == a: sphere) */
} ellipsoid_t;

typedef struct {
    double lat_rad; /* geodetic latitude [rad], [-pi/2, pi/2] */
    double lon_rad; /* longitude east [rad]; from_pcpf returns (-pi, pi] */
    double alt_m;   /* height above the ellipsoid along its normal [m] */
} geodetic_t;

/* True when 0 < b <= a and both are finite. */
bool geodesy_ellipsoid_valid(const ellipsoid_t *e);

/* Geodetic -> PCPF position [m]. Returns the zero vector on NULL or invalid ellipsoid. */
vec3_t geodesy_to_pcpf(const ellipsoid_t *e, const geodetic_t *g);

/* PCPF position [m] -> geodetic. GEODESY_OK (0) on success. Works at the poles (lat
 * = +-pi/2, lon = atan2(y, x)), on the equator, at the centre (the origin maps to lat 0,
 * alt = -a, which round-trips), inside the evolute near the centre (one of the several
 * normals through the point is returned, always a valid representation) and far away
 * (tested to 1e8 m). On failure *out is set to zeros. */
int geodesy_from_pcpf(const ellipsoid_t *e, vec3_t r_pcpf_m, geodetic_t *out);

/* The altitude of geodesy_from_pcpf alone, bit for bit, without the latitude and longitude
 * (two atan2 fewer): for evaluations that need only the height. GEODESY_OK or an error. */
int geodesy_altitude_m(const ellipsoid_t *e, vec3_t r_pcpf_m, double *alt_m);

/* The altitude by Bowring's formula with one iteration (B. R. Bowring, "Transformation from
 * spatial to geographical coordinates", Survey Review 23(181), 1976): tan(theta) = a z / (b p),
 * tan(lat) = (z + e'^2 b sin^3 theta) / (p - e^2 a cos^3 theta), h = p cos(lat) + z sin(lat) -
 * a sqrt(1 - e^2 sin^2 lat); four square roots, no trigonometry, no cube root. Within 3e-8 m of
 * geodesy_altitude_m from -10 to 1000 km on Mars, Earth and Neptune, 1e-5 m on Saturn
 * (tests/unit/geodesy/test_geodesy.c): for predictors that evaluate the height thousands of
 * times. Where the formula does not hold (near the centre, a bad ellipsoid or input) it returns
 * geodesy_altitude_m's result and status. */
int geodesy_altitude_fast_m(const ellipsoid_t *e, vec3_t r_pcpf_m, double *alt_m);

/* Geocentric latitude atan2(z, sqrt(x^2 + y^2)) [rad]; 0 for the zero vector. */
double geodesy_geocentric_lat_rad(vec3_t r);

/* Geodetic latitude of the surface point (altitude 0) at geocentric latitude lat_c [rad]:
 * tan(lat) = (a^2 / b^2) tan(lat_c). */
double geodesy_surface_geodetic_lat_rad(const ellipsoid_t *e, double lat_c);

#endif /* EDL_GEODESY_H */
