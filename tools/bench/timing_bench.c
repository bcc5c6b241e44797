/* SPDX-License-Identifier: Apache-2.0
 *
 * edl-bench-timing: the FSW base-frame loop (the partition's rate groups on the rt/ executive,
 * monotonic clock, absolute clock_nanosleep) for a fixed duration at the scenario's frame
 * rate, then cyclictest with the same period, priority, affinity and duration, in the same
 * run on the same machine (docs/real-time.md). Prints the host (kernel, CPUs, load), the knobs
 * granted, both wake-up latency rows (N, min, p50, p90, p99, p99.9, max), the ratio of the p99
 * latencies, per-group execution times and the overrun counters. Goal (issue 5): FSW p99 <=
 * 1.5 x cyclictest p99 and no overruns at 50 Hz in 60 s on an idle machine.
 * The workload is the real partition flying the scenario's entry state held constant.
 */
#define _POSIX_C_SOURCE 200809L

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fsw_exec.h"
#include "rt_knobs.h"
#include "rt_report.h"
#include "run_common.h"

#define LABEL_W 18

typedef struct {
    const char *scenario;
    double duration_s;
    int priority, cpu;
    bool cyclictest;
} bench_opt_t;

static int parse(int argc, char **argv, bench_opt_t *o)
{
    static const struct option longopts[] = {{"scenario", required_argument, NULL, 's'},
                                             {"duration", required_argument, NULL, 'd'},
                                             {"priority", required_argument, NULL, 'p'},
                                             {"cpu", required_argument, NULL, 'c'},
                                             {"no-cyclictest", no_argument, NULL, 'n'},
                                             {"help", no_argument, NULL, 'h'},
                                             {NULL, 0, NULL, 0}};
    int c;
    char *end = NULL;
    while ((c = getopt_long(argc, argv, "h", longopts, NULL)) != -1) {
        switch (c) {
        case 's':
            o->scenario = optarg;
            break;
        case 'd':
            o->duration_s = strtod(optarg, &end);
            if (*end != '\0' || !(o->duration_s > 0.0 && o->duration_s <= 3600.0)) {
                fprintf(stderr, "edl-bench-timing: --duration %s: seconds in (0, 3600]\n", optarg);
                return -1;
            }
            break;
        case 'p':
            o->priority = (int)strtol(optarg, &end, 10);
            if (*end != '\0' || o->priority < 0 || o->priority > 99) {
                fprintf(stderr, "edl-bench-timing: --priority %s: 0..99\n", optarg);
                return -1;
            }
            break;
        case 'c':
            o->cpu = (int)strtol(optarg, &end, 10);
            if (*end != '\0' || o->cpu < 0 || o->cpu > 1023) {
                fprintf(stderr, "edl-bench-timing: --cpu %s: 0..1023\n", optarg);
                return -1;
            }
            break;
        case 'n':
            o->cyclictest = false;
            break;
        default:
            fputs("usage: edl-bench-timing [--scenario FILE] [--duration S] [--priority P]\n"
                  "                        [--cpu N] [--no-cyclictest]\n"
                  "  defaults: scenarios/mer_ballistic.yaml (50 Hz), 60 s, SCHED_FIFO 80, no "
                  "pinning\n",
                  c == 'h' ? stdout : stderr);
            return c == 'h' ? 1 : -1;
        }
    }
    return optind == argc ? 0 : -1;
}

/* Runs cyclictest -m -p P -i PERIOD -D S -q -h MAX [-a CPU] and reads its histogram (1 us
 * buckets; an overflow counts at the reported maximum). 0 ok, -1 if it did not run. */
static int run_cyclictest(const bench_opt_t *o, int64_t period_ns, timing_hist_t *h)
{
    char cmd[256], aff[32] = "";
    if (o->cpu >= 0) {
        snprintf(aff, sizeof aff, " -a %d", o->cpu);
    }
    unsigned hmax_us = (unsigned)(period_ns / 1000);
    snprintf(cmd, sizeof cmd, "cyclictest -m -p %d -i %lld -D %.0f -q -h %u%s 2>&1", o->priority,
             (long long)(period_ns / 1000), o->duration_s, hmax_us, aff);
    printf("running: %s\n", cmd);
    fflush(stdout);
    FILE *p = popen(cmd, "r");
    if (p == NULL) {
        return -1;
    }
    char line[512];
    unsigned long long overflows = 0u, max_us = 0u;
    timing_hist_reset(h);
    while (fgets(line, sizeof line, p) != NULL) {
        unsigned long long bucket, count;
        if (line[0] == '#') {
            (void)sscanf(line, "# Histogram Overflows: %llu", &overflows);
            (void)sscanf(line, "# Max Latencies: %llu", &max_us);
        } else if (sscanf(line, "%llu %llu", &bucket, &count) == 2) {
            for (unsigned long long i = 0u; i < count; i++) {
                timing_hist_add(h, bucket * 1000u + 500u);
            }
        }
    }
    int rc = pclose(p);
    for (unsigned long long i = 0u; i < overflows; i++) {
        timing_hist_add(h, max_us * 1000u);
    }
    if (max_us > 0u) {
        h->max_ns = max_us * 1000u;
    }
    return rc == 0 && h->n > 0u ? 0 : -1;
}

static void print_groups(const rt_exec_t *ex)
{
    printf("\nFSW per-group execution time:\n");
    rt_hist_header(stdout, LABEL_W);
    for (uint32_t i = 0u; i < ex->n_groups; i++) {
        rt_hist_row(stdout, LABEL_W, ex->groups[i].name, &ex->groups[i].exec_ns);
    }
    for (uint32_t i = 0u; i < ex->n_groups; i++) {
        printf("  %s: %llu runs, %llu over budget\n", ex->groups[i].name,
               (unsigned long long)ex->groups[i].runs,
               (unsigned long long)ex->groups[i].budget_overruns);
    }
}

int main(int argc, char **argv)
{
    bench_opt_t o = {"scenarios/mer_ballistic.yaml", 60.0, 80, -1, true};
    int rc = parse(argc, argv, &o);
    if (rc != 0) {
        return rc > 0 ? 0 : 2;
    }
    static scenario_t scn;
    static plant_setup_t ps;
    static fsw_partition_t part;
    static rt_exec_t ex;
    static fsw_exec_io_t io;
    if (run_load(o.scenario, &scn, &ps) != 0 || fsw_init(&part, &ps.scenario.fsw.table) != FSW_OK) {
        return 2;
    }
    rt_clock_t mono = rt_monotonic_clock();
    if (fsw_exec_init(&ex, &mono, &io, &part, RT_POLICY_SKIP, 0u, NULL) != 0) {
        return 2;
    }
    rt_host_info_t host;
    rt_host_info(&host);
    printf("host: %s; %ld CPUs; load %.2f %.2f %.2f\n", host.kernel, host.cpus, host.load[0],
           host.load[1], host.load[2]);
    rt_knobs_request_t req = {true, o.priority, o.cpu, 1};
    rt_knobs_report_t rep;
    (void)rt_knobs_apply(&req, &rep);
    printf("knobs:\n");
    rt_knobs_print(&req, &rep, stdout);
    int64_t period = ex.period_ns;
    uint32_t frames = (uint32_t)(o.duration_s * 1e9 / (double)period);
    printf("FSW loop: %s, %.1f Hz, %u frames (%.0f s)\n", o.scenario, 1e9 / (double)period, frames,
           o.duration_s);
    fflush(stdout);
    io.sensors.mass_kg = ps.initial.mass_kg;
    io.sensors.status_flags = FSW_SENSORS_NAV_PERFECT;
    memcpy(io.sensors.pos_pci_m, &ps.initial.r_m, sizeof io.sensors.pos_pci_m);
    memcpy(io.sensors.vel_pci_mps, &ps.initial.v_mps, sizeof io.sensors.vel_pci_mps);
    rt_exec_start(&ex, 0);
    while (ex.next_frame < frames) {
        io.sensors.t_ns = (int64_t)ex.next_frame * period;
        (void)rt_exec_tick(&ex);
    }
    timing_hist_t cyc;
    bool have_cyc = o.cyclictest && run_cyclictest(&o, period, &cyc) == 0;
    printf("\nwake-up latency:\n");
    rt_hist_header(stdout, LABEL_W);
    rt_hist_row(stdout, LABEL_W, "FSW executive", &ex.wakeup_ns);
    if (have_cyc) {
        rt_hist_row(stdout, LABEL_W, "cyclictest", &cyc);
        double ratio = (double)timing_hist_percentile(&ex.wakeup_ns, 99.0) /
                       (double)timing_hist_percentile(&cyc, 99.0);
        printf("p99 ratio FSW / cyclictest: %.2f (goal <= 1.5: %s)\n", ratio,
               ratio <= 1.5 ? "met" : "NOT met");
    } else if (o.cyclictest) {
        printf("cyclictest: did not run (Debian package rt-tests; scripts/bootstrap)\n");
    }
    printf("overruns: %llu cycle slips, %llu frames skipped, max lateness %.1f us (goal: none)\n",
           (unsigned long long)ex.counters.cycle_slips,
           (unsigned long long)ex.counters.frames_skipped,
           (double)ex.counters.max_lateness_ns * 1e-3);
    print_groups(&ex);
    return 0;
}
