/* SPDX-License-Identifier: Apache-2.0
 *
 * One Monte Carlo trial (docs/monte-carlo.md): its draws put into the scenario, the set-up,
 * an in-process lockstep run with the same FSW partition as every other run, and what the
 * campaign keeps of it: status, stop reason, the metrics of its summary and a decimated
 * trajectory (time, altitude, speed, g-load) for the envelope plots. No file is written. A
 * worker owns the large scratch (scenario, set-up) and flies one trial at a time; workers
 * share the read-only source, dispersions and columns.
 */
#ifndef EDL_MC_TRIAL_H
#define EDL_MC_TRIAL_H

#include <signal.h>
#include <stdbool.h>
#include <stdint.h>

#include <cjson/cJSON.h>

#include "mc_metrics.h"
#include "mc_sample.h"
#include "mc_spec.h"
#include "plant_setup.h"
#include "scenario_source.h"

#define MC_TRAJ_POINTS 256 /* per trial; the spacing doubles whenever they are used up */

typedef struct {
    uint32_t n;
    float time_s[MC_TRAJ_POINTS];
    float altitude_m[MC_TRAJ_POINTS];
    float velocity_mps[MC_TRAJ_POINTS]; /* planet-relative */
    float sensed_accel_g[MC_TRAJ_POINTS];
} mc_traj_t;

typedef struct {
    const scenario_source_t *src;
    const mc_spec_t *spec;
    uint32_t seed;
    const char *data_dir;
    const mc_columns_t *cols;                 /* the campaign's metric columns */
    const volatile sig_atomic_t *interrupted; /* stops a trial cleanly (or NULL) */
} mc_context_t;

typedef struct {
    uint32_t index;
    mc_draw_t draw;
    char status[16];      /* completed, failed (the run failed) or error (no run: bad draw) */
    char stop_reason[32]; /* the run's, or scenario / setup / sampling for an error */
    char message[320];
    mc_value_t metrics[MC_METRICS_MAX];
    mc_traj_t traj;
} mc_result_t;

typedef struct mc_worker mc_worker_t;

mc_worker_t *mc_worker_new(void);
void mc_worker_free(mc_worker_t *w);

/* Loads src with the overrides and sets it up: the set-up (owned by w, valid until its next
 * use), or NULL with the reason ("scenario" or "setup") and the first error line. */
const plant_setup_t *mc_worker_setup(mc_worker_t *w, const scenario_source_t *src,
                                     const scenario_override_t *ov, size_t n, const char *data_dir,
                                     const char **reason, char *why, size_t len);

/* Draws trial index (nominal: none), loads and sets it up: the set-up (owned by w, valid until
 * its next trial), or NULL with status error, its stop reason and message in out. */
const plant_setup_t *mc_trial_load(mc_worker_t *w, const mc_context_t *ctx, uint32_t index,
                                   bool nominal, mc_result_t *out);

/* Flies trial index (nominal: no draws, the scenario as written); 0, or -1 when out of
 * memory. With summary not NULL, *summary receives the run's summary tree (or NULL when
 * there was no run); the caller deletes it. */
int mc_trial_fly(mc_worker_t *w, const mc_context_t *ctx, uint32_t index, bool nominal,
                 mc_result_t *out, cJSON **summary);

#endif
