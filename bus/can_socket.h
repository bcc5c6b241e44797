/* SPDX-License-Identifier: Apache-2.0
 *
 * Raw SocketCAN sockets (Linux): open and bind one on an interface (brought up with
 * libsocketcan if it is down), optionally with CAN FD frames, kernel receive timestamps and
 * drop counts; read and write one frame. Used by the CAN bus backend and by the frame tools
 * (edl-candecode, the CAN ping-pong benchmark).
 */
#ifndef EDL_CAN_SOCKET_H
#define EDL_CAN_SOCKET_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "can_codec.h"

/* The socket, or -1 with err. filter_ids/filter_masks: n receive filters (n = 0: all). */
int can_socket_open(const char *ifname, bool fd_frames, const uint32_t *filter_ids,
                    const uint32_t *filter_masks, size_t n, char *err, size_t err_len);

typedef struct {
    int64_t unix_ns;   /* kernel receive time */
    uint32_t rx_drops; /* the kernel's count of frames dropped from this socket's queue */
    bool error_frame;  /* a CAN error frame (not data) */
} can_rx_info_t;

/* Waits up to timeout_ms (0: poll, -1: forever) for one frame. 1 a frame (data or error, see
 * info), 0 nothing, -1 a socket error. Frames of an unexpected size are returned with len 0. */
int can_socket_read(int fd, int timeout_ms, can_wire_frame_t *f, can_rx_info_t *info);

/* Asks for a receive buffer of `bytes` (SO_RCVBUFFORCE when privileged, else SO_RCVBUF up to
 * the system limit), for readers that must not drop a burst. 0 ok, -1 with errno. */
int can_socket_set_rcvbuf(int fd, int bytes);

/* 0 written; -1 with errno (ENOBUFS: the transmit queue is full). */
int can_socket_write(int fd, const can_wire_frame_t *f);

#endif
