/* SPDX-License-Identifier: Apache-2.0
 *
 * FSW application loop (see fsw_app.h). The protocol is bus/lockstep_fsw.c, the partition
 * behind it fsw_node.c; this file joins them to a bus endpoint and its timeouts.
 */
#include "fsw_app.h"

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void fsw_app_init(fsw_app_t *app, bus_t *bus, uint32_t run_id, fsw_app_result_t *res)
{
    memset(app, 0, sizeof *app);
    memset(res, 0, sizeof *res);
    app->bus = bus;
    lockstep_fsw_hooks_t hooks = fsw_node_hooks(&app->node);
    lockstep_fsw_init(&app->core, run_id, &hooks);
    res->exit_code = 1;
}

static void copy_counts(const fsw_app_t *app, fsw_app_result_t *res)
{
    res->frames = app->core.frames;
    res->resent_commands = app->core.resent_commands;
    res->counters = app->core.counters;
}

/* The end of the run, in words: 0 after a completed run, 1 otherwise. */
static int on_end(const fsw_app_t *app, lockstep_fsw_event_t ev, fsw_app_result_t *res)
{
    const lockstep_fsw_t *c = &app->core;
    if (ev == LOCKSTEP_FSW_STOP_OK) {
        snprintf(res->message, sizeof res->message, "Stop received after %u frames", c->frames);
        return 0;
    }
    if (ev == LOCKSTEP_FSW_VERSION) {
        snprintf(res->message, sizeof res->message,
                 "%s: the plant speaks bus protocol version %u, this FSW version %u: refusing "
                 "to run",
                 bus_transport_name(app->bus), c->peer_version, BUS_PROTOCOL_VERSION);
    } else if (ev == LOCKSTEP_FSW_LAYOUT) {
        snprintf(res->message, sizeof res->message,
                 "%s: the plant was built with other message layouts (layout id 0x%08x, this "
                 "FSW 0x%08x: another module list or idl/messages.toml): refusing to run",
                 bus_transport_name(app->bus), c->peer_layout, BUS_MSG_LAYOUT_ID);
    } else if (c->table_status.code != FSW_TABLE_OK) {
        snprintf(res->message, sizeof res->message,
                 "the plant stopped the run: this FSW rejected its table (%s)",
                 fsw_table_strerror(c->table_status.code));
    } else {
        snprintf(res->message, sizeof res->message,
                 "the plant aborted the run after %u frames (see its summary)", c->frames);
    }
    return 1;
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
    if (st != BUS_OK) {
        snprintf(res->message, sizeof res->message, "%s: %s after frame %u; FSW stops",
                 bus_transport_name(app->bus), bus_strerror(st), app->core.next_seq);
        app->done = true;
        copy_counts(app, res);
        return FSW_APP_DONE;
    }
    bus_msg_t out[LOCKSTEP_FSW_REPLIES_MAX];
    uint32_t n = 0u;
    lockstep_fsw_event_t ev = lockstep_fsw_handle(&app->core, &in, out, &n);
    for (uint32_t i = 0u; i < n && st == BUS_OK; i++) {
        st = bus_send(app->bus, &out[i]);
    }
    copy_counts(app, res);
    if (st != BUS_OK) {
        snprintf(res->message, sizeof res->message, "%s: FSW could not answer frame %u: %s",
                 bus_transport_name(app->bus), in.header.seq, bus_strerror(st));
        app->done = true;
    } else if (ev != LOCKSTEP_FSW_CONTINUE) {
        res->exit_code = on_end(app, ev, res);
        app->done = true;
    }
    return app->done ? FSW_APP_DONE : FSW_APP_BUSY;
}

static void fsw_app_serve(fsw_app_t *app, bus_t *bus, const fsw_app_options_t *opt,
                          fsw_app_result_t *res)
{
    fsw_app_init(app, bus, opt->run_id, res);
    bus_status_t peer = bus_wait_peer(bus, opt->startup_timeout_ns);
    if (peer != BUS_OK) {
        snprintf(res->message, sizeof res->message, "%s: no plant appeared within %.1f s: %s",
                 bus_transport_name(bus), (double)opt->startup_timeout_ns * 1e-9,
                 bus_strerror(peer));
        return;
    }
    for (;;) {
        int64_t timeout = app->core.configured ? opt->frame_timeout_ns : opt->startup_timeout_ns;
        fsw_app_poll_t p = fsw_app_poll(app, timeout, res);
        if (p == FSW_APP_DONE) {
            return;
        }
        if (p == FSW_APP_IDLE) {
            snprintf(res->message, sizeof res->message,
                     "%s: plant silent for %.1f s after frame %u; FSW stops",
                     bus_transport_name(bus), (double)timeout * 1e-9, app->core.next_seq);
            return;
        }
    }
}

void fsw_app_run(bus_t *bus, const fsw_app_options_t *opt, fsw_app_result_t *res)
{
    fsw_app_t *app = calloc(1u, sizeof *app); /* large (frame cache, table buffer) */
    if (app == NULL) {
        memset(res, 0, sizeof *res);
        res->exit_code = 1;
        snprintf(res->message, sizeof res->message, "out of memory");
        return;
    }
    fsw_app_serve(app, bus, opt, res);
    free(app);
}
