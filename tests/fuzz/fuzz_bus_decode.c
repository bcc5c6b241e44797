/* SPDX-License-Identifier: Apache-2.0
 *
 * libFuzzer harness: every bus message decoder, dispatched on the first byte (mod the number of
 * decoders):
 *   0 .. N-1  the CAN catalogue's payload decoder (bus/can_catalogue.c, can_payload_decode) of
 *             entry k (docs/generated/icd-messages.md), on the rest of the input (the decoder
 *             takes exactly its message's size: shorter inputs are zero-padded, the bytes
 *             beyond it are ignored); invariant: re-encoding gives the same bytes;
 *   N         the SLCAN line decoder (bus/slcan.c) on the rest as a byte stream; invariant:
 *             each frame it decodes encodes to a line that decodes to the same frame.
 */
#include <stdbool.h>

#include "can_catalogue.h"
#include "fuzz_common.h"
#include "slcan.h"

static void payload(const can_message_t *m, const uint8_t *data, size_t size)
{
    size_t need = can_payload_bytes(m);
    uint8_t *buf = calloc(need, 1u); /* exact size: a read past the message is reported */
    FUZZ_CHECK(buf != NULL);
    memcpy(buf, data, size < need ? size : need);
    bus_msg_t msg;
    can_payload_decode(m, buf, &msg);
    FUZZ_CHECK(msg.type == (bus_msg_type_t)m->type);
    uint8_t again[CAN_PAYLOAD_MAX];
    FUZZ_CHECK(can_payload_encode(m, &msg, again) == need);
    FUZZ_CHECK(memcmp(again, buf, need) == 0);
    free(buf);
}

static void slcan_stream(const uint8_t *data, size_t size)
{
    slcan_decoder_t d;
    slcan_decoder_init(&d);
    for (size_t i = 0u; i < size; i++) {
        can_wire_frame_t f;
        slcan_event_t ev = slcan_decode_byte(&d, data[i], &f);
        if (ev == SLCAN_COMMAND) {
            FUZZ_CHECK(strlen(slcan_command(&d)) < SLCAN_LINE_MAX);
        }
        if (ev != SLCAN_FRAME) {
            continue;
        }
        FUZZ_CHECK(f.can_id <= 0x7FFu && f.len <= 8u && !f.fd);
        char line[SLCAN_FRAME_TEXT_MAX];
        size_t n = slcan_encode(&f, line);
        FUZZ_CHECK(n > 0u && n <= sizeof line);
        slcan_decoder_t e;
        slcan_decoder_init(&e);
        can_wire_frame_t g;
        slcan_event_t last = SLCAN_NONE;
        for (size_t j = 0u; j < n; j++) {
            last = slcan_decode_byte(&e, (uint8_t)line[j], &g);
        }
        FUZZ_CHECK(last == SLCAN_FRAME);
        FUZZ_CHECK(g.can_id == f.can_id && g.len == f.len && memcmp(g.data, f.data, f.len) == 0);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1u) {
        return 0;
    }
    size_t n_cat;
    const can_message_t *cat = can_catalogue(&n_cat);
    size_t which = data[0] % (n_cat + 1u);
    if (which < n_cat) {
        payload(&cat[which], data + 1, size - 1u);
    } else {
        slcan_stream(data + 1, size - 1u);
    }
    return 0;
}
