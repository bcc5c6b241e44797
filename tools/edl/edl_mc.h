/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl mc SCENARIO --dispersions FILE ...`: Monte Carlo campaigns (docs/monte-carlo.md).
 */
#ifndef EDL_MC_COMMAND_H
#define EDL_MC_COMMAND_H

/* argv[0] is "mc". Returns the process exit status (0 ok, 1 failed, 2 bad input). */
int edl_mc_main(int argc, char **argv, const char *data_dir);

#endif
