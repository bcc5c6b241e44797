/* SPDX-License-Identifier: Apache-2.0
 *
 * One trial's draws (docs/monte-carlo.md): the value of every dispersed key for trial k of a
 * campaign seed, as a number (for trials.csv) and as the YAML text the scenario receives.
 * Each key draws from its own stream (mc_rng.h), named by its path; a correlated block draws
 * from the stream of its first key. Numbers are written "%.17g": the text reads back to the
 * same double.
 */
#ifndef EDL_MC_SAMPLE_H
#define EDL_MC_SAMPLE_H

#include <stdint.h>

#include "mc_spec.h"
#include "scenario_source.h"

#define MC_SEED_MAX  2147483647u /* per_trial seeds lie in [1, MC_SEED_MAX] */
#define MC_DRAWS_MAX 1000u       /* truncated normal: draws before giving up */

typedef struct {
    double value[MC_DISPERSIONS_MAX]; /* NAN for a choice that is not a number */
    char text[MC_DISPERSIONS_MAX][MC_TEXT_MAX];
    scenario_override_t override[MC_SETS_MAX + MC_DISPERSIONS_MAX]; /* the set: keys, then
                                                                       the draws */
    size_t n_override;
    uint32_t trial_seed; /* the trial's own seed (the trials.csv "seed" column) */
} mc_draw_t;

/* The draws of trial k; 0, or -1 when a truncated normal found no value in MC_DRAWS_MAX. */
int mc_sample(const mc_spec_t *s, uint32_t seed, uint32_t trial, mc_draw_t *out);

#endif
