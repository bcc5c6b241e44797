/* SPDX-License-Identifier: Apache-2.0
 *
 * CAN frame log lines and bus time (see can_log.h).
 */
#include "can_log.h"

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "slcan.h"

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

/* Hexadecimal digits at *p (at most max of them) into *v; their number (0: none). */
static size_t parse_hex(const char **p, size_t max, unsigned long *v)
{
    size_t n = 0u;
    *v = 0u;
    while (n < max && slcan_hex_value((*p)[0]) >= 0) {
        *v = *v << 4 | (unsigned long)slcan_hex_value((*p)[0]);
        (*p)++;
        n++;
    }
    return n;
}

/* Every step stops at the line's NUL: a line may end anywhere (no newline, cut short). */
int can_log_parse(const char *line, can_wire_frame_t *f)
{
    memset(f, 0, sizeof *f);
    if (line[0] != '(') {
        return -1;
    }
    const char *p = strchr(line, ')');
    if (p == NULL || p[1] != ' ' || p[2] == ' ' || p[2] == '\0') {
        return -1;
    }
    p = strchr(p + 2, ' '); /* after "(time) ifname" */
    if (p == NULL) {
        return -1;
    }
    p++;
    unsigned long id;
    if (parse_hex(&p, 3u, &id) == 0u || *p != '#' || id > 0x7FFu) {
        return -1;
    }
    f->can_id = (uint32_t)id;
    p++;
    if (*p == '#') {
        f->fd = true;
        if (slcan_hex_value(p[1]) < 0) {
            return -1;
        }
        p += 2;
    }
    size_t n = 0u;
    while (n < CAN_FRAME_DATA_MAX && slcan_hex_value(p[0]) >= 0 && slcan_hex_value(p[1]) >= 0) {
        f->data[n++] = (uint8_t)(slcan_hex_value(p[0]) << 4 | slcan_hex_value(p[1]));
        p += 2;
    }
    f->len = (uint8_t)n;
    return (*p == '\0' || *p == '\n' || *p == '\r') && (f->fd || n <= 8u) ? 0 : -1;
}
