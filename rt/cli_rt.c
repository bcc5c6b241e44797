/* SPDX-License-Identifier: Apache-2.0
 *
 * Real-time options (see cli_rt.h).
 */
#include "cli_rt.h"

#include <string.h>

#include "cli_args.h"

const char CLI_RT_USAGE[] =
    "  --realtime             real time: the plant paces frames on the monotonic clock, the\n"
    "                         FSW runs on its own timer with the newest Sensors (timing.json)\n"
    "  --rt-priority P        SCHED_FIFO priority 1..99 in real time (default 80; 0: none)\n"
    "  --rt-cpu N             pin each process to CPU N (default: no pinning)\n"
    "  --rt-catch-up N        FSW slip policy: run up to N missed frames late (default 0: skip\n"
    "                         ahead and count)\n"
    "  --rt-strict            a refused RT knob (mlockall, SCHED_FIFO, affinity, timer slack)\n"
    "                         ends the run instead of being reported\n";

void cli_rt_defaults(cli_rt_t *r)
{
    memset(r, 0, sizeof *r);
    r->priority = 80u;
    r->cpu = -1;
}

int cli_rt_option(cli_rt_t *r, int code, const char *arg, char *err, size_t err_len)
{
    uint32_t v = 0u;
    switch (code) {
    case CLI_OPT_REALTIME:
        r->realtime = true;
        return 1;
    case CLI_OPT_RT_STRICT:
        r->strict = true;
        return 1;
    case CLI_OPT_RT_PRIORITY:
        if (cli_parse_u32("--rt-priority", arg, &v, err, err_len) != 0 || v > 99u) {
            snprintf(err, err_len, "--rt-priority %s: a SCHED_FIFO priority 0..99", arg);
            return -1;
        }
        r->priority = v;
        return 1;
    case CLI_OPT_RT_CPU:
        if (cli_parse_u32("--rt-cpu", arg, &v, err, err_len) != 0 || v > 1023u) {
            snprintf(err, err_len, "--rt-cpu %s: a CPU number 0..1023", arg);
            return -1;
        }
        r->cpu = (int)v;
        return 1;
    case CLI_OPT_RT_CATCH_UP:
        if (cli_parse_u32("--rt-catch-up", arg, &v, err, err_len) != 0 || v > 100u) {
            snprintf(err, err_len, "--rt-catch-up %s: frames 0..100", arg);
            return -1;
        }
        r->catch_up = v;
        return 1;
    default:
        return 0;
    }
}

int cli_rt_args(const cli_rt_t *r, char **argv, int argc, char storage[][32])
{
    if (!r->realtime) {
        return argc;
    }
    argv[argc++] = "--realtime";
    snprintf(storage[0], 32, "%u", r->priority);
    argv[argc++] = "--rt-priority";
    argv[argc++] = storage[0];
    snprintf(storage[1], 32, "%u", r->catch_up);
    argv[argc++] = "--rt-catch-up";
    argv[argc++] = storage[1];
    if (r->cpu >= 0) {
        snprintf(storage[2], 32, "%d", r->cpu);
        argv[argc++] = "--rt-cpu";
        argv[argc++] = storage[2];
    }
    if (r->strict) {
        argv[argc++] = "--rt-strict";
    }
    return argc;
}

int cli_rt_apply(const cli_rt_t *r, const char *who, rt_knobs_report_t *rep, FILE *f)
{
    rt_knobs_request_t req = {true, (int)r->priority, r->cpu, 1};
    int rc = rt_knobs_apply(&req, rep);
    fprintf(f, "%s: real-time knobs:\n", who);
    rt_knobs_print(&req, rep, f);
    if (rc != 0 && r->strict) {
        fprintf(f, "%s: --rt-strict: a real-time knob was refused; nothing was run\n", who);
        return -1;
    }
    return 0;
}
