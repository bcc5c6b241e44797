/* SPDX-License-Identifier: Apache-2.0
 *
 * Cross-beam consistency check of the radar ranges (see beam_check.h for the rule and its
 * constants). Embedded-safe: no heap, loops bounded by RADAR_BEAM_COUNT.
 */
#include "beam_check.h"

#include <math.h>
#include <string.h>

void beam_check_init(beam_check_t *c)
{
    memset(c, 0, sizeof *c);
}

/* Median of n <= RADAR_BEAM_COUNT values (insertion sort of a copy). */
static double median(const double *v, uint32_t n)
{
    double s[RADAR_BEAM_COUNT];
    for (uint32_t i = 0u; i < n; i++) {
        uint32_t j = i;
        while (j > 0u && s[j - 1u] > v[i]) {
            s[j] = s[j - 1u];
            j--;
        }
        s[j] = v[i];
    }
    return (n % 2u) == 1u ? s[n / 2u] : 0.5 * (s[n / 2u - 1u] + s[n / 2u]);
}

uint32_t beam_check_update(beam_check_t *c, const double q_frac[RADAR_BEAM_COUNT],
                           uint32_t valid_mask)
{
    double q[RADAR_BEAM_COUNT];
    uint32_t n = 0u;
    uint32_t judged = valid_mask & ~c->excluded_mask; /* an excluded beam no longer votes */
    for (int b = 0; b < RADAR_BEAM_COUNT; b++) {
        if ((judged & (1u << (unsigned)b)) != 0u && isfinite(q_frac[b])) {
            q[n++] = q_frac[b];
        }
    }
    if (n < BEAM_CHECK_MIN_BEAMS) {
        return 0u;
    }
    double med = median(q, n);
    uint32_t newly = 0u;
    for (int b = 0; b < RADAR_BEAM_COUNT; b++) {
        uint32_t bit = 1u << (unsigned)b;
        if ((judged & bit) == 0u || !isfinite(q_frac[b])) {
            continue;
        }
        c->dev_frac[b] += BEAM_CHECK_GAIN * ((q_frac[b] - med) - c->dev_frac[b]);
        c->samples[b]++;
        if (c->samples[b] >= BEAM_CHECK_MIN_SAMPLES &&
            fabs(c->dev_frac[b]) > BEAM_CHECK_THRESHOLD) {
            c->excluded_mask |= bit;
            newly |= bit;
        }
    }
    return newly;
}
