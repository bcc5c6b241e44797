/* SPDX-License-Identifier: Apache-2.0
 *
 * libFuzzer harness: CAN transfer reassembly (bus/can_codec.c, can_reassemble), the receiving
 * side of the transfer format of can_codec.h. The input drives one reassembler (byte 0: FD or
 * classic, plant or FSW as the peer) with a stream of records:
 *   0x00-0x7F  a raw frame: identifier (2 bytes, low 11 bits), FD flag and length (1 byte),
 *              then its data bytes;
 *   0x80-0xFF  a real transfer: catalogue entry (1 byte), counter (1 byte), the payload bytes,
 *              segmented by can_segment and fed whole, or with one frame dropped, repeated or
 *              one bit flipped (record byte's low bits).
 * Invariants: a delivered message re-encodes to payload bytes that segment and reassemble again
 * to the same bytes; an unmodified transfer of the peer's is always delivered, bit-exact.
 */
#include <stdbool.h>

#include "can_codec.h"
#include "fuzz_common.h"

typedef struct {
    const uint8_t *p;
    size_t left;
} cursor_t;

static size_t take(cursor_t *c, uint8_t *out, size_t n)
{
    size_t k = n < c->left ? n : c->left;
    if (k > 0u) {
        memcpy(out, c->p, k);
    }
    if (k < n) {
        memset(out + k, 0, n - k);
    }
    c->p += k;
    c->left -= k;
    return k;
}

/* A delivered message: its payload must survive a second trip through the codec. */
static void check_delivered(const can_message_t *m, const bus_msg_t *out, bool fd)
{
    FUZZ_CHECK(out->type == (bus_msg_type_t)m->type);
    uint8_t a[CAN_PAYLOAD_MAX], b[CAN_PAYLOAD_MAX];
    size_t la = can_payload_encode(m, out, a);
    FUZZ_CHECK(la == can_payload_bytes(m));
    can_wire_frame_t frames[CAN_ID_STRIDE];
    size_t n = can_segment(m, out, fd, 0u, frames, CAN_ID_STRIDE);
    FUZZ_CHECK(n > 0u);
    can_reassembler_t r;
    can_reassembler_init(&r, (bus_role_t)m->sender, fd);
    bus_msg_t again;
    for (size_t i = 0u; i < n; i++) {
        FUZZ_CHECK(can_reassemble(&r, &frames[i], &again) == (i + 1u == n ? 1 : 0));
    }
    size_t lb = can_payload_encode(m, &again, b);
    FUZZ_CHECK(la == lb && memcmp(a, b, la) == 0);
}

static void raw_frame(can_reassembler_t *r, cursor_t *c)
{
    uint8_t head[3];
    take(c, head, sizeof head);
    can_wire_frame_t f;
    memset(&f, 0, sizeof f);
    f.can_id = ((uint32_t)head[0] | (uint32_t)head[1] << 8) & 0x7FFu;
    f.fd = (head[2] & 0x80u) != 0u;
    f.len = (uint8_t)((head[2] & 0x7Fu) % (CAN_FRAME_DATA_MAX + 1u));
    take(c, f.data, f.len);
    bus_msg_t out;
    if (can_reassemble(r, &f, &out) == 1) {
        check_delivered(can_catalogue_by_id(f.can_id), &out, r->fd);
    }
}

static void transfer(can_reassembler_t *r, cursor_t *c, uint8_t record)
{
    uint8_t sel[2];
    take(c, sel, sizeof sel);
    size_t n_cat;
    const can_message_t *cat = can_catalogue(&n_cat);
    const can_message_t *m = &cat[sel[0] % n_cat];
    uint8_t payload[CAN_PAYLOAD_MAX];
    take(c, payload, can_payload_bytes(m));
    bus_msg_t in, out;
    can_payload_decode(m, payload, &in);
    can_wire_frame_t frames[CAN_ID_STRIDE];
    size_t n = can_segment(m, &in, r->fd, sel[1], frames, CAN_ID_STRIDE);
    FUZZ_CHECK(n > 0u);
    unsigned how = record & 0x3u, victim = (unsigned)((record >> 2) & 0x1Fu) % n;
    int delivered = 0;
    for (size_t i = 0u; i < n; i++) {
        if (how == 1u && i == victim) {
            continue; /* dropped */
        }
        if (how == 3u && i == victim) {
            frames[i].data[1u + (unsigned)(sel[1] % (frames[i].len - 1u))] ^= 0x10u;
        }
        int rc = can_reassemble(r, &frames[i], &out);
        if (rc == 1) {
            delivered++;
            check_delivered(m, &out, r->fd);
        }
        if (how == 2u && i == victim && i + 1u < n) {
            (void)can_reassemble(r, &frames[i], &out); /* repeated: a sequence error */
        }
    }
    if (how == 0u && m->sender == (uint32_t)r->peer) {
        FUZZ_CHECK(delivered == 1);
        uint8_t a[CAN_PAYLOAD_MAX];
        can_payload_encode(m, &out, a);
        FUZZ_CHECK(memcmp(a, payload, can_payload_bytes(m)) == 0);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1u) {
        return 0;
    }
    cursor_t c = {data + 1, size - 1u};
    can_reassembler_t r;
    can_reassembler_init(&r, (data[0] & 2u) != 0u ? BUS_ROLE_FSW : BUS_ROLE_PLANT,
                         (data[0] & 1u) != 0u);
    for (int records = 0; c.left > 0u && records < 256; records++) {
        uint8_t record;
        take(&c, &record, 1u);
        if (record < 0x80u) {
            raw_frame(&r, &c);
        } else {
            transfer(&r, &c, record);
        }
    }
    return 0;
}
