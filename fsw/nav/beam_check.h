/* SPDX-License-Identifier: Apache-2.0
 *
 * Cross-beam consistency check of the terminal descent radar's ranges (docs/navigation.md,
 * "A biased beam"). Over flat ground a navigation altitude error dh changes every beam's range by
 * the same fraction, dh / h (range = h / cos(incidence)), while a beam that sees a cliff or is
 * biased departs from the others. Per frame, with q_b = measured / predicted range - 1 of each
 * valid beam (predicted at the frame's navigated state, before its updates), the deviation
 * d_b = q_b - median(q) over the valid beams not excluded is low-pass filtered, m_b += gain (d_b - m_b),
 * only in frames with at least BEAM_CHECK_MIN_BEAMS valid beams (with two, the median is their
 * mean: both would depart). A beam whose |m_b| exceeds BEAM_CHECK_THRESHOLD after
 * BEAM_CHECK_MIN_SAMPLES such frames is excluded for the rest of the run (latched).
 * The constants: 2 % range noise (1 sigma) gives m_b a 1-sigma of ~0.35 % at gain 0.05, so the
 * 2.5 % threshold sits ~7 sigma above it, and a 500 m bias at 8 km (6 %) crosses it within
 * ~12 frames. Embedded-safe: no heap, loops bounded by RADAR_BEAM_COUNT.
 */
#ifndef EDL_BEAM_CHECK_H
#define EDL_BEAM_CHECK_H

#include <stdint.h>

#include "radar_beams.h"

#define BEAM_CHECK_MIN_BEAMS   3u
#define BEAM_CHECK_MIN_SAMPLES 10u
#define BEAM_CHECK_GAIN        0.05
#define BEAM_CHECK_THRESHOLD   0.025

typedef struct {
    double dev_frac[RADAR_BEAM_COUNT]; /* m_b: filtered deviation from the median (fraction) */
    uint32_t samples[RADAR_BEAM_COUNT];
    uint32_t excluded_mask; /* latched */
} beam_check_t;

void beam_check_init(beam_check_t *c);

/* One frame: q_frac[b] for the beams of valid_mask (others ignored). Returns the beams excluded
 * in this frame (newly; c->excluded_mask holds all of them). */
uint32_t beam_check_update(beam_check_t *c, const double q_frac[RADAR_BEAM_COUNT],
                           uint32_t valid_mask);

#endif
