/* SPDX-License-Identifier: Apache-2.0
 *
 * Campaign orchestration (see mc_campaign.h).
 */
#define _POSIX_C_SOURCE 200809L

#include "mc_campaign.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mc_runner.h"
#include "mc_stats.h"
#include "mc_trial.h"

#define DEFAULT_SEED      1u
#define PROGRESS_PERIOD_S 0.5

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Every success criterion names a column of the nominal run. */
static bool criteria_known(const mc_campaign_t *c, char *err, size_t len)
{
    size_t used = 0u;
    for (size_t k = 0u; k < c->spec.n_success; k++) {
        if (mc_column_index(&c->cols, c->spec.success[k].metric) < 0 && used < len) {
            int w = snprintf(err + used, len - used,
                             "%s: success: '%s': %s is not a metric of the nominal run (see its "
                             "summary.json)\n",
                             c->spec.path, c->spec.success[k].text, c->spec.success[k].metric);
            used += w > 0 ? (size_t)w : 0u;
        }
    }
    return used == 0u;
}

/* The nominal run: the scenario as written must fly, and its metrics name the columns. */
static mc_status_t fly_nominal(mc_campaign_t *c, char *err, size_t len)
{
    mc_worker_t *w = mc_worker_new();
    mc_result_t *r = calloc(1u, sizeof *r);
    cJSON *summary = NULL;
    mc_status_t st = MC_FAILED;
    if (w == NULL || r == NULL || mc_trial_fly(w, &c->ctx, 0u, true, r, &summary) != 0) {
        snprintf(err, len, "out of memory flying the nominal run");
    } else if (strcmp(r->status, "error") == 0) {
        snprintf(err, len, "%s\n", r->message);
        st = MC_BAD_INPUT;
    } else {
        mc_columns_from_summary(summary, &c->cols);
        const cJSON *name = cJSON_GetObjectItemCaseSensitive(summary, "scenario");
        snprintf(c->name, sizeof c->name, "%s", cJSON_IsString(name) ? name->valuestring : "run");
        st = criteria_known(c, err, len) ? MC_OK : MC_BAD_INPUT;
    }
    cJSON_Delete(summary);
    free(r);
    mc_worker_free(w);
    return st;
}

static mc_status_t check_range(mc_campaign_t *c, char *err, size_t len)
{
    const mc_options_t *o = &c->opt;
    c->first = o->have_range ? o->first : 0u;
    c->end = o->have_range ? o->end : c->trials;
    if (c->first >= c->end || c->end > c->trials) {
        snprintf(err, len, "--trial-range %u:%u: must lie in 0:%u with A < B\n", c->first, c->end,
                 c->trials);
        return MC_BAD_INPUT;
    }
    return MC_OK;
}

mc_status_t mc_campaign_prepare(mc_campaign_t *c, const mc_options_t *o, char *err, size_t len)
{
    memset(c, 0, sizeof *c);
    c->opt = *o;
    if (scenario_source_read(o->scenario, &c->src, err, len) != 0) {
        strncat(err, "\n", len - strlen(err) - 1u);
        return MC_BAD_INPUT;
    }
    scenario_errors_t errs;
    if (mc_spec_load(o->dispersions, &c->src, &c->spec, &errs) != 0) {
        snprintf(err, len, "%s", errs.text);
        return MC_BAD_INPUT;
    }
    c->trials = o->have_trials ? o->trials : c->spec.trials;
    c->seed = o->have_seed ? o->seed : c->spec.have_seed ? c->spec.seed : DEFAULT_SEED;
    if (!o->have_trials && !c->spec.have_trials) {
        snprintf(err, len, "no trial count: give --trials N (or trials: in %s)\n", o->dispersions);
        return MC_BAD_INPUT;
    }
    if (check_range(c, err, len) != MC_OK) {
        return MC_BAD_INPUT;
    }
    c->ctx = (mc_context_t){&c->src, &c->spec, c->seed, o->data_dir, &c->cols, o->interrupted};
    mc_status_t st = fly_nominal(c, err, len);
    if (st != MC_OK) {
        return st;
    }
    mc_config_hash(c->src.digest_crc32, c->spec.digest_crc32, c->seed, c->config_hash);
    if (mc_header(&c->spec, &c->cols, c->header, sizeof c->header) == 0u) {
        snprintf(err, len, "the trials.csv header is longer than %d bytes\n", MC_ROW_MAX);
        return MC_BAD_INPUT;
    }
    return MC_OK;
}

mc_store_info_t mc_campaign_store_info(const mc_campaign_t *c, const char *dir)
{
    mc_store_info_t in = {{0},       {0},      c->opt.scenario, c->opt.dispersions, c->seed,
                          c->trials, c->first, c->end,          c->header};
    snprintf(in.dir, sizeof in.dir, "%s", dir);
    memcpy(in.config_hash, c->config_hash, sizeof in.config_hash);
    return in;
}

int mc_campaign_stats(const mc_campaign_t *c, const char *dir, char *err, size_t len)
{
    mc_stats_input_t in = {dir, &c->spec, c->opt.scenario, c->config_hash, c->seed, c->trials};
    return mc_stats_write(&in, err, len);
}

typedef struct {
    double start_s, last_s;
    uint32_t at_start, failed;
} progress_t;

static void show_progress(const mc_campaign_t *c, progress_t *p, uint32_t done, bool last)
{
    double t = now_s();
    if (!c->opt.progress || (!last && t - p->last_s < PROGRESS_PERIOD_S)) {
        return;
    }
    p->last_s = t;
    uint32_t total = c->end - c->first, flown = done - p->at_start;
    double rate = flown > 0u ? flown / (t - p->start_s) : 0.0;
    double eta = rate > 0.0 ? (total - done) / rate : 0.0;
    fprintf(stderr, "\r[mc] %u/%u trials (%.1f %%), %.1f trials/s, ETA %.0f s, %u not completed ",
            done, total, 100.0 * done / total, rate, eta, p->failed);
    if (last) {
        fputc('\n', stderr);
    }
}

mc_status_t mc_campaign_run(mc_campaign_t *c, char *err, size_t len)
{
    mc_store_t store;
    mc_store_info_t info = mc_campaign_store_info(c, c->opt.out_dir);
    if (mc_store_open(&store, &info, c->opt.resume, err, len) != 0) {
        return MC_FAILED;
    }
    progress_t prog = {now_s(), 0.0, store.done, 0u};
    mc_runner_t *r = mc_runner_start(&c->ctx, c->first + store.done, 1u, c->end, c->opt.jobs);
    mc_record_t *rec = malloc(sizeof *rec);
    int got = r != NULL && rec != NULL ? 1 : -1;
    if (got < 0) {
        snprintf(err, len, "cannot start the trial workers (out of memory or threads)");
    }
    while (got == 1 && (got = mc_runner_next(r, rec, err, len)) == 1) {
        if (mc_store_append(&store, rec, err, len) != 0) {
            got = -1;
            break;
        }
        prog.failed += rec->completed ? 0u : 1u;
        show_progress(c, &prog, store.done, false);
    }
    mc_runner_stop(r);
    free(rec);
    bool complete = store.done == c->end - c->first;
    show_progress(c, &prog, store.done, true);
    mc_store_close(&store);
    if (got < 0 || !complete) {
        if (got == 0) {
            snprintf(err, len, "interrupted after %u of %u trials: --resume to go on", store.done,
                     c->end - c->first);
        }
        return MC_FAILED;
    }
    return mc_campaign_stats(c, c->opt.out_dir, err, len) == 0 ? MC_OK : MC_FAILED;
}

void mc_campaign_free(mc_campaign_t *c)
{
    scenario_source_free(&c->src);
}
