/* SPDX-License-Identifier: Apache-2.0
 *
 * The real-time options shared by edl, edl-plant and edl-fsw (--realtime, --rt-priority,
 * --rt-cpu, --rt-catch-up, --rt-strict): getopt entries, checked parsing, the usage text,
 * the argument list handed on to the two processes, and applying the RT knobs (rt_knobs.h)
 * with a report line per knob; a refusal is fatal only with --rt-strict.
 */
#ifndef EDL_CLI_RT_H
#define EDL_CLI_RT_H

#include <getopt.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "rt_knobs.h"

enum {
    CLI_OPT_REALTIME = 330,
    CLI_OPT_RT_PRIORITY,
    CLI_OPT_RT_CPU,
    CLI_OPT_RT_CATCH_UP,
    CLI_OPT_RT_STRICT
};

#define CLI_RT_LONGOPTS                                                                            \
    {"realtime", no_argument, NULL, CLI_OPT_REALTIME},                                             \
        {"rt-priority", required_argument, NULL, CLI_OPT_RT_PRIORITY},                             \
        {"rt-cpu", required_argument, NULL, CLI_OPT_RT_CPU},                                       \
        {"rt-catch-up", required_argument, NULL, CLI_OPT_RT_CATCH_UP},                             \
    {                                                                                              \
        "rt-strict", no_argument, NULL, CLI_OPT_RT_STRICT                                          \
    }

extern const char CLI_RT_USAGE[];

typedef struct {
    bool realtime, strict;
    uint32_t priority; /* SCHED_FIFO priority; 0: stay SCHED_OTHER */
    int cpu;           /* -1: no pinning */
    uint32_t catch_up; /* 0: skip policy; N: bounded catch-up of N frames */
} cli_rt_t;

void cli_rt_defaults(cli_rt_t *r);
/* 1 if `code` was a real-time option (stored), 0 if not one, -1 on a bad value (err). */
int cli_rt_option(cli_rt_t *r, int code, const char *arg, char *err, size_t err_len);
/* Appends the options that reproduce r (nothing if not real time). Returns the new argc. */
int cli_rt_args(const cli_rt_t *r, char **argv, int argc, char storage[][32]);
/* Applies the knobs and prints "who: knob ...: granted|refused" lines to f. 0, or -1 when
 * a knob was refused and --rt-strict was given. */
int cli_rt_apply(const cli_rt_t *r, const char *who, rt_knobs_report_t *rep, FILE *f);

#endif
