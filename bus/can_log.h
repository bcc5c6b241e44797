/* SPDX-License-Identifier: Apache-2.0
 *
 * Host-side CAN frame helpers: the worst-case time a frame occupies the bus (for the bus-load
 * figures) and the candump -L log line format (can-utils), written and parsed.
 */
#ifndef EDL_CAN_LOG_H
#define EDL_CAN_LOG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "can_codec.h"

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
