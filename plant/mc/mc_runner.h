/* SPDX-License-Identifier: Apache-2.0
 *
 * The parallel trial runner: J worker threads fly the trials first, first + step, ... below
 * end (each with its own mc_worker_t), and the caller takes the finished records one by one
 * in index order. Workers run at most a window of 2 J trials ahead of the caller, so memory
 * is a fixed number of records whatever the trial count. The caller's thread is the only
 * one that takes records (an MPI rank sends them from there).
 */
#ifndef EDL_MC_RUNNER_H
#define EDL_MC_RUNNER_H

#include <stdbool.h>
#include <stdint.h>

#include "mc_record.h"
#include "mc_trial.h"

#define MC_JOBS_MAX 256u

typedef struct mc_runner mc_runner_t;

/* Starts the workers; NULL when out of memory or threads. */
mc_runner_t *mc_runner_start(const mc_context_t *ctx, uint32_t first, uint32_t step, uint32_t end,
                             uint32_t jobs);

/* The next record in index order into *out. 1: a record; 0: none left (all taken, or the
 * run was interrupted: the trials cut short are not records); -1: a worker failed (out of
 * memory, or a row too long: *message says which). */
int mc_runner_next(mc_runner_t *r, mc_record_t *out, char *message, size_t len);

/* Stops the workers (after the trials in flight) and frees everything. */
void mc_runner_stop(mc_runner_t *r);

#endif
