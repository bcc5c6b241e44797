/* SPDX-License-Identifier: Apache-2.0
 *
 * Lockstep protocol, FSW side (docs/icd.md; docs/design.md §3): the state machine an FSW runs
 * whatever its transport. It answers the plant's Hello (adopting its run id, or serving only
 * the one it was given), assembles the segmented table and acknowledges it with the CRC-32 it
 * computed and the verdict of a configure hook, then answers each Sensors(k) with Commands(k)
 * (and FswTelemetry(k) when due) from a frame hook, answers a re-sent Sensors(k) from its cache
 * without stepping the frame again, ignores and counts foreign and stale samples, and ends on
 * Stop. The partition behind the hooks is the caller's. Transport-free and embedded-safe (no
 * heap, no stdio): the same code serves DDS and CAN processes and an FSW on a target.
 */
#ifndef EDL_LOCKSTEP_FSW_H
#define EDL_LOCKSTEP_FSW_H

#include <stdbool.h>
#include <stdint.h>

#include "bus_msg.h"
#include "edl_table.h"

typedef struct {
    uint64_t foreign_ignored; /* samples with another run id */
    uint64_t stale_ignored;   /* samples of this run with an old sequence number */
    uint64_t unexpected;      /* messages of a type not expected at that point */
    uint64_t resends;         /* plant: Sensors re-sent after a timeout */
} lockstep_counters_t;

/* The FSW behind the protocol. configure: a whole table arrived (not yet decoded; the plant
 * compares the CRC echoed in TableAck with its own): decode it, start the partition, return
 * the verdict. It runs at most once per accepted table: a re-sent copy of that table is
 * acknowledged again without it, and any other table is refused (FSW_TABLE_E_CONFIGURED).
 * frame: run frame seq on sensors; fill cmd and, returning true, tlm. */
typedef struct {
    fsw_table_status_t (*configure)(void *ctx, const uint8_t *image, uint32_t len);
    bool (*frame)(void *ctx, uint32_t seq, const fsw_sensors_t *sensors, fsw_commands_t *cmd,
                  fsw_telemetry_t *tlm);
    void *ctx;
} lockstep_fsw_hooks_t;

#define LOCKSTEP_FSW_SEGMENT_WORDS ((BUS_TABLE_SEGMENTS_MAX + 31u) / 32u)

typedef struct {
    lockstep_fsw_hooks_t hooks;
    uint32_t run_id;
    bool have_run;         /* run_id is set: pinned at init or adopted from the first Hello */
    uint32_t peer_version; /* the plant's protocol version (its last Hello) */
    uint32_t peer_layout;  /* ... and its message layout id */
    uint8_t table[BUS_TABLE_SEGMENT_BYTES * BUS_TABLE_SEGMENTS_MAX];
    uint32_t table_len;
    uint32_t table_crc;    /* CRC-32 announced by the transfer being assembled */
    uint32_t accepted_crc; /* fsw_table_body_crc of the table accepted (when configured) */
    uint32_t accepted_len;
    uint32_t segment_count;
    uint32_t segments_seen[LOCKSTEP_FSW_SEGMENT_WORDS]; /* bit per received segment */
    bool configured;
    fsw_table_status_t table_status; /* verdict on the last table assembled */
    uint32_t next_seq;               /* the frame expected next */
    bus_msg_t last_commands;         /* cache for re-sent Sensors */
    bus_msg_t last_telemetry;
    bool last_has_telemetry;
    uint32_t frames;          /* frames stepped */
    uint32_t resent_commands; /* re-sent Sensors answered from the cache */
    lockstep_counters_t counters;
} lockstep_fsw_t;

typedef enum {
    LOCKSTEP_FSW_CONTINUE = 0,    /* go on (replies, if any, are to be sent) */
    LOCKSTEP_FSW_STOP_OK = 1,     /* Stop after a completed run */
    LOCKSTEP_FSW_STOP_FAILED = 2, /* Stop after a run the plant aborted */
    LOCKSTEP_FSW_VERSION = 3,     /* the plant speaks another protocol version (reply sent) */
    LOCKSTEP_FSW_LAYOUT = 4       /* the plant has other message layouts (reply sent) */
} lockstep_fsw_event_t;

#define LOCKSTEP_FSW_REPLIES_MAX 2u

/* run_id 0: adopt the run of the first plant Hello; otherwise serve only that run. */
void lockstep_fsw_init(lockstep_fsw_t *l, uint32_t run_id, const lockstep_fsw_hooks_t *hooks);

/* Handles one received message: *n_out replies (at most LOCKSTEP_FSW_REPLIES_MAX) to send, in
 * order, and what happened. */
lockstep_fsw_event_t lockstep_fsw_handle(lockstep_fsw_t *l, const bus_msg_t *in, bus_msg_t *out,
                                         uint32_t *n_out);

/* Sample filter shared by both sides: 1 if msg belongs to run_id, else counts it. */
int lockstep_is_own_run(const bus_msg_t *msg, uint32_t run_id, lockstep_counters_t *counters);

#endif
