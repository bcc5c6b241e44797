/* SPDX-License-Identifier: Apache-2.0
 *
 * SLCAN, the Lawicel ASCII protocol of serial and USB-CAN adapters (Lawicel CANUSB/CAN232
 * manuals; the format the Linux slcan driver and can-utils' slcand speak), carrying the CAN
 * catalogue's classic frames (can_codec.h) over a serial line: a standard data frame is
 * "tIIILDD..\r" (t, three hex digits of the 11-bit identifier, the data length 0-8, two hex
 * digits a byte, carriage return). Command lines (O open, C close, Sn bit rate, ...) are told
 * apart from frames; a device answers a command with "\r" (ok) or BEL (error) and may confirm a
 * transmitted frame with "z\r". The decoder takes one byte at a time, never holds more than
 * one line, and rejects and counts what is not a well-formed line: a frame whose text was hit
 * by a dropped or changed byte either fails here or fails the transfer's CRC-32 afterwards.
 * Embedded-safe: the PIL target and the host's serial backend share it.
 */
#ifndef EDL_SLCAN_H
#define EDL_SLCAN_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "can_codec.h"

#define SLCAN_LINE_MAX       32u /* "t" + 3 + 1 + 16 and a margin: longer is not a classic frame */
#define SLCAN_FRAME_TEXT_MAX (1u + 3u + 1u + 16u + 1u) /* the longest frame line, with its \r */

typedef enum {
    SLCAN_NONE = 0,    /* nothing complete yet */
    SLCAN_FRAME = 1,   /* a data frame: *frame holds it */
    SLCAN_COMMAND = 2, /* a command line: slcan_command() gives its text */
    SLCAN_OK = 3,      /* an empty line: a command's "ok" (or "z", a frame sent) */
    SLCAN_ERROR = 4,   /* BEL: the other side refused a command */
    SLCAN_REJECTED = 5 /* a malformed or overlong line, counted */
} slcan_event_t;

typedef struct {
    uint64_t frames;          /* data frames decoded */
    uint64_t commands;        /* command lines */
    uint64_t rejected_syntax; /* lines that are neither: bad hex, length, identifier */
    uint64_t rejected_long;   /* lines longer than SLCAN_LINE_MAX */
    uint64_t errors;          /* BEL answers */
} slcan_counters_t;

typedef struct {
    char line[SLCAN_LINE_MAX];
    size_t len;
    bool overlong; /* the line outgrew the buffer: dropped at its \r */
    slcan_counters_t counters;
} slcan_decoder_t;

void slcan_decoder_init(slcan_decoder_t *d);

/* Takes one received byte; what completed, if anything (a frame into *frame). */
slcan_event_t slcan_decode_byte(slcan_decoder_t *d, uint8_t byte, can_wire_frame_t *frame);

/* The text of the command line just decoded (valid until the next byte), NUL-terminated. */
const char *slcan_command(const slcan_decoder_t *d);

/* The value of a hex digit (either case), -1 if c is not one (also for candump logs). */
int slcan_hex_value(char c);

/* The line of a classic data frame, "\r" included, into out (at least SLCAN_FRAME_TEXT_MAX
 * bytes); its length, 0 if the frame is not a classic one of at most 8 bytes. */
size_t slcan_encode(const can_wire_frame_t *f, char *out);

#endif
