/* SPDX-License-Identifier: Apache-2.0
 *
 * The FSW node behind the lockstep protocol, whatever carries it (docs/design.md §3): the hooks
 * of bus/lockstep_fsw.h that decode and check the table the protocol assembled, start the
 * partition and its rate groups on the sim clock (fsw_exec.h), and run one base frame per
 * Sensors(k). edl-fsw and the in-process run use it on a bus endpoint (fsw_app.h), the
 * Cortex-M7 PIL image on its UART (fsw/app/m7). Embedded-safe: no heap, no stdio, no OS.
 */
#ifndef EDL_FSW_NODE_H
#define EDL_FSW_NODE_H

#include <stdbool.h>
#include <stdint.h>

#include "fsw_exec.h"
#include "fsw_partition.h"
#include "lockstep_fsw.h"

typedef struct {
    fsw_table_t table; /* the last table decoded */
    fsw_partition_t partition;
    rt_exec_t exec;           /* the partition's rate groups (fsw_exec.h) */
    rt_sim_clock_t sim_clock; /* lockstep: set from each Sensors' frame */
    fsw_exec_io_t exec_io;
} fsw_node_t;

/* The protocol hooks (configure, frame) on n. */
lockstep_fsw_hooks_t fsw_node_hooks(fsw_node_t *n);

#endif
