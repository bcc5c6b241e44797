/* SPDX-License-Identifier: Apache-2.0
 *
 * CAN frame catalogue and payload codec (see can_catalogue.h). Identifiers, by priority
 * (idl/messages.toml; docs/generated/icd-messages.md):
 *   0x080 Stop          plant -> FSW      0x280 TableLoad      plant -> FSW
 *   0x100 Commands      FSW -> plant      0x300 Hello          plant -> FSW
 *   0x180 Sensors       plant -> FSW      0x380 Hello          FSW -> plant
 *   0x1C0 Sensors, short (no IMU, radar)  0x400 FswTelemetry   FSW -> plant
 *   0x200 TableAck      FSW -> plant
 */
#include "can_catalogue.h"

#include <stdbool.h>
#include <string.h>

#include "byte_codec.h"

static size_t field_bytes(const edl_msg_field_t *f)
{
    return (size_t)edl_type_bytes(f->type) * f->count;
}

size_t can_payload_bytes(const can_message_t *m)
{
    size_t bytes = sizeof(uint32_t) * 2u + sizeof(int64_t); /* header */
    for (size_t k = 0u; k < m->n_fields; k++) {
        bytes += field_bytes(&m->fields[k]);
    }
    return bytes;
}

const can_message_t *can_catalogue(size_t *n)
{
    *n = EDL_N_MSG_CHANNELS;
    return EDL_MSG_CHANNELS;
}

const can_message_t *can_catalogue_find(bus_msg_type_t type, bus_role_t sender)
{
    size_t n;
    const can_message_t *c = can_catalogue(&n), *full = NULL;
    for (size_t i = 0u; i < n; i++) {
        if (c[i].type == type && c[i].sender == sender &&
            (full == NULL || c[i].n_fields > full->n_fields)) {
            full = &c[i];
        }
    }
    return full;
}

/* Fields [from, full->n_fields) of msg's body are all zero bytes. */
static bool zero_tail(const can_message_t *full, size_t from, const bus_msg_t *msg)
{
    const uint8_t *body = (const uint8_t *)&msg->body;
    for (size_t k = from; k < full->n_fields; k++) {
        const edl_msg_field_t *f = &full->fields[k];
        for (size_t j = 0u; j < field_bytes(f); j++) {
            if (body[f->offset + j] != 0u) {
                return false;
            }
        }
    }
    return true;
}

const can_message_t *can_catalogue_for(const bus_msg_t *msg, bus_role_t sender)
{
    const can_message_t *full = can_catalogue_find(msg->type, sender), *best = full;
    size_t n;
    const can_message_t *c = can_catalogue(&n);
    for (size_t i = 0u; full != NULL && i < n; i++) {
        if (c[i].type == full->type && c[i].sender == sender && c[i].fields == full->fields &&
            c[i].n_fields < best->n_fields && zero_tail(full, c[i].n_fields, msg)) {
            best = &c[i];
        }
    }
    return best;
}

const can_message_t *can_catalogue_by_id(uint32_t can_id)
{
    size_t n;
    const can_message_t *c = can_catalogue(&n), *found = NULL;
    for (size_t i = 0u; i < n; i++) {
        if (can_id >= c[i].base_id && can_id / CAN_ID_STRIDE == c[i].base_id / CAN_ID_STRIDE &&
            (found == NULL || c[i].base_id > found->base_id)) {
            found = &c[i];
        }
    }
    return found;
}

size_t can_payload_encode(const can_message_t *m, const bus_msg_t *msg, uint8_t *buf)
{
    byte_writer_t w = byte_writer(buf, can_payload_bytes(m));
    byte_put_u32(&w, msg->header.run_id);
    byte_put_u32(&w, msg->header.seq);
    byte_put_i64(&w, msg->header.t_ns);
    const uint8_t *body = (const uint8_t *)&msg->body;
    for (size_t k = 0u; k < m->n_fields; k++) {
        const edl_msg_field_t *f = &m->fields[k];
        for (uint32_t j = 0u; j < f->count; j++) {
            const uint8_t *p = body + f->offset;
            if (f->type == EDL_T_U8) {
                byte_put_u8(&w, p[j]);
            } else if (edl_type_bytes(f->type) == 4u) {
                uint32_t v;
                memcpy(&v, p + 4u * j, sizeof v);
                byte_put_u32(&w, v);
            } else {
                uint64_t v; /* int64 and double alike: the 8 bytes, bit-exact */
                memcpy(&v, p + 8u * j, sizeof v);
                byte_put_u64(&w, v);
            }
        }
    }
    return w.pos;
}

void can_payload_decode(const can_message_t *m, const uint8_t *buf, bus_msg_t *msg)
{
    memset(msg, 0, sizeof *msg);
    msg->type = m->type;
    byte_reader_t r = byte_reader(buf, can_payload_bytes(m));
    msg->header.run_id = byte_get_u32(&r);
    msg->header.seq = byte_get_u32(&r);
    msg->header.t_ns = byte_get_i64(&r);
    uint8_t *body = (uint8_t *)&msg->body;
    for (size_t k = 0u; k < m->n_fields; k++) {
        const edl_msg_field_t *f = &m->fields[k];
        for (uint32_t j = 0u; j < f->count; j++) {
            uint8_t *p = body + f->offset;
            if (f->type == EDL_T_U8) {
                p[j] = byte_get_u8(&r);
            } else if (edl_type_bytes(f->type) == 4u) {
                uint32_t v = byte_get_u32(&r);
                memcpy(p + 4u * j, &v, sizeof v);
            } else {
                uint64_t v = byte_get_u64(&r);
                memcpy(p + 8u * j, &v, sizeof v);
            }
        }
    }
}
