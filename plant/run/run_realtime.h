/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl run --realtime` (docs/real-time.md): the pieces shared by the in-process run and the
 * two processes. Each side writes its part (timing_plant.json by the plant, timing_fsw.json
 * by the FSW); when both are done edl flies the same scenario in lockstep (inproc) into
 * DIR/lockstep_reference, merges the parts with the host facts and the difference of the
 * final states (real time minus lockstep) into DIR/timing.json, and prints that difference.
 */
#ifndef EDL_RUN_REALTIME_H
#define EDL_RUN_REALTIME_H

#include "cli_rt.h"
#include "fsw_app.h"
#include "lockstep_rt.h"
#include "plant_run.h"
#include "rt_knobs.h"

#define RUN_TIMING_PLANT_FILE "timing_plant.json"
#define RUN_TIMING_FSW_FILE   "timing_fsw.json"

/* DIR/timing_plant.json: {"knobs": {...}, "plant": {...}}. 0 or -1. */
int run_write_plant_timing(const char *out_dir, const rt_knobs_report_t *knobs,
                           const lockstep_rt_t *rt);

/* In-process real time: the FSW on its own thread (own timer), the plant paced on this one;
 * the timing parts go to out_dir. Knobs apply to the process. 0 ran (res says how), -1 could
 * not start. */
int inproc_run_realtime(const plant_setup_t *ps, const plant_run_options_t *opt, const cli_rt_t *rt,
                        const char *out_dir, plant_result_t *res, fsw_app_result_t *fsw_res);

/* After a real-time run: the lockstep reference, timing.json, the difference printed.
 * 0, or -1 (message printed). */
int run_realtime_finish(const char *scenario, const char *out_dir, const char *transport);

#endif
