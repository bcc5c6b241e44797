/* SPDX-License-Identifier: Apache-2.0
 *
 * In-process lockstep run (see inproc_run.h).
 */
#include "inproc_run.h"

typedef struct {
    fsw_app_t app;
    fsw_app_result_t result;
} fsw_side_t;

/* Serves the FSW end of the in-process bus until it has nothing left to do. */
static void fsw_pump(void *ctx)
{
    fsw_side_t *fsw = ctx;
    while (fsw_app_poll(&fsw->app, 0, &fsw->result) == FSW_APP_BUSY) {
    }
}

int inproc_run(const plant_setup_t *ps, plant_run_options_t *opt, plant_result_t *res,
               fsw_app_result_t *fsw_res)
{
    static fsw_side_t fsw; /* one run at a time per process */
    bus_t *plant_end = NULL, *fsw_end = NULL;
    if (bus_inproc_open_pair(&plant_end, &fsw_end) != BUS_OK) {
        return -1;
    }
    fsw_app_init(&fsw.app, fsw_end, 0u, &fsw.result);
    (void)bus_inproc_set_pump(plant_end, fsw_pump, &fsw);
    opt->transport_name = "inproc";
    plant_run(ps, plant_end, opt, res);
    fsw_pump(&fsw); /* lets the FSW see the Stop */
    bus_close(plant_end);
    bus_close(fsw_end);
    *fsw_res = fsw.result;
    return 0;
}
