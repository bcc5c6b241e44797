/* SPDX-License-Identifier: Apache-2.0
 *
 * A trial as the campaign files hold it (docs/monte-carlo.md): its trials.csv row
 *   index,seed,status,stop_reason,<sampled inputs>,<metrics>,message
 * (numbers "%.17g", a missing value empty, texts quoted when they hold a comma, a quote or a
 * line break) and its traj.bin record (u32 index, u32 points, then MC_TRAJ_POINTS float32
 * each of time_s, altitude_m, velocity_mps, sensed_accel_g; unused points NaN; little-endian).
 * Formatting happens where the trial is flown, so a writer (thread, MPI rank 0, shard merge)
 * only appends bytes.
 */
#ifndef EDL_MC_RECORD_H
#define EDL_MC_RECORD_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "mc_metrics.h"
#include "mc_spec.h"
#include "mc_trial.h"

#define MC_ROW_MAX           16384
#define MC_TRAJ_RECORD_BYTES (8u + 16u * MC_TRAJ_POINTS)
#define MC_TRAJ_HEADER_BYTES 16u /* "EDLT", u32 version 1, u32 points, u32 fields (4) */

typedef struct {
    uint32_t index;
    bool completed; /* the trial's status is completed */
    uint32_t row_len;
    char row[MC_ROW_MAX]; /* ends in '\n' */
    uint8_t traj[MC_TRAJ_RECORD_BYTES];
} mc_record_t;

/* The trials.csv header line (with '\n') for these inputs and metric columns; its length,
 * or 0 if it does not fit n bytes. */
size_t mc_header(const mc_spec_t *spec, const mc_columns_t *cols, char *out, size_t n);

/* The record of a flown trial; 0, or -1 if the row does not fit MC_ROW_MAX. */
int mc_record_make(const mc_spec_t *spec, const mc_columns_t *cols, const mc_result_t *r,
                   mc_record_t *out);

/* The traj.bin file header. */
void mc_traj_header(uint8_t out[MC_TRAJ_HEADER_BYTES]);

/* Appends text to a CSV line as one field (quoted when needed); false when it does not fit. */
typedef struct {
    char *buf;
    size_t len, cap;
    int fields;
} mc_line_t;
bool mc_line_text(mc_line_t *l, const char *text);
bool mc_line_number(mc_line_t *l, double v, bool present);

#endif
