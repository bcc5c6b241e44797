/* SPDX-License-Identifier: Apache-2.0
 *
 * One-dimensional lookup tables of the FSW blocks (float rows, as the table carries them):
 * linear interpolation clamped to the table ends, and the variant that continues the top
 * interval's slope above the last row (an ln(density) table: the exponential of the top
 * scale height). Shared by the NPC and FNPAG predictors (fsw/guidance/npc, fsw/guidance/fnpag).
 * The _from variants search from a remembered interval (a predictor's altitude moves by a row
 * or less per evaluation) and return exactly what the search from the bottom returns.
 * Embedded-safe: no heap, loops bounded by the row count.
 */
#ifndef EDL_LUT_H
#define EDL_LUT_H

#include <stdint.h>

/* Index i and weight w with x[i] <= v <= x[i+1] (x increasing, n >= 2), clamped to the ends. */
uint32_t lut_bracket(const float *x, uint32_t n, double v, double *w);

/* lut_bracket, searched from the interval *hint (any value: clamped to [0, n-2]) down or up;
 * *hint gets the interval found. Bit for bit lut_bracket's i and w. */
uint32_t lut_bracket_from(const float *x, uint32_t n, double v, uint32_t *hint, double *w);

/* y[i] + w (y[i+1] - y[i]). */
double lut_lerp(const float *y, uint32_t i, double w);

/* y(v) interpolated, clamped below x[0], continued above x[n-1] with the top interval's slope. */
double lut_interp_extrap_hi(const float *x, const float *y, uint32_t n, double v);

/* lut_interp_extrap_hi with the search of lut_bracket_from (*hint as there). */
double lut_interp_extrap_hi_from(const float *x, const float *y, uint32_t n, double v,
                                 uint32_t *hint);

/* 1 when the first n samples are finite and strictly increasing (a table axis), else 0. */
int lut_axis_increasing(const float *x, uint32_t n);

#endif
