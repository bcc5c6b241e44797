/* SPDX-License-Identifier: Apache-2.0
 *
 * SocketCAN backend of the bus API (docs/design.md §4; catalogue in can_catalogue.c, transfers in
 * can_codec.c). A raw CAN socket on one interface, CAN FD frames by default (classic 8-byte
 * frames as an option), kernel receive filters for the peer's identifier ranges, error frames
 * received and counted, kernel receive timestamps (SO_TIMESTAMPNS) and drop counts
 * (SO_RXQ_OVFL). A full transmit queue (ENOBUFS) is retried a bounded number of times, then
 * reported as BUS_E_FULL. libsocketcan brings a down interface up and reads its state and
 * bit timing where the interface has them (vcan has neither: "not applicable", not an error).
 * Every frame sent and received can be logged in candump -L format (replay with canplayer).
 */
#define _POSIX_C_SOURCE 200809L

#include "bus_backend.h"

#include <errno.h>
#include <libsocketcan.h>
#include <linux/can/netlink.h>
#include <net/if.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "can_codec.h"
#include "can_log.h"
#include "can_socket.h"

#define ENOBUFS_RETRIES  2000 /* x 50 us: up to 100 ms for the queue to drain */
#define ENOBUFS_PAUSE_NS 50000L

typedef struct {
    bus_t bus;
    int fd;
    bus_can_options_t opt;
    char ifname[IF_NAMESIZE];
    uint8_t counter[BUS_MSG_CHANNELS]; /* per catalogue entry: next transfer counter */
    can_reassembler_t rx;
    bus_can_stats_t stats;
    FILE *log;
} can_end_t;

static can_end_t *end_of(bus_t *bus)
{
    return (can_end_t *)bus->impl;
}

static int64_t realtime_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

static void log_frame(can_end_t *e, int64_t unix_ns, const can_wire_frame_t *f)
{
    if (e->log != NULL) {
        char line[256];
        can_log_format(line, sizeof line, unix_ns, e->ifname, f);
        fprintf(e->log, "%s\n", line);
    }
}

static void account(can_end_t *e, const can_wire_frame_t *f, uint64_t *per_message)
{
    size_t n;
    const can_message_t *cat = can_catalogue(&n);
    const can_message_t *m = can_catalogue_by_id(f->can_id);
    if (m != NULL) {
        per_message[m - cat]++;
    }
    e->stats.bus_time_s +=
        can_frame_bus_time_s(f->len, f->fd, e->opt.nominal_bitrate_bps, e->opt.data_bitrate_bps);
}

static bus_status_t write_frame(can_end_t *e, const can_wire_frame_t *f)
{
    for (int attempt = 0; attempt <= ENOBUFS_RETRIES; attempt++) {
        if (can_socket_write(e->fd, f) == 0) {
            log_frame(e, realtime_ns(), f);
            account(e, f, e->stats.tx_frames);
            return BUS_OK;
        }
        if (errno == ENOBUFS) {
            e->stats.enobufs_retries++;
            struct timespec pause = {0, ENOBUFS_PAUSE_NS};
            nanosleep(&pause, NULL);
        } else if (errno != EINTR) {
            return BUS_E_TRANSPORT;
        }
    }
    return BUS_E_FULL;
}

/* Segments and writes one transfer; a bit of it flipped first when corrupt_bit >= 0. */
static bus_status_t send_transfer(bus_t *bus, const bus_msg_t *msg, int64_t corrupt_bit)
{
    can_end_t *e = end_of(bus);
    size_t n;
    const can_message_t *cat = can_catalogue(&n);
    const can_message_t *m = can_catalogue_for(msg, e->opt.role);
    if (m == NULL) {
        return BUS_E_ARG;
    }
    can_wire_frame_t frames[CAN_ID_STRIDE];
    size_t count =
        can_segment(m, msg, !e->opt.classic, e->counter[m - cat]++, frames, CAN_ID_STRIDE);
    if (count == 0u) {
        return BUS_E_ARG;
    }
    if (corrupt_bit >= 0) {
        (void)can_flip_transfer_bit(m, frames, count, (uint32_t)corrupt_bit);
    }
    for (size_t i = 0u; i < count; i++) {
        bus_status_t st = write_frame(e, &frames[i]);
        if (st != BUS_OK) {
            return st;
        }
    }
    return BUS_OK;
}

static bus_status_t can_send(bus_t *bus, const bus_msg_t *msg)
{
    return send_transfer(bus, msg, -1);
}

/* Fault injection: the frames go out with a flipped bit, the peer's CRC-32 check rejects them. */
static bus_status_t can_send_corrupt(bus_t *bus, const bus_msg_t *msg, uint32_t bit)
{
    return send_transfer(bus, msg, (int64_t)bit);
}

/* Waits up to timeout_ms for one data frame: 1 in *f, 0 none (or an error frame), -1 error. */
static int read_frame(can_end_t *e, int timeout_ms, can_wire_frame_t *f)
{
    can_rx_info_t info;
    int r = can_socket_read(e->fd, timeout_ms, f, &info);
    if (r != 1) {
        return r;
    }
    e->stats.rx_queue_drops = info.rx_drops;
    if (info.error_frame) {
        e->stats.error_frames++;
        return 0;
    }
    log_frame(e, info.unix_ns, f);
    account(e, f, e->stats.rx_frames);
    return 1;
}

static bus_status_t can_recv(bus_t *bus, bus_msg_t *msg, int64_t timeout_ns)
{
    can_end_t *e = end_of(bus);
    int64_t deadline = bus_monotonic_ns() + timeout_ns;
    for (;;) {
        int64_t left = deadline - bus_monotonic_ns();
        int ms = left <= 0 ? 0 : (int)((left + 999999LL) / 1000000LL);
        can_wire_frame_t f;
        int r = read_frame(e, ms, &f);
        if (r < 0) {
            return BUS_E_TRANSPORT;
        }
        if (r == 1 && can_reassemble(&e->rx, &f, msg) == 1) {
            return BUS_OK;
        }
        if (r == 0 && left <= 0) {
            return BUS_E_TIMEOUT;
        }
    }
}

static void can_close_end(bus_t *bus)
{
    can_end_t *e = end_of(bus);
    close(e->fd);
    if (e->log != NULL) {
        fclose(e->log);
    }
    free(e);
}

static const bus_ops_t CAN_OPS = {"can", can_send, can_recv, NULL, can_close_end, NULL};

/* Interface state and bit timing from libsocketcan; vcan has none ("n/a"). */
static void read_link(can_end_t *e)
{
    static const char *const states[] = {"error-active", "error-warning", "error-passive",
                                         "bus-off",      "stopped",       "sleeping"};
    int state = -1;
    if (can_get_state(e->ifname, &state) == 0 && state >= 0 &&
        (size_t)state < sizeof states / sizeof states[0]) {
        snprintf(e->stats.link_state, sizeof e->stats.link_state, "%s", states[state]);
    } else {
        snprintf(e->stats.link_state, sizeof e->stats.link_state, "n/a");
    }
    struct can_bittiming bt;
    e->stats.link_bitrate_bps = can_get_bittiming(e->ifname, &bt) == 0 ? bt.bitrate : 0u;
    struct can_berr_counter bc;
    e->stats.have_berr = can_get_berr_counter(e->ifname, &bc) == 0;
    e->stats.tx_errors = e->stats.have_berr ? bc.txerr : 0u;
    e->stats.rx_errors = e->stats.have_berr ? bc.rxerr : 0u;
}

/* The peer's identifier ranges: one receive filter per CAN_ID_STRIDE block of the catalogue
 * entries it sends (a short form shares its message's block; a frame matching two filters would
 * be received twice). */
static size_t peer_filters(bus_role_t role, uint32_t *ids, uint32_t *masks)
{
    size_t n, k = 0u;
    const can_message_t *cat = can_catalogue(&n);
    const uint32_t block = 0x7FFu & ~(CAN_ID_STRIDE - 1u);
    for (size_t i = 0u; i < n; i++) {
        if (cat[i].sender != role && (k == 0u || ids[k - 1u] != (cat[i].base_id & block))) {
            ids[k] = cat[i].base_id & block; /* the catalogue is in identifier order */
            masks[k] = block;
            k++;
        }
    }
    return k;
}

bus_status_t bus_can_open(const bus_can_options_t *opt, bus_t **out, char *err, size_t err_len)
{
    *out = NULL;
    if ((opt->role != BUS_ROLE_PLANT && opt->role != BUS_ROLE_FSW) || opt->ifname == NULL ||
        strlen(opt->ifname) >= IF_NAMESIZE || !(opt->nominal_bitrate_bps > 0.0) ||
        !(opt->data_bitrate_bps > 0.0)) {
        snprintf(err, err_len, "can: bad options (role, interface name, bit rates)");
        return BUS_E_ARG;
    }
    can_end_t *e = calloc(1, sizeof *e);
    if (e == NULL) {
        snprintf(err, err_len, "can: out of memory");
        return BUS_E_NOMEM;
    }
    e->opt = *opt;
    snprintf(e->ifname, sizeof e->ifname, "%s", opt->ifname);
    e->opt.ifname = e->ifname;
    uint32_t ids[BUS_MSG_CHANNELS], masks[BUS_MSG_CHANNELS];
    size_t nf = peer_filters(opt->role, ids, masks);
    e->fd = can_socket_open(e->ifname, !opt->classic, ids, masks, nf, err, err_len);
    if (e->fd >= 0 && opt->log_path != NULL && (e->log = fopen(opt->log_path, "w")) == NULL) {
        snprintf(err, err_len, "can: cannot write the CAN log %s: %s", opt->log_path,
                 strerror(errno));
        close(e->fd);
        e->fd = -1;
    }
    if (e->fd < 0) {
        free(e);
        return BUS_E_TRANSPORT;
    }
    can_reassembler_init(&e->rx, opt->role == BUS_ROLE_PLANT ? BUS_ROLE_FSW : BUS_ROLE_PLANT,
                         !opt->classic);
    read_link(e);
    e->bus.ops = &CAN_OPS;
    e->bus.impl = e;
    e->bus.send_corrupt = can_send_corrupt;
    *out = &e->bus;
    return BUS_OK;
}

bus_status_t bus_can_get_stats(const bus_t *bus, bus_can_stats_t *stats)
{
    bus = bus_innermost(bus);
    if (bus == NULL || bus->ops != &CAN_OPS) {
        return BUS_E_ARG;
    }
    const can_end_t *e = (const can_end_t *)bus->impl;
    *stats = e->stats;
    stats->rx = e->rx.counters;
    stats->classic = e->opt.classic;
    stats->nominal_bitrate_bps = e->opt.nominal_bitrate_bps;
    stats->data_bitrate_bps = e->opt.data_bitrate_bps;
    return BUS_OK;
}
