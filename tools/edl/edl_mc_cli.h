/* SPDX-License-Identifier: Apache-2.0
 *
 * The options of `edl mc` and of its MPI twin `edl-mc` (docs/monte-carlo.md), their
 * defaults (jobs: the processors online; progress on a terminal), the interrupt flag that
 * SIGINT/SIGTERM set, and how a failure is reported.
 */
#ifndef EDL_MC_CLI_H
#define EDL_MC_CLI_H

#include <signal.h>
#include <stdbool.h>
#include <stdint.h>

#include "mc_campaign.h"

#define ERR_MAX 8192

typedef struct {
    mc_options_t mc;
    bool have_trial;
    uint32_t trial;
    bool quiet;
    bool emit_slurm;
    uint32_t shards;
    const char *merge_dir;
    bool no_report; /* --no-report: no report.html after the campaign */
} edl_mc_cli_t;

/* Parses argv (argv[0] the command's name), fills in the defaults and installs the SIGINT and
 * SIGTERM handlers; 0, or the exit status after a usage message (2; 0 after --help). */
int edl_mc_parse(int argc, char **argv, const char *data_dir, edl_mc_cli_t *cli);

/* Prints a failed campaign's messages; returns the exit status (1, or 2 for bad input). */
int edl_mc_report(mc_status_t st, const char *err);

/* The flag the signal handlers set. */
const volatile sig_atomic_t *edl_mc_interrupted(void);

#endif
