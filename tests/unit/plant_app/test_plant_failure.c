/* SPDX-License-Identifier: Apache-2.0
 *
 * A run that fails mid-way (docs/design.md §3.3, §9): the FSW answers frames 0..49 and then goes
 * silent. The plant must stop within its bounded re-sends, exit 1, and leave complete
 * outputs: trajectory.csv up to the last frame flown and a summary.json with status
 * "failed", the reason and a message naming the transport and the frame.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "fsw_app.h"
#include "plant_run.h"

#define FRAMES_ANSWERED 50u

typedef struct {
    fsw_app_t app;
    fsw_app_result_t result;
} fsw_side_t;

/* Serves the FSW until it has answered FRAMES_ANSWERED frames, then nothing more. */
static void pump_until_silent(void *ctx)
{
    fsw_side_t *fsw = ctx;
    while (fsw->result.frames < FRAMES_ANSWERED &&
           fsw_app_poll(&fsw->app, 0, &fsw->result) == FSW_APP_BUSY) {
    }
}

static char *read_file(const char *path)
{
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    static char text[1 << 20];
    size_t n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
    return text;
}

static void test_silent_fsw_leaves_complete_outputs(void **state)
{
    (void)state;
    static scenario_t scn;
    static scenario_errors_t errs;
    static plant_setup_t ps;
    static fsw_side_t fsw;
    char err[512];
    assert_int_equal(scenario_load(EDL_SOURCE_DIR "/scenarios/mer_ballistic.yaml", &scn, &errs), 0);
    assert_int_equal(plant_setup(&ps, &scn, EDL_SOURCE_DIR "/data", err, sizeof err), 0);
    bus_t *plant_end, *fsw_end;
    assert_int_equal(bus_inproc_open_pair(&plant_end, &fsw_end), BUS_OK);
    fsw_app_init(&fsw.app, fsw_end, 0u, &fsw.result);
    assert_int_equal(bus_inproc_set_pump(plant_end, pump_until_silent, &fsw), BUS_OK);
    char out_dir[] = "/tmp/edl_test_failure_XXXXXX";
    assert_non_null(mkdtemp(out_dir));
    /* Short timeouts: with the pump, a missing answer is known at once anyway. */
    run_files_t files;
    plant_run_options_t opt = {.sink = run_sink_files(&files, out_dir),
                               .transport_name = "inproc",
                               .run_id = 77u,
                               .timing = {10000000LL, 2u, 100000000LL}};
    plant_result_t res;
    plant_run(&ps, plant_end, &opt, &res);
    bus_close(plant_end);
    bus_close(fsw_end);

    assert_int_equal(res.exit_code, 1);
    assert_string_equal(res.stop_reason, "fsw_timeout");
    assert_non_null(strstr(res.message, "inproc"));
    assert_non_null(strstr(res.message, "frame 50"));
    assert_int_equal(res.frames, FRAMES_ANSWERED);

    char path[600];
    snprintf(path, sizeof path, "%s/summary.json", out_dir);
    const char *summary = read_file(path);
    assert_non_null(strstr(summary, "\"status\":\t\"failed\""));
    assert_non_null(strstr(summary, "\"stop_reason\":\t\"fsw_timeout\""));
    assert_non_null(strstr(summary, "frame 50"));

    /* 50 frames at 50 Hz flown = 1.0 s; at 10 Hz output that is rows t = 0.0 .. 0.9 s. */
    snprintf(path, sizeof path, "%s/trajectory.csv", out_dir);
    const char *csv = read_file(path);
    int rows = 0;
    for (const char *c = csv; *c != '\0'; c++) {
        rows += *c == '\n';
    }
    assert_int_equal(rows, 1 + 10);
    assert_non_null(strstr(csv, "\n0.9,"));
    assert_int_equal(strncmp(csv, "time_s,altitude_m,", 18), 0);
    const char *names[] = {"summary.json", "trajectory.csv", "fsw.csv"};
    for (size_t i = 0; i < 3; i++) {
        snprintf(path, sizeof path, "%s/%s", out_dir, names[i]);
        remove(path);
    }
    remove(out_dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_silent_fsw_leaves_complete_outputs)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
