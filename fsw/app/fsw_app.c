/* SPDX-License-Identifier: Apache-2.0
 *
 * FSW application loop (see fsw_app.h; protocol in DESIGN §3). The partition itself
 * (fsw_partition.c) is pure; this file owns the bus, the table buffer and the timeouts.
 */
#include "fsw_app.h"

#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "crc32.h"
#include "fsw_config.h"

static bus_status_t reply(fsw_app_t *app, bus_msg_t *m, bus_msg_type_t type, uint32_t seq,
                          int64_t t_ns)
{
    m->type = type;
    m->header.run_id = app->run_id;
    m->header.seq = seq;
    m->header.t_ns = t_ns;
    return bus_send(app->bus, m);
}

/* Answers a plant's Hello (0), or refuses a plant of another protocol version (-1). */
static int on_hello(fsw_app_t *app, const bus_msg_t *in, fsw_app_result_t *res)
{
    if (in->body.hello.role != BUS_ROLE_PLANT) {
        return 0;
    }
    if (app->have_run && in->header.run_id != app->run_id) {
        res->counters.foreign_ignored++;
        return 0;
    }
    app->run_id = in->header.run_id;
    app->have_run = true;
    bus_msg_t m;
    memset(&m, 0, sizeof m);
    m.body.hello.role = BUS_ROLE_FSW;
    m.body.hello.protocol_version = BUS_PROTOCOL_VERSION; /* so a mismatched plant can say so */
    if (reply(app, &m, BUS_MSG_HELLO, 0u, 0) != BUS_OK) {
        snprintf(res->message, sizeof res->message, "%s: cannot answer the plant's Hello",
                 bus_transport_name(app->bus));
        return -1;
    }
    if (in->body.hello.protocol_version != BUS_PROTOCOL_VERSION) {
        snprintf(res->message, sizeof res->message,
                 "%s: the plant speaks bus protocol version %u, this FSW version %u: refusing "
                 "to run",
                 bus_transport_name(app->bus), in->body.hello.protocol_version,
                 BUS_PROTOCOL_VERSION);
        return -1;
    }
    return 0;
}

/* Stores one segment; when all are in, checks the CRC, configures the partition and acks. */
static bus_status_t on_table_load(fsw_app_t *app, const bus_msg_t *in)
{
    const bus_table_load_t *tl = &in->body.table_load;
    if (tl->segment_count == 0u || tl->segment_count > BUS_TABLE_SEGMENTS_MAX ||
        tl->segment_index >= tl->segment_count || tl->segment_len > BUS_TABLE_SEGMENT_BYTES ||
        tl->table_len > sizeof app->table) {
        return BUS_OK;
    }
    if (app->segments_seen != 0u &&
        (tl->table_len != app->table_len || tl->table_crc != app->table_crc)) {
        app->segments_seen = 0u; /* a new transfer: never mix segments of two tables */
    }
    memcpy(app->table + (size_t)tl->segment_index * BUS_TABLE_SEGMENT_BYTES, tl->bytes,
           tl->segment_len);
    app->table_len = tl->table_len;
    app->table_crc = tl->table_crc;
    app->segments_seen |= 1u << tl->segment_index;
    uint32_t all = tl->segment_count == 32u ? 0xFFFFFFFFu : (1u << tl->segment_count) - 1u;
    if (app->segments_seen != all) {
        return BUS_OK;
    }
    app->segments_seen = 0u;
    bus_msg_t m;
    memset(&m, 0, sizeof m);
    m.body.table_ack.table_crc = crc32_compute(app->table, app->table_len);
    fsw_config_t cfg;
    fsw_config_status_t cs = fsw_config_decode(app->table, app->table_len, &cfg);
    if (cs == FSW_CONFIG_OK && fsw_init(&app->partition, &cfg) != FSW_OK) {
        cs = FSW_CONFIG_E_RANGE;
    }
    rt_clock_t sim = rt_sim_clock(&app->sim_clock);
    if (cs == FSW_CONFIG_OK && fsw_exec_init(&app->exec, &sim, &app->exec_io, &app->partition,
                                             RT_POLICY_SKIP, 0u, NULL) != 0) {
        cs = FSW_CONFIG_E_RANGE;
    }
    m.body.table_ack.status = (uint32_t)cs;
    app->configured = cs == FSW_CONFIG_OK;
    app->table_status = cs;
    return reply(app, &m, BUS_MSG_TABLE_ACK, 0u, 0);
}

static bus_status_t send_cached(fsw_app_t *app)
{
    bus_status_t st = BUS_OK;
    if (app->last_has_telemetry) {
        st = bus_send(app->bus, &app->last_telemetry);
    }
    return st == BUS_OK ? bus_send(app->bus, &app->last_commands) : st;
}

static bus_status_t on_sensors(fsw_app_t *app, const bus_msg_t *in, fsw_app_result_t *res)
{
    if (!app->configured) {
        res->counters.unexpected++;
        return BUS_OK;
    }
    if (app->next_seq > 0u && in->header.seq == app->next_seq - 1u) {
        res->resent_commands++;
        return send_cached(app);
    }
    if (in->header.seq != app->next_seq) {
        res->counters.stale_ignored++;
        return BUS_OK;
    }
    /* lockstep: the Sensors drive the sim clock and name the frame the executive runs */
    app->exec_io.sensors = in->body.sensors;
    rt_sim_clock_set_frame(&app->sim_clock, in->header.seq, app->exec.period_ns);
    rt_exec_run_frame(&app->exec, in->header.seq);
    const fsw_telemetry_t *tlm = &app->exec_io.telemetry;
    bool tlm_due = app->exec_io.telemetry_due;
    memset(&app->last_commands, 0, sizeof app->last_commands);
    app->last_commands.body.commands.cmd = app->exec_io.commands;
    app->last_commands.body.commands.telemetry_follows = tlm_due ? 1u : 0u;
    app->last_commands.type = BUS_MSG_COMMANDS;
    app->last_commands.header = in->header;
    app->last_has_telemetry = tlm_due;
    if (tlm_due) {
        memset(&app->last_telemetry, 0, sizeof app->last_telemetry);
        app->last_telemetry.type = BUS_MSG_TELEMETRY;
        app->last_telemetry.header = in->header;
        app->last_telemetry.body.telemetry = *tlm;
    }
    app->next_seq++;
    res->frames++;
    return send_cached(app);
}

/* The end of the run: 1 after a completed run, -1 when the plant aborted it. */
static int on_stop(const fsw_app_t *app, const bus_msg_t *in, fsw_app_result_t *res)
{
    if (in->body.stop.reason == (uint32_t)BUS_STOP_COMPLETE) {
        return 1;
    }
    if (app->table_status != FSW_CONFIG_OK) {
        snprintf(res->message, sizeof res->message,
                 "the plant stopped the run: this FSW rejected its table (%s)",
                 fsw_config_strerror(app->table_status));
    } else {
        snprintf(res->message, sizeof res->message,
                 "the plant aborted the run after %u frames (see its summary)", res->frames);
    }
    return -1;
}

/* Handles one message; returns 1 when the run is over (Stop), 0 to go on, -1 on failure. */
static int dispatch(fsw_app_t *app, const bus_msg_t *in, fsw_app_result_t *res)
{
    if (in->type == BUS_MSG_HELLO && !app->configured) {
        return on_hello(app, in, res);
    }
    if (!app->have_run || !lockstep_is_own_run(in, app->run_id, &res->counters)) {
        return 0;
    }
    bus_status_t st = BUS_OK;
    switch (in->type) {
    case BUS_MSG_TABLE_LOAD:
        st = on_table_load(app, in);
        break;
    case BUS_MSG_SENSORS:
        st = on_sensors(app, in, res);
        break;
    case BUS_MSG_STOP:
        return on_stop(app, in, res);
    default:
        res->counters.unexpected++;
        break;
    }
    if (st != BUS_OK) {
        snprintf(res->message, sizeof res->message, "%s: FSW could not answer frame %u: %s",
                 bus_transport_name(app->bus), in->header.seq, bus_strerror(st));
        return -1;
    }
    return 0;
}

void fsw_app_init(fsw_app_t *app, bus_t *bus, uint32_t run_id, fsw_app_result_t *res)
{
    memset(app, 0, sizeof *app);
    memset(res, 0, sizeof *res);
    app->bus = bus;
    app->run_id = run_id;
    app->have_run = run_id != 0u;
    res->exit_code = 1;
}

fsw_app_poll_t fsw_app_poll(fsw_app_t *app, int64_t timeout_ns, fsw_app_result_t *res)
{
    if (app->done) {
        return FSW_APP_DONE;
    }
    bus_msg_t in;
    bus_status_t st = bus_recv(app->bus, &in, timeout_ns);
    if (st == BUS_E_TIMEOUT) {
        return FSW_APP_IDLE;
    }
    int rc = st == BUS_OK ? dispatch(app, &in, res) : -1;
    if (st != BUS_OK) {
        snprintf(res->message, sizeof res->message, "%s: %s after frame %u; FSW stops",
                 bus_transport_name(app->bus), bus_strerror(st), app->next_seq);
    } else if (rc > 0) {
        res->exit_code = 0;
        snprintf(res->message, sizeof res->message, "Stop received after %u frames", res->frames);
    }
    app->done = rc != 0;
    return rc != 0 ? FSW_APP_DONE : FSW_APP_BUSY;
}

void fsw_app_run(bus_t *bus, const fsw_app_options_t *opt, fsw_app_result_t *res)
{
    static fsw_app_t app; /* one run per process; large (frame cache, table buffer) */
    fsw_app_init(&app, bus, opt->run_id, res);
    bus_status_t peer = bus_wait_peer(bus, opt->startup_timeout_ns);
    if (peer != BUS_OK) {
        snprintf(res->message, sizeof res->message, "%s: no plant appeared within %.1f s: %s",
                 bus_transport_name(bus), (double)opt->startup_timeout_ns * 1e-9,
                 bus_strerror(peer));
        return;
    }
    for (;;) {
        int64_t timeout = app.configured ? opt->frame_timeout_ns : opt->startup_timeout_ns;
        fsw_app_poll_t p = fsw_app_poll(&app, timeout, res);
        if (p == FSW_APP_DONE) {
            return;
        }
        if (p == FSW_APP_IDLE) {
            snprintf(res->message, sizeof res->message,
                     "%s: plant silent for %.1f s after frame %u; FSW stops",
                     bus_transport_name(bus), (double)timeout * 1e-9, app.next_seq);
            return;
        }
    }
}
