/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl atmos`: prints an atmosphere profile of one body as CSV (docs/command-line.md).
 */
#ifndef EDL_TOOLS_EDL_ATMOS_H
#define EDL_TOOLS_EDL_ATMOS_H

/* argv[0] is "atmos". Returns the exit status: 0, or 2 for bad usage / input. */
int edl_atmos_main(int argc, char **argv, const char *data_dir);

#endif
