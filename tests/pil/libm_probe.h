/* SPDX-License-Identifier: Apache-2.0
 *
 * The libm probe (test_libm.sh): the math functions the FSW partition calls, each evaluated
 * on the same PROBE_POINTS deterministic arguments, one text line per result
 * ("name index 0x<IEEE-754 bits>"), so that a host (glibc) and a target (newlib) run can be
 * compared bit for bit. Formatting without printf: the Cortex-M7 image links no stdio.
 */
#ifndef EDL_LIBM_PROBE_H
#define EDL_LIBM_PROBE_H

#define PROBE_POINTS 2000u

/* Calls emit with each line (newline included). */
void libm_probe(void (*emit)(const char *line));

#endif
