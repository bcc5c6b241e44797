/* SPDX-License-Identifier: Apache-2.0
 *
 * Where a run's outputs go (plant_run_options_t.sink): a context and the callbacks plant_run
 * calls with it, each NULL when not wanted. Three sinks: files (trajectory.csv, fsw.csv,
 * aero.csv of database runs and summary.json in a folder, as run_output.c, run_aero_output.c
 * and run_summary.c format them), memory (the rows and the summary kept for the caller, e.g. a
 * Monte Carlo that only wants arrays) and summary only (no rows; summary.json only if asked).
 */
#ifndef EDL_RUN_SINK_H
#define EDL_RUN_SINK_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "plant_setup.h"
#include "run_output.h"
#include "run_summary.h"

typedef struct {
    void *ctx;
    /* Before the first frame: 0, or -1 with a message (the run does not start). */
    int (*open)(void *ctx, const plant_setup_t *ps, char *err, size_t err_len);
    /* A trajectory row (output rate, and at the stop) and the state it was made from. */
    void (*sample)(void *ctx, int64_t t_ns, const traj_sample_t *row, const dyn_aux_t *aux,
                   const dyn_controls_t *u);
    /* FSW telemetry received at t_ns (the fsw.csv rate). */
    void (*telemetry)(void *ctx, int64_t t_ns, const fsw_telemetry_t *tlm);
    /* After the last row: 0, or -1 with a message (the run becomes an output_error). */
    int (*end)(void *ctx, char *err, size_t err_len);
    /* The complete summary: 0, or -1 with a message (output_error). */
    int (*summary)(void *ctx, const run_summary_t *s, char *err, size_t err_len);
} run_sink_t;

/* Files: dir is created if missing and a previous run's files in it are replaced. */
typedef struct {
    const char *dir;
    const aero_db_t *db; /* database runs: aero.csv rows re-evaluate it */
    run_output_t out;
} run_files_t;

run_sink_t run_sink_files(run_files_t *files, const char *dir);

/* Memory: every row the files sink would write to trajectory.csv and fsw.csv, in order (not
 * aero.csv), and the summary. */
typedef struct {
    int64_t t_ns;
    fsw_telemetry_t tlm;
} run_fsw_row_t;

typedef struct {
    traj_sample_t *trajectory;
    size_t n_trajectory, cap_trajectory;
    run_fsw_row_t *fsw;
    size_t n_fsw, cap_fsw;
    bool out_of_memory;    /* a row could not be kept: the run ends as an output_error */
    run_summary_t summary; /* complete when plant_run returns */
} run_memory_t;

/* Starts *m empty; give it back with run_memory_free. */
run_sink_t run_sink_memory(run_memory_t *m);
void run_memory_free(run_memory_t *m);

/* Summary only: no rows; summary.json written into dir (an existing folder) unless it is NULL. */
typedef struct {
    const char *dir;
    run_summary_t summary; /* complete when plant_run returns */
} run_summary_only_t;

run_sink_t run_sink_summary(run_summary_only_t *s, const char *dir);

#endif
