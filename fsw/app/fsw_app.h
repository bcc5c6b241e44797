/* SPDX-License-Identifier: Apache-2.0
 *
 * The FSW application layer (the only part of fsw/ that touches the OS and the bus): the
 * FSW side of the lockstep protocol (bus/lockstep_fsw.h) on a bus endpoint, with the node
 * behind it (fsw_node.h: the table it assembles is decoded and checked and starts the
 * partition's rate groups; each Sensors(k) runs one base frame; docs/design.md §3). A re-sent
 * Sensors(k) gets the cached Commands(k): the partition never steps a frame twice.
 */
#ifndef EDL_FSW_APP_H
#define EDL_FSW_APP_H

#include <stdbool.h>
#include <stdint.h>

#include "bus.h"
#include "fsw_node.h"
#include "lockstep_fsw.h"

typedef struct {
    uint32_t run_id;            /* serve only this run (0: the first plant that says Hello) */
    int64_t startup_timeout_ns; /* waiting for the plant, its Hello and the table */
    int64_t frame_timeout_ns;   /* silence from the plant that ends the run */
} fsw_app_options_t;

typedef struct {
    int exit_code;            /* 0 Stop received; 1 failure */
    uint32_t frames;          /* frames stepped */
    uint32_t resent_commands; /* re-sent Sensors answered from the cache */
    lockstep_counters_t counters;
    char message[256]; /* why it ended */
} fsw_app_result_t;

/* The app's state: the protocol (bus/lockstep_fsw.h) and the node behind it (fsw_node.h). */
typedef struct {
    bus_t *bus;
    lockstep_fsw_t core; /* Hello, table, frames, re-sends, Stop */
    fsw_node_t node;     /* the table, the partition and its executive */
    bool done;           /* Stop received or a failure: res says which */
} fsw_app_t;

typedef enum {
    FSW_APP_IDLE = 0, /* nothing arrived within the timeout */
    FSW_APP_BUSY,     /* one message handled */
    FSW_APP_DONE      /* the run is over (res->exit_code says how) */
} fsw_app_poll_t;

/* run_id 0: adopt the run of the first plant Hello; otherwise serve only that run. */
void fsw_app_init(fsw_app_t *app, bus_t *bus, uint32_t run_id, fsw_app_result_t *res);

/* Waits up to timeout_ns for one message and handles it. */
fsw_app_poll_t fsw_app_poll(fsw_app_t *app, int64_t timeout_ns, fsw_app_result_t *res);

/* The whole process life: wait for the plant's endpoints, then poll until Stop, or until the
 * plant is silent for a timeout. */
void fsw_app_run(bus_t *bus, const fsw_app_options_t *opt, fsw_app_result_t *res);

#endif
