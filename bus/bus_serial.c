/* SPDX-License-Identifier: Apache-2.0
 *
 * Serial-line backend of the bus API (see bus.h; docs/embedded.md): messages segmented into the
 * CAN catalogue's classic frames (can_codec.h) and written as SLCAN lines (slcan.h); received
 * bytes decoded line by line and reassembled, with malformed lines and bad transfers rejected
 * and counted. The line is a tty (a USB-CAN adapter, a real UART, a pty: raw 8N1, 115200 Bd) or
 * a Unix stream socket (QEMU's socket chardev), which may appear only after the emulator
 * starts: open retries it until connect_timeout_ns. Writes wait at most WRITE_TIMEOUT_MS for
 * the line to drain; closing waits for the last bytes to be taken (serial_close_end).
 */
#define _DEFAULT_SOURCE /* cfmakeraw */

#include "bus_backend.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#define WRITE_TIMEOUT_MS 2000
#define CLOSE_WAIT_MS    3000
#define RX_CHUNK         4096u
#define RETRY_PAUSE_NS   20000000L /* between attempts to reach a socket that is not there yet */

typedef struct {
    bus_t bus;
    int fd;
    bool is_socket;
    bus_role_t role;
    uint8_t counter[BUS_MSG_CHANNELS]; /* per catalogue entry: next transfer counter */
    slcan_decoder_t slcan;
    can_reassembler_t rx;
    uint8_t in[RX_CHUNK];
    size_t in_pos, in_len;
    bus_serial_stats_t stats;
} serial_end_t;

static serial_end_t *end_of(bus_t *bus)
{
    return (serial_end_t *)bus->impl;
}

static bus_status_t write_all(serial_end_t *e, const char *text, size_t n)
{
    size_t done = 0u;
    while (done < n) {
        ssize_t w = e->is_socket ? send(e->fd, text + done, n - done, MSG_NOSIGNAL)
                                 : write(e->fd, text + done, n - done);
        if (w > 0) {
            done += (size_t)w;
            continue;
        }
        if (w < 0 && errno == EPIPE) {
            return BUS_E_CLOSED;
        }
        if (w < 0 && errno != EAGAIN && errno != EINTR) {
            return BUS_E_TRANSPORT;
        }
        struct pollfd p = {e->fd, POLLOUT, 0};
        if (poll(&p, 1, WRITE_TIMEOUT_MS) == 0) {
            return BUS_E_FULL;
        }
    }
    e->stats.tx_bytes += n;
    return BUS_OK;
}

static bus_status_t serial_send(bus_t *bus, const bus_msg_t *msg)
{
    serial_end_t *e = end_of(bus);
    size_t n;
    const can_message_t *cat = can_catalogue(&n);
    const can_message_t *m = can_catalogue_for(msg, e->role);
    if (m == NULL) {
        return BUS_E_ARG;
    }
    can_wire_frame_t frames[CAN_ID_STRIDE];
    size_t count = can_segment(m, msg, false, e->counter[m - cat]++, frames, CAN_ID_STRIDE);
    if (count == 0u) {
        return BUS_E_ARG;
    }
    char text[CAN_ID_STRIDE * SLCAN_FRAME_TEXT_MAX];
    size_t len = 0u;
    for (size_t i = 0u; i < count; i++) {
        len += slcan_encode(&frames[i], text + len);
    }
    bus_status_t st = write_all(e, text, len);
    e->stats.tx_frames += st == BUS_OK ? count : 0u;
    return st;
}

/* The buffered bytes through SLCAN and reassembly: 1 when *msg is complete. */
static int drain(serial_end_t *e, bus_msg_t *msg)
{
    while (e->in_pos < e->in_len) {
        can_wire_frame_t f;
        slcan_event_t ev = slcan_decode_byte(&e->slcan, e->in[e->in_pos++], &f);
        if (ev == SLCAN_FRAME && can_reassemble(&e->rx, &f, msg) == 1) {
            return 1;
        }
    }
    return 0;
}

static bus_status_t serial_recv(bus_t *bus, bus_msg_t *msg, int64_t timeout_ns)
{
    serial_end_t *e = end_of(bus);
    int64_t deadline = bus_monotonic_ns() + timeout_ns;
    for (;;) {
        if (drain(e, msg) == 1) {
            return BUS_OK;
        }
        int64_t left = deadline - bus_monotonic_ns();
        struct pollfd p = {e->fd, POLLIN, 0};
        int r = poll(&p, 1, left <= 0 ? 0 : (int)((left + 999999LL) / 1000000LL));
        if (r < 0 && errno != EINTR) {
            return BUS_E_TRANSPORT;
        }
        if (r == 0 && left <= 0) {
            return BUS_E_TIMEOUT;
        }
        if (r <= 0) {
            continue;
        }
        ssize_t got = read(e->fd, e->in, sizeof e->in);
        if (got == 0 || (got < 0 && (errno == ECONNRESET || errno == EIO))) {
            return BUS_E_CLOSED;
        }
        if (got < 0 && errno != EAGAIN && errno != EINTR) {
            return BUS_E_TRANSPORT;
        }
        e->in_pos = 0u;
        e->in_len = got > 0 ? (size_t)got : 0u;
        e->stats.rx_bytes += e->in_len;
    }
}

/* The last message (Stop) must reach the peer: a tty drains, a socket is shut for writing and
 * its peer given CLOSE_WAIT_MS to read what is queued and close its end (QEMU drops the unread
 * bytes of a socket that closes). */
static void serial_close_end(bus_t *bus)
{
    serial_end_t *e = end_of(bus);
    if (!e->is_socket) {
        tcdrain(e->fd);
    } else if (shutdown(e->fd, SHUT_WR) == 0) {
        int64_t deadline = bus_monotonic_ns() + CLOSE_WAIT_MS * 1000000LL;
        struct pollfd p = {e->fd, POLLIN, 0};
        while (bus_monotonic_ns() < deadline && poll(&p, 1, 50) >= 0 &&
               !((p.revents & POLLIN) != 0 && read(e->fd, e->in, sizeof e->in) <= 0)) {
        }
    }
    close(e->fd);
    free(e);
}

static const bus_ops_t SERIAL_OPS = {"serial", serial_send,      serial_recv,
                                     NULL,     serial_close_end, NULL};

/* A Unix stream socket at path, retried while it does not exist or refuses; fd or -1. */
static int connect_socket(const char *path, int64_t timeout_ns, char *err, size_t err_len)
{
    struct sockaddr_un addr;
    memset(&addr, 0, sizeof addr);
    addr.sun_family = AF_UNIX;
    if (strlen(path) >= sizeof addr.sun_path) {
        snprintf(err, err_len, "serial: socket path too long: %s", path);
        return -1;
    }
    memcpy(addr.sun_path, path, strlen(path));
    int64_t deadline = bus_monotonic_ns() + timeout_ns;
    for (;;) {
        int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
        if (fd >= 0 && connect(fd, (struct sockaddr *)&addr, sizeof addr) == 0) {
            return fd;
        }
        int why = errno;
        if (fd >= 0) {
            close(fd);
        }
        if ((why != ENOENT && why != ECONNREFUSED) || bus_monotonic_ns() > deadline) {
            snprintf(err, err_len, "serial: cannot connect to %s within %.1f s: %s", path,
                     (double)timeout_ns * 1e-9, strerror(why));
            return -1;
        }
        struct timespec pause = {0, RETRY_PAUSE_NS};
        nanosleep(&pause, NULL);
    }
}

/* A tty (or any other character device) in raw 8N1 mode at 115200 Bd; fd or -1. */
static int open_tty(const char *path, char *err, size_t err_len)
{
    int fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        snprintf(err, err_len, "serial: cannot open %s: %s", path, strerror(errno));
        return -1;
    }
    struct termios t;
    if (isatty(fd) && tcgetattr(fd, &t) == 0) {
        cfmakeraw(&t);
        cfsetispeed(&t, B115200);
        cfsetospeed(&t, B115200);
        t.c_cflag |= CLOCAL | CREAD;
        if (tcsetattr(fd, TCSANOW, &t) != 0) {
            snprintf(err, err_len, "serial: cannot set %s to raw 115200 8N1: %s", path,
                     strerror(errno));
            close(fd);
            return -1;
        }
    }
    return fd;
}

static int open_line(const bus_serial_options_t *opt, bool *is_socket, char *err, size_t err_len)
{
    struct stat st;
    bool exists = stat(opt->path, &st) == 0;
    *is_socket = !exists || S_ISSOCK(st.st_mode); /* not there yet: an emulator's socket */
    return *is_socket ? connect_socket(opt->path, opt->connect_timeout_ns, err, err_len)
                      : open_tty(opt->path, err, err_len);
}

bus_status_t bus_serial_open(const bus_serial_options_t *opt, bus_t **out, char *err,
                             size_t err_len)
{
    *out = NULL;
    if ((opt->role != BUS_ROLE_PLANT && opt->role != BUS_ROLE_FSW) || opt->path == NULL ||
        opt->connect_timeout_ns < 0) {
        snprintf(err, err_len, "serial: bad options (role, path, timeout)");
        return BUS_E_ARG;
    }
    serial_end_t *e = calloc(1, sizeof *e);
    if (e == NULL) {
        snprintf(err, err_len, "serial: out of memory");
        return BUS_E_NOMEM;
    }
    e->fd = open_line(opt, &e->is_socket, err, err_len);
    if (e->fd < 0) {
        free(e);
        return BUS_E_TRANSPORT;
    }
    if (e->is_socket) {
        fcntl(e->fd, F_SETFL, fcntl(e->fd, F_GETFL) | O_NONBLOCK);
    }
    e->role = opt->role;
    e->bus.ops = &SERIAL_OPS;
    e->bus.impl = e;
    slcan_decoder_init(&e->slcan);
    can_reassembler_init(&e->rx, opt->role == BUS_ROLE_PLANT ? BUS_ROLE_FSW : BUS_ROLE_PLANT,
                         false);
    static const char START[] = "C\rS8\rO\r"; /* close, 1 Mbit/s, open: as to an adapter */
    if (write_all(e, START, sizeof START - 1u) != BUS_OK) {
        snprintf(err, err_len, "serial: cannot write to %s", opt->path);
        serial_close_end(&e->bus);
        return BUS_E_TRANSPORT;
    }
    *out = &e->bus;
    return BUS_OK;
}

bus_status_t bus_serial_get_stats(const bus_t *bus, bus_serial_stats_t *stats)
{
    bus = bus_innermost(bus);
    if (bus == NULL || bus->ops != &SERIAL_OPS) {
        return BUS_E_ARG;
    }
    const serial_end_t *e = (const serial_end_t *)bus->impl;
    *stats = e->stats;
    stats->slcan = e->slcan.counters;
    stats->rx = e->rx.counters;
    return BUS_OK;
}
