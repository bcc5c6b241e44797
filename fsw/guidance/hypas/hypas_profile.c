/* SPDX-License-Identifier: Apache-2.0
 *
 * Density profile remembered on the way down (see hypas_profile.h). Embedded-safe.
 */
#include "hypas_profile.h"

#include <math.h>
#include <stddef.h>

#define HYPAS_PROFILE_TOP_SPAN 4u /* samples the top scale height is measured over */

void hypas_profile_init(hypas_profile_t *p, double bin_m)
{
    p->bin_m = bin_m;
    p->n = 0u;
}

void hypas_profile_record(hypas_profile_t *p, double alt_m, double rho_kgm3)
{
    if (p->n >= HYPAS_PROFILE_SAMPLES || !(rho_kgm3 > 0.0) ||
        (p->n > 0u && alt_m > p->alt_m[p->n - 1u] - p->bin_m)) {
        return;
    }
    p->alt_m[p->n] = alt_m;
    p->rho_kgm3[p->n] = rho_kgm3;
    p->n++;
}

/* int_lo^hi rho dh of the exponential through (lo, rho_lo) and (hi, rho_hi). */
static double segment_column(double lo_m, double rho_lo, double hi_m, double rho_hi)
{
    double ratio = log(rho_lo / rho_hi);
    if (fabs(ratio) < 1e-12) {
        return rho_lo * (hi_m - lo_m);
    }
    return (rho_lo - rho_hi) * (hi_m - lo_m) / ratio;
}

/* Scale height of the top of the profile, over up to HYPAS_PROFILE_TOP_SPAN samples; the
 * given one when the densities do not fall with height there. */
static double top_scale_height(const hypas_profile_t *p, double hs_fallback_m)
{
    uint32_t k = p->n - 1u < HYPAS_PROFILE_TOP_SPAN ? p->n - 1u : HYPAS_PROFILE_TOP_SPAN;
    double ratio = log(p->rho_kgm3[k] / p->rho_kgm3[0]);
    return ratio > 0.0 ? (p->alt_m[0] - p->alt_m[k]) / ratio : hs_fallback_m;
}

double hypas_profile_column_height(const hypas_profile_t *p, double alt_m, double hs_fallback_m)
{
    if (p->n < 2u) {
        return 0.0;
    }
    if (alt_m >= p->alt_m[0]) { /* above the first sample: the exponential continuation */
        return top_scale_height(p, hs_fallback_m);
    }
    double column = p->rho_kgm3[0] * top_scale_height(p, hs_fallback_m);
    uint32_t k = 1u; /* alt_m[k] <= alt_m < alt_m[k - 1], or below the lowest sample */
    while (k < p->n - 1u && p->alt_m[k] > alt_m) {
        column +=
            segment_column(p->alt_m[k], p->rho_kgm3[k], p->alt_m[k - 1u], p->rho_kgm3[k - 1u]);
        k++;
    }
    double hi = p->alt_m[k - 1u], lo = p->alt_m[k];
    double f = (alt_m - lo) / (hi - lo); /* negative below the lowest: the segment continues */
    double rho = p->rho_kgm3[k] * pow(p->rho_kgm3[k - 1u] / p->rho_kgm3[k], f);
    column += segment_column(alt_m, rho, hi, p->rho_kgm3[k - 1u]);
    return column / rho;
}
