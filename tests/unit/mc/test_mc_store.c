/* SPDX-License-Identifier: Apache-2.0
 *
 * Campaign directories (plant/mc/mc_store.h): records appended in index order only; a resume
 * cuts a torn row or trajectory back to the trials both files hold whole (as after a kill
 * -9), so appending again gives the files an uninterrupted campaign would have; another
 * campaign, a campaign without --resume and a folder of other files are refused.
 */
#define _POSIX_C_SOURCE 200809L

#include <fcntl.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "mc_store.h"
#include "mc_test_files.h"

#define HEADER "index,seed,status,stop_reason,message\n"

static mc_store_info_t info_for(const char *dir, const char *hash)
{
    mc_store_info_t in = {{0}, {0}, "s.yaml", "d.yaml", 1u, 10u, 0u, 10u, HEADER};
    snprintf(in.dir, sizeof in.dir, "%s", dir);
    snprintf(in.config_hash, sizeof in.config_hash, "%s", hash);
    return in;
}

static mc_record_t *record(uint32_t index)
{
    static mc_record_t r; /* tests only: one at a time */
    memset(&r, 0, sizeof r);
    r.index = index;
    r.row_len = (uint32_t)snprintf(r.row, sizeof r.row, "%u,%u,completed,stop,row %u\n", index,
                                   100u + index, index);
    for (size_t i = 0u; i < MC_TRAJ_RECORD_BYTES; i++) {
        r.traj[i] = (uint8_t)(index + i);
    }
    return &r;
}

static off_t size_of(const char *dir, const char *name)
{
    char path[256];
    struct stat st;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    assert_int_equal(stat(path, &st), 0);
    return st.st_size;
}

static void append_raw(const char *dir, const char *name, const void *bytes, size_t n)
{
    char path[256];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    int fd = open(path, O_WRONLY | O_APPEND);
    assert_true(fd >= 0);
    assert_int_equal(write(fd, bytes, n), (ssize_t)n);
    close(fd);
}

static void fill(const char *dir, uint32_t from, uint32_t to, bool resume)
{
    mc_store_t s;
    char err[512];
    mc_store_info_t in = info_for(dir, "12345678");
    if (mc_store_open(&s, &in, resume, err, sizeof err) != 0) {
        fail_msg("%s", err);
    }
    assert_int_equal(s.done, from);
    for (uint32_t i = from; i < to; i++) {
        assert_int_equal(mc_store_append(&s, record(i), err, sizeof err), 0);
    }
    mc_store_close(&s);
}

static void test_resume_after_a_torn_trial(void **state)
{
    (void)state;
    char whole[64], torn[64];
    mc_test_dir(whole, sizeof whole);
    mc_test_dir(torn, sizeof torn);
    fill(whole, 0u, 6u, false);
    fill(torn, 0u, 4u, false);
    /* a kill between the two writes of trial 4 (its trajectory whole, no row), then a torn
     * half row of trial 5 and a partial trajectory */
    append_raw(torn, "traj.bin", record(4u)->traj, MC_TRAJ_RECORD_BYTES);
    append_raw(torn, "trials.csv", "5,105,compl", 11u);
    append_raw(torn, "traj.bin", record(5u)->traj, 100u);
    fill(torn, 4u, 6u, true);
    assert_int_equal(size_of(torn, "trials.csv"), size_of(whole, "trials.csv"));
    assert_int_equal(size_of(torn, "traj.bin"), size_of(whole, "traj.bin"));
    assert_int_equal(size_of(whole, "traj.bin"), MC_TRAJ_HEADER_BYTES + 6 * MC_TRAJ_RECORD_BYTES);
    char cmd[512];
    snprintf(cmd, sizeof cmd,
             "cmp -s %s/trials.csv %s/trials.csv && cmp -s %s/traj.bin %s/traj.bin", whole, torn,
             whole, torn);
    assert_int_equal(system(cmd), 0);
}

static void test_refusals(void **state)
{
    (void)state;
    char dir[64], path[256], err[512];
    mc_test_dir(dir, sizeof dir);
    fill(dir, 0u, 2u, false);
    mc_store_t s;
    mc_store_info_t other = info_for(dir, "87654321");
    assert_int_equal(mc_store_open(&s, &other, true, err, sizeof err), -1);
    assert_non_null(
        strstr(err, "holds another campaign (config hash 12345678, this one 87654321)"));
    mc_store_info_t same = info_for(dir, "12345678");
    assert_int_equal(mc_store_open(&s, &same, false, err, sizeof err), -1);
    assert_non_null(strstr(err, "already holds this campaign: --resume"));
    assert_int_equal(mc_store_open(&s, &same, true, err, sizeof err), 0);
    assert_int_equal(mc_store_append(&s, record(3u), err, sizeof err), -1); /* 2 belongs here */
    assert_non_null(strstr(err, "trial 3 arrived where trial 2 belongs"));
    mc_store_close(&s);
    char other_dir[64];
    mc_test_dir(other_dir, sizeof other_dir);
    mc_test_file(other_dir, "notes.txt", "mine\n", path, sizeof path);
    mc_store_info_t in = info_for(other_dir, "12345678");
    assert_int_equal(mc_store_open(&s, &in, false, err, sizeof err), -1);
    assert_non_null(strstr(err, "not empty and holds no campaign"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_resume_after_a_torn_trial),
        cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
