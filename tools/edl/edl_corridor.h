/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl corridor SCENARIO`: the aerocapture entry corridor, flown in memory (plant/mc).
 */
#ifndef EDL_CORRIDOR_CLI_H
#define EDL_CORRIDOR_CLI_H

/* argv[0] is "corridor". Returns the exit status (0 both bounds found, 1 not, 2 bad input). */
int edl_corridor_main(int argc, char **argv, const char *data_dir);

#endif
