/* SPDX-License-Identifier: Apache-2.0
 *
 * Shared by the atmosphere tests that check a shipped data/atmos/<body>_mean.txt against its
 * generator (plant/atmos/atmos_profile_gen.c, linked in): regenerate into a temporary file and
 * compare byte for byte, naming the first differing byte and line.
 */
#ifndef EDL_TESTS_ATMOS_GEN_TEST_UTIL_H
#define EDL_TESTS_ATMOS_GEN_TEST_UTIL_H

#include "atmos_profile_gen.h"
#include "atmos_test_util.h"

static inline void assert_file_matches_generator(const char *body)
{
    char path[1024];
    (void)snprintf(path, sizeof path, "%s/atmos/%s_mean.txt", atmos_test_data_dir(), body);
    const gen_body_t *b = gen_atmos_find(body);
    assert_non_null(b);
    FILE *gen = tmpfile();
    assert_non_null(gen);
    assert_int_equal(gen_atmos_write(b, gen, stderr), 0);
    rewind(gen);
    FILE *shipped = fopen(path, "rb");
    assert_non_null(shipped);
    long offset = 0;
    long line = 1;
    int a, c;
    do {
        a = fgetc(gen);
        c = fgetc(shipped);
        if (a != c) {
            print_error("%s differs from the generator at byte %ld (line %ld): regenerate with "
                        "edl-gen-atmos %s > data/atmos/%s_mean.txt\n",
                        path, offset, line, body, body);
            fail();
        }
        line += (a == '\n');
        offset++;
    } while (a != EOF);
    assert_true(line > 100);
    assert_int_equal(fclose(shipped), 0);
    assert_int_equal(fclose(gen), 0);
}

#endif /* EDL_TESTS_ATMOS_GEN_TEST_UTIL_H */
