/* SPDX-License-Identifier: Apache-2.0
 *
 * Timing reports (see rt_report.h).
 */
#define _DEFAULT_SOURCE /* getloadavg */

#include "rt_report.h"

#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <unistd.h>

static const double PERCENTILES[4] = {50.0, 90.0, 99.0, 99.9};

void rt_host_info(rt_host_info_t *info)
{
    memset(info, 0, sizeof *info);
    struct utsname u;
    if (uname(&u) == 0) {
        snprintf(info->kernel, sizeof info->kernel, "%s %s", u.release, u.version);
    } else {
        snprintf(info->kernel, sizeof info->kernel, "unknown");
    }
    info->cpus = sysconf(_SC_NPROCESSORS_ONLN);
    if (getloadavg(info->load, 3) != 3) {
        info->load[0] = info->load[1] = info->load[2] = -1.0;
    }
}

void rt_host_json(const rt_host_info_t *info, FILE *f)
{
    fputs("{\"kernel\": \"", f);
    for (const char *c = info->kernel; *c != '\0'; c++) {
        if (*c == '"' || *c == '\\') {
            fputc('\\', f);
        }
        fputc(*c, f);
    }
    fprintf(f, "\", \"cpus\": %ld, \"load_average\": [%.2f, %.2f, %.2f]}", info->cpus,
            info->load[0], info->load[1], info->load[2]);
}

static double us(uint64_t ns)
{
    return (double)ns * 1e-3;
}

void rt_hist_header(FILE *f, int label_width)
{
    fprintf(f, "%-*s %8s %9s %9s %9s %9s %9s %9s  (us)\n", label_width, "", "N", "min", "p50",
            "p90", "p99", "p99.9", "max");
}

void rt_hist_row(FILE *f, int label_width, const char *label, const timing_hist_t *h)
{
    fprintf(f, "%-*s %8llu %9.1f", label_width, label, (unsigned long long)h->n,
            us(h->n > 0u ? h->min_ns : 0u));
    for (int i = 0; i < 4; i++) {
        fprintf(f, " %9.1f", us(timing_hist_percentile(h, PERCENTILES[i])));
    }
    fprintf(f, " %9.1f\n", us(h->max_ns));
}

void rt_hist_json(const timing_hist_t *h, FILE *f)
{
    static const char *const NAMES[4] = {"p50_us", "p90_us", "p99_us", "p999_us"};
    fprintf(f, "{\"n\": %llu, \"min_us\": %.3f", (unsigned long long)h->n,
            us(h->n > 0u ? h->min_ns : 0u));
    for (int i = 0; i < 4; i++) {
        fprintf(f, ", \"%s\": %.3f", NAMES[i], us(timing_hist_percentile(h, PERCENTILES[i])));
    }
    fprintf(f, ", \"max_us\": %.3f, \"mean_us\": %.3f}", us(h->max_ns), timing_hist_mean(h) * 1e-3);
}
