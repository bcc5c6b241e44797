/* SPDX-License-Identifier: Apache-2.0
 *
 * The FSW application in real-time mode (see fsw_app_rt.h).
 */
#include "fsw_app_rt.h"

#include <string.h>

#include "rt_report.h"

static void finish(fsw_rt_t *rt, int exit_code, const char *message)
{
    rt->done = true;
    rt->res->exit_code = exit_code;
    snprintf(rt->res->message, sizeof rt->res->message, "%s", message);
}

/* One message of the run: the newest Sensors are kept, Stop ends the run. */
static void take(fsw_rt_t *rt, const bus_msg_t *m)
{
    if (m->type == BUS_MSG_SENSORS) {
        if (m->header.seq >= rt->newest.header.seq || rt->newest.type != BUS_MSG_SENSORS) {
            rt->newest = *m;
        } else {
            rt->res->counters.stale_ignored++;
        }
    } else if (m->type == BUS_MSG_STOP) {
        bool ok = m->body.stop.reason == (uint32_t)BUS_STOP_COMPLETE;
        finish(rt, ok ? 0 : 1,
               ok ? "Stop received (real time)" : "the plant aborted the run (see its summary)");
    } else {
        rt->res->counters.unexpected++; /* late Hello or table segments */
    }
}

static void job_bus_in(void *ctx, uint32_t frame)
{
    fsw_rt_t *rt = ctx;
    fsw_app_t *app = rt->app;
    bus_msg_t m;
    bus_status_t st;
    while (!rt->done && (st = bus_recv(app->bus, &m, 0)) != BUS_E_TIMEOUT) {
        if (st != BUS_OK) {
            finish(rt, 1, bus_strerror(st));
        } else if (lockstep_is_own_run(&m, app->core.run_id, &rt->res->counters)) {
            take(rt, &m);
        }
    }
    uint32_t seq = rt->newest.header.seq;
    int64_t now = app->node.exec.clock.now_ns(app->node.exec.clock.ctx);
    if (rt->have_used && seq == rt->used_seq) {
        rt->counters.stale++;
        if (now - rt->last_fresh_ns > rt->frame_timeout_ns && !rt->done) {
            finish(rt, 1, "plant silent in real time; FSW stops");
        }
    } else {
        rt->counters.fresh++;
        rt->counters.missed += rt->have_used ? seq - rt->used_seq - 1u : seq;
        rt->last_fresh_ns = now;
    }
    rt->counters.late += seq < frame ? 1u : 0u;
    rt->used_seq = seq;
    rt->have_used = true;
    app->node.exec_io.sensors = rt->newest.body.sensors;
}

static void job_bus_out(void *ctx, uint32_t frame)
{
    (void)frame;
    fsw_rt_t *rt = ctx;
    fsw_app_t *app = rt->app;
    if (rt->done) {
        return;
    }
    bus_msg_t m;
    memset(&m, 0, sizeof m);
    m.header = rt->newest.header;
    bus_status_t st = BUS_OK;
    if (app->node.exec_io.telemetry_due) {
        m.type = BUS_MSG_TELEMETRY;
        m.body.telemetry = app->node.exec_io.telemetry;
        st = bus_send(app->bus, &m);
        memset(&m.body, 0, sizeof m.body);
    }
    m.type = BUS_MSG_COMMANDS;
    m.body.commands.cmd = app->node.exec_io.commands;
    m.body.commands.telemetry_follows = app->node.exec_io.telemetry_due ? 1u : 0u;
    if (st == BUS_OK) {
        st = bus_send(app->bus, &m);
    }
    if (st != BUS_OK) {
        finish(rt, 1, bus_strerror(st));
    }
    rt->res->frames++;
}

/* Start-up as in lockstep, until the table is in; then the first Sensors. 0 or -1. */
static int start_up(fsw_rt_t *rt, const fsw_app_options_t *opt)
{
    fsw_app_t *app = rt->app;
    while (!app->core.configured) {
        fsw_app_poll_t p = fsw_app_poll(app, opt->startup_timeout_ns, rt->res);
        if (p != FSW_APP_BUSY) {
            if (p == FSW_APP_IDLE) {
                snprintf(rt->res->message, sizeof rt->res->message,
                         "no plant Hello and table within %.1f s",
                         (double)opt->startup_timeout_ns * 1e-9);
            }
            return -1;
        }
    }
    while (rt->newest.type != BUS_MSG_SENSORS && !rt->done) {
        bus_msg_t m;
        bus_status_t st = bus_recv(app->bus, &m, opt->startup_timeout_ns);
        if (st != BUS_OK) {
            snprintf(rt->res->message, sizeof rt->res->message,
                     "no first Sensors within %.1f s: %s", (double)opt->startup_timeout_ns * 1e-9,
                     bus_strerror(st));
            return -1;
        }
        if (lockstep_is_own_run(&m, app->core.run_id, &rt->res->counters)) {
            take(rt, &m);
        }
    }
    return rt->done ? -1 : 0;
}

void fsw_app_run_realtime(fsw_app_t *app, bus_t *bus, const fsw_app_options_t *opt,
                          const fsw_rt_options_t *ro, fsw_app_result_t *res, fsw_rt_t *rt)
{
    fsw_app_init(app, bus, opt->run_id, res);
    memset(rt, 0, sizeof *rt);
    rt->app = app;
    rt->res = res;
    rt->frame_timeout_ns = opt->frame_timeout_ns;
    bus_status_t peer = bus_wait_peer(bus, opt->startup_timeout_ns);
    if (peer != BUS_OK) {
        snprintf(res->message, sizeof res->message, "%s: no plant appeared within %.1f s: %s",
                 bus_transport_name(bus), (double)opt->startup_timeout_ns * 1e-9,
                 bus_strerror(peer));
        return;
    }
    if (start_up(rt, opt) != 0) {
        return;
    }
    rt_clock_t mono = rt_monotonic_clock();
    fsw_exec_hooks_t hooks = {job_bus_in, job_bus_out, rt};
    if (fsw_exec_init(&app->node.exec, &mono, &app->node.exec_io, &app->node.partition, ro->policy,
                      ro->max_catch_up, &hooks) != 0) {
        snprintf(res->message, sizeof res->message, "the executive refused the table's rates");
        return;
    }
    int64_t first = mono.now_ns(mono.ctx);
    rt->last_fresh_ns = first;
    rt_exec_start(&app->node.exec, first + app->node.exec.period_ns / 4);
    while (!rt->done) {
        (void)rt_exec_tick(&app->node.exec);
    }
}

void fsw_rt_json(const fsw_rt_t *rt, FILE *f)
{
    const rt_exec_t *ex = &rt->app->node.exec;
    fprintf(f, "{\"period_ns\": %lld, \"policy\": \"%s\", \"max_catch_up\": %u,\n",
            (long long)ex->period_ns, ex->policy == RT_POLICY_SKIP ? "skip" : "catch-up",
            ex->max_catch_up);
    fputs("   \"wakeup_latency\": ", f);
    rt_hist_json(&ex->wakeup_ns, f);
    fprintf(f,
            ",\n   \"overruns\": {\"cycle_slips\": %llu, \"frames_skipped\": %llu, "
            "\"frames_caught_up\": %llu, \"max_lateness_us\": %.3f},\n",
            (unsigned long long)ex->counters.cycle_slips,
            (unsigned long long)ex->counters.frames_skipped,
            (unsigned long long)ex->counters.frames_caught_up,
            (double)ex->counters.max_lateness_ns * 1e-3);
    fprintf(f,
            "   \"sensors\": {\"frames\": %llu, \"fresh\": %llu, \"stale\": %llu, \"missed\": "
            "%llu, \"late\": %llu},\n   \"groups\": [",
            (unsigned long long)ex->counters.frames_run, (unsigned long long)rt->counters.fresh,
            (unsigned long long)rt->counters.stale, (unsigned long long)rt->counters.missed,
            (unsigned long long)rt->counters.late);
    for (uint32_t i = 0u; i < ex->n_groups; i++) {
        const rt_group_t *g = &ex->groups[i];
        fprintf(f,
                "%s\n     {\"name\": \"%s\", \"divisor\": %u, \"offset\": %u, \"runs\": %llu, "
                "\"budget_us\": %.3f, \"over_budget\": %llu, \"exec\": ",
                i > 0u ? "," : "", g->name, g->divisor, g->offset, (unsigned long long)g->runs,
                (double)g->budget_ns * 1e-3, (unsigned long long)g->budget_overruns);
        rt_hist_json(&g->exec_ns, f);
        fputc('}', f);
    }
    fputs("]}", f);
}

int fsw_rt_write_timing(const char *path, const rt_knobs_report_t *knobs, const fsw_rt_t *rt)
{
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        return -1;
    }
    fputs("{\"knobs\": ", f);
    rt_knobs_json(knobs, f);
    fputs(",\n \"fsw\": ", f);
    fsw_rt_json(rt, f);
    fputs("}\n", f);
    return fclose(f) == 0 ? 0 : -1;
}
