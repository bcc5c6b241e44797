/* SPDX-License-Identifier: Apache-2.0
 *
 * Real-time mode, plant side (see lockstep_rt.h).
 */
#include "lockstep_rt.h"

#include <stdio.h>
#include <string.h>

#include "rt_clock.h"
#include "rt_report.h"

void lockstep_rt_init(lockstep_rt_t *rt, lockstep_plant_t *lp, int64_t period_ns)
{
    memset(rt, 0, sizeof *rt);
    rt->lp = lp;
    rt->period_ns = period_ns;
    timing_hist_reset(&rt->stats.wakeup_ns);
    timing_hist_reset(&rt->stats.round_trip_ns);
}

/* Takes replies until Commands(seq) (+ the telemetry they announce) are in, or the window
 * closes at window_end_ns. 1 complete, 0 window closed, -1 bus failure. */
static int collect(lockstep_rt_t *rt, uint32_t seq, int64_t sent_ns, int64_t window_end_ns,
                   fsw_commands_t *commands, fsw_telemetry_t *tlm, bool *tlm_received)
{
    lockstep_plant_t *lp = rt->lp;
    bool have_commands = false, tlm_follows = false;
    while (!have_commands || (tlm_follows && !*tlm_received)) {
        int64_t left = window_end_ns - rt_monotonic_now_ns();
        bus_msg_t in;
        bus_status_t st = bus_recv(lp->bus, &in, left > 0 ? left : 0);
        if (st == BUS_E_TIMEOUT) {
            return 0;
        }
        if (st != BUS_OK) {
            snprintf(lp->error, sizeof lp->error, "%s: waiting for Commands of frame %u: %s",
                     bus_transport_name(lp->bus), seq, bus_strerror(st));
            return -1;
        }
        if (!lockstep_is_own_run(&in, lp->run_id, &lp->counters)) {
            continue;
        }
        if (in.type != BUS_MSG_COMMANDS && in.type != BUS_MSG_TELEMETRY) {
            lp->counters.unexpected++;
        } else if (in.header.seq != seq) {
            rt->stats.late += in.type == BUS_MSG_COMMANDS ? 1u : 0u;
        } else if (in.type == BUS_MSG_COMMANDS) {
            int64_t now = rt_monotonic_now_ns();
            timing_hist_add(&rt->stats.round_trip_ns, (uint64_t)(now - sent_ns));
            rt->last_reply_ns = now;
            *commands = in.body.commands.cmd;
            tlm_follows = in.body.commands.telemetry_follows != 0u;
            have_commands = true;
        } else {
            *tlm = in.body.telemetry;
            *tlm_received = true;
        }
    }
    return 1;
}

lockstep_status_t lockstep_rt_frame(lockstep_rt_t *rt, uint32_t seq, int64_t t_ns,
                                    const fsw_sensors_t *sensors, fsw_commands_t *commands,
                                    fsw_telemetry_t *tlm, bool *tlm_received)
{
    lockstep_plant_t *lp = rt->lp;
    rt_clock_t mono = rt_monotonic_clock();
    if (seq == 0u) {
        rt->start_ns = rt_monotonic_now_ns();
        rt->last_reply_ns = rt->start_ns;
    }
    int64_t due = rt->start_ns + (int64_t)seq * rt->period_ns;
    mono.sleep_until_ns(mono.ctx, due);
    int64_t sent = rt_monotonic_now_ns();
    timing_hist_add(&rt->stats.wakeup_ns, (uint64_t)(sent - due));
    rt->stats.plant_overruns += sent - due > rt->period_ns ? 1u : 0u;
    rt->stats.frames++;
    bus_msg_t out;
    memset(&out, 0, sizeof out);
    out.type = BUS_MSG_SENSORS;
    out.header.run_id = lp->run_id;
    out.header.seq = seq;
    out.header.t_ns = t_ns;
    out.body.sensors = *sensors;
    bus_status_t st = bus_send(lp->bus, &out);
    if (st != BUS_OK) {
        snprintf(lp->error, sizeof lp->error, "%s: cannot send Sensors (frame %u): %s",
                 bus_transport_name(lp->bus), seq, bus_strerror(st));
        return LOCKSTEP_E_BUS;
    }
    *tlm_received = false;
    int got = collect(rt, seq, sent, due + rt->period_ns, commands, tlm, tlm_received);
    if (got < 0) {
        return LOCKSTEP_E_BUS;
    }
    if (got > 0) {
        rt->stats.on_time++;
        rt->held = *commands;
        return LOCKSTEP_OK;
    }
    rt->stats.missed++;
    *commands = rt->held;
    if (rt_monotonic_now_ns() - rt->last_reply_ns > lp->timing.reply_timeout_ns) {
        snprintf(lp->error, sizeof lp->error,
                 "%s: real time: no Commands from the FSW for %.3f s (frame %u, t = %.3f s)",
                 bus_transport_name(lp->bus), (double)lp->timing.reply_timeout_ns * 1e-9, seq,
                 (double)t_ns * 1e-9);
        return LOCKSTEP_E_TIMEOUT;
    }
    return LOCKSTEP_OK;
}

void lockstep_rt_json(const lockstep_rt_t *rt, FILE *f)
{
    const lockstep_rt_stats_t *s = &rt->stats;
    fprintf(f,
            "{\"period_ns\": %lld, \"frames\": %llu, \"commands_on_time\": %llu, "
            "\"commands_missed\": %llu, \"commands_late\": %llu, \"plant_overruns\": %llu,\n"
            "   \"wakeup_latency\": ",
            (long long)rt->period_ns, (unsigned long long)s->frames, (unsigned long long)s->on_time,
            (unsigned long long)s->missed, (unsigned long long)s->late,
            (unsigned long long)s->plant_overruns);
    rt_hist_json(&s->wakeup_ns, f);
    fputs(",\n   \"sensor_to_command_round_trip\": ", f);
    rt_hist_json(&s->round_trip_ns, f);
    fputc('}', f);
}
