/* SPDX-License-Identifier: Apache-2.0
 *
 * Log-linear timing histogram (see timing_hist.h). Bucket b < 32 holds the value b; above,
 * a value v with most significant bit m (m >= 5) goes to shift s = m - 4, bucket
 * 16 (s + 1) + (v >> s) - 16, whose width is 2^s.
 */
#include "timing_hist.h"

#include <math.h>
#include <string.h>

#define SUB         (1u << TIMING_HIST_SUB_BITS) /* 16 on the host */
#define EXACT_BELOW (2u * SUB)                   /* 32 on the host */

void timing_hist_reset(timing_hist_t *h)
{
    memset(h, 0, sizeof *h);
    h->min_ns = UINT64_MAX;
}

uint32_t timing_hist_bucket(uint64_t v)
{
    if (v < EXACT_BELOW) {
        return (uint32_t)v;
    }
    uint32_t msb = 63u - (uint32_t)__builtin_clzll(v);
    uint32_t shift = msb - TIMING_HIST_SUB_BITS;
    return SUB * (shift + 1u) + (uint32_t)(v >> shift) - SUB;
}

void timing_hist_bucket_range(uint32_t b, uint64_t *low_ns, uint64_t *width_ns)
{
    if (b < EXACT_BELOW) {
        *low_ns = b;
        *width_ns = 1u;
        return;
    }
    uint32_t shift = b / SUB - 1u;
    *low_ns = (uint64_t)(SUB + b % SUB) << shift;
    *width_ns = (uint64_t)1u << shift;
}

void timing_hist_add(timing_hist_t *h, uint64_t v)
{
    h->count[timing_hist_bucket(v)]++;
    h->n++;
    h->sum_ns += (double)v;
    h->min_ns = v < h->min_ns ? v : h->min_ns;
    h->max_ns = v > h->max_ns ? v : h->max_ns;
}

void timing_hist_merge(timing_hist_t *into, const timing_hist_t *from)
{
    for (uint32_t b = 0u; b < TIMING_HIST_BUCKETS; b++) {
        into->count[b] += from->count[b];
    }
    into->n += from->n;
    into->sum_ns += from->sum_ns;
    into->min_ns = from->min_ns < into->min_ns ? from->min_ns : into->min_ns;
    into->max_ns = from->max_ns > into->max_ns ? from->max_ns : into->max_ns;
}

uint64_t timing_hist_percentile(const timing_hist_t *h, double p)
{
    if (h->n == 0u) {
        return 0u;
    }
    double want = ceil(p / 100.0 * (double)h->n);
    uint64_t rank = want < 1.0 ? 1u : (uint64_t)want;
    rank = rank > h->n ? h->n : rank;
    uint64_t seen = 0u;
    uint32_t b = 0u;
    for (; b < TIMING_HIST_BUCKETS; b++) {
        seen += h->count[b];
        if (seen >= rank) {
            break;
        }
    }
    uint64_t low, width;
    timing_hist_bucket_range(b, &low, &width);
    uint64_t mid = low + (width - 1u) / 2u;
    mid = mid < h->min_ns ? h->min_ns : mid;
    return mid > h->max_ns ? h->max_ns : mid;
}

double timing_hist_mean(const timing_hist_t *h)
{
    return h->n == 0u ? 0.0 : h->sum_ns / (double)h->n;
}
