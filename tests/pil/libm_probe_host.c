/* SPDX-License-Identifier: Apache-2.0
 *
 * The libm probe on a Linux host or target (glibc's libm): the lines on standard output.
 */
#include <stdio.h>

#include "libm_probe.h"

static void put(const char *line)
{
    fputs(line, stdout);
}

int main(void)
{
    libm_probe(put);
    fputs("end\n", stdout);
    return 0;
}
