/* SPDX-License-Identifier: Apache-2.0
 * test_can_codec.c - cmocka tests of the CAN frame catalogue and transfer codec
 * (bus/can_catalogue.c, bus/can_codec.c), with no CAN socket: identifier plan (unique,
 * disjoint, priority order), frame counts and lengths for CAN FD and classic CAN, bit-exact
 * round trips of every message, rejection and counting of frames with a bad CRC, a wrong
 * sequence, a wrong length or padding, unknown identifiers, and recovery afterwards; the
 * worst-case bus time of a classic frame against the published 135 bits for 8 bytes; and
 * candump -L lines both ways; the Sensors short form (sent exactly when the IMU and radar fields
 * are all zero bytes, delivered bit-identical, its own identifiers and transfer counter).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "can_codec.h"
#include "can_log.h"

static uint64_t rng = 0x9E3779B97F4A7C15ull;

static uint8_t random_byte(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (uint8_t)rng;
}

/* A message of m's type whose every payload field holds random bits. */
static bus_msg_t random_msg(const can_message_t *m)
{
    uint8_t payload[CAN_PAYLOAD_MAX];
    for (size_t i = 0u; i < can_payload_bytes(m); i++) {
        payload[i] = random_byte();
    }
    bus_msg_t msg;
    can_payload_decode(m, payload, &msg);
    return msg;
}

/* Payload bytes of a message (the wire content the round trip must preserve). */
static size_t payload_of(const can_message_t *m, const bus_msg_t *msg, uint8_t *buf)
{
    return can_payload_encode(m, msg, buf);
}

static void test_catalogue_plan(void **state)
{
    (void)state;
    size_t n;
    const can_message_t *c = can_catalogue(&n);
    assert_int_equal(n, BUS_MSG_CHANNELS);
    size_t shorts = 0u;
    for (size_t i = 0u; i < n; i++) {
        assert_true(c[i].base_id + CAN_ID_STRIDE - 1u <= 0x7FFu); /* 11-bit */
        uint8_t last;
        size_t frames = can_transfer_frames(&c[i], false, &last);
        if (c[i].base_id % CAN_ID_STRIDE != 0u) {
            /* a short form: in its message's block, after that message's classic frames, with a
             * prefix of its field list */
            shorts++;
            assert_true(i > 0u && c[i - 1u].type == c[i].type && c[i - 1u].sender == c[i].sender);
            assert_ptr_equal(c[i].fields, c[i - 1u].fields);
            assert_true(c[i].n_fields < c[i - 1u].n_fields);
            uint8_t l;
            assert_true(c[i - 1u].base_id + can_transfer_frames(&c[i - 1u], false, &l) <=
                        c[i].base_id);
            assert_ptr_equal(can_catalogue_find(c[i].type, c[i].sender), &c[i - 1u]);
        } else {
            assert_ptr_equal(can_catalogue_find(c[i].type, c[i].sender), &c[i]);
        }
        if (i > 0u) {
            assert_true(c[i].base_id > c[i - 1u].base_id); /* disjoint, in priority order */
        }
        assert_true(c[i].base_id % CAN_ID_STRIDE + frames <= CAN_ID_STRIDE);
        assert_ptr_equal(can_catalogue_by_id(c[i].base_id + 5u), &c[i]);
        assert_ptr_equal(can_catalogue_by_id(c[i].base_id + (uint32_t)frames - 1u), &c[i]);
        assert_true(can_payload_bytes(&c[i]) <= CAN_PAYLOAD_MAX);
    }
    assert_int_equal(shorts, 1u); /* the Sensors' */
    /* Stop, then Commands: the highest priorities. */
    assert_int_equal(c[0].type, BUS_MSG_STOP);
    assert_int_equal(c[1].type, BUS_MSG_COMMANDS);
    assert_null(can_catalogue_by_id(0x7FFu));
    assert_null(can_catalogue_find(BUS_MSG_SENSORS, BUS_ROLE_FSW));
}

static void test_frame_counts_and_lengths(void **state)
{
    (void)state;
    const can_message_t *s = can_catalogue_find(BUS_MSG_SENSORS, BUS_ROLE_PLANT);
    /* header 16 + t_ns 8 + 15 doubles + mass 8 + flags 4 + quaternion 32 + IMU 48 + radar 96
     * + mask 4 = 336 bytes, + CRC 4 = 340 */
    assert_int_equal(can_payload_bytes(s), 336u);
    uint8_t last;
    assert_int_equal(can_transfer_frames(s, true, &last), 6u);   /* 5 x 63 + 25 */
    assert_int_equal(last, 32u);                                 /* 26 rounded up to an FD length */
    assert_int_equal(can_transfer_frames(s, false, &last), 49u); /* 48 x 7 + 4 */
    assert_int_equal(last, 5u);
    const can_message_t *stop = can_catalogue_find(BUS_MSG_STOP, BUS_ROLE_PLANT);
    assert_int_equal(can_transfer_frames(stop, true, &last), 1u); /* 20 + 4 + counter = 25 */
    assert_int_equal(last, 32u);
    assert_int_equal(can_transfer_frames(stop, false, &last), 4u);
    /* the short form: without IMU 48, radar 96 and mask 4: 188 bytes, + CRC 4 = 192 */
    const can_message_t *sh = can_catalogue_by_id(0x1C0u);
    assert_non_null(sh);
    assert_true(sh != s && sh->type == BUS_MSG_SENSORS && sh->sender == BUS_ROLE_PLANT);
    assert_int_equal(can_payload_bytes(sh), 188u);
    assert_int_equal(can_transfer_frames(sh, true, &last), 4u); /* 3 x 63 + 3 */
    assert_int_equal(last, 4u);
    assert_int_equal(can_transfer_frames(sh, false, &last), 28u); /* 27 x 7 + 3 */
    assert_int_equal(last, 4u);
}

/* Sensors of a perfect-navigation frame: state, mass, flags and attitude set, no IMU or radar. */
static bus_msg_t perfect_nav_sensors(void)
{
    bus_msg_t m;
    memset(&m, 0, sizeof m);
    m.type = BUS_MSG_SENSORS;
    m.header.run_id = 77u;
    m.header.seq = 1234u;
    m.header.t_ns = 61700000000LL;
    fsw_sensors_t *b = &m.body.sensors;
    b->t_ns = m.header.t_ns;
    for (int i = 0; i < 3; i++) {
        b->pos_pci_m[i] = 3.39e6 * (i + 1);
        b->vel_pci_mps[i] = -5.8e3 / (i + 1);
        b->pos_pcpf_m[i] = 3.38e6 * (i + 1);
        b->vel_pcpf_mps[i] = -5.6e3 / (i + 1);
        b->sensed_accel_pci_mps2[i] = 12.5 * (i + 1);
    }
    b->mass_kg = 3257.0;
    b->status_flags = FSW_SENSORS_NAV_PERFECT;
    b->q_pci_from_body[0] = 0.5;
    b->q_pci_from_body[3] = -0.5;
    return m;
}

/* Sent over fd or classic CAN through a fresh reassembler: the entry used and what arrived. */
static const can_message_t *send_receive(const bus_msg_t *in, bool fd, uint8_t counter,
                                         can_reassembler_t *r, bus_msg_t *out)
{
    const can_message_t *m = can_catalogue_for(in, BUS_ROLE_PLANT);
    can_wire_frame_t f[CAN_ID_STRIDE];
    size_t k = can_segment(m, in, fd, counter, f, CAN_ID_STRIDE);
    int delivered = 0;
    for (size_t j = 0u; j < k; j++) {
        delivered += can_reassemble(r, &f[j], out);
    }
    assert_int_equal(delivered, 1);
    return m;
}

/* The short form goes out exactly when the IMU and radar fields are all zero bytes (-0.0 is
 * not: its sign bit is set), and either form arrives bit-identical to what was sent. */
static void test_sensors_short_form(void **state)
{
    (void)state;
    const can_message_t *full = can_catalogue_find(BUS_MSG_SENSORS, BUS_ROLE_PLANT);
    const can_message_t *sh = can_catalogue_by_id(0x1C0u);
    for (int fd = 0; fd < 2; fd++) {
        can_reassembler_t r;
        can_reassembler_init(&r, BUS_ROLE_PLANT, fd == 1);
        uint8_t counter[2] = {0u, 0u};
        for (int variant = 0; variant < 8; variant++) {
            bus_msg_t in = perfect_nav_sensors(), out;
            fsw_sensors_t *b = &in.body.sensors;
            switch (variant) {
            case 1:
                b->imu_dv_body_mps[0] = 1e-3;
                break;
            case 2:
                b->imu_dtheta_body_rad[2] = -2e-6;
                break;
            case 3:
                b->radar_range_m[5] = 1500.0;
                break;
            case 4:
                b->radar_vel_mps[0] = -0.0;
                break;
            case 5:
                b->radar_valid_mask = 0x20u;
                break;
            case 6:
                memset(b->q_pci_from_body, 0, sizeof b->q_pci_from_body);
                break; /* still short */
            case 7:
                b->status_flags = FSW_SENSORS_NAV_INIT;
                break; /* still short */
            default:
                break;
            }
            bool want_short = variant == 0 || variant >= 6;
            size_t which = want_short ? 0u : 1u;
            const can_message_t *m = send_receive(&in, fd == 1, counter[which]++, &r, &out);
            assert_ptr_equal(m, want_short ? sh : full);
            assert_int_equal(out.type, BUS_MSG_SENSORS);
            assert_memory_equal(&out.header, &in.header, sizeof in.header);
            assert_memory_equal(&out.body.sensors, &in.body.sensors, sizeof in.body.sensors);
        }
        /* the two forms alternated, each with its own transfer counter: no gap seen */
        assert_int_equal(r.counters.transfers, 8u);
        assert_int_equal(r.counters.transfer_gaps, 0u);
        /* a frame past the short form's last one, and one past the full form's, are refused */
        can_wire_frame_t f[CAN_ID_STRIDE];
        bus_msg_t in = perfect_nav_sensors(), out;
        size_t k = can_segment(sh, &in, fd == 1, counter[0], f, CAN_ID_STRIDE);
        f[k - 1u].can_id += 1u;
        for (size_t j = 0u; j < k; j++) {
            assert_int_equal(can_reassemble(&r, &f[j], &out), 0);
        }
        can_wire_frame_t beyond = f[0];
        beyond.can_id = full->base_id + (fd == 1 ? 6u : 49u);
        assert_int_equal(can_reassemble(&r, &beyond, &out), 0);
        assert_int_equal(r.counters.rejected_length, 2u);
    }
    /* Every other message has a single form. */
    size_t n;
    const can_message_t *c = can_catalogue(&n);
    for (size_t i = 0u; i < n; i++) {
        if (c[i].type != BUS_MSG_SENSORS) {
            bus_msg_t zero;
            memset(&zero, 0, sizeof zero);
            zero.type = (bus_msg_type_t)c[i].type;
            assert_ptr_equal(can_catalogue_for(&zero, c[i].sender),
                             can_catalogue_find(zero.type, c[i].sender));
        }
    }
}

static void round_trip(bool fd)
{
    size_t n;
    const can_message_t *c = can_catalogue(&n);
    for (size_t i = 0u; i < n; i++) {
        can_reassembler_t r;
        can_reassembler_init(&r, c[i].sender, fd);
        for (int rep = 0; rep < 20; rep++) {
            bus_msg_t in = random_msg(&c[i]), out;
            can_wire_frame_t frames[CAN_ID_STRIDE];
            size_t k = can_segment(&c[i], &in, fd, (uint8_t)rep, frames, CAN_ID_STRIDE);
            assert_true(k > 0u);
            for (size_t j = 0u; j < k; j++) {
                assert_int_equal(can_reassemble(&r, &frames[j], &out), j + 1u == k ? 1 : 0);
            }
            uint8_t a[CAN_PAYLOAD_MAX], b[CAN_PAYLOAD_MAX];
            size_t la = payload_of(&c[i], &in, a), lb = payload_of(&c[i], &out, b);
            assert_int_equal(la, lb);
            assert_memory_equal(a, b, la);
            assert_int_equal(out.type, c[i].type);
        }
        assert_int_equal(r.counters.transfers, 20u);
        assert_int_equal(r.counters.transfer_gaps, 0u);
        assert_int_equal(r.counters.rejected_crc + r.counters.rejected_sequence +
                             r.counters.rejected_length + r.counters.unknown_id,
                         0u);
    }
}

static void test_round_trip_fd(void **state)
{
    (void)state;
    round_trip(true);
}

static void test_round_trip_classic(void **state)
{
    (void)state;
    round_trip(false);
}

/* Doubles survive bit for bit, including the awkward ones. */
static void test_doubles_bit_exact(void **state)
{
    (void)state;
    const can_message_t *s = can_catalogue_find(BUS_MSG_SENSORS, BUS_ROLE_PLANT);
    bus_msg_t in, out;
    memset(&in, 0, sizeof in);
    in.type = BUS_MSG_SENSORS;
    in.header.t_ns = -123456789012345LL;
    in.body.sensors.pos_pci_m[0] = 1.0 / 3.0;
    in.body.sensors.pos_pci_m[1] = -0.0;
    in.body.sensors.pos_pci_m[2] = 4.9406564584124654e-324; /* smallest subnormal */
    in.body.sensors.mass_kg = NAN;
    can_wire_frame_t f[CAN_ID_STRIDE];
    size_t k = can_segment(s, &in, false, 9u, f, CAN_ID_STRIDE);
    can_reassembler_t r;
    can_reassembler_init(&r, BUS_ROLE_PLANT, false);
    for (size_t j = 0u; j < k; j++) {
        (void)can_reassemble(&r, &f[j], &out);
    }
    assert_int_equal(r.counters.transfers, 1u);
    assert_memory_equal(&in.body.sensors.pos_pci_m, &out.body.sensors.pos_pci_m,
                        sizeof in.body.sensors.pos_pci_m);
    assert_memory_equal(&in.body.sensors.mass_kg, &out.body.sensors.mass_kg, sizeof(double));
    assert_true(out.header.t_ns == in.header.t_ns);
}

/* Frames of a Sensors transfer, CAN FD. */
static size_t sensors_frames(can_wire_frame_t *f, uint8_t counter, bus_msg_t *in)
{
    const can_message_t *s = can_catalogue_find(BUS_MSG_SENSORS, BUS_ROLE_PLANT);
    *in = random_msg(s);
    return can_segment(s, in, true, counter, f, CAN_ID_STRIDE);
}

static void feed(can_reassembler_t *r, const can_wire_frame_t *f, size_t n, int *delivered)
{
    bus_msg_t out;
    for (size_t j = 0u; j < n; j++) {
        *delivered += can_reassemble(r, &f[j], &out);
    }
}

static void test_rejects_counted_and_recovered(void **state)
{
    (void)state;
    can_reassembler_t r;
    can_reassembler_init(&r, BUS_ROLE_PLANT, true);
    can_wire_frame_t f[CAN_ID_STRIDE];
    bus_msg_t in;
    int delivered = 0;
    uint8_t counter = 0u;

    size_t n = sensors_frames(f, counter++, &in); /* bad CRC: one payload bit flipped */
    f[1].data[10] ^= 0x20u;
    feed(&r, f, n, &delivered);
    assert_int_equal(r.counters.rejected_crc, 1u);

    n = sensors_frames(f, counter++, &in); /* a frame missing: sequence */
    feed(&r, &f[0], 1u, &delivered);
    feed(&r, &f[2], 1u, &delivered);
    assert_int_equal(r.counters.rejected_sequence, 1u);

    n = sensors_frames(f, counter++, &in); /* a frame of another transfer counter */
    f[1].data[0] ^= 0x01u;
    feed(&r, f, n, &delivered);
    assert_int_equal(r.counters.rejected_sequence, 6u); /* frame 1, then orphan frames 2-5 */

    n = sensors_frames(f, counter++, &in); /* wrong length */
    f[0].len = 32u;
    feed(&r, f, 1u, &delivered);
    assert_int_equal(r.counters.rejected_length, 1u);

    n = sensors_frames(f, counter++, &in); /* non-zero padding in the last frame */
    f[n - 1u].data[f[n - 1u].len - 1u] = 0xAAu;
    feed(&r, f, n, &delivered);
    assert_int_equal(r.counters.rejected_length, 2u);

    can_wire_frame_t stranger = f[0]; /* an identifier outside the catalogue, and our own */
    stranger.can_id = 0x7F0u;
    feed(&r, &stranger, 1u, &delivered);
    stranger.can_id = 0x100u; /* Commands: the FSW's, not what a plant-role peer sends */
    feed(&r, &stranger, 1u, &delivered);
    assert_int_equal(r.counters.unknown_id, 2u);

    can_wire_frame_t classic = f[0]; /* a classic frame on an FD link */
    classic.fd = false;
    classic.len = 8u;
    feed(&r, &classic, 1u, &delivered);
    assert_int_equal(r.counters.rejected_length, 3u);
    assert_int_equal(delivered, 0);

    n = sensors_frames(f, counter++, &in); /* and a good one gets through */
    bus_msg_t out;
    for (size_t j = 0u; j < n; j++) {
        delivered += can_reassemble(&r, &f[j], &out);
    }
    assert_int_equal(delivered, 1);
    assert_memory_equal(&out.body.sensors, &in.body.sensors, sizeof in.body.sensors);
    assert_int_equal(r.counters.transfer_gaps, 0u);      /* the first one delivered */
    n = sensors_frames(f, (uint8_t)(counter + 3u), &in); /* three transfers never seen */
    feed(&r, f, n, &delivered);
    assert_int_equal(r.counters.transfer_gaps, 1u);
}

static void test_bus_time(void **state)
{
    (void)state;
    /* Classic, 11-bit ID, 8 bytes, worst-case stuffing + intermission: 135 bits. */
    assert_true(fabs(can_frame_bus_time_s(8u, false, 1e6, 5e6) - 135e-6) < 1e-12);
    assert_true(fabs(can_frame_bus_time_s(8u, false, 5e5, 5e6) - 270e-6) < 1e-12);
    /* 0 bytes: 44 + 8 stuff + 3 = 55 bits. */
    assert_true(fabs(can_frame_bus_time_s(0u, false, 1e6, 5e6) - 55e-6) < 1e-12);
    /* FD: longer frames take longer; the data phase scales with the data rate only. */
    double fd64 = can_frame_bus_time_s(64u, true, 1e6, 5e6);
    double fd64_fast = can_frame_bus_time_s(64u, true, 1e6, 8e6);
    assert_true(fd64 > can_frame_bus_time_s(48u, true, 1e6, 5e6));
    assert_true(fd64_fast < fd64 && fd64_fast > 34e-6);
    /* 64 bytes at 1/5 Mbit/s: 34 nominal bits + 678 data bits = 169.6 us. */
    assert_true(fabs(fd64 - (34e-6 + 678.0 / 5e6)) < 1e-12);
    /* One FD frame of 64 bytes beats the 9 classic frames carrying the same 63 bytes. */
    assert_true(fd64 < 9.0 * can_frame_bus_time_s(8u, false, 1e6, 5e6));
}

static void test_log_lines(void **state)
{
    (void)state;
    can_wire_frame_t f, g;
    memset(&f, 0, sizeof f);
    f.can_id = 0x181u;
    f.len = 12u;
    f.fd = true;
    for (uint8_t i = 0u; i < 12u; i++) {
        f.data[i] = (uint8_t)(0xA0u + i);
    }
    char line[256];
    can_log_format(line, sizeof line, 1700000000123456789LL, "vcan0", &f);
    assert_string_equal(line, "(1700000000.123456) vcan0 181##1A0A1A2A3A4A5A6A7A8A9AAAB");
    assert_int_equal(can_log_parse(line, &g), 0);
    assert_true(g.can_id == f.can_id && g.len == f.len && g.fd);
    assert_memory_equal(g.data, f.data, f.len);
    assert_int_equal(can_log_parse("(1700000000.000001) vcan0 080#0102030405060708", &g), 0);
    assert_true(g.can_id == 0x080u && g.len == 8u && !g.fd && g.data[7] == 8u);
    assert_int_equal(can_log_parse("(1700000000.000001) vcan0 080#010203040506070809", &g), -1);
    assert_int_equal(can_log_parse("garbage", &g), -1);
    assert_int_equal(can_log_parse("(1.0) vcan0 G00#00", &g), -1);
}

/* can_segment checks before it writes anything: a message too large for the transfer buffer
 * (six 200-byte U8 fields: 1216 payload bytes against CAN_TRANSFER_MAX = 1028) or for the
 * caller's frames is refused with the frames untouched. The first used to be encoded into the
 * 1028-byte stack buffer before the frame count was checked (AddressSanitizer: stack overflow). */
static void test_segment_checks_first(void **state)
{
    (void)state;
    static const edl_msg_field_t big_fields[] = {
        {"a", 0u, EDL_T_U8, 200u, ""}, {"b", 0u, EDL_T_U8, 200u, ""}, {"c", 0u, EDL_T_U8, 200u, ""},
        {"d", 0u, EDL_T_U8, 200u, ""}, {"e", 0u, EDL_T_U8, 200u, ""}, {"f", 0u, EDL_T_U8, 200u, ""},
    };
    const can_message_t big = {BUS_MSG_TELEMETRY, BUS_ROLE_FSW, "Big", "big", 0x400u,
                               big_fields,        6u,           200u};
    assert_true(can_payload_bytes(&big) + 4u > CAN_TRANSFER_MAX);
    bus_msg_t msg;
    memset(&msg, 0x5A, sizeof msg);
    can_wire_frame_t frames[CAN_ID_STRIDE];
    memset(frames, 0xEE, sizeof frames);
    assert_int_equal(can_segment(&big, &msg, true, 0u, frames, CAN_ID_STRIDE), 0u);
    assert_int_equal(frames[0].data[0], 0xEEu);
    /* a real message and too few frames: refused, nothing written */
    const can_message_t *s = can_catalogue_find(BUS_MSG_SENSORS, BUS_ROLE_PLANT);
    assert_int_equal(can_segment(s, &msg, false, 7u, frames, 48u), 0u); /* it needs 49 */
    assert_int_equal(frames[0].can_id, 0xEEEEEEEEu);
    assert_int_equal(can_segment(s, &msg, false, 7u, frames, 49u), 49u);
    assert_int_equal(frames[0].can_id, s->base_id);
}

/* A line may end anywhere, with no newline: every prefix of a log line, each in a heap buffer of
 * exactly its size (so AddressSanitizer sees one byte read past it), parses or is refused
 * without reading beyond its NUL. "(1)" used to make the parser look two bytes past the ')'. */
static void test_log_line_cut_anywhere(void **state)
{
    (void)state;
    const char *full = "(1700000000.000001) vcan0 181##1A0A1A2A3";
    size_t n = strlen(full);
    int parsed = 0;
    for (size_t cut = 0u; cut <= n; cut++) {
        char *line = malloc(cut + 1u);
        assert_non_null(line);
        memcpy(line, full, cut);
        line[cut] = '\0';
        can_wire_frame_t g;
        if (can_log_parse(line, &g) == 0) {
            parsed++;
            assert_true(g.can_id == 0x181u && g.len == (g.fd ? (cut - (n - 8u)) / 2u : 0u));
        }
        free(line);
    }
    /* the cuts that are lines: "181#" (classic, no data), "181##1" (FD, no data), then each
     * whole data byte up to the full line */
    assert_int_equal(parsed, 6);
    const char *shorts[] = {"(1)", "(1) ", "(1) vcan0", "(1) vcan0 ", "(1) vcan0 080", ")", "("};
    for (size_t i = 0u; i < sizeof shorts / sizeof shorts[0]; i++) {
        size_t len = strlen(shorts[i]);
        char *line = malloc(len + 1u);
        assert_non_null(line);
        memcpy(line, shorts[i], len + 1u);
        can_wire_frame_t g;
        assert_int_equal(can_log_parse(line, &g), -1);
        free(line);
    }
    can_wire_frame_t g;
    assert_int_equal(can_log_parse("(1) vcan0 080#", &g), 0); /* a frame with no data */
    assert_true(g.can_id == 0x080u && g.len == 0u && !g.fd);
    assert_int_equal(can_log_parse("(1) vcan0 800#00", &g), -1); /* beyond 11 bits */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_catalogue_plan),
        cmocka_unit_test(test_frame_counts_and_lengths),
        cmocka_unit_test(test_sensors_short_form),
        cmocka_unit_test(test_round_trip_fd),
        cmocka_unit_test(test_round_trip_classic),
        cmocka_unit_test(test_doubles_bit_exact),
        cmocka_unit_test(test_rejects_counted_and_recovered),
        cmocka_unit_test(test_bus_time),
        cmocka_unit_test(test_log_lines),
        cmocka_unit_test(test_log_line_cut_anywhere),
        cmocka_unit_test(test_segment_checks_first),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
