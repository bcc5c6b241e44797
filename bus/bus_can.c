/* SPDX-License-Identifier: Apache-2.0
 *
 * SocketCAN backend of the bus API (DESIGN §4; catalogue in can_catalogue.c, transfers in
 * can_codec.c). A raw CAN socket on one interface, CAN FD frames by default (classic 8-byte
 * frames as an option), kernel receive filters for the peer's identifier ranges, error frames
 * received and counted, kernel receive timestamps (SO_TIMESTAMPNS) and drop counts
 * (SO_RXQ_OVFL). A full transmit queue (ENOBUFS) is retried a bounded number of times, then
 * reported as BUS_E_FULL. libsocketcan brings a down interface up and reads its state and
 * bit timing where the interface has them (vcan has neither: "not applicable", not an error).
 * Every frame sent and received can be logged in candump -L format (replay with canplayer).
 */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* struct ifreq, SO_TIMESTAMPNS names in glibc */

#include "bus_backend.h"

#include <errno.h>
#include <libsocketcan.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/netlink.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include "can_codec.h"

#define ENOBUFS_RETRIES  2000 /* x 50 us: up to 100 ms for the queue to drain */
#define ENOBUFS_PAUSE_NS 50000L

typedef struct {
    bus_t bus;
    int fd;
    bus_can_options_t opt;
    char ifname[IFNAMSIZ];
    uint8_t counter[8]; /* per catalogue entry: next transfer counter */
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

static int64_t monotonic_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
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
    struct canfd_frame cf;
    memset(&cf, 0, sizeof cf);
    cf.can_id = f->can_id;
    cf.len = f->len;
    cf.flags = f->fd ? CANFD_BRS : 0u;
    memcpy(cf.data, f->data, f->len);
    size_t size = f->fd ? CANFD_MTU : CAN_MTU;
    for (int attempt = 0; attempt <= ENOBUFS_RETRIES; attempt++) {
        ssize_t w = write(e->fd, &cf, size);
        if (w == (ssize_t)size) {
            log_frame(e, realtime_ns(), f);
            account(e, f, e->stats.tx_frames);
            return BUS_OK;
        }
        if (w < 0 && errno == ENOBUFS) {
            e->stats.enobufs_retries++;
            struct timespec pause = {0, ENOBUFS_PAUSE_NS};
            nanosleep(&pause, NULL);
        } else if (!(w < 0 && errno == EINTR)) {
            return BUS_E_TRANSPORT;
        }
    }
    return BUS_E_FULL;
}

static bus_status_t can_send(bus_t *bus, const bus_msg_t *msg)
{
    can_end_t *e = end_of(bus);
    size_t n;
    const can_message_t *cat = can_catalogue(&n);
    const can_message_t *m = can_catalogue_find(msg->type, e->opt.role);
    if (m == NULL) {
        return BUS_E_ARG;
    }
    can_wire_frame_t frames[CAN_ID_STRIDE];
    size_t count = can_segment(m, msg, !e->opt.classic, e->counter[m - cat]++, frames,
                               CAN_ID_STRIDE);
    if (count == 0u) {
        return BUS_E_ARG;
    }
    for (size_t i = 0u; i < count; i++) {
        bus_status_t st = write_frame(e, &frames[i]);
        if (st != BUS_OK) {
            return st;
        }
    }
    return BUS_OK;
}

/* Reads one frame (the socket is readable). 1 a data frame in *f, 0 nothing usable, -1 error. */
static int read_frame(can_end_t *e, can_wire_frame_t *f)
{
    struct canfd_frame cf;
    struct iovec iov = {&cf, sizeof cf};
    char control[CMSG_SPACE(sizeof(struct timespec)) + CMSG_SPACE(sizeof(uint32_t))];
    struct msghdr mh;
    memset(&mh, 0, sizeof mh);
    mh.msg_iov = &iov;
    mh.msg_iovlen = 1;
    mh.msg_control = control;
    mh.msg_controllen = sizeof control;
    ssize_t got = recvmsg(e->fd, &mh, MSG_DONTWAIT);
    if (got < 0) {
        return errno == EAGAIN || errno == EINTR ? 0 : -1;
    }
    int64_t stamp_ns = realtime_ns();
    for (struct cmsghdr *c = CMSG_FIRSTHDR(&mh); c != NULL; c = CMSG_NXTHDR(&mh, c)) {
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMPNS) {
            struct timespec ts;
            memcpy(&ts, CMSG_DATA(c), sizeof ts);
            stamp_ns = (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
        } else if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
            uint32_t dropped;
            memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
            e->stats.rx_queue_drops = dropped; /* the kernel's running count */
        }
    }
    if (got != (ssize_t)CAN_MTU && got != (ssize_t)CANFD_MTU) {
        e->rx.counters.rejected_length++;
        return 0;
    }
    if ((cf.can_id & CAN_ERR_FLAG) != 0u) {
        e->stats.error_frames++;
        return 0;
    }
    memset(f, 0, sizeof *f);
    f->can_id = cf.can_id & CAN_SFF_MASK;
    f->fd = got == (ssize_t)CANFD_MTU;
    f->len = cf.len > CAN_FRAME_DATA_MAX ? CAN_FRAME_DATA_MAX : cf.len;
    memcpy(f->data, cf.data, f->len);
    log_frame(e, stamp_ns, f);
    account(e, f, e->stats.rx_frames);
    return 1;
}

static bus_status_t can_recv(bus_t *bus, bus_msg_t *msg, int64_t timeout_ns)
{
    can_end_t *e = end_of(bus);
    int64_t deadline = monotonic_ns() + timeout_ns;
    for (;;) {
        can_wire_frame_t f;
        int r;
        while ((r = read_frame(e, &f)) == 1) {
            if (can_reassemble(&e->rx, &f, msg) == 1) {
                return BUS_OK;
            }
        }
        if (r < 0) {
            return BUS_E_TRANSPORT;
        }
        int64_t left = deadline - monotonic_ns();
        if (left <= 0) {
            return BUS_E_TIMEOUT;
        }
        struct pollfd p = {e->fd, POLLIN, 0};
        int ms = (int)((left + 999999LL) / 1000000LL);
        if (poll(&p, 1, ms) < 0 && errno != EINTR) {
            return BUS_E_TRANSPORT;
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

static const bus_ops_t CAN_OPS = {"can", can_send, can_recv, NULL, can_close_end};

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

/* Up, or brought up with libsocketcan (needs CAP_NET_ADMIN). */
static int ensure_up(int fd, const char *ifname, char *err, size_t err_len)
{
    struct ifreq ifr;
    memset(&ifr, 0, sizeof ifr);
    snprintf(ifr.ifr_name, sizeof ifr.ifr_name, "%s", ifname);
    if (ioctl(fd, SIOCGIFFLAGS, &ifr) != 0) {
        snprintf(err, err_len, "can: no interface %s: %s", ifname, strerror(errno));
        return -1;
    }
    if ((ifr.ifr_flags & IFF_UP) == 0 && can_do_start(ifname) != 0) {
        snprintf(err, err_len, "can: %s is down and could not be brought up (needs CAP_NET_ADMIN)",
                 ifname);
        return -1;
    }
    return 0;
}

/* Receive only the peer's identifier ranges (one filter per catalogue entry), and errors. */
static int set_filters(can_end_t *e)
{
    size_t n;
    const can_message_t *cat = can_catalogue(&n);
    struct can_filter filters[8];
    size_t k = 0u;
    for (size_t i = 0u; i < n && k < 8u; i++) {
        if (cat[i].sender != e->opt.role) {
            filters[k].can_id = cat[i].base_id;
            filters[k].can_mask = CAN_SFF_MASK & ~(CAN_ID_STRIDE - 1u);
            filters[k].can_mask |= CAN_EFF_FLAG | CAN_RTR_FLAG; /* standard data frames only */
            k++;
        }
    }
    can_err_mask_t errmask = CAN_ERR_MASK;
    int on = 1;
    return setsockopt(e->fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters,
                      (socklen_t)(k * sizeof filters[0])) == 0 &&
                   setsockopt(e->fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errmask, sizeof errmask) ==
                       0 &&
                   setsockopt(e->fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) == 0 &&
                   setsockopt(e->fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) == 0
               ? 0
               : -1;
}

bus_status_t bus_can_open(const bus_can_options_t *opt, bus_t **out, char *err, size_t err_len)
{
    *out = NULL;
    if ((opt->role != BUS_ROLE_PLANT && opt->role != BUS_ROLE_FSW) || opt->ifname == NULL ||
        strlen(opt->ifname) >= IFNAMSIZ || !(opt->nominal_bitrate_bps > 0.0) ||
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
    e->fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (e->fd < 0) {
        snprintf(err, err_len, "can: no CAN support in this kernel (socket: %s)", strerror(errno));
        free(e);
        return BUS_E_TRANSPORT;
    }
    int on = 1;
    struct sockaddr_can addr;
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    const char *fail = NULL;
    if (ensure_up(e->fd, e->ifname, err, err_len) != 0) {
        fail = "";
    } else if ((addr.can_ifindex = (int)if_nametoindex(e->ifname)) == 0 ||
               bind(e->fd, (struct sockaddr *)&addr, sizeof addr) != 0) {
        fail = "bind";
    } else if (!opt->classic &&
               setsockopt(e->fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
        fail = "CAN FD frames (the interface MTU must be 72: ip link set IF mtu 72)";
    } else if (set_filters(e) != 0) {
        fail = "receive filters";
    } else if (opt->log_path != NULL && (e->log = fopen(opt->log_path, "w")) == NULL) {
        fail = "the CAN log file";
    }
    if (fail != NULL) {
        if (fail[0] != '\0') {
            snprintf(err, err_len, "can: %s on %s: %s", fail, e->ifname, strerror(errno));
        }
        close(e->fd);
        free(e);
        return BUS_E_TRANSPORT;
    }
    can_reassembler_init(&e->rx, opt->role == BUS_ROLE_PLANT ? BUS_ROLE_FSW : BUS_ROLE_PLANT,
                         !opt->classic);
    read_link(e);
    e->bus.ops = &CAN_OPS;
    e->bus.impl = e;
    *out = &e->bus;
    return BUS_OK;
}

bus_status_t bus_can_get_stats(const bus_t *bus, bus_can_stats_t *stats)
{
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
