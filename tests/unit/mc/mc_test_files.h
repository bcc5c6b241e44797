/* SPDX-License-Identifier: Apache-2.0
 *
 * Helpers of the Monte Carlo unit tests: a scratch folder per test and text files in it.
 */
#ifndef EDL_MC_TEST_FILES_H
#define EDL_MC_TEST_FILES_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A new empty folder /tmp/edl-mc-test-XXXXXX (mkdtemp) into dir; fails the test otherwise. */
static inline void mc_test_dir(char *dir, size_t n)
{
    snprintf(dir, n, "/tmp/edl-mc-test-XXXXXX");
    assert_non_null(mkdtemp(dir));
}

/* Writes text to dir/name and returns the path (in path). */
static inline const char *mc_test_file(const char *dir, const char *name, const char *text,
                                       char *path, size_t n)
{
    snprintf(path, n, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    assert_true(fputs(text, f) >= 0);
    assert_int_equal(fclose(f), 0);
    return path;
}

#endif
