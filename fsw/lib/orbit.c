/* SPDX-License-Identifier: Apache-2.0
 *
 * Osculating orbit elements (see orbit.h).
 */
#include "orbit.h"

#include <math.h>
#include <stddef.h>

int orbit_from_state(double mu_m3s2, vec3_t r_m, vec3_t v_mps, orbit_elements_t *out)
{
    double r = vec3_norm(r_m);
    vec3_t h = vec3_cross(r_m, v_mps);
    double h_norm = vec3_norm(h);
    if (out == NULL || !(mu_m3s2 > 0.0) || !(r > 0.0) || !(h_norm > 0.0)) {
        return -1;
    }
    double v2 = vec3_dot(v_mps, v_mps);
    double energy = 0.5 * v2 - mu_m3s2 / r;
    vec3_t e_vec =
        vec3_sub(vec3_scale(vec3_cross(v_mps, h), 1.0 / mu_m3s2), vec3_scale(r_m, 1.0 / r));
    double e = vec3_norm(e_vec);
    double p = h_norm * h_norm / mu_m3s2; /* semi-latus rectum: valid for every conic */
    out->specific_energy_jkg = energy;
    out->eccentricity = e;
    out->semi_major_axis_m = -mu_m3s2 / (2.0 * energy);
    out->inclination_rad = acos(fmax(-1.0, fmin(1.0, h.z / h_norm)));
    out->periapsis_radius_m = p / (1.0 + e);
    out->apoapsis_radius_m = e < 1.0 ? p / (1.0 - e) : INFINITY;
    return 0;
}

/* Vis-viva speed at radius r on an orbit of semi-major axis a. */
static double vis_viva(double mu, double r, double a)
{
    return sqrt(fmax(mu * (2.0 / r - 1.0 / a), 0.0));
}

int orbit_correction_dv(double mu_m3s2, const orbit_elements_t *o, double ra_target_m,
                        double rp_target_m, double di_rad, orbit_correction_t *out)
{
    if (o == NULL || out == NULL || !(mu_m3s2 > 0.0) || !(o->eccentricity < 1.0) ||
        !(o->periapsis_radius_m > 0.0) || !(ra_target_m > 0.0) || !(rp_target_m > 0.0)) {
        return -1;
    }
    double ra = o->apoapsis_radius_m;
    double a1 = 0.5 * (ra + rp_target_m); /* after the apoapsis burn */
    double a2 = 0.5 * (rp_target_m + ra_target_m);
    double va0 = vis_viva(mu_m3s2, ra, o->semi_major_axis_m);
    double va1 = vis_viva(mu_m3s2, ra, a1);
    /* one burn at the apoapsis turns va0 into va1 in the target plane (law of cosines) */
    double apo_burn = sqrt(fmax(va0 * va0 + va1 * va1 - 2.0 * va0 * va1 * cos(fabs(di_rad)), 0.0));
    out->periapsis_raise_mps = fabs(va1 - va0);
    out->plane_change_mps = apo_burn - out->periapsis_raise_mps;
    out->apoapsis_correction_mps =
        fabs(vis_viva(mu_m3s2, rp_target_m, a2) - vis_viva(mu_m3s2, rp_target_m, a1));
    out->total_mps = apo_burn + out->apoapsis_correction_mps;
    return 0;
}
