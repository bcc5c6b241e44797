/* SPDX-License-Identifier: Apache-2.0
 *
 * The plant application: turns a validated scenario into models (plant_setup), then flies the
 * lockstep run over a bus, writing trajectory.csv, fsw.csv and summary.json (plant_run;
 * DESIGN §3, §9). Setup does every check that can fail on bad input before anything is
 * written, so bad input leaves no output behind.
 */
#ifndef EDL_PLANT_APP_H
#define EDL_PLANT_APP_H

#include <signal.h>
#include <stdbool.h>
#include <stdint.h>

#include "aero.h"
#include "atmos.h"
#include "bus.h"
#include "dynamics.h"
#include "fsw_config.h"
#include "lockstep.h"
#include "lockstep_rt.h"
#include "planet.h"
#include "scenario.h"

typedef struct {
    scenario_t scenario;
    planet_t planet;
    atmos_model_t atmos;
    atmos_pert_t atmos_pert; /* restarted from the seed by every plant_run */
    aero_model_t aero;
    aero_db_t aero_db; /* vehicle.aero is a database: the model aero points at */
    dyn_env_t env;
    dyn_state_t initial;
    fsw_config_t fsw_config;
    uint8_t fsw_table[FSW_CONFIG_IMAGE_MAX];
    size_t fsw_table_len;
} plant_setup_t;

/* 0 ok; -1 with a message (bad input: the driver exits 2). */
int plant_setup(plant_setup_t *ps, const scenario_t *scn, const char *data_dir, char *err,
                size_t err_len);

typedef struct {
    const char *out_dir;
    const char *transport_name; /* for the summary */
    uint32_t run_id;
    lockstep_timing_t timing;
    bool progress;                            /* print progress to stderr (a terminal) */
    const volatile sig_atomic_t *interrupted; /* set by a signal handler: stop cleanly (or NULL) */
    lockstep_rt_t *realtime; /* real-time mode: paced frames, stats kept here; NULL: lockstep */
} plant_run_options_t;

typedef struct {
    int exit_code; /* 0 completed, 1 failed */
    char stop_reason[32];
    char message[320];
    uint32_t frames;
    uint64_t plant_steps;
    double sim_time_s;
    double wall_time_s;
    double peak_sensed_accel_g, peak_heat_rate_wm2, peak_dynamic_pressure_pa;
    double final_altitude_m, final_velocity_mps, final_mach;
    double propellant_used_kg;
} plant_result_t;

void plant_run(plant_setup_t *ps, bus_t *bus, const plant_run_options_t *opt, plant_result_t *res);

#endif
