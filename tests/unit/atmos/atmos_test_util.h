/* SPDX-License-Identifier: Apache-2.0
 *
 * Helpers shared by the atmosphere unit tests: the data directory (EDL_DATA_DIR from the
 * environment, as CTest sets it, else <source>/data), model set-up that fails the test with
 * the init message, and a relative-error helper.
 */
#ifndef EDL_TESTS_ATMOS_TEST_UTIL_H
#define EDL_TESTS_ATMOS_TEST_UTIL_H

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <cmocka.h>

#include "atmos.h"

static inline const char *atmos_test_data_dir(void)
{
    const char *dir = getenv("EDL_DATA_DIR");
    return (dir != NULL && dir[0] != '\0') ? dir : EDL_SOURCE_DIR "/data";
}

/* Allocated because atmos_model_t holds its tables (~25 kB); freed by the caller. */
static inline atmos_model_t *atmos_test_model(const atmos_config_t *cfg)
{
    char err[512];
    atmos_model_t *m = malloc(sizeof *m);
    assert_non_null(m);
    if (atmos_init(m, cfg, atmos_test_data_dir(), err, sizeof err) != 0) {
        print_error("atmos_init: %s\n", err);
        fail();
    }
    return m;
}

/* Universal gas constant of the models, J/(kmol K). */
#define ATMOS_TEST_RSTAR 8314.46

static inline double rel_err(double value, double expected)
{
    return fabs(value / expected - 1.0);
}

#endif /* EDL_TESTS_ATMOS_TEST_UTIL_H */
