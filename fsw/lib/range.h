/* SPDX-License-Identifier: Apache-2.0
 * range.h - range and azimuth to a target on the oblate planet, and the split of that range
 * into downrange and crossrange about a reference track (the report's rangeg.f outputs
 * TH_TOTAL_RANGE, TH_CROSSRANGE, TH_DOWNRANG, TH_TARG_AZ, §5.2.3 Table 5.2.3.2).
 * Distance and azimuths: Vincenty's inverse geodesic on the ellipsoid (Vincenty, Survey
 * Review 23(176), 1975), iteration bounded; near-antipodal points where it does not converge
 * fall back to the great circle on the mean sphere and say so. The downrange/crossrange split
 * uses spherical trigonometry on the mean radius (2a+b)/3 with the ellipsoidal distance.
 * Embedded rules (docs/design.md §5).
 */
#ifndef EDL_RANGE_H
#define EDL_RANGE_H

#include <stdbool.h>

#include "geodesy.h"

#define RANGE_MAX_ITERS 64

typedef struct {
    double distance_m;       /* geodesic distance */
    double azimuth_rad;      /* initial azimuth at point 1 towards point 2, [0, 2 pi) */
    double back_azimuth_rad; /* azimuth at point 2 pointing away from point 1 */
    bool converged;          /* false: great-circle fallback */
} geodesic_t;

/* Inverse problem between geodetic (lat, lon) points. */
geodesic_t range_inverse(const ellipsoid_t *e, double lat1_rad, double lon1_rad, double lat2_rad,
                         double lon2_rad);

typedef struct {
    double total_range_m;      /* current position to target */
    double target_azimuth_rad; /* azimuth from the current position to the target */
    double downrange_m;        /* along the track, still to go to the target (< 0: overflown) */
    double crossrange_m;       /* off the track, positive to the right of the direction of travel */
} range_split_t;

/* Range of (lat, lon) to the target, split about the track from ref to the target. */
range_split_t range_split(const ellipsoid_t *e, const geodetic_t *ref, const geodetic_t *target,
                          const geodetic_t *current);

/* The track of range_split as seen from the target (the geodesic target -> ref), for callers
 * that split many positions about one track: range_split_on(e, &track, target, current) is
 * range_split(e, ref, target, current), bit for bit, with one inverse problem fewer. */
geodesic_t range_track(const ellipsoid_t *e, const geodetic_t *ref, const geodetic_t *target);
range_split_t range_split_on(const ellipsoid_t *e, const geodesic_t *track,
                             const geodetic_t *target, const geodetic_t *current);

#endif
