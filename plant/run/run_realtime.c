/* SPDX-License-Identifier: Apache-2.0
 *
 * Real-time runs: parts, in-process threads, the lockstep reference and timing.json (see
 * run_realtime.h).
 */
#define _POSIX_C_SOURCE 200809L

#include "run_realtime.h"

#include <cjson/cJSON.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fsw_app_rt.h"
#include "inproc_run.h"
#include "rt_report.h"
#include "run_common.h"

#define PATH_LEN 1024

int run_write_plant_timing(const char *out_dir, const rt_knobs_report_t *knobs,
                           const lockstep_rt_t *rt)
{
    char path[PATH_LEN];
    snprintf(path, sizeof path, "%s/%s", out_dir, RUN_TIMING_PLANT_FILE);
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        return -1;
    }
    fputs("{\"knobs\": ", f);
    rt_knobs_json(knobs, f);
    fputs(",\n \"plant\": ", f);
    lockstep_rt_json(rt, f);
    fputs("}\n", f);
    return fclose(f) == 0 ? 0 : -1;
}

typedef struct {
    bus_t *bus;
    fsw_app_t app;
    fsw_rt_options_t ro;
    fsw_app_result_t res;
    fsw_rt_t rt;
} fsw_thread_t;

static void *fsw_thread(void *arg)
{
    fsw_thread_t *t = arg;
    fsw_app_options_t opt = {0u, 30000000000LL, 10000000000LL};
    fsw_app_run_realtime(&t->app, t->bus, &opt, &t->ro, &t->res, &t->rt);
    return NULL;
}

/* Both sides of an in-process real-time run: large (timing histograms), so allocated. */
typedef struct {
    fsw_thread_t fsw;
    lockstep_rt_t plant;
} realtime_sides_t;

/* Flies the run with the FSW on a thread; -1 if the bus or the thread could not start. */
static int fly_realtime(const plant_setup_t *ps, const plant_run_options_t *opt, const cli_rt_t *rt,
                        realtime_sides_t *sides, plant_result_t *res)
{
    bus_t *plant_end = NULL, *fsw_end = NULL;
    if (bus_inproc_open_pair(&plant_end, &fsw_end) != BUS_OK) {
        return -1;
    }
    sides->fsw.bus = fsw_end;
    sides->fsw.ro.policy = rt->catch_up > 0u ? RT_POLICY_CATCH_UP : RT_POLICY_SKIP;
    sides->fsw.ro.max_catch_up = rt->catch_up;
    pthread_t thread;
    if (pthread_create(&thread, NULL, fsw_thread, &sides->fsw) != 0) {
        bus_close(plant_end);
        bus_close(fsw_end);
        return -1;
    }
    plant_run_options_t paced = *opt;
    paced.transport_name = "inproc";
    paced.realtime = &sides->plant;
    plant_run(ps, plant_end, &paced, res);
    pthread_join(thread, NULL);
    bus_close(plant_end);
    bus_close(fsw_end);
    return 0;
}

int inproc_run_realtime(const plant_setup_t *ps, const plant_run_options_t *opt, const cli_rt_t *rt,
                        const char *out_dir, plant_result_t *res, fsw_app_result_t *fsw_res)
{
    rt_knobs_report_t knobs;
    if (cli_rt_apply(rt, "edl", &knobs, stderr) != 0) {
        return -1;
    }
    realtime_sides_t *sides = calloc(1u, sizeof *sides);
    if (sides == NULL || fly_realtime(ps, opt, rt, sides, res) != 0) {
        free(sides);
        return -1;
    }
    *fsw_res = sides->fsw.res;
    char path[PATH_LEN];
    snprintf(path, sizeof path, "%s/%s", out_dir, RUN_TIMING_FSW_FILE);
    bool ok = run_write_plant_timing(out_dir, &knobs, &sides->plant) == 0 &&
              (sides->fsw.rt.app == NULL || fsw_rt_write_timing(path, &knobs, &sides->fsw.rt) == 0);
    free(sides);
    return ok ? 0 : -1;
}

static cJSON *read_json(const char *path)
{
    enum { JSON_MAX = 1 << 20 };
    char *buf = malloc(JSON_MAX);
    FILE *f = buf != NULL ? fopen(path, "rb") : NULL;
    cJSON *json = NULL;
    if (f != NULL) {
        size_t n = fread(buf, 1u, JSON_MAX - 1u, f);
        fclose(f);
        buf[n] = '\0';
        json = cJSON_Parse(buf);
    }
    free(buf);
    return json;
}

/* Flies the scenario in lockstep (inproc) into DIR/lockstep_reference. 0 or -1. */
static int lockstep_reference(const char *scenario, const char *ref_dir)
{
    int rc;
    run_loaded_t *l = run_load_new(scenario, &rc);
    if (l == NULL) {
        return -1;
    }
    run_files_t files;
    plant_run_options_t opt = {.sink = run_sink_files(&files, ref_dir),
                               .transport_name = "inproc",
                               .run_id = run_new_id(),
                               .timing = run_default_timing()};
    plant_result_t res;
    fsw_app_result_t fsw;
    rc = inproc_run(&l->ps, &opt, &res, &fsw) == 0 && res.exit_code == 0 ? 0 : -1;
    free(l);
    return rc;
}

/* {"field": realtime - lockstep, ...} over the numbers of summary.json "final". */
static cJSON *final_difference(const cJSON *rt_summary, const cJSON *ls_summary)
{
    static const char *const FIELDS[] = {"time_s",       "altitude_m",    "velocity_mps",
                                         "latitude_deg", "longitude_deg", "fpa_deg",
                                         "azimuth_deg",  "bank_deg",      "heat_load_jm2"};
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(rt_summary, "final");
    const cJSON *b = cJSON_GetObjectItemCaseSensitive(ls_summary, "final");
    cJSON *d = cJSON_CreateObject();
    for (size_t i = 0u; i < sizeof FIELDS / sizeof FIELDS[0]; i++) {
        const cJSON *x = cJSON_GetObjectItemCaseSensitive(a, FIELDS[i]);
        const cJSON *y = cJSON_GetObjectItemCaseSensitive(b, FIELDS[i]);
        if (cJSON_IsNumber(x) && cJSON_IsNumber(y)) {
            cJSON_AddNumberToObject(d, FIELDS[i], x->valuedouble - y->valuedouble);
        }
    }
    return d;
}

static cJSON *host_json(void)
{
    rt_host_info_t h;
    rt_host_info(&h);
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "kernel", h.kernel);
    cJSON_AddNumberToObject(o, "cpus", (double)h.cpus);
    cJSON *load = cJSON_AddArrayToObject(o, "load_average");
    for (int i = 0; i < 3; i++) {
        cJSON_AddItemToArray(load, cJSON_CreateNumber(h.load[i]));
    }
    return o;
}

/* Moves part[key] and part["knobs"] (as key.knobs) into root; NULL part leaves key null. */
static void take_part(cJSON *root, const char *key, cJSON *part)
{
    cJSON *side = part != NULL ? cJSON_DetachItemFromObject(part, key) : NULL;
    cJSON *knobs = part != NULL ? cJSON_DetachItemFromObject(part, "knobs") : NULL;
    if (side != NULL && knobs != NULL) {
        cJSON_AddItemToObject(side, "knobs", knobs);
    } else {
        cJSON_Delete(knobs);
    }
    cJSON_AddItemToObject(root, key, side != NULL ? side : cJSON_CreateNull());
    cJSON_Delete(part);
}

int run_realtime_finish(const char *scenario, const char *out_dir, const char *transport)
{
    char path[PATH_LEN], ref_dir[PATH_LEN - 32];
    snprintf(ref_dir, sizeof ref_dir, "%s/lockstep_reference", out_dir);
    if (lockstep_reference(scenario, ref_dir) != 0) {
        fprintf(stderr, "edl: the lockstep reference run failed\n");
        return -1;
    }
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "mode", "realtime");
    cJSON_AddStringToObject(root, "transport", transport);
    cJSON_AddItemToObject(root, "host", host_json());
    const char *parts[2][2] = {{RUN_TIMING_PLANT_FILE, "plant"}, {RUN_TIMING_FSW_FILE, "fsw"}};
    for (int i = 0; i < 2; i++) {
        snprintf(path, sizeof path, "%s/%s", out_dir, parts[i][0]);
        take_part(root, parts[i][1], read_json(path));
        remove(path);
    }
    snprintf(path, sizeof path, "%s/summary.json", out_dir);
    cJSON *rt_sum = read_json(path);
    snprintf(path, sizeof path, "%s/summary.json", ref_dir);
    cJSON *ls_sum = read_json(path);
    cJSON *diff = final_difference(rt_sum, ls_sum);
    cJSON_AddStringToObject(diff, "reference", "lockstep_reference/summary.json");
    cJSON_AddItemToObject(root, "realtime_minus_lockstep", diff);
    cJSON_Delete(rt_sum);
    cJSON_Delete(ls_sum);
    char *text = cJSON_Print(root);
    snprintf(path, sizeof path, "%s/timing.json", out_dir);
    FILE *f = fopen(path, "w");
    int rc = f != NULL && text != NULL && fputs(text, f) >= 0 ? 0 : -1;
    if (f != NULL && fclose(f) != 0) {
        rc = -1;
    }
    const cJSON *alt = cJSON_GetObjectItemCaseSensitive(diff, "altitude_m");
    const cJSON *vel = cJSON_GetObjectItemCaseSensitive(diff, "velocity_mps");
    const cJSON *tim = cJSON_GetObjectItemCaseSensitive(diff, "time_s");
    if (cJSON_IsNumber(alt) && cJSON_IsNumber(vel) && cJSON_IsNumber(tim)) {
        printf("realtime - lockstep at the end: %+.3f s, altitude %+.3f m, velocity %+.4f m/s "
               "(%s)\n",
               tim->valuedouble, alt->valuedouble, vel->valuedouble, path);
    }
    free(text);
    cJSON_Delete(root);
    if (rc != 0) {
        fprintf(stderr, "edl: cannot write %s\n", path);
    }
    return rc;
}
