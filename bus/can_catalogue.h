/* SPDX-License-Identifier: Apache-2.0
 *
 * The CAN frame catalogue of the bus messages (docs/design.md §4; idl/edl.idl). Each message and
 * direction has a base CAN identifier (11-bit; lower = higher priority: Stop and Commands
 * first); frame i of a transfer goes out on base + i. A message travels as one transfer:
 * its payload (header {run_id, seq, t_ns} then the body fields in IDL order, little-endian,
 * doubles bit-exact) followed by the CRC-32 of the payload. The entries and their field lists
 * are generated from idl/messages.toml with the DDS IDL, so the two transports cannot drift.
 *
 * Short forms (a sender's can_short in idl/messages.toml): a second entry of the same message
 * and sender, on its own base identifier, carrying only the first n_fields of the field list.
 * can_catalogue_for sends a message in its short form when every field past those packs to
 * zero bytes, and can_payload_decode leaves the missing fields zero, so a message arrives
 * bit-identical in either form. The Sensors use one: without IMU and radar data (perfect
 * navigation) they are 188 payload bytes, 28 classic frames, instead of 336 and 49.
 */
#ifndef EDL_CAN_CATALOGUE_H
#define EDL_CAN_CATALOGUE_H

#include <stddef.h>
#include <stdint.h>

#include "bus_msg.h"
#include "edl_desc.h"
#include "edl_msg_desc.h"

#define CAN_ID_STRIDE   0x80u /* identifiers per message: at most 128 frames a transfer */
#define CAN_PAYLOAD_MAX 1024u /* bytes of the largest message payload (checked below) */

/* A module whose telemetry outgrows CAN fails the build here, not the first run: the largest
 * message (FswTelemetry, which grows with the module list) must fit the transfer buffer and,
 * in classic frames of 7 payload bytes with its CRC-32, the identifiers of one message. */
_Static_assert(BUS_MSG_PACKED_MAX <= CAN_PAYLOAD_MAX, "a message outgrew the CAN transfer buffer");
_Static_assert((BUS_MSG_PACKED_MAX + 4u + 6u) / 7u <= CAN_ID_STRIDE,
               "a message needs more classic CAN frames than it has identifiers");

/* One catalogue entry: a message and its sender, its base identifier and field list
 * (generated from idl/messages.toml, edl_msg_desc.h). */
typedef edl_msg_info_t can_message_t;

/* The catalogue, in priority (identifier) order; n set to its length. */
const can_message_t *can_catalogue(size_t *n);

/* The entry for a message type and sender with all its fields (not a short form), or NULL. */
const can_message_t *can_catalogue_find(bus_msg_type_t type, bus_role_t sender);

/* The entry to send msg on from sender: its shortest form whose missing fields are all zero
 * bytes in msg (the full entry when there is no such form), or NULL. */
const can_message_t *can_catalogue_for(const bus_msg_t *msg, bus_role_t sender);

/* The entry whose identifier range holds can_id (frame index = can_id - base_id), or NULL: the
 * entry with the highest base_id at or below can_id in the same CAN_ID_STRIDE block. */
const can_message_t *can_catalogue_by_id(uint32_t can_id);

/* Bytes of the payload (header + fields, without the CRC). */
size_t can_payload_bytes(const can_message_t *m);

/* Payload of msg (header + body) into buf; returns the length (can_payload_bytes). */
size_t can_payload_encode(const can_message_t *m, const bus_msg_t *msg, uint8_t *buf);

/* bus_msg_t from a payload of exactly can_payload_bytes(m) bytes. */
void can_payload_decode(const can_message_t *m, const uint8_t *buf, bus_msg_t *msg);

#endif
