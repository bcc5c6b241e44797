/* SPDX-License-Identifier: Apache-2.0
 *
 * The parallel trial runner (see mc_runner.h): a window of W slots, slot k % W for the k-th
 * trial of the sequence; a worker takes the next trial only while it lies inside the window
 * that starts at the caller's next record.
 */
#include "mc_runner.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef enum { SLOT_EMPTY = 0, SLOT_READY, SLOT_FAILED, SLOT_CUT } slot_state_t;

typedef struct {
    slot_state_t state;
    mc_record_t rec;
} slot_t;

typedef struct worker worker_t;

struct mc_runner {
    mc_context_t ctx;
    uint32_t first, step, count; /* the k-th trial is first + k step, k < count */
    uint32_t jobs, window;
    pthread_mutex_t lock;
    pthread_cond_t changed;
    uint32_t next_start; /* k of the next trial to fly */
    uint32_t next_take;  /* k of the next record for the caller */
    bool stopping;
    char error[256];
    slot_t *slots;
    worker_t *workers;
    uint32_t started; /* threads running */
};

struct worker {
    mc_runner_t *r;
    pthread_t thread;
    mc_worker_t *w;
    mc_result_t result;
    mc_record_t rec;
};

/* The next k to fly, or count when there is none (or the runner stops). */
static uint32_t claim(mc_runner_t *r)
{
    pthread_mutex_lock(&r->lock);
    while (!r->stopping && r->next_start < r->count && r->next_start >= r->next_take + r->window) {
        pthread_cond_wait(&r->changed, &r->lock);
    }
    uint32_t k = r->stopping ? r->count : r->next_start;
    if (k < r->count) {
        r->next_start++;
    }
    pthread_mutex_unlock(&r->lock);
    return k;
}

static void deposit(mc_runner_t *r, uint32_t k, slot_state_t state, const mc_record_t *rec,
                    const char *error)
{
    pthread_mutex_lock(&r->lock);
    slot_t *s = &r->slots[k % r->window];
    if (rec != NULL) {
        s->rec = *rec;
    }
    s->state = state;
    if (error != NULL && r->error[0] == '\0') {
        snprintf(r->error, sizeof r->error, "%s", error);
    }
    pthread_cond_broadcast(&r->changed);
    pthread_mutex_unlock(&r->lock);
}

static bool cut_short(const mc_runner_t *r, const mc_result_t *res)
{
    return r->ctx.interrupted != NULL && *r->ctx.interrupted &&
           strcmp(res->stop_reason, "interrupted") == 0;
}

static void *work(void *arg)
{
    worker_t *wk = arg;
    mc_runner_t *r = wk->r;
    for (uint32_t k = claim(r); k < r->count; k = claim(r)) {
        uint32_t index = r->first + k * r->step;
        if (mc_trial_fly(wk->w, &r->ctx, index, false, &wk->result, NULL) != 0) {
            deposit(r, k, SLOT_FAILED, NULL, "out of memory flying a trial");
        } else if (cut_short(r, &wk->result)) {
            deposit(r, k, SLOT_CUT, NULL, NULL);
        } else if (mc_record_make(r->ctx.spec, r->ctx.cols, &wk->result, &wk->rec) != 0) {
            deposit(r, k, SLOT_FAILED, NULL, "a trials.csv row longer than 16 KiB");
        } else {
            deposit(r, k, SLOT_READY, &wk->rec, NULL);
        }
    }
    return NULL;
}

mc_runner_t *mc_runner_start(const mc_context_t *ctx, uint32_t first, uint32_t step, uint32_t end,
                             uint32_t jobs)
{
    mc_runner_t *r = calloc(1u, sizeof *r);
    if (r == NULL) {
        return NULL;
    }
    r->ctx = *ctx;
    r->first = first;
    r->step = step > 0u ? step : 1u;
    r->count = end > first ? (end - first + r->step - 1u) / r->step : 0u;
    r->jobs = jobs < 1u ? 1u : jobs > MC_JOBS_MAX ? MC_JOBS_MAX : jobs;
    r->window = 2u * r->jobs;
    pthread_mutex_init(&r->lock, NULL);
    pthread_cond_init(&r->changed, NULL);
    r->slots = calloc(r->window, sizeof *r->slots);
    r->workers = calloc(r->jobs, sizeof *r->workers);
    bool ok = r->slots != NULL && r->workers != NULL;
    for (uint32_t i = 0u; ok && i < r->jobs; i++) {
        worker_t *wk = &r->workers[i];
        wk->r = r;
        wk->w = mc_worker_new();
        ok = wk->w != NULL && pthread_create(&wk->thread, NULL, work, wk) == 0;
        r->started += ok ? 1u : 0u;
    }
    if (!ok) {
        mc_runner_stop(r);
        return NULL;
    }
    return r;
}

int mc_runner_next(mc_runner_t *r, mc_record_t *out, char *message, size_t len)
{
    pthread_mutex_lock(&r->lock);
    if (r->next_take >= r->count) {
        pthread_mutex_unlock(&r->lock);
        return 0;
    }
    slot_t *s = &r->slots[r->next_take % r->window];
    while (s->state == SLOT_EMPTY) {
        pthread_cond_wait(&r->changed, &r->lock);
    }
    int rc = s->state == SLOT_READY ? 1 : s->state == SLOT_CUT ? 0 : -1;
    if (rc == 1) {
        *out = s->rec;
        s->state = SLOT_EMPTY;
        r->next_take++;
        pthread_cond_broadcast(&r->changed);
    } else {
        snprintf(message, len, "%s", rc < 0 ? r->error : "interrupted");
        r->stopping = true;
        pthread_cond_broadcast(&r->changed);
    }
    pthread_mutex_unlock(&r->lock);
    return rc;
}

void mc_runner_stop(mc_runner_t *r)
{
    if (r == NULL) {
        return;
    }
    pthread_mutex_lock(&r->lock);
    r->stopping = true;
    pthread_cond_broadcast(&r->changed);
    pthread_mutex_unlock(&r->lock);
    for (uint32_t i = 0u; r->workers != NULL && i < r->jobs; i++) {
        if (i < r->started) {
            pthread_join(r->workers[i].thread, NULL);
        }
        mc_worker_free(r->workers[i].w);
    }
    pthread_mutex_destroy(&r->lock);
    pthread_cond_destroy(&r->changed);
    free(r->workers);
    free(r->slots);
    free(r);
}
