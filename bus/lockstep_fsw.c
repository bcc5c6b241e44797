/* SPDX-License-Identifier: Apache-2.0
 *
 * Lockstep protocol, FSW side (see lockstep_fsw.h). Embedded-safe: no heap, no stdio.
 */
#include "lockstep_fsw.h"

#include <stddef.h>
#include <string.h>

void lockstep_fsw_init(lockstep_fsw_t *l, uint32_t run_id, const lockstep_fsw_hooks_t *hooks)
{
    memset(l, 0, sizeof *l);
    l->hooks = *hooks;
    l->run_id = run_id;
    l->have_run = run_id != 0u;
    l->table_status = fsw_table_status(FSW_TABLE_OK);
}

int lockstep_is_own_run(const bus_msg_t *msg, uint32_t run_id, lockstep_counters_t *counters)
{
    if (msg->header.run_id != run_id) {
        counters->foreign_ignored++;
        return 0;
    }
    return 1;
}

static void reply(const lockstep_fsw_t *l, bus_msg_t *m, bus_msg_type_t type)
{
    m->type = type;
    m->header.run_id = l->run_id;
    m->header.seq = 0u;
    m->header.t_ns = 0;
}

/* Answers a plant's Hello, refusing (after the answer) a plant of another protocol version or
 * other message layouts. */
static lockstep_fsw_event_t on_hello(lockstep_fsw_t *l, const bus_msg_t *in, bus_msg_t *out,
                                     uint32_t *n_out)
{
    if (in->body.hello.role != BUS_ROLE_PLANT) {
        return LOCKSTEP_FSW_CONTINUE;
    }
    if (l->have_run && in->header.run_id != l->run_id) {
        l->counters.foreign_ignored++;
        return LOCKSTEP_FSW_CONTINUE;
    }
    l->run_id = in->header.run_id;
    l->have_run = true;
    l->peer_version = in->body.hello.protocol_version;
    l->peer_layout = in->body.hello.layout_id;
    memset(&out[0], 0, sizeof out[0]);
    reply(l, &out[0], BUS_MSG_HELLO);
    out[0].body.hello.role = BUS_ROLE_FSW;
    out[0].body.hello.protocol_version = BUS_PROTOCOL_VERSION; /* so the plant can say so */
    out[0].body.hello.layout_id = BUS_MSG_LAYOUT_ID;
    *n_out = 1u;
    if (l->peer_version != BUS_PROTOCOL_VERSION) {
        return LOCKSTEP_FSW_VERSION;
    }
    return l->peer_layout == BUS_MSG_LAYOUT_ID ? LOCKSTEP_FSW_CONTINUE : LOCKSTEP_FSW_LAYOUT;
}

/* A segment that belongs to a table this FSW can hold, at its place in it. */
static bool segment_valid(const bus_table_load_t *tl)
{
    uint32_t count = (tl->table_len + BUS_TABLE_SEGMENT_BYTES - 1u) / BUS_TABLE_SEGMENT_BYTES;
    if (tl->table_len == 0u || tl->table_len > BUS_TABLE_SEGMENT_BYTES * BUS_TABLE_SEGMENTS_MAX ||
        tl->segment_count != count || tl->segment_index >= count) {
        return false;
    }
    uint32_t rest = tl->table_len - tl->segment_index * BUS_TABLE_SEGMENT_BYTES;
    return tl->segment_len == (rest < BUS_TABLE_SEGMENT_BYTES ? rest : BUS_TABLE_SEGMENT_BYTES);
}

static bool all_segments_in(const lockstep_fsw_t *l)
{
    for (uint32_t i = 0u; i < l->segment_count; i++) {
        if ((l->segments_seen[i / 32u] & (1u << (i % 32u))) == 0u) {
            return false;
        }
    }
    return true;
}

/* Stores one segment; once all are in, configures through the hook and acknowledges. */
static void on_table_load(lockstep_fsw_t *l, const bus_msg_t *in, bus_msg_t *out, uint32_t *n_out)
{
    const bus_table_load_t *tl = &in->body.table_load;
    if (!segment_valid(tl)) {
        l->counters.unexpected++;
        return;
    }
    if (tl->table_len != l->table_len || tl->table_crc != l->table_crc) {
        memset(l->segments_seen, 0, sizeof l->segments_seen); /* a new transfer: never mix */
    }
    memcpy(l->table + (size_t)tl->segment_index * BUS_TABLE_SEGMENT_BYTES, tl->bytes,
           tl->segment_len);
    l->table_len = tl->table_len;
    l->table_crc = tl->table_crc;
    l->segment_count = tl->segment_count;
    l->segments_seen[tl->segment_index / 32u] |= 1u << (tl->segment_index % 32u);
    if (!all_segments_in(l)) {
        return;
    }
    memset(l->segments_seen, 0, sizeof l->segments_seen);
    uint32_t crc = fsw_table_body_crc(l->table, l->table_len);
    fsw_table_status_t s = l->table_status;
    if (!l->configured) {
        s = l->hooks.configure(l->hooks.ctx, l->table, l->table_len);
        l->configured = s.code == FSW_TABLE_OK;
        l->table_status = s;
        l->accepted_crc = crc;
        l->accepted_len = l->table_len;
    } else if (crc != l->accepted_crc || l->table_len != l->accepted_len) {
        s = fsw_table_status(FSW_TABLE_E_CONFIGURED); /* the partition keeps its table */
        l->counters.unexpected++;
    } /* else: a re-sent copy of the accepted table (its ack was lost): acknowledge it again */
    memset(&out[0], 0, sizeof out[0]);
    reply(l, &out[0], BUS_MSG_TABLE_ACK);
    bus_table_ack_t *ack = &out[0].body.table_ack;
    ack->table_crc = crc;
    ack->status = s.code;
    ack->block_id = s.block_id;
    ack->block_version = s.version_found;
    ack->expected_version = s.version_expected;
    ack->field = s.field;
    *n_out = 1u;
}

static void send_cached(const lockstep_fsw_t *l, bus_msg_t *out, uint32_t *n_out)
{
    *n_out = 0u;
    if (l->last_has_telemetry) {
        out[(*n_out)++] = l->last_telemetry;
    }
    out[(*n_out)++] = l->last_commands;
}

static void on_sensors(lockstep_fsw_t *l, const bus_msg_t *in, bus_msg_t *out, uint32_t *n_out)
{
    if (!l->configured) {
        l->counters.unexpected++;
        return;
    }
    if (l->next_seq > 0u && in->header.seq == l->next_seq - 1u) {
        l->resent_commands++;
        send_cached(l, out, n_out);
        return;
    }
    if (in->header.seq != l->next_seq) {
        l->counters.stale_ignored++;
        return;
    }
    memset(&l->last_commands, 0, sizeof l->last_commands);
    memset(&l->last_telemetry, 0, sizeof l->last_telemetry);
    bool tlm =
        l->hooks.frame(l->hooks.ctx, in->header.seq, &in->body.sensors,
                       &l->last_commands.body.commands.cmd, &l->last_telemetry.body.telemetry);
    l->last_commands.type = BUS_MSG_COMMANDS;
    l->last_commands.header = in->header;
    l->last_commands.body.commands.telemetry_follows = tlm ? 1u : 0u;
    l->last_telemetry.type = BUS_MSG_TELEMETRY;
    l->last_telemetry.header = in->header;
    l->last_has_telemetry = tlm;
    l->next_seq++;
    l->frames++;
    send_cached(l, out, n_out);
}

lockstep_fsw_event_t lockstep_fsw_handle(lockstep_fsw_t *l, const bus_msg_t *in, bus_msg_t *out,
                                         uint32_t *n_out)
{
    *n_out = 0u;
    if (in->type == BUS_MSG_HELLO && !l->configured) {
        return on_hello(l, in, out, n_out);
    }
    if (!l->have_run || !lockstep_is_own_run(in, l->run_id, &l->counters)) {
        return LOCKSTEP_FSW_CONTINUE;
    }
    switch (in->type) {
    case BUS_MSG_TABLE_LOAD:
        on_table_load(l, in, out, n_out);
        break;
    case BUS_MSG_SENSORS:
        on_sensors(l, in, out, n_out);
        break;
    case BUS_MSG_STOP:
        return in->body.stop.reason == (uint32_t)BUS_STOP_COMPLETE ? LOCKSTEP_FSW_STOP_OK
                                                                   : LOCKSTEP_FSW_STOP_FAILED;
    default:
        l->counters.unexpected++;
        break;
    }
    return LOCKSTEP_FSW_CONTINUE;
}
