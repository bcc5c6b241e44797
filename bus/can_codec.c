/* SPDX-License-Identifier: Apache-2.0
 *
 * CAN transfer codec (see can_codec.h).
 */
#include "can_codec.h"

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "crc32.h"

#define CLASSIC_DATA 8u

/* Valid CAN FD data lengths above 8. */
static uint8_t fd_round_up(size_t n)
{
    static const uint8_t lens[] = {8, 12, 16, 20, 24, 32, 48, 64};
    if (n <= 8u) {
        return (uint8_t)n;
    }
    for (size_t i = 0u; i < sizeof lens; i++) {
        if (n <= lens[i]) {
            return lens[i];
        }
    }
    return 64u;
}

static size_t per_frame(bool fd)
{
    return (fd ? CAN_FRAME_DATA_MAX : CLASSIC_DATA) - 1u; /* byte 0: transfer counter */
}

size_t can_transfer_frames(const can_message_t *m, bool fd, uint8_t *last_len)
{
    size_t bytes = can_payload_bytes(m) + 4u, each = per_frame(fd);
    size_t n = (bytes + each - 1u) / each;
    size_t rest = bytes - (n - 1u) * each;
    *last_len = fd ? fd_round_up(rest + 1u) : (uint8_t)(rest + 1u);
    return n;
}

size_t can_segment(const can_message_t *m, const bus_msg_t *msg, bool fd, uint8_t counter,
                   can_wire_frame_t *frames, size_t cap)
{
    uint8_t transfer[CAN_TRANSFER_MAX];
    size_t len = can_payload_encode(m, msg, transfer);
    uint32_t crc = crc32_compute(transfer, len);
    for (int i = 0; i < 4; i++) {
        transfer[len++] = (uint8_t)(crc >> (8 * i));
    }
    uint8_t last_len;
    size_t n = can_transfer_frames(m, fd, &last_len), each = per_frame(fd);
    if (n > cap || n > CAN_ID_STRIDE) {
        return 0u;
    }
    for (size_t i = 0u; i < n; i++) {
        can_wire_frame_t *f = &frames[i];
        memset(f, 0, sizeof *f);
        f->can_id = m->base_id + (uint32_t)i;
        f->fd = fd;
        f->len = i + 1u < n ? (uint8_t)(each + 1u) : last_len;
        f->data[0] = counter;
        size_t off = i * each, take = len - off < each ? len - off : each;
        memcpy(&f->data[1], &transfer[off], take);
    }
    return n;
}

void can_reassembler_init(can_reassembler_t *r, bus_role_t peer, bool fd)
{
    memset(r, 0, sizeof *r);
    r->peer = peer;
    r->fd = fd;
}

/* Drops a transfer in progress; counts nothing itself. */
static void abandon(can_rx_slot_t *s)
{
    s->active = false;
    s->filled = 0u;
    s->next_index = 0u;
}

static int reject(can_rx_slot_t *s, uint64_t *counter)
{
    (*counter)++;
    abandon(s);
    return 0;
}

static bool zero_from(const uint8_t *p, size_t from, size_t to)
{
    for (size_t i = from; i < to; i++) {
        if (p[i] != 0u) {
            return false;
        }
    }
    return true;
}

int can_reassemble(can_reassembler_t *r, const can_wire_frame_t *f, bus_msg_t *out)
{
    size_t n_cat;
    const can_message_t *cat = can_catalogue(&n_cat);
    const can_message_t *m = can_catalogue_by_id(f->can_id);
    if (m == NULL || m->sender != r->peer) {
        r->counters.unknown_id++;
        return 0;
    }
    can_rx_slot_t *s = &r->slot[m - cat];
    uint8_t last_len;
    size_t n = can_transfer_frames(m, r->fd, &last_len), each = per_frame(r->fd);
    uint32_t index = f->can_id - m->base_id;
    bool last = index + 1u == n;
    size_t want_len = last ? last_len : each + 1u;
    if (index >= n || f->len != want_len || f->fd != r->fd) {
        return reject(s, &r->counters.rejected_length);
    }
    if (index == 0u) {
        if (s->active) {
            r->counters.rejected_sequence++; /* the previous transfer never completed */
        }
        s->active = true;
        s->counter = f->data[0];
        s->next_index = 0u;
        s->filled = 0u;
    } else if (!s->active || f->data[0] != s->counter || index != s->next_index) {
        return reject(s, &r->counters.rejected_sequence);
    }
    size_t total = can_payload_bytes(m) + 4u;
    size_t take = total - s->filled < each ? total - s->filled : each;
    if (last && !zero_from(f->data, 1u + take, f->len)) {
        return reject(s, &r->counters.rejected_length); /* padding must be zero */
    }
    memcpy(&s->bytes[s->filled], &f->data[1], take);
    s->filled += take;
    s->next_index = index + 1u;
    r->counters.frames++;
    if (!last) {
        return 0;
    }
    size_t len = total - 4u;
    uint32_t crc = (uint32_t)s->bytes[len] | (uint32_t)s->bytes[len + 1u] << 8 |
                   (uint32_t)s->bytes[len + 2u] << 16 | (uint32_t)s->bytes[len + 3u] << 24;
    if (crc32_compute(s->bytes, len) != crc) {
        return reject(s, &r->counters.rejected_crc);
    }
    if (s->have_previous && (uint8_t)(s->previous_counter + 1u) != s->counter) {
        r->counters.transfer_gaps++;
    }
    s->have_previous = true;
    s->previous_counter = s->counter;
    can_payload_decode(m, s->bytes, out);
    abandon(s);
    r->counters.transfers++;
    return 1;
}

double can_frame_bus_time_s(uint8_t len, bool fd, double nominal_bps, double data_bps)
{
    double n8 = 8.0 * len;
    if (!fd) {
        /* SOF..CRC (34 + 8n bits) stuffed every 4 bits at worst, + delimiters, ACK, EOF, IFS */
        double bits = 44.0 + n8 + floor((33.0 + n8) / 4.0) + 3.0;
        return bits / nominal_bps;
    }
    /* Arbitration (SOF, ID, RRS, IDE, FDF, res, BRS = 17 bits, 4 stuff bits) and the tail
     * (CRC delimiter, ACK, ACK delimiter, EOF 7, IFS 3) at the nominal rate. */
    double nominal_bits = 17.0 + 4.0 + 13.0;
    double crc_bits = len > 16u ? 21.0 : 17.0;
    double data_bits = 5.0 + n8 + floor((4.0 + n8) / 4.0) /* ESI, DLC, data, dynamic stuff */
                       + 4.0 + crc_bits + ceil((4.0 + crc_bits) / 4.0); /* count, CRC, fixed */
    return nominal_bits / nominal_bps + data_bits / data_bps;
}

int can_log_format(char *line, size_t cap, int64_t unix_ns, const char *ifname,
                   const can_wire_frame_t *f)
{
    char hex[2 * CAN_FRAME_DATA_MAX + 1];
    for (size_t i = 0u; i < f->len; i++) {
        snprintf(&hex[2u * i], 3, "%02X", f->data[i]);
    }
    hex[2u * f->len] = '\0';
    long long sec = (long long)(unix_ns / 1000000000LL);
    long usec = (long)((unix_ns % 1000000000LL) / 1000LL);
    if (f->fd) {
        return snprintf(line, cap, "(%lld.%06ld) %s %03" PRIX32 "##%X%s", sec, usec, ifname,
                        f->can_id, 1u /* bit-rate switch */, hex);
    }
    return snprintf(line, cap, "(%lld.%06ld) %s %03" PRIX32 "#%s", sec, usec, ifname, f->can_id,
                    hex);
}

static int hex_nibble(char c)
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

int can_log_parse(const char *line, can_wire_frame_t *f)
{
    memset(f, 0, sizeof *f);
    const char *p = strchr(line, ')');
    p = p != NULL ? strchr(p + 2, ' ') : NULL; /* after "(time) ifname" */
    if (p == NULL) {
        return -1;
    }
    char *end = NULL;
    unsigned long id = strtoul(p + 1, &end, 16);
    if (end == p + 1 || *end != '#' || id > 0x7FFu) {
        return -1;
    }
    f->can_id = (uint32_t)id;
    p = end + 1;
    if (*p == '#') {
        f->fd = true;
        if (hex_nibble(p[1]) < 0) {
            return -1;
        }
        p += 2;
    }
    size_t n = 0u;
    while (hex_nibble(p[0]) >= 0 && hex_nibble(p[1]) >= 0 && n < CAN_FRAME_DATA_MAX) {
        f->data[n++] = (uint8_t)(hex_nibble(p[0]) << 4 | hex_nibble(p[1]));
        p += 2;
    }
    f->len = (uint8_t)n;
    return (*p == '\0' || *p == '\n' || *p == '\r') && (f->fd || n <= 8u) ? 0 : -1;
}
