/* SPDX-License-Identifier: Apache-2.0
 *
 * Reporting for timing runs (docs/real-time.md): the host facts every timing figure needs
 * (kernel release and version string, CPU count, load average), a percentile row of a
 * timing histogram in microseconds (N, min, p50, p90, p99, p99.9, max) for terminals, and the
 * same as a JSON object for timing.json.
 */
#ifndef EDL_RT_REPORT_H
#define EDL_RT_REPORT_H

#include <stdio.h>

#include "timing_hist.h"

typedef struct {
    char kernel[160]; /* "6.1.0-18-amd64 #1 SMP PREEMPT_DYNAMIC ..." */
    long cpus;        /* online CPUs */
    double load[3];   /* 1, 5, 15 min; -1 if unknown */
} rt_host_info_t;

void rt_host_info(rt_host_info_t *info);
void rt_host_json(const rt_host_info_t *info, FILE *f);

/* "label  N  min  p50  p90  p99  p99.9  max" in us; rt_hist_header prints the column names. */
void rt_hist_header(FILE *f, int label_width);
void rt_hist_row(FILE *f, int label_width, const char *label, const timing_hist_t *h);
/* {"n": N, "min_us": .., "p50_us": .., "p90_us": .., "p99_us": .., "p999_us": .., "max_us": ..,
 *  "mean_us": ..} */
void rt_hist_json(const timing_hist_t *h, FILE *f);

#endif
