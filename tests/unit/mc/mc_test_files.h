/* SPDX-License-Identifier: Apache-2.0
 *
 * Helpers of the Monte Carlo unit tests: a scratch folder per test and text files in it.
 */
#ifndef EDL_MC_TEST_FILES_H
#define EDL_MC_TEST_FILES_H

#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MC_TEST_DIRS_MAX = 16 };
static char mc_test_dirs[MC_TEST_DIRS_MAX][64];
static int mc_test_dir_count;

static int mc_test_remove_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)flag;
    (void)ftw;
    return remove(path);
}

/* At exit: the scratch folders of this test program, with what the tests wrote in them. */
static void mc_test_remove_dirs(void)
{
    for (int i = 0; i < mc_test_dir_count; i++) {
        nftw(mc_test_dirs[i], mc_test_remove_entry, 8, FTW_DEPTH | FTW_PHYS);
    }
}

/* A new empty folder /tmp/edl-mc-test-XXXXXX (mkdtemp) into dir, removed when the test program
 * exits; fails the test otherwise. */
static inline void mc_test_dir(char *dir, size_t n)
{
    snprintf(dir, n, "/tmp/edl-mc-test-XXXXXX");
    assert_non_null(mkdtemp(dir));
    assert_true(mc_test_dir_count < MC_TEST_DIRS_MAX && strlen(dir) < sizeof mc_test_dirs[0]);
    if (mc_test_dir_count == 0) {
        atexit(mc_test_remove_dirs);
    }
    strcpy(mc_test_dirs[mc_test_dir_count++], dir);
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
