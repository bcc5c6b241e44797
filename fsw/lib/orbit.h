/* SPDX-License-Identifier: Apache-2.0
 *
 * Osculating two-body orbit elements from an inertial state (Vallado, "Fundamentals of
 * Astrodynamics and Applications", RV2COE): semi-major axis from the vis-viva energy,
 * eccentricity vector e = (v x h)/mu - r^, inclination from h. Used for atmospheric-exit
 * summaries and, later, aerocapture targeting. Embedded-safe.
 */
#ifndef EDL_ORBIT_H
#define EDL_ORBIT_H

#include "vec3.h"

typedef struct {
    double semi_major_axis_m; /* negative for hyperbolic orbits */
    double eccentricity;
    double inclination_rad;
    double periapsis_radius_m;
    double apoapsis_radius_m; /* +inf for e >= 1 */
    double specific_energy_jkg;
} orbit_elements_t;

/* 0 ok; -1 for a degenerate state (r = 0, mu <= 0, rectilinear h = 0). */
int orbit_from_state(double mu_m3s2, vec3_t r_m, vec3_t v_mps, orbit_elements_t *out);

/* Impulsive corrections from an elliptic orbit to a target (docs/guidance/hypas.md, vis-viva):
 * raise (or lower) the periapsis to rp* and change the plane by di in one burn at the apoapsis
 * (va0 to va1 across the angle di: sqrt(va0^2 + va1^2 - 2 va0 va1 cos di), the usual way to
 * pay for a plane change where the speed is lowest), then correct the apoapsis to ra* with a
 * burn at the new periapsis. periapsis_raise is the in-plane part |va1 - va0| and
 * plane_change what the plane change adds to that burn, so the three parts sum to total. */
typedef struct {
    double periapsis_raise_mps;
    double apoapsis_correction_mps;
    double plane_change_mps;
    double total_mps;
} orbit_correction_t;

/* 0 ok; -1 if the orbit is not elliptic or a radius is not positive. */
int orbit_correction_dv(double mu_m3s2, const orbit_elements_t *o, double ra_target_m,
                        double rp_target_m, double di_rad, orbit_correction_t *out);

#endif
