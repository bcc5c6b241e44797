/* SPDX-License-Identifier: Apache-2.0
 *
 * Density profile remembered on the way down, for the HYPAS exit phase (ours, in the spirit of
 * the report's "reference profiles updated in flight"). The climb out passes back through the
 * altitudes the descent measured, so the drag still to come is better described by that
 * measured profile than by the local scale height, which can jump at a temperature kink (the
 * Mars table's 50 km minimum: 7.4 km below, 5.6 km above).
 * Samples (altitude, density) are kept every bin_m of descent, at most HYPAS_PROFILE_SAMPLES;
 * between samples the profile is exponential. The exit uses its column height
 *   H_col(h) = int_h^inf rho dh / rho(h),
 * the scale height an exponential atmosphere with the same column above h would have. Above the
 * first sample the profile continues exponentially with the scale height of its top (over up to
 * four samples), or the one given when the densities there do not fall with height; below the
 * lowest sample the lowest segment continues (the pull-out bottom is up to a bin below it).
 * Embedded-safe: fixed storage, bounded loops.
 */
#ifndef EDL_HYPAS_PROFILE_H
#define EDL_HYPAS_PROFILE_H

#include <stdint.h>

#define HYPAS_PROFILE_SAMPLES 128

typedef struct {
    double bin_m;                        /* descent between samples */
    uint32_t n;                          /* samples kept */
    double alt_m[HYPAS_PROFILE_SAMPLES]; /* decreasing */
    double rho_kgm3[HYPAS_PROFILE_SAMPLES];
} hypas_profile_t;

void hypas_profile_init(hypas_profile_t *p, double bin_m);

/* Keeps (alt, rho) when it is at least bin_m below the last sample (and there is room). */
void hypas_profile_record(hypas_profile_t *p, double alt_m, double rho_kgm3);

/* Column height at alt (m); hs_fallback_m continues the profile above its first sample when its
 * top does not fall with height; 0 when fewer than two samples are kept. */
double hypas_profile_column_height(const hypas_profile_t *p, double alt_m, double hs_fallback_m);

#endif
