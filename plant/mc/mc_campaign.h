/* SPDX-License-Identifier: Apache-2.0
 *
 * A Monte Carlo campaign (docs/monte-carlo.md): the scenario and dispersion file checked, the
 * nominal run flown (its metrics are the campaign's columns), the trials of a range flown by
 * the parallel runner and appended in index order to the campaign directory, progress on a
 * terminal, and campaign.json from trials.csv at the end. The same preparation serves one
 * process, an MPI rank and a shard.
 */
#ifndef EDL_MC_CAMPAIGN_H
#define EDL_MC_CAMPAIGN_H

#include <signal.h>
#include <stdbool.h>
#include <stdint.h>

#include "mc_metrics.h"
#include "mc_record.h"
#include "mc_spec.h"
#include "mc_store.h"
#include "scenario_source.h"

typedef struct {
    const char *scenario, *dispersions, *out_dir, *data_dir;
    bool have_trials, have_seed, have_range;
    uint32_t trials, seed;
    uint32_t first, end; /* --trial-range A:B */
    uint32_t jobs;
    bool resume;
    bool progress;
    const volatile sig_atomic_t *interrupted;
} mc_options_t;

typedef struct {
    mc_options_t opt;
    scenario_source_t src;
    mc_spec_t spec;
    mc_columns_t cols;
    char name[SCENARIO_NAME_MAX]; /* the scenario's name */
    char opt_out_dir[600];        /* storage for opt.out_dir when the caller builds it */
    uint32_t trials, seed, first, end;
    char config_hash[9];
    char header[MC_ROW_MAX];
    mc_context_t ctx;
} mc_campaign_t;

typedef enum { MC_OK = 0, MC_FAILED = 1, MC_BAD_INPUT = 2 } mc_status_t;

/* Checks the inputs and flies the nominal run. MC_BAD_INPUT with every message in err (one
 * per line, "file:line:col: key: message"); nothing is written. */
mc_status_t mc_campaign_prepare(mc_campaign_t *c, const mc_options_t *o, char *err, size_t len);

/* Flies the trials of the range not yet in out_dir and appends them; then campaign.json.
 * MC_OK, or MC_FAILED with a message (an interrupted campaign can be resumed). */
mc_status_t mc_campaign_run(mc_campaign_t *c, char *err, size_t len);

/* The store description of this campaign for out_dir. */
mc_store_info_t mc_campaign_store_info(const mc_campaign_t *c, const char *dir);

/* campaign.json of dir from its trials.csv. */
int mc_campaign_stats(const mc_campaign_t *c, const char *dir, char *err, size_t len);

void mc_campaign_free(mc_campaign_t *c);

#endif
