/* SPDX-License-Identifier: Apache-2.0
 *
 * Timing statistics with bounded memory: a log-linear histogram of durations in nanoseconds
 * (HdrHistogram-style: 16 linear sub-buckets per power of two, so any reported percentile is
 * within 1/32 of the true sample value; values below 32 ns are exact). Fixed size (976
 * buckets), no allocation, mergeable: merging two histograms gives the histogram of the
 * combined samples. Used for lockstep frame round trips and, in rt/, for wake-up latency and
 * per-rate-group execution time. A target with little RAM builds with fewer sub-buckets
 * (-DTIMING_HIST_SUB_BITS=2: 4 per octave, within 1/8, 252 buckets; cmake/toolchains).
 */
#ifndef EDL_TIMING_HIST_H
#define EDL_TIMING_HIST_H

#include <stdint.h>

#ifndef TIMING_HIST_SUB_BITS
#define TIMING_HIST_SUB_BITS 4u /* 16 sub-buckets per octave above 32 ns */
#endif
/* 2^b exact values below 2^(b+1), then 2^b buckets for each most significant bit b+1..63 */
#define TIMING_HIST_BUCKETS ((1u << TIMING_HIST_SUB_BITS) * (65u - TIMING_HIST_SUB_BITS))

typedef struct {
    uint64_t count[TIMING_HIST_BUCKETS];
    uint64_t n;
    uint64_t min_ns, max_ns;
    double sum_ns;
} timing_hist_t;

void timing_hist_reset(timing_hist_t *h);
void timing_hist_add(timing_hist_t *h, uint64_t value_ns);
/* into += from */
void timing_hist_merge(timing_hist_t *into, const timing_hist_t *from);
/* The value at percentile p (0..100): the midpoint of the bucket holding the ceil(p/100 * n)-th
 * smallest sample, clamped to [min, max]. 0 for an empty histogram. */
uint64_t timing_hist_percentile(const timing_hist_t *h, double p);
double timing_hist_mean(const timing_hist_t *h);

/* Bucket arithmetic, exposed for tests: index of a value, and a bucket's [low, low + width). */
uint32_t timing_hist_bucket(uint64_t value_ns);
void timing_hist_bucket_range(uint32_t bucket, uint64_t *low_ns, uint64_t *width_ns);

#endif
