/* SPDX-License-Identifier: Apache-2.0
 *
 * summary.json writer (see run_summary.h). cJSON builds the document; the text goes to
 * summary.json.tmp first and is renamed into place, so a reader never sees half a file.
 */
#include "run_summary.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static cJSON *sample_object(const traj_sample_t *s)
{
    cJSON *o = cJSON_CreateObject();
    for (int i = 0; i < TRAJ_COLUMNS; i++) {
        cJSON_AddNumberToObject(o, traj_column_name(i), s->v[i]);
    }
    return o;
}

static void add_peaks(cJSON *root, const run_summary_t *s)
{
    cJSON *p = cJSON_AddObjectToObject(root, "peak");
    cJSON_AddNumberToObject(p, "sensed_accel_g", s->at_peak_accel.v[TRAJ_SENSED_ACCEL_G]);
    cJSON_AddNumberToObject(p, "sensed_accel_time_s", s->at_peak_accel.v[TRAJ_TIME_S]);
    cJSON_AddNumberToObject(p, "sensed_accel_altitude_m", s->at_peak_accel.v[TRAJ_ALTITUDE_M]);
    cJSON_AddNumberToObject(p, "dynamic_pressure_pa", s->at_peak_q.v[TRAJ_DYNAMIC_PRESSURE_PA]);
    cJSON_AddNumberToObject(p, "dynamic_pressure_time_s", s->at_peak_q.v[TRAJ_TIME_S]);
    cJSON_AddNumberToObject(p, "heat_rate_wm2", s->at_peak_heat.v[TRAJ_HEAT_RATE_WM2]);
    cJSON_AddNumberToObject(p, "heat_rate_time_s", s->at_peak_heat.v[TRAJ_TIME_S]);
    cJSON_AddNumberToObject(p, "heat_load_jm2", s->final.v[TRAJ_HEAT_LOAD_JM2]);
}

static void add_events(cJSON *root, const run_summary_t *s)
{
    cJSON *arr = cJSON_AddArrayToObject(root, "events");
    for (size_t i = 0u; i < s->n_events; i++) {
        const traj_sample_t *at = &s->events[i].at;
        cJSON *e = cJSON_CreateObject();
        cJSON_AddStringToObject(e, "name", s->events[i].name);
        cJSON_AddNumberToObject(e, "time_s", at->v[TRAJ_TIME_S]);
        cJSON_AddNumberToObject(e, "altitude_m", at->v[TRAJ_ALTITUDE_M]);
        cJSON_AddNumberToObject(e, "velocity_mps", at->v[TRAJ_VELOCITY_MPS]);
        cJSON_AddNumberToObject(e, "mach", at->v[TRAJ_MACH]);
        cJSON_AddNumberToObject(e, "dynamic_pressure_pa", at->v[TRAJ_DYNAMIC_PRESSURE_PA]);
        cJSON_AddItemToArray(arr, e);
    }
}

static void add_orbit(cJSON *root, const run_summary_t *s)
{
    const orbit_elements_t *o = &s->orbit;
    cJSON *j = cJSON_AddObjectToObject(root, "orbit");
    const double rad_to_deg = 180.0 / 3.14159265358979323846;
    if (isfinite(o->apoapsis_radius_m)) {
        cJSON_AddNumberToObject(j, "apoapsis_alt_m", o->apoapsis_radius_m - s->orbit_ref_radius_m);
    } else {
        cJSON_AddNullToObject(j, "apoapsis_alt_m"); /* hyperbolic: escapes */
    }
    cJSON_AddNumberToObject(j, "periapsis_alt_m", o->periapsis_radius_m - s->orbit_ref_radius_m);
    cJSON_AddNumberToObject(j, "inclination_deg", o->inclination_rad * rad_to_deg);
    cJSON_AddNumberToObject(j, "eccentricity", o->eccentricity);
    cJSON_AddNumberToObject(j, "semi_major_axis_m", o->semi_major_axis_m);
    cJSON_AddNumberToObject(j, "specific_energy_jkg", o->specific_energy_jkg);
}

static void add_counters(cJSON *root, const run_summary_t *s)
{
    cJSON_AddNumberToObject(root, "bank_reversals", s->bank_reversals);
    cJSON_AddNumberToObject(root, "envelope_violations", (double)s->envelope_violations);
    if (s->have_aero_envelope) {
        cJSON *e = cJSON_AddObjectToObject(root, "aero_envelope");
        for (int v = 0; v < AERO_ENV_COUNT; v++) {
            cJSON_AddNumberToObject(e, aero_env_var_name((aero_env_var_t)v),
                                    (double)s->aero_envelope[v]);
        }
    }
    cJSON *l = cJSON_AddObjectToObject(root, "lockstep");
    cJSON_AddNumberToObject(l, "frames", s->frames);
    cJSON_AddNumberToObject(l, "resends", (double)s->counters.resends);
    cJSON_AddNumberToObject(l, "stale_ignored", (double)s->counters.stale_ignored);
    cJSON_AddNumberToObject(l, "foreign_ignored", (double)s->counters.foreign_ignored);
    cJSON_AddNumberToObject(l, "unexpected", (double)s->counters.unexpected);
}

static void add_run(cJSON *root, const run_summary_t *s)
{
    char crc[16];
    snprintf(crc, sizeof crc, "%08x", s->scenario->digest_crc32);
    cJSON *r = cJSON_AddObjectToObject(root, "run");
    cJSON_AddStringToObject(r, "version", EDL_VERSION);
    cJSON_AddStringToObject(r, "scenario_file", s->scenario->source_path);
    cJSON_AddStringToObject(r, "scenario_crc32", crc);
    cJSON_AddStringToObject(r, "transport", s->transport);
    cJSON_AddNumberToObject(r, "run_id", s->run_id);
    cJSON_AddNumberToObject(r, "plant_steps", (double)s->plant_steps);
    cJSON_AddNumberToObject(r, "plant_dt_s", (double)s->scenario->plant.dt_ns * 1e-9);
    cJSON_AddNumberToObject(r, "fsw_frame_hz", s->scenario->fsw.frame_hz);
    cJSON_AddNumberToObject(r, "wall_time_s", s->wall_time_s);
}

static cJSON *build(const run_summary_t *s)
{
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "scenario", s->scenario->name);
    cJSON_AddStringToObject(root, "status", s->completed ? "completed" : "failed");
    cJSON_AddStringToObject(root, "stop_reason", s->stop_reason);
    cJSON_AddStringToObject(root, "message", s->message);
    if (s->have_final) {
        cJSON_AddItemToObject(root, "final", sample_object(&s->final));
        add_peaks(root, s);
    }
    add_events(root, s);
    if (s->have_orbit) {
        add_orbit(root, s);
    }
    add_counters(root, s);
    add_run(root, s);
    return root;
}

int run_summary_write(const char *dir, const run_summary_t *s, char *err, size_t err_len)
{
    char path[640], tmp[660];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    cJSON *root = build(s);
    char *text = cJSON_Print(root);
    cJSON_Delete(root);
    if (text == NULL) {
        snprintf(err, err_len, "%s: out of memory building the summary", path);
        return -1;
    }
    FILE *f = fopen(tmp, "w");
    int ok = f != NULL && fputs(text, f) >= 0 && fputc('\n', f) != EOF;
    ok = (f != NULL && fclose(f) == 0) && ok;
    free(text);
    if (!ok || rename(tmp, path) != 0) {
        snprintf(err, err_len, "%s: cannot write: %s", path, strerror(errno));
        (void)remove(tmp);
        return -1;
    }
    return 0;
}
