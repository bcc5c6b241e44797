/* SPDX-License-Identifier: Apache-2.0
 *
 * CAN transfers of bus messages, without sockets (testable anywhere): segmentation of a
 * message into CAN FD (64-byte) or classic (8-byte) frames, the receiving side's reassembly
 * with its checks and reject counters, the worst-case time a frame occupies the bus, and the
 * candump -L log line format.
 *
 * Frame i of a transfer has identifier base_id + i (can_catalogue.h); data byte 0 is the
 * per-message transfer counter (mod 256), the rest carries payload then CRC-32 (little-endian)
 * of the payload. A classic frame carries 7 transfer bytes, an FD frame 63; the last frame is
 * as long as needed (FD: rounded up to a valid FD length, zero padding). Every message has a
 * fixed size, so the receiver knows each frame's length exactly.
 */
#ifndef EDL_CAN_CODEC_H
#define EDL_CAN_CODEC_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "bus.h"
#include "can_catalogue.h"

#define CAN_FRAME_DATA_MAX 64u
#define CAN_TRANSFER_MAX   (CAN_PAYLOAD_MAX + 4u)

typedef struct {
    uint32_t can_id; /* 11-bit identifier */
    uint8_t len;     /* data bytes */
    bool fd;         /* CAN FD frame (bit-rate switch on) */
    uint8_t data[CAN_FRAME_DATA_MAX];
} can_wire_frame_t;

/* Frames of one transfer of m, and the data length of its last frame. */
size_t can_transfer_frames(const can_message_t *m, bool fd, uint8_t *last_len);

/* Splits msg into frames (at most cap); returns their number, 0 if cap is too small. */
size_t can_segment(const can_message_t *m, const bus_msg_t *msg, bool fd, uint8_t counter,
                   can_wire_frame_t *frames, size_t cap);

typedef bus_can_rx_counters_t can_rx_counters_t; /* see bus.h */

typedef struct {
    bool active;
    uint8_t counter;
    uint32_t next_index;
    size_t filled;
    bool have_previous;
    uint8_t previous_counter;
    uint8_t bytes[CAN_TRANSFER_MAX];
} can_rx_slot_t;

typedef struct {
    bus_role_t peer; /* accept only messages this role sends */
    bool fd;
    can_rx_slot_t slot[BUS_MSG_CHANNELS]; /* one per catalogue entry */
    can_rx_counters_t counters;
} can_reassembler_t;

void can_reassembler_init(can_reassembler_t *r, bus_role_t peer, bool fd);

/* Takes one received frame. 1: *out holds a complete, CRC-checked message; 0: nothing yet
 * (or the frame was rejected and counted). */
int can_reassemble(can_reassembler_t *r, const can_wire_frame_t *f, bus_msg_t *out);

/* Worst-case time (s) a data frame of len bytes occupies the bus: 11-bit identifier, maximal
 * bit stuffing, 3-bit intermission. Classic at nominal_bps; FD with bit-rate switch:
 * arbitration and end of frame at nominal_bps, data phase at data_bps (ISO 11898-1:2015
 * frame layout, CRC-17/21 with fixed stuff bits). */
double can_frame_bus_time_s(uint8_t len, bool fd, double nominal_bps, double data_bps);

/* "(sec.usec) IF ID#DATA" (classic) or "(sec.usec) IF ID##FDATA" (FD, flags nibble F) as
 * candump -L writes; returns the line length (without a newline). */
int can_log_format(char *line, size_t cap, int64_t unix_ns, const char *ifname,
                   const can_wire_frame_t *f);

/* Parses such a line; 0 ok, -1 if it is not one. */
int can_log_parse(const char *line, can_wire_frame_t *f);

#endif
