/* SPDX-License-Identifier: Apache-2.0
 *
 * edl-gen-atmos: prints data/atmos/BODY_mean.txt to stdout. Usage:
 *   edl-gen-atmos BODY > data/atmos/BODY_mean.txt
 * BODY: mars venus titan neptune uranus jupiter saturn. The profile is built in
 * atmos_profile_gen.c from the published checkpoints in atmos_gen_bodies.c by hydrostatic
 * integration.
 */
#include "atmos_profile_gen.h"

#include <stdio.h>

int main(int argc, char **argv)
{
    const gen_body_t *b = argc == 2 ? gen_atmos_find(argv[1]) : NULL;
    if (b == NULL) {
        fputs("usage: edl-gen-atmos BODY > data/atmos/BODY_mean.txt\n  BODY:", stderr);
        for (size_t i = 0; gen_atmos_bodies[i] != NULL; i++) {
            fprintf(stderr, " %s", gen_atmos_bodies[i]->name);
        }
        fputs("\n", stderr);
        return 2;
    }
    if (gen_atmos_write(b, stdout, stderr) != 0) {
        return 1;
    }
    if (fflush(stdout) != 0) {
        fprintf(stderr, "edl-gen-atmos: write to stdout failed\n");
        return 1;
    }
    return 0;
}
