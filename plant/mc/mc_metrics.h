/* SPDX-License-Identifier: Apache-2.0
 *
 * A trial's metrics: every number and text of its summary.json, named by dotted path
 * ("peak.sensed_accel_g", "target.miss_distance_m", "events.mach_5.time_s": list entries
 * with a "name" are named by it), except the run's metadata and timing (scenario, status,
 * stop_reason, message, run, lockstep, can), which are not results. A campaign's columns are
 * the metrics of its nominal run, in summary order; a trial without one of them leaves it
 * empty.
 */
#ifndef EDL_MC_METRICS_H
#define EDL_MC_METRICS_H

#include <stdbool.h>
#include <stddef.h>

#include <cjson/cJSON.h>

#include "mc_spec.h"

#define MC_METRICS_MAX 256

typedef struct {
    size_t n;
    char name[MC_METRICS_MAX][MC_PATH_MAX];
} mc_columns_t;

typedef struct {
    bool present;
    bool is_text;
    double number;
    char text[MC_TEXT_MAX];
} mc_value_t;

/* The columns of a summary (the nominal run's). */
void mc_columns_from_summary(const cJSON *summary, mc_columns_t *out);

/* The values of summary for the columns (values[i] for cols->name[i]). */
void mc_values_from_summary(const cJSON *summary, const mc_columns_t *cols, mc_value_t *values);

/* Index of name in cols, or -1. */
int mc_column_index(const mc_columns_t *cols, const char *name);

#endif
