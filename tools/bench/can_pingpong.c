/* SPDX-License-Identifier: Apache-2.0
 *
 * edl-can-pingpong: the raw SocketCAN floor for one lockstep frame. Two processes on one
 * interface: the pinger writes the frames of a Sensors-sized transfer (the catalogue's sizes,
 * CAN FD or classic; the Sensors' short form, which a perfect-navigation run sends) and waits for
 * the frames of a Commands-sized reply, which the echoer writes as soon as it has read the last
 * request frame; no reassembly, no CRC check, no physics. Prints round trips per second and the
 * round-trip p50/p99 (rt/timing_hist). usage: edl-can-pingpong IF [ROUND_TRIPS (default 5000)]
 * [--can-classic]
 */
#define _POSIX_C_SOURCE 200809L

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "can_codec.h"
#include "can_socket.h"
#include "timing_hist.h"

static int64_t now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

/* Frames of one transfer of (type, sender), all zero: the entry can_catalogue_for picks. */
static size_t frames_of(bus_msg_type_t type, bus_role_t sender, bool fd, can_wire_frame_t *f)
{
    bus_msg_t m;
    memset(&m, 0, sizeof m);
    m.type = type;
    return can_segment(can_catalogue_for(&m, sender), &m, fd, 0u, f, CAN_ID_STRIDE);
}

/* Reads until the frame with identifier last_id arrives; 0 ok, -1 on error or 2 s silence. */
static int wait_for(int s, uint32_t last_id)
{
    for (;;) {
        can_wire_frame_t f;
        can_rx_info_t info;
        if (can_socket_read(s, 2000, &f, &info) != 1) {
            return -1;
        }
        if (!info.error_frame && f.can_id == last_id) {
            return 0;
        }
    }
}

static int send_all(int s, const can_wire_frame_t *f, size_t n)
{
    for (size_t i = 0u; i < n; i++) {
        while (can_socket_write(s, &f[i]) != 0) {
            struct timespec pause = {0, 20000L}; /* ENOBUFS: let the queue drain */
            nanosleep(&pause, NULL);
        }
    }
    return 0;
}

static int open_for(const char *ifname, bool fd, uint32_t base)
{
    uint32_t id = base, mask = 0x7FFu & ~(CAN_ID_STRIDE - 1u);
    char err[256];
    int s = can_socket_open(ifname, fd, &id, &mask, 1u, err, sizeof err);
    if (s < 0) {
        fprintf(stderr, "edl-can-pingpong: %s\n", err);
    }
    return s;
}

int main(int argc, char **argv)
{
    const char *ifname = argc > 1 ? argv[1] : NULL;
    long trips = argc > 2 && argv[2][0] != '-' ? atol(argv[2]) : 5000;
    bool fd = !(argc > 2 && strcmp(argv[argc - 1], "--can-classic") == 0);
    if (ifname == NULL || trips < 1) {
        fputs("usage: edl-can-pingpong IF [ROUND_TRIPS] [--can-classic]\n", stderr);
        return 2;
    }
    can_wire_frame_t req[CAN_ID_STRIDE], rep[CAN_ID_STRIDE];
    size_t nreq = frames_of(BUS_MSG_SENSORS, BUS_ROLE_PLANT, fd, req);
    size_t nrep = frames_of(BUS_MSG_COMMANDS, BUS_ROLE_FSW, fd, rep);
    int to_echo = open_for(ifname, fd, req[0].can_id),
        to_ping = open_for(ifname, fd, rep[0].can_id);
    if (to_echo < 0 || to_ping < 0) {
        return 1;
    }
    pid_t echo = fork();
    if (echo == 0) {
        while (wait_for(to_echo, req[nreq - 1u].can_id) == 0) {
            send_all(to_echo, rep, nrep);
        }
        _exit(0);
    }
    static timing_hist_t h;
    timing_hist_reset(&h);
    int64_t start = now_ns();
    long done = 0;
    for (; done < trips; done++) {
        int64_t t0 = now_ns();
        send_all(to_ping, req, nreq);
        if (wait_for(to_ping, rep[nrep - 1u].can_id) != 0) {
            break;
        }
        timing_hist_add(&h, (uint64_t)(now_ns() - t0));
    }
    double wall_s = (double)(now_ns() - start) * 1e-9;
    kill(echo, SIGTERM);
    waitpid(echo, NULL, 0);
    if (done < trips) {
        fprintf(stderr, "edl-can-pingpong: no reply after %ld round trips\n", done);
        return 1;
    }
    printf("raw %s round trip  %.0f round trips/s (%zu + %zu %s frames; p50 %.1f us, p99 %.1f "
           "us)\n",
           ifname, (double)done / wall_s, nreq, nrep, fd ? "CAN FD" : "classic",
           (double)timing_hist_percentile(&h, 50.0) * 1e-3,
           (double)timing_hist_percentile(&h, 99.0) * 1e-3);
    return 0;
}
