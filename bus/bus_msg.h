/* SPDX-License-Identifier: Apache-2.0
 *
 * The messages every transport carries (DESIGN §3-§4), as fixed-size C structs: Hello,
 * TableLoad (segmented, CRC-32), TableAck, Sensors, Commands, FswTelemetry, Stop. Each
 * carries a header {run_id, seq, t_ns}. The DDS IDL and the CAN catalogue of later
 * transports mirror these fields one for one.
 */
#ifndef EDL_BUS_MSG_H
#define EDL_BUS_MSG_H

#include <stdint.h>

#include "fsw_types.h"

#define BUS_PROTOCOL_VERSION    1u
#define BUS_TABLE_SEGMENT_BYTES 48u /* fits one CAN FD frame with its segment header */
#define BUS_TABLE_SEGMENTS_MAX  32u /* 32 x 48 = 1536 bytes >= FSW_CONFIG_IMAGE_MAX */

typedef enum {
    BUS_MSG_HELLO = 1,
    BUS_MSG_TABLE_LOAD = 2,
    BUS_MSG_TABLE_ACK = 3,
    BUS_MSG_SENSORS = 4,
    BUS_MSG_COMMANDS = 5,
    BUS_MSG_TELEMETRY = 6,
    BUS_MSG_STOP = 7
} bus_msg_type_t;

typedef enum { BUS_ROLE_PLANT = 1, BUS_ROLE_FSW = 2 } bus_role_t;

typedef enum {
    BUS_STOP_COMPLETE = 0, /* a stop condition of the scenario was reached */
    BUS_STOP_FAILED = 1    /* the plant aborted the run (reason in its summary) */
} bus_stop_reason_t;

typedef struct {
    uint32_t run_id; /* chosen by the plant per run; samples of other runs are ignored */
    uint32_t seq;    /* frame number k (lockstep), or segment/attempt counter */
    int64_t t_ns;    /* simulated time of frame k */
} bus_header_t;

typedef struct {
    uint32_t role;             /* bus_role_t of the sender */
    uint32_t protocol_version; /* BUS_PROTOCOL_VERSION */
    uint32_t table_len;        /* plant: bytes of the table to come */
    uint32_t table_crc;        /* plant: CRC-32 of the table image */
} bus_hello_t;

typedef struct {
    uint32_t table_len;     /* whole image */
    uint32_t table_crc;     /* CRC-32 of the whole image */
    uint32_t segment_index; /* 0 .. segment_count-1 */
    uint32_t segment_count;
    uint32_t segment_len; /* valid bytes in this segment */
    uint8_t bytes[BUS_TABLE_SEGMENT_BYTES];
} bus_table_load_t;

typedef struct {
    uint32_t table_crc; /* CRC-32 the FSW computed over what it assembled */
    uint32_t status;    /* fsw_config_status_t (0 = accepted) */
} bus_table_ack_t;

typedef struct {
    fsw_commands_t cmd;
    uint32_t telemetry_follows; /* 1: an FswTelemetry with the same seq was sent too */
} bus_commands_t;

typedef struct {
    uint32_t reason; /* bus_stop_reason_t */
} bus_stop_t;

typedef struct {
    bus_msg_type_t type;
    bus_header_t header;
    union {
        bus_hello_t hello;
        bus_table_load_t table_load;
        bus_table_ack_t table_ack;
        fsw_sensors_t sensors;
        bus_commands_t commands;
        fsw_telemetry_t telemetry;
        bus_stop_t stop;
    } body;
} bus_msg_t;

#endif
