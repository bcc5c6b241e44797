/* SPDX-License-Identifier: Apache-2.0
 *
 * libFuzzer harness: the FSW side of the lockstep protocol (bus/lockstep_fsw.c, docs/design.md
 * §3) behind the real FSW node (fsw/app/fsw_node.c: table decode and check, partition, rate
 * groups), fed the plant's messages as they come off the CAN payload decoder. The input is a
 * stream of records: a byte choosing the catalogue entry, then that message's payload bytes
 * (docs/generated/icd-messages.md). Invariants: at most LOCKSTEP_FSW_REPLIES_MAX replies; no
 * segment bit set at or past the announced segment count; and whatever came before, an FSW not
 * yet configured accepts the real table of scenarios/mer_ballistic.yaml sent after it (a
 * TableAck with its CRC and status 0, at the latest on the plant's second pass), i.e. no stray
 * segment keeps a transfer from ending.
 */
#include <stdbool.h>

#include "can_catalogue.h"
#include "fsw_node.h"
#include "fuzz_common.h"
#include "lockstep_fsw.h"
#include "plant_setup.h"

static plant_setup_t ps; /* the reference table: ps.fsw_table */

int LLVMFuzzerInitialize(int *argc, char ***argv);

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    static scenario_t scn;
    static scenario_errors_t errs;
    char err[4096] = "";
    if (scenario_load(EDL_SOURCE_DIR "/scenarios/mer_ballistic.yaml", &scn, &errs) != 0 ||
        plant_setup(&ps, &scn, EDL_SOURCE_DIR "/data", err, sizeof err) != 0) {
        fprintf(stderr, "fuzz_lockstep_fsw: %s%s\n", errs.text, err);
        abort();
    }
    return 0;
}

static void check_state(const lockstep_fsw_t *l, uint32_t n_out)
{
    FUZZ_CHECK(n_out <= LOCKSTEP_FSW_REPLIES_MAX);
    for (uint32_t i = l->segment_count; i < BUS_TABLE_SEGMENTS_MAX; i++) {
        FUZZ_CHECK((l->segments_seen[i / 32u] & (1u << (i % 32u))) == 0u);
    }
}

/* One pass of the real table, segment by segment, as the plant sends it, until a TableAck
 * (segments of the same table, same length and CRC, that came before count: the ack may come
 * early). Returns whether one came; *ack holds it. */
static bool table_pass(lockstep_fsw_t *l, uint32_t run, bus_table_ack_t *ack)
{
    bus_msg_t m, out[LOCKSTEP_FSW_REPLIES_MAX];
    uint32_t n_out;
    uint32_t len = (uint32_t)ps.fsw_table_len, crc = fsw_table_body_crc(ps.fsw_table, len);
    uint32_t count = (len + BUS_TABLE_SEGMENT_BYTES - 1u) / BUS_TABLE_SEGMENT_BYTES;
    for (uint32_t i = 0u; i < count; i++) {
        memset(&m, 0, sizeof m);
        m.type = BUS_MSG_TABLE_LOAD;
        m.header.run_id = run;
        m.header.seq = i;
        bus_table_load_t *tl = &m.body.table_load;
        uint32_t off = i * BUS_TABLE_SEGMENT_BYTES, rest = len - off;
        tl->table_len = len;
        tl->table_crc = crc;
        tl->segment_index = i;
        tl->segment_count = count;
        tl->segment_len = rest < BUS_TABLE_SEGMENT_BYTES ? rest : BUS_TABLE_SEGMENT_BYTES;
        memcpy(tl->bytes, ps.fsw_table + off, tl->segment_len);
        (void)lockstep_fsw_handle(l, &m, out, &n_out);
        check_state(l, n_out);
        if (n_out > 0u) {
            FUZZ_CHECK(n_out == 1u && out[0].type == BUS_MSG_TABLE_ACK);
            *ack = out[0].body.table_ack;
            return true;
        }
    }
    return false;
}

/* Hello, then the real table; a plant re-sends it after a refusal (a stale segment of the same
 * table with other bytes fails the CRC once): it must be accepted by the second pass. */
static void send_real_table(lockstep_fsw_t *l)
{
    bus_msg_t m, out[LOCKSTEP_FSW_REPLIES_MAX];
    uint32_t n_out;
    uint32_t run = l->have_run ? l->run_id : 0x5EED0001u;
    memset(&m, 0, sizeof m);
    m.type = BUS_MSG_HELLO;
    m.header.run_id = run;
    m.body.hello.role = BUS_ROLE_PLANT;
    m.body.hello.protocol_version = BUS_PROTOCOL_VERSION;
    m.body.hello.layout_id = BUS_MSG_LAYOUT_ID;
    (void)lockstep_fsw_handle(l, &m, out, &n_out);
    bus_table_ack_t ack;
    memset(&ack, 0, sizeof ack);
    bool acked = table_pass(l, run, &ack);
    if (!acked || ack.status != 0u) {
        FUZZ_CHECK(table_pass(l, run, &ack));
    }
    FUZZ_CHECK(ack.status == 0u);
    FUZZ_CHECK(ack.table_crc == fsw_table_body_crc(ps.fsw_table, ps.fsw_table_len));
    FUZZ_CHECK(l->configured);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static fsw_node_t node;
    static lockstep_fsw_t l;
    memset(&node, 0, sizeof node);
    lockstep_fsw_hooks_t hooks = fsw_node_hooks(&node);
    lockstep_fsw_init(&l, 0u, &hooks);
    size_t n_cat;
    const can_message_t *cat = can_catalogue(&n_cat);
    size_t pos = 0u;
    bool stopped = false;
    while (pos < size && !stopped) {
        const can_message_t *m = &cat[data[pos++] % n_cat];
        uint8_t payload[CAN_PAYLOAD_MAX] = {0};
        size_t need = can_payload_bytes(m), k = size - pos < need ? size - pos : need;
        memcpy(payload, data + pos, k);
        pos += k;
        bus_msg_t in, out[LOCKSTEP_FSW_REPLIES_MAX];
        can_payload_decode(m, payload, &in);
        uint32_t n_out = 0u;
        lockstep_fsw_event_t ev = lockstep_fsw_handle(&l, &in, out, &n_out);
        check_state(&l, n_out);
        stopped = ev != LOCKSTEP_FSW_CONTINUE;
    }
    if (!stopped && !l.configured) {
        send_real_table(&l);
    }
    return 0;
}
