/* SPDX-License-Identifier: Apache-2.0
 *
 * Campaign statistics (docs/monte-carlo.md), computed from trials.csv alone, so that every
 * way of flying a campaign (1 or J jobs, MPI, shards and merge, resume) that gives the same
 * trials.csv gives the same campaign.json:
 *   metrics.<name>: n, mean, std (n - 1), min, max and the 0.135/1/50/99/99.865 percentiles
 *     (linear between order statistics) over the completed trials; text metrics: counts;
 *   inputs.<key>: the same for the sampled inputs over all trials;
 *   success[]: the fraction of all trials meeting each criterion, Clopper-Pearson 95 %;
 *   footprint (landing: target.downrange/crossrange_error_m): mean, covariance and the 3-sigma
 *     and 99 % ellipses in the local track frame;
 *   aerocapture (aerocapture.outcome): capture fraction, and dV-budget fraction with
 *     aerocapture.dv_budget_mps.
 * Memory: one row, plus up to 32 columns of doubles (8 bytes per trial each) at a time.
 */
#ifndef EDL_MC_STATS_H
#define EDL_MC_STATS_H

#include <stddef.h>
#include <stdint.h>

#include "mc_spec.h"

typedef struct {
    const char *dir;       /* holds trials.csv; campaign.json goes there */
    const mc_spec_t *spec; /* inputs and criteria */
    const char *scenario;  /* for the header of campaign.json */
    const char *config_hash;
    uint32_t seed, trials;
} mc_stats_input_t;

/* Writes dir/campaign.json (atomically); 0, or -1 with a message. */
int mc_stats_write(const mc_stats_input_t *in, char *err, size_t len);

/* Clopper-Pearson interval of k successes in n trials at confidence 1 - alpha. */
void mc_clopper_pearson(uint32_t k, uint32_t n, double alpha, double *lo, double *hi);

/* The percentile p (0-100) of sorted x[0..n-1], linear between order statistics
 * (h = (n - 1) p / 100). */
double mc_percentile(const double *sorted, size_t n, double p);

#endif
