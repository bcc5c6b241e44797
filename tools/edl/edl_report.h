/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl report DIR`: the HTML report of a run or a Monte Carlo campaign (docs/reports.md),
 * drawn by tools/plot/run_report.py or mc_report.py with Debian's /usr/bin/python3.
 */
#ifndef EDL_REPORT_CLI_H
#define EDL_REPORT_CLI_H

#include <stdbool.h>

/* Writes DIR/report.html (a campaign when DIR holds manifest.json, else a run); the script's
 * exit status (0 ok, 2 bad input), or 1 when it cannot be started. quiet: no output
 * unless it fails. */
int edl_report_write(const char *dir, bool quiet);

/* argv[0] is "report". */
int edl_report_main(int argc, char **argv);

#endif
