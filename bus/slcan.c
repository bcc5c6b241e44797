/* SPDX-License-Identifier: Apache-2.0
 *
 * SLCAN line codec (see slcan.h).
 */
#include "slcan.h"

#include <string.h>

#define SLCAN_CR  '\r'
#define SLCAN_BEL '\a'

static const char HEX[] = "0123456789ABCDEF";

void slcan_decoder_init(slcan_decoder_t *d)
{
    memset(d, 0, sizeof *d);
}

int slcan_hex_value(char c)
{
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    return -1;
}

/* n hex digits from text; -1 if one is not a digit. */
static int32_t hex_field(const char *text, size_t n)
{
    int32_t v = 0;
    for (size_t i = 0u; i < n; i++) {
        int h = slcan_hex_value(text[i]);
        if (h < 0) {
            return -1;
        }
        v = v * 16 + h;
    }
    return v;
}

/* "tIIIL" + 2L hex digits: 0 and the frame, or -1. */
static int parse_frame(const char *line, size_t len, can_wire_frame_t *f)
{
    if (len < 5u) {
        return -1;
    }
    int32_t id = hex_field(&line[1], 3u);
    int dlc = slcan_hex_value(line[4]);
    if (id < 0 || id > 0x7FF || dlc < 0 || dlc > 8 || len != 5u + 2u * (size_t)dlc) {
        return -1;
    }
    memset(f, 0, sizeof *f);
    f->can_id = (uint32_t)id;
    f->len = (uint8_t)dlc;
    f->fd = false;
    for (int i = 0; i < dlc; i++) {
        int32_t b = hex_field(&line[5 + 2 * i], 2u);
        if (b < 0) {
            return -1;
        }
        f->data[i] = (uint8_t)b;
    }
    return 0;
}

/* A command line: an upper-case command letter (not t, T, r, R: frames), then printable text. */
static bool is_command(const char *line, size_t len)
{
    if (len == 0u || line[0] < 'A' || line[0] > 'Z' || line[0] == 'T' || line[0] == 'R') {
        return false;
    }
    for (size_t i = 1u; i < len; i++) {
        if (line[i] < ' ' || line[i] > '~') {
            return false;
        }
    }
    return true;
}

static slcan_event_t end_of_line(slcan_decoder_t *d, can_wire_frame_t *frame)
{
    size_t len = d->len;
    bool overlong = d->overlong;
    d->len = 0u;
    d->overlong = false;
    if (overlong) {
        d->counters.rejected_long++;
        return SLCAN_REJECTED;
    }
    if (len == 0u || (len == 1u && (d->line[0] == 'z' || d->line[0] == 'Z'))) {
        return SLCAN_OK;
    }
    if (d->line[0] == 't') {
        if (parse_frame(d->line, len, frame) == 0) {
            d->counters.frames++;
            return SLCAN_FRAME;
        }
    } else if (is_command(d->line, len)) {
        d->line[len] = '\0';
        d->counters.commands++;
        return SLCAN_COMMAND;
    }
    d->counters.rejected_syntax++;
    return SLCAN_REJECTED;
}

slcan_event_t slcan_decode_byte(slcan_decoder_t *d, uint8_t byte, can_wire_frame_t *frame)
{
    if (byte == (uint8_t)SLCAN_CR) {
        return end_of_line(d, frame);
    }
    if (byte == (uint8_t)SLCAN_BEL && d->len == 0u) {
        d->counters.errors++;
        return SLCAN_ERROR;
    }
    if (d->len + 1u >= SLCAN_LINE_MAX) { /* room for the NUL of a command */
        d->overlong = true;
        return SLCAN_NONE;
    }
    d->line[d->len++] = (char)byte;
    return SLCAN_NONE;
}

const char *slcan_command(const slcan_decoder_t *d)
{
    return d->line;
}

size_t slcan_encode(const can_wire_frame_t *f, char *out)
{
    if (f->fd || f->len > 8u || f->can_id > 0x7FFu) {
        return 0u;
    }
    size_t n = 0u;
    out[n++] = 't';
    out[n++] = HEX[(f->can_id >> 8) & 0xFu];
    out[n++] = HEX[(f->can_id >> 4) & 0xFu];
    out[n++] = HEX[f->can_id & 0xFu];
    out[n++] = HEX[f->len];
    for (uint8_t i = 0u; i < f->len; i++) {
        out[n++] = HEX[f->data[i] >> 4];
        out[n++] = HEX[f->data[i] & 0xFu];
    }
    out[n++] = SLCAN_CR;
    return n;
}
