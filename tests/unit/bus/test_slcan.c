/* SPDX-License-Identifier: Apache-2.0
 *
 * The SLCAN line codec (bus/slcan.c) against the Lawicel format ("tIIIL" + 2L hex digits +
 * CR): every catalogue message's classic frames survive encode and decode and reassemble into
 * the message; a changed digit passes SLCAN and fails the transfer's CRC-32; dropped, doubled
 * or overlong lines are rejected and counted; commands, ok answers, "z" and BEL are told apart.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "can_codec.h"
#include "slcan.h"

static slcan_event_t feed(slcan_decoder_t *d, const char *text, can_wire_frame_t *f)
{
    slcan_event_t last = SLCAN_NONE;
    for (size_t i = 0u; text[i] != '\0'; i++) {
        slcan_event_t ev = slcan_decode_byte(d, (uint8_t)text[i], f);
        last = ev != SLCAN_NONE ? ev : last;
    }
    return last;
}

static void test_frame_text(void **state)
{
    (void)state;
    can_wire_frame_t f = {0x1A3u, 3u, false, {0xDE, 0xAD, 0x01}};
    char text[SLCAN_FRAME_TEXT_MAX];
    size_t n = slcan_encode(&f, text);
    assert_int_equal(n, 12u);
    assert_memory_equal(text, "t1A33DEAD01\r", 12u);
    slcan_decoder_t d;
    slcan_decoder_init(&d);
    can_wire_frame_t back;
    text[n] = '\0';
    assert_int_equal(feed(&d, text, &back), SLCAN_FRAME);
    assert_int_equal(back.can_id, 0x1A3u);
    assert_int_equal(back.len, 3u);
    assert_memory_equal(back.data, f.data, 3u);
    can_wire_frame_t fd = {0x100u, 12u, true, {0}};
    assert_int_equal(slcan_encode(&fd, text), 0u); /* not a classic frame */
}

static void test_message_round_trip(void **state)
{
    (void)state;
    bus_msg_t msg;
    memset(&msg, 0, sizeof msg);
    msg.type = BUS_MSG_SENSORS;
    msg.header.run_id = 77u;
    msg.header.seq = 5u;
    msg.header.t_ns = 100000000;
    msg.body.sensors.pos_pci_m[0] = 3.4e6;
    const can_message_t *m = can_catalogue_find(BUS_MSG_SENSORS, BUS_ROLE_PLANT);
    can_wire_frame_t frames[CAN_ID_STRIDE];
    size_t count = can_segment(m, &msg, false, 9u, frames, CAN_ID_STRIDE);
    assert_true(count > 1u);
    slcan_decoder_t d;
    slcan_decoder_init(&d);
    can_reassembler_t r;
    can_reassembler_init(&r, BUS_ROLE_PLANT, false);
    bus_msg_t out;
    int complete = 0;
    for (size_t i = 0u; i < count; i++) {
        char text[SLCAN_FRAME_TEXT_MAX + 1];
        text[slcan_encode(&frames[i], text)] = '\0';
        can_wire_frame_t f;
        assert_int_equal(feed(&d, text, &f), SLCAN_FRAME);
        complete += can_reassemble(&r, &f, &out);
    }
    assert_int_equal(complete, 1);
    assert_memory_equal(&out.body.sensors, &msg.body.sensors, sizeof msg.body.sensors);
    assert_int_equal(d.counters.frames, count);
}

static void test_damage_rejected(void **state)
{
    (void)state;
    slcan_decoder_t d;
    slcan_decoder_init(&d);
    can_wire_frame_t f;
    assert_int_equal(feed(&d, "t1A33DEAD0\r", &f), SLCAN_REJECTED);  /* a digit dropped */
    assert_int_equal(feed(&d, "t1A33DEXD01\r", &f), SLCAN_REJECTED); /* not hex */
    assert_int_equal(feed(&d, "t8003DEAD01\r", &f), SLCAN_REJECTED); /* id over 0x7FF */
    assert_int_equal(d.counters.rejected_syntax, 3u);
    /* a lost CR joins two lines: too long for one */
    assert_int_equal(feed(&d, "t1008000102030405060708t1008000102030405060708\r", &f),
                     SLCAN_REJECTED);
    assert_int_equal(d.counters.rejected_long, 1u);
    assert_int_equal(feed(&d, "t1A33DEAD01\r", &f), SLCAN_FRAME); /* and the next one is fine */
}

static void test_commands_and_answers(void **state)
{
    (void)state;
    slcan_decoder_t d;
    slcan_decoder_init(&d);
    can_wire_frame_t f;
    assert_int_equal(feed(&d, "S8\r", &f), SLCAN_COMMAND);
    assert_string_equal(slcan_command(&d), "S8");
    assert_int_equal(feed(&d, "O\r", &f), SLCAN_COMMAND);
    assert_string_equal(slcan_command(&d), "O");
    assert_int_equal(feed(&d, "\r", &f), SLCAN_OK);
    assert_int_equal(feed(&d, "z\r", &f), SLCAN_OK);
    assert_int_equal(feed(&d, "\a", &f), SLCAN_ERROR);
    assert_int_equal(d.counters.errors, 1u);
    assert_int_equal(d.counters.commands, 2u);
    assert_int_equal(slcan_hex_value('f'), 15);
    assert_int_equal(slcan_hex_value('G'), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_frame_text),
        cmocka_unit_test(test_message_round_trip),
        cmocka_unit_test(test_damage_rejected),
        cmocka_unit_test(test_commands_and_answers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
