/* SPDX-License-Identifier: Apache-2.0
 *
 * Raw SocketCAN sockets (see can_socket.h).
 */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* struct ifreq, SO_TIMESTAMPNS in glibc */

#include "can_socket.h"

#include <errno.h>
#include <libsocketcan.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <stdio.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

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

int can_socket_open(const char *ifname, bool fd_frames, const uint32_t *filter_ids,
                    const uint32_t *filter_masks, size_t n, char *err, size_t err_len)
{
    if (strlen(ifname) >= IF_NAMESIZE || n > 16u) {
        snprintf(err, err_len, "can: bad interface name or filter count");
        return -1;
    }
    int s = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (s < 0) {
        snprintf(err, err_len, "can: no CAN support in this kernel (socket: %s)", strerror(errno));
        return -1;
    }
    struct sockaddr_can addr;
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    struct can_filter filters[16];
    for (size_t i = 0u; i < n; i++) {
        filters[i].can_id = filter_ids[i];
        filters[i].can_mask = filter_masks[i] | CAN_EFF_FLAG | CAN_RTR_FLAG; /* standard data */
    }
    can_err_mask_t errmask = CAN_ERR_MASK;
    int on = 1;
    const char *what = NULL;
    if (ensure_up(s, ifname, err, err_len) != 0) {
        what = "";
    } else if ((addr.can_ifindex = (int)if_nametoindex(ifname)) == 0 ||
               bind(s, (struct sockaddr *)&addr, sizeof addr) != 0) {
        what = "bind";
    } else if (fd_frames && setsockopt(s, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
        what = "CAN FD frames (the interface MTU must be 72: ip link set IF mtu 72)";
    } else if ((n > 0u && setsockopt(s, SOL_CAN_RAW, CAN_RAW_FILTER, filters,
                                     (socklen_t)(n * sizeof filters[0])) != 0) ||
               setsockopt(s, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errmask, sizeof errmask) != 0 ||
               setsockopt(s, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) != 0 ||
               setsockopt(s, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) != 0) {
        what = "receive filters and options";
    }
    if (what != NULL) {
        if (what[0] != '\0') {
            snprintf(err, err_len, "can: %s on %s: %s", what, ifname, strerror(errno));
        }
        close(s);
        return -1;
    }
    return s;
}

int can_socket_read(int fd, int timeout_ms, can_wire_frame_t *f, can_rx_info_t *info)
{
    memset(info, 0, sizeof *info);
    struct pollfd p = {fd, POLLIN, 0};
    int ready = poll(&p, 1, timeout_ms);
    if (ready <= 0) {
        return ready < 0 && errno != EINTR ? -1 : 0;
    }
    struct canfd_frame cf;
    struct iovec iov = {&cf, sizeof cf};
    char control[CMSG_SPACE(sizeof(struct timespec)) + CMSG_SPACE(sizeof(uint32_t))];
    struct msghdr mh;
    memset(&mh, 0, sizeof mh);
    mh.msg_iov = &iov;
    mh.msg_iovlen = 1;
    mh.msg_control = control;
    mh.msg_controllen = sizeof control;
    ssize_t got = recvmsg(fd, &mh, MSG_DONTWAIT);
    if (got < 0) {
        return errno == EAGAIN || errno == EINTR ? 0 : -1;
    }
    struct timespec now;
    clock_gettime(CLOCK_REALTIME, &now);
    info->unix_ns = (int64_t)now.tv_sec * 1000000000LL + now.tv_nsec;
    for (struct cmsghdr *c = CMSG_FIRSTHDR(&mh); c != NULL; c = CMSG_NXTHDR(&mh, c)) {
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMPNS) {
            struct timespec ts;
            memcpy(&ts, CMSG_DATA(c), sizeof ts);
            info->unix_ns = (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
        } else if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
            memcpy(&info->rx_drops, CMSG_DATA(c), sizeof info->rx_drops);
        }
    }
    memset(f, 0, sizeof *f);
    if (got != (ssize_t)CAN_MTU && got != (ssize_t)CANFD_MTU) {
        return 1; /* len 0: not a frame we know */
    }
    info->error_frame = (cf.can_id & CAN_ERR_FLAG) != 0u;
    f->can_id = cf.can_id & CAN_SFF_MASK;
    f->fd = got == (ssize_t)CANFD_MTU;
    f->len = cf.len > CAN_FRAME_DATA_MAX ? CAN_FRAME_DATA_MAX : cf.len;
    memcpy(f->data, cf.data, f->len);
    return 1;
}

int can_socket_set_rcvbuf(int fd, int bytes)
{
    if (setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &bytes, sizeof bytes) == 0) {
        return 0;
    }
    return setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
}

int can_socket_write(int fd, const can_wire_frame_t *f)
{
    struct canfd_frame cf;
    memset(&cf, 0, sizeof cf);
    cf.can_id = f->can_id;
    cf.len = f->len;
    cf.flags = f->fd ? CANFD_BRS : 0u;
    memcpy(cf.data, f->data, f->len);
    size_t size = f->fd ? CANFD_MTU : CAN_MTU;
    ssize_t w = write(fd, &cf, size);
    return w == (ssize_t)size ? 0 : -1;
}
