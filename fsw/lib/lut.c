/* SPDX-License-Identifier: Apache-2.0
 *
 * One-dimensional lookup tables (see lut.h). Embedded-safe.
 */
#include "lut.h"

uint32_t lut_bracket_from(const float *x, uint32_t n, double v, uint32_t *hint, double *w)
{
    if (v <= (double)x[0]) {
        *w = 0.0;
        *hint = 0u;
        return 0u;
    }
    if (v >= (double)x[n - 1u]) {
        *w = 1.0;
        *hint = n - 2u;
        return n - 2u;
    }
    /* the smallest i with v <= x[i+1], as the search from the bottom finds it: down while
     * x[i] >= v (interval i-1 holds v too), then up while v > x[i+1]; n - 2 steps at most */
    uint32_t i = *hint < n - 2u ? *hint : n - 2u;
    while (i > 0u && v <= (double)x[i]) {
        i--;
    }
    while (i + 2u < n && v > (double)x[i + 1u]) {
        i++;
    }
    *w = (v - (double)x[i]) / ((double)x[i + 1u] - (double)x[i]);
    *hint = i;
    return i;
}

uint32_t lut_bracket(const float *x, uint32_t n, double v, double *w)
{
    uint32_t hint = 0u;
    return lut_bracket_from(x, n, v, &hint, w);
}

double lut_lerp(const float *y, uint32_t i, double w)
{
    return (double)y[i] + w * ((double)y[i + 1u] - (double)y[i]);
}

double lut_interp_extrap_hi_from(const float *x, const float *y, uint32_t n, double v,
                                 uint32_t *hint)
{
    double w;
    uint32_t i = lut_bracket_from(x, n, v, hint, &w);
    double out = lut_lerp(y, i, w);
    if (v > (double)x[n - 1u]) {
        uint32_t k = n - 2u;
        double slope = ((double)y[k + 1u] - (double)y[k]) / ((double)x[k + 1u] - (double)x[k]);
        out += slope * (v - (double)x[k + 1u]);
    }
    return out;
}

double lut_interp_extrap_hi(const float *x, const float *y, uint32_t n, double v)
{
    uint32_t hint = 0u;
    return lut_interp_extrap_hi_from(x, y, n, v, &hint);
}

int lut_axis_increasing(const float *x, uint32_t n)
{
    for (uint32_t i = 1u; i < n; i++) {
        if (!(x[i] > x[i - 1u])) {
            return 0;
        }
    }
    return 1;
}
