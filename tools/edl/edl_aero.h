/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl aero MODEL ...`: evaluates one of the five vehicle aerodynamic databases and prints
 * the coefficients as CSV, or its ranges, sources and fidelity notes with --info.
 */
#ifndef EDL_AERO_CLI_H
#define EDL_AERO_CLI_H

/* argv[0] is "aero". Returns the process exit status (0 ok, 2 bad input). */
int edl_aero_main(int argc, char **argv, const char *data_dir);

#endif
