/* SPDX-License-Identifier: Apache-2.0
 * test_lockstep.c - cmocka tests of the lockstep protocol (docs/design.md §3): the plant side
 * (bus/lockstep.c) against the real FSW application (fsw/app/fsw_app.c) over an in-process
 * bus pair in one thread, the FSW served by the bus pump as tools/edl/edl_main.c does.
 * Covers handshake and table ack, per-frame Commands(k), foreign/stale sample filtering,
 * the cached answer to a re-sent Sensors(k), CRC rejection of a corrupted table, the bounded
 * retry and its error text, and Stop.
 */
#define _POSIX_C_SOURCE 200809L

#include <setjmp.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cmocka.h>

#define EDL_TEST_WITH_FSW_CONFIG
#include "edl_test_support.h"

#include "bus.h"
#include "fsw_app.h"
#include "crc32.h"
#include "edl_table.h"
#include "lockstep.h"

#define PERIOD_NS            100000000LL /* 10 Hz base frame */
#define TLM_DIV              4u
#define BANK_RAD             0.75
#define ALPHA_RAD            -0.25
#define RUN_ID               0x5EEDu
#define REPLY_NS             20000000LL /* 20 ms per attempt */
#define MAX_RESENDS          2u
#define FRAMES               20u
#define IMAGE_BYTES_EXPECTED 104u /* the constant-bank table (tests/unit/fsw/test_fsw_table.c) */

typedef struct {
    bus_t *plant_end;
    bus_t *fsw_end;
    fsw_app_t app;
    fsw_app_result_t result;
    lockstep_plant_t lp;
    uint8_t table[FSW_TABLE_IMAGE_MAX];
    size_t table_len;
    fsw_table_t cfg;
    uint32_t drop_answers; /* the pump discards this many rounds of FSW answers */
} rig_t;

static int64_t now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

static fsw_table_t table_config(void)
{
    return edl_test_constant_bank_table(PERIOD_NS, TLM_DIV, BANK_RAD, ALPHA_RAD);
}

/* Runs the FSW until it is idle; with drop_answers set, then throws its answers away (the
 * pump is lifted meanwhile so that draining the plant end cannot re-enter it). */
static void fsw_pump(void *ctx)
{
    rig_t *r = ctx;
    while (fsw_app_poll(&r->app, 0, &r->result) == FSW_APP_BUSY) {
    }
    if (r->drop_answers > 0u) {
        r->drop_answers--;
        assert_int_equal(bus_inproc_set_pump(r->plant_end, NULL, NULL), BUS_OK);
        bus_msg_t m;
        while (bus_recv(r->plant_end, &m, 0) == BUS_OK) {
        }
        assert_int_equal(bus_inproc_set_pump(r->plant_end, fsw_pump, r), BUS_OK);
    }
}

static int rig_teardown(void **state)
{
    rig_t *r = *state;
    bus_close(r->plant_end);
    bus_close(r->fsw_end);
    free(r);
    return 0;
}

static int rig_setup(void **state)
{
    rig_t *r = calloc(1u, sizeof *r);
    if (r == NULL || bus_inproc_open_pair(&r->plant_end, &r->fsw_end) != BUS_OK) {
        free(r);
        return -1;
    }
    *state = r;
    r->cfg = table_config();
    r->table_len = fsw_table_encode(&r->cfg, r->table, sizeof r->table);
    fsw_app_init(&r->app, r->fsw_end, 0u, &r->result);
    lockstep_timing_t timing = {REPLY_NS, MAX_RESENDS, 200000000LL};
    lockstep_plant_init(&r->lp, r->plant_end, RUN_ID, &timing);
    if (r->table_len == 0u || bus_inproc_set_pump(r->plant_end, fsw_pump, r) != BUS_OK) {
        rig_teardown(state);
        return -1;
    }
    return 0;
}

static fsw_sensors_t sensors(uint32_t k)
{
    fsw_sensors_t s;
    memset(&s, 0, sizeof s);
    s.t_ns = (int64_t)k * PERIOD_NS;
    s.pos_pcpf_m[0] = 3396190.0 + 1.0e5;
    s.pos_pci_m[0] = 3396190.0 + 1.0e5;
    s.vel_pcpf_mps[1] = 4500.0;
    s.vel_pci_mps[1] = 4700.0;
    s.mass_kg = 3300.0;
    s.status_flags = FSW_SENSORS_NAV_PERFECT;
    return s;
}

static lockstep_status_t frame(rig_t *r, uint32_t k, fsw_commands_t *cmd, fsw_telemetry_t *tlm,
                               bool *got_tlm)
{
    fsw_sensors_t s = sensors(k);
    return lockstep_plant_frame(&r->lp, k, (int64_t)k * PERIOD_NS, &s, cmd, tlm, got_tlm);
}

static void frame_ok(rig_t *r, uint32_t k)
{
    fsw_commands_t cmd;
    fsw_telemetry_t tlm;
    bool got_tlm = false;
    lockstep_status_t st = frame(r, k, &cmd, &tlm, &got_tlm);
    if (st != LOCKSTEP_OK) {
        fail_msg("frame %u: %s", k, r->lp.error);
    }
    /* Constant-bank guidance through the perfect controller: the table's values, exactly. */
    assert_true(cmd.bank_rad == BANK_RAD);
    assert_true(cmd.alpha_rad == ALPHA_RAD);
    assert_int_equal(cmd.health, 0u);
    assert_int_equal(got_tlm, k % TLM_DIV == 0u);
    if (got_tlm) {
        assert_int_equal(tlm.frame, k); /* telemetry of this frame, not a stale one */
    }
}

static void start_ok(rig_t *r)
{
    lockstep_status_t st = lockstep_plant_start(&r->lp, r->table, r->table_len);
    if (st != LOCKSTEP_OK) {
        fail_msg("start: %s", r->lp.error);
    }
}

/* A message as the FSW would send it, but injected straight into the plant's queue. */
static void inject_commands(rig_t *r, uint32_t run_id, uint32_t seq, bus_msg_type_t type)
{
    bus_msg_t m;
    memset(&m, 0, sizeof m);
    m.type = type;
    m.header.run_id = run_id;
    m.header.seq = seq;
    m.body.commands.cmd.bank_rad = -2.0; /* would show if it were taken */
    assert_int_equal(bus_send(r->fsw_end, &m), BUS_OK);
}

static void expect_clean_counters(const lockstep_counters_t *c)
{
    assert_int_equal(c->foreign_ignored, 0u);
    assert_int_equal(c->stale_ignored, 0u);
    assert_int_equal(c->unexpected, 0u);
    assert_int_equal(c->resends, 0u);
}

static void test_handshake_and_frames(void **state)
{
    rig_t *r = *state;
    start_ok(r);
    assert_true(r->app.core.configured);
    assert_int_equal(r->app.core.run_id, RUN_ID);
    /* The FSW holds the table as sent: re-encoded, it is the same image byte for byte
     * (compared as images because the struct has padding). */
    uint8_t again[FSW_TABLE_IMAGE_MAX];
    assert_int_equal(fsw_table_encode(&r->app.node.table, again, sizeof again), r->table_len);
    assert_memory_equal(again, r->table, r->table_len);
    for (uint32_t k = 0u; k < FRAMES; k++) {
        frame_ok(r, k);
    }
    expect_clean_counters(&r->lp.counters);
    expect_clean_counters(&r->result.counters);
    assert_int_equal(r->result.frames, FRAMES);
    assert_int_equal(r->app.node.partition.frame, FRAMES);
    /* Hello + TableAck + one Commands per frame + FswTelemetry on frames 0, 4, ..., 16: the
     * plant received exactly these, so no answer was duplicated or discarded on the way. */
    assert_int_equal(bus_stats(r->plant_end).received, 2u + FRAMES + FRAMES / TLM_DIV);
    /* One Hello + 3 48-byte segments of the table + one Sensors per frame. */
    assert_int_equal(r->table_len, IMAGE_BYTES_EXPECTED);
    assert_int_equal(bus_stats(r->plant_end).sent,
                     1u + (IMAGE_BYTES_EXPECTED + 47u) / 48u + FRAMES);
}

static void test_foreign_run_ignored(void **state)
{
    rig_t *r = *state;
    start_ok(r);
    frame_ok(r, 0u);
    inject_commands(r, RUN_ID + 1u, 1u, BUS_MSG_COMMANDS);     /* right seq, other run */
    inject_commands(r, RUN_ID ^ 0xFFu, 1u, BUS_MSG_TELEMETRY); /* and its telemetry */
    frame_ok(r, 1u); /* bank is still BANK_RAD, not the injected -2 */
    assert_int_equal(r->lp.counters.foreign_ignored, 2u);
    assert_int_equal(r->lp.counters.stale_ignored, 0u);
    /* The FSW filters the same way: a Sensors of another run does not step the partition. */
    bus_msg_t m;
    memset(&m, 0, sizeof m);
    m.type = BUS_MSG_SENSORS;
    m.header.run_id = RUN_ID + 7u;
    m.header.seq = 2u;
    m.body.sensors = sensors(2u);
    assert_int_equal(bus_send(r->plant_end, &m), BUS_OK);
    frame_ok(r, 2u);
    assert_int_equal(r->result.counters.foreign_ignored, 1u);
    assert_int_equal(r->result.frames, 3u);
    assert_int_equal(r->app.node.partition.frame, 3u);
}

static void test_stale_commands_ignored(void **state)
{
    rig_t *r = *state;
    start_ok(r);
    frame_ok(r, 0u);
    frame_ok(r, 1u);
    inject_commands(r, RUN_ID, 0u, BUS_MSG_COMMANDS); /* this run, an old frame */
    inject_commands(r, RUN_ID, 1u, BUS_MSG_COMMANDS);
    frame_ok(r, 2u);
    assert_int_equal(r->lp.counters.stale_ignored, 2u);
    assert_int_equal(r->lp.counters.foreign_ignored, 0u);
    assert_int_equal(r->result.frames, 3u);
}

static void test_resent_sensors_answered_from_cache(void **state)
{
    rig_t *r = *state;
    start_ok(r);
    for (uint32_t k = 0u; k < TLM_DIV; k++) {
        frame_ok(r, k);
    }
    /* Frame 4 (a telemetry frame): the FSW's first answer is lost, so the plant times out
     * and re-sends Sensors(4); the FSW must answer from its cache without stepping again. */
    r->drop_answers = 1u;
    frame_ok(r, TLM_DIV);
    assert_int_equal(r->lp.counters.resends, 1u);
    assert_int_equal(r->result.resent_commands, 1u);
    assert_int_equal(r->result.frames, TLM_DIV + 1u);
    assert_int_equal(r->app.node.partition.frame, TLM_DIV + 1u);
    assert_int_equal(r->app.core.next_seq, TLM_DIV + 1u);
    frame_ok(r, TLM_DIV + 1u); /* and the run goes on in step */
    assert_int_equal(r->app.node.partition.frame, TLM_DIV + 2u);
    assert_int_equal(r->result.resent_commands, 1u);
}

static void test_corrupted_table_rejected(void **state)
{
    rig_t *r = *state;
    r->table[20] ^= 0x10u; /* a body byte: header intact, so only the CRC can catch it */
    lockstep_status_t st = lockstep_plant_start(&r->lp, r->table, r->table_len);
    assert_int_equal(st, LOCKSTEP_E_REJECTED);
    assert_non_null(strstr(r->lp.error, "CRC"));
    char status[32];
    snprintf(status, sizeof status, "status %u", (unsigned)FSW_TABLE_E_CRC);
    assert_non_null(strstr(r->lp.error, status)); /* rejected for the CRC, not another check */
    assert_false(r->app.core.configured);
    /* An unconfigured FSW does not answer frames: the plant gets a timeout, not commands. */
    fsw_commands_t cmd;
    fsw_telemetry_t tlm;
    bool got_tlm;
    assert_int_equal(frame(r, 0u, &cmd, &tlm, &got_tlm), LOCKSTEP_E_TIMEOUT);
    assert_int_equal(r->result.frames, 0u);
}

/* Nobody serves the other end: the plant tries max_resends + 1 times, each attempt waiting
 * reply_timeout (20 ms), then fails with a message naming transport, frame and time. */
static void test_silent_fsw_times_out(void **state)
{
    rig_t *r = *state;
    assert_int_equal(bus_inproc_set_pump(r->plant_end, NULL, NULL), BUS_OK);
    fsw_commands_t cmd;
    fsw_telemetry_t tlm;
    bool got_tlm = true;
    int64_t t0 = now_ns();
    assert_int_equal(frame(r, 7u, &cmd, &tlm, &got_tlm), LOCKSTEP_E_TIMEOUT);
    int64_t waited = now_ns() - t0;
    assert_false(got_tlm);
    assert_int_equal(r->lp.counters.resends, MAX_RESENDS);
    /* Deadlines are on CLOCK_MONOTONIC, so never early; 2 s upper bound only means "no hang". */
    assert_true(waited >= (int64_t)(MAX_RESENDS + 1u) * REPLY_NS);
    assert_true(waited < 2000000000LL);
    assert_non_null(strstr(r->lp.error, "inproc"));
    assert_non_null(strstr(r->lp.error, "frame 7"));
    assert_non_null(strstr(r->lp.error, "t = 0.700 s"));
    assert_non_null(strstr(r->lp.error, "3 attempts"));
    /* Exactly max_resends + 1 identical Sensors(7) went out. */
    bus_msg_t m;
    for (uint32_t i = 0u; i < MAX_RESENDS + 1u; i++) {
        assert_int_equal(bus_recv(r->fsw_end, &m, 0), BUS_OK);
        assert_int_equal(m.type, BUS_MSG_SENSORS);
        assert_int_equal(m.header.seq, 7u);
        assert_int_equal(m.header.run_id, RUN_ID);
        assert_true(m.body.sensors.mass_kg == 3300.0);
    }
    assert_int_equal(bus_recv(r->fsw_end, &m, 0), BUS_E_TIMEOUT);
}

static void test_silent_fsw_at_startup(void **state)
{
    rig_t *r = *state;
    assert_int_equal(bus_inproc_set_pump(r->plant_end, NULL, NULL), BUS_OK);
    r->lp.timing.startup_timeout_ns = 100000000LL; /* one Hello period */
    assert_int_equal(lockstep_plant_start(&r->lp, r->table, r->table_len), LOCKSTEP_E_TIMEOUT);
    assert_non_null(strstr(r->lp.error, "inproc"));
    assert_non_null(strstr(r->lp.error, "Hello"));
}

static void test_closed_fsw_is_a_bus_error(void **state)
{
    rig_t *r = *state;
    start_ok(r);
    frame_ok(r, 0u);
    bus_close(r->fsw_end);
    r->fsw_end = NULL;
    assert_int_equal(bus_inproc_set_pump(r->plant_end, NULL, NULL), BUS_OK);
    fsw_commands_t cmd;
    fsw_telemetry_t tlm;
    bool got_tlm;
    assert_int_equal(frame(r, 1u, &cmd, &tlm, &got_tlm), LOCKSTEP_E_BUS);
    assert_non_null(strstr(r->lp.error, "inproc"));
    assert_non_null(strstr(r->lp.error, "frame 1"));
}

static void test_stop_ends_fsw_cleanly(void **state)
{
    rig_t *r = *state;
    start_ok(r);
    for (uint32_t k = 0u; k < 5u; k++) {
        frame_ok(r, k);
    }
    assert_int_equal(r->result.exit_code, 1); /* not over yet */
    assert_int_equal(lockstep_plant_stop(&r->lp, BUS_STOP_COMPLETE), LOCKSTEP_OK);
    fsw_pump(r); /* as edl_main does: lets the FSW see the Stop */
    assert_int_equal(r->result.exit_code, 0);
    assert_true(r->app.done);
    assert_non_null(strstr(r->result.message, "after 5 frames"));
    assert_int_equal(fsw_app_poll(&r->app, 0, &r->result), FSW_APP_DONE);
}

/* The FSW notices a plant that went away, also when it only polls (docs/design.md §3 item 3). */
static void test_fsw_sees_closed_plant(void **state)
{
    rig_t *r = *state;
    start_ok(r);
    frame_ok(r, 0u);
    bus_close(r->plant_end);
    r->plant_end = NULL;
    assert_int_equal(fsw_app_poll(&r->app, 0, &r->result), FSW_APP_DONE);
    assert_int_equal(r->result.exit_code, 1);
    assert_non_null(strstr(r->result.message, "inproc"));
}

/* A table whose constant-bank block has a version this FSW does not know, well sealed: the
 * FSW refuses it and the plant's message names the block and both versions. */
static void test_block_version_named(void **state)
{
    rig_t *r = *state;
    size_t at = 16u + 56u + 2u; /* the constant-bank block's version field */
    r->table[at] = (uint8_t)(CONSTANT_BANK_BLOCK_VERSION + 1u);
    edl_test_reseal(r->table, r->table_len);
    assert_int_equal(lockstep_plant_start(&r->lp, r->table, r->table_len), LOCKSTEP_E_REJECTED);
    char want[96];
    snprintf(want, sizeof want, "block constant_bank (id %u) version %u, this FSW knows version %u",
             EDL_MODULE_CONSTANT_BANK, CONSTANT_BANK_BLOCK_VERSION + 1u,
             CONSTANT_BANK_BLOCK_VERSION);
    if (strstr(r->lp.error, want) == NULL) {
        fail_msg("%s", r->lp.error);
    }
    assert_false(r->app.core.configured);
}

/* Segments that cannot belong to the table they announce (an index past its segment count, a
 * count or length that disagree with its size) are counted and dropped; they can neither
 * complete a table nor keep a real one from completing. */
static void test_bad_segments_dropped(void **state)
{
    rig_t *r = *state;
    bus_msg_t m;
    memset(&m, 0, sizeof m);
    m.type = BUS_MSG_TABLE_LOAD;
    m.header.run_id = RUN_ID;
    bus_table_load_t *tl = &m.body.table_load;
    tl->table_len = (uint32_t)r->table_len;
    tl->table_crc = fsw_table_body_crc(r->table, r->table_len);
    tl->segment_count = 3u;
    tl->segment_index = 5u; /* beyond the 3 segments of a 104-byte table */
    tl->segment_len = 48u;
    /* adopt the run first: the FSW ignores everything until a plant says Hello */
    bus_msg_t hello;
    memset(&hello, 0, sizeof hello);
    hello.type = BUS_MSG_HELLO;
    hello.header.run_id = RUN_ID;
    hello.body.hello.role = BUS_ROLE_PLANT;
    hello.body.hello.protocol_version = BUS_PROTOCOL_VERSION;
    hello.body.hello.layout_id = BUS_MSG_LAYOUT_ID;
    assert_int_equal(bus_send(r->plant_end, &hello), BUS_OK);
    assert_int_equal(bus_send(r->plant_end, &m), BUS_OK);
    tl->segment_index = 1u;
    tl->segment_count = 4u; /* a count that does not match 104 bytes */
    assert_int_equal(bus_send(r->plant_end, &m), BUS_OK);
    tl->segment_count = 3u;
    tl->segment_len = 40u; /* a middle segment is full */
    assert_int_equal(bus_send(r->plant_end, &m), BUS_OK);
    fsw_pump(r);
    assert_int_equal(r->result.counters.unexpected, 3u);
    while (bus_recv(r->plant_end, &m, 0) == BUS_OK) { /* the FSW's Hello */
    }
    start_ok(r); /* the real table still completes */
    frame_ok(r, 0u);
}

/* Sends image as the plant's TableLoad segments straight into the FSW and returns its
 * TableAck (what a plant re-sending its table, or a faulty plant, would do). */
static bus_table_ack_t send_raw_table(rig_t *r, const uint8_t *image, size_t len)
{
    uint32_t count = (uint32_t)((len + BUS_TABLE_SEGMENT_BYTES - 1u) / BUS_TABLE_SEGMENT_BYTES);
    for (uint32_t i = 0u; i < count; i++) {
        bus_msg_t m;
        memset(&m, 0, sizeof m);
        m.type = BUS_MSG_TABLE_LOAD;
        m.header.run_id = RUN_ID;
        m.header.seq = i;
        bus_table_load_t *tl = &m.body.table_load;
        size_t off = (size_t)i * BUS_TABLE_SEGMENT_BYTES;
        tl->table_len = (uint32_t)len;
        tl->table_crc = fsw_table_body_crc(image, len);
        tl->segment_index = i;
        tl->segment_count = count;
        tl->segment_len =
            (uint32_t)(len - off < BUS_TABLE_SEGMENT_BYTES ? len - off : BUS_TABLE_SEGMENT_BYTES);
        memcpy(tl->bytes, image + off, tl->segment_len);
        assert_int_equal(bus_send(r->plant_end, &m), BUS_OK);
    }
    fsw_pump(r);
    bus_msg_t ack;
    assert_int_equal(bus_recv(r->plant_end, &ack, 0), BUS_OK);
    assert_int_equal(ack.type, BUS_MSG_TABLE_ACK);
    return ack.body.table_ack;
}

/* The handshake names a table by the CRC before its trailer: the stored CRC, different for
 * two tables (the CRC-32 over an image and its own CRC is one constant for all). */
static void test_table_crc_names_the_table(void **state)
{
    rig_t *r = *state;
    fsw_table_t other = edl_test_constant_bank_table(PERIOD_NS, TLM_DIV, -BANK_RAD, ALPHA_RAD);
    uint8_t image[FSW_TABLE_IMAGE_MAX];
    size_t len = fsw_table_encode(&other, image, sizeof image);
    assert_int_equal(len, r->table_len);
    assert_int_equal(fsw_table_body_crc(r->table, r->table_len),
                     fsw_table_image_crc(r->table, r->table_len));
    assert_int_not_equal(fsw_table_body_crc(r->table, r->table_len),
                         fsw_table_body_crc(image, len));
    assert_int_equal(crc32_compute(r->table, r->table_len), crc32_compute(image, len));
    start_ok(r);
}

/* After the table is accepted and frames have run, a re-sent copy of it (its TableAck lost)
 * is acknowledged again without restarting the partition; another table is refused and the
 * partition keeps flying the first one. */
static void test_one_table_per_run(void **state)
{
    rig_t *r = *state;
    start_ok(r);
    frame_ok(r, 0u);
    frame_ok(r, 1u);
    bus_table_ack_t ack = send_raw_table(r, r->table, r->table_len);
    assert_int_equal(ack.status, FSW_TABLE_OK);
    assert_int_equal(ack.table_crc, fsw_table_image_crc(r->table, r->table_len));
    assert_int_equal(r->app.node.partition.frame, 2u); /* not restarted */
    assert_int_equal(r->result.counters.unexpected, 0u);

    fsw_table_t other = edl_test_constant_bank_table(PERIOD_NS, TLM_DIV, -BANK_RAD, ALPHA_RAD);
    uint8_t image[FSW_TABLE_IMAGE_MAX];
    size_t len = fsw_table_encode(&other, image, sizeof image);
    ack = send_raw_table(r, image, len);
    assert_int_equal(ack.status, FSW_TABLE_E_CONFIGURED);
    assert_int_equal(ack.table_crc, fsw_table_body_crc(image, len));
    assert_int_equal(r->result.counters.unexpected, 1u);
    assert_true(r->app.core.configured);
    frame_ok(r, 2u); /* still BANK_RAD, in step */
    assert_int_equal(r->app.node.partition.frame, 3u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_handshake_and_frames, rig_setup, rig_teardown),
        cmocka_unit_test_setup_teardown(test_foreign_run_ignored, rig_setup, rig_teardown),
        cmocka_unit_test_setup_teardown(test_stale_commands_ignored, rig_setup, rig_teardown),
        cmocka_unit_test_setup_teardown(test_resent_sensors_answered_from_cache, rig_setup,
                                        rig_teardown),
        cmocka_unit_test_setup_teardown(test_corrupted_table_rejected, rig_setup, rig_teardown),
        cmocka_unit_test_setup_teardown(test_silent_fsw_times_out, rig_setup, rig_teardown),
        cmocka_unit_test_setup_teardown(test_silent_fsw_at_startup, rig_setup, rig_teardown),
        cmocka_unit_test_setup_teardown(test_closed_fsw_is_a_bus_error, rig_setup, rig_teardown),
        cmocka_unit_test_setup_teardown(test_stop_ends_fsw_cleanly, rig_setup, rig_teardown),
        cmocka_unit_test_setup_teardown(test_fsw_sees_closed_plant, rig_setup, rig_teardown),
        cmocka_unit_test_setup_teardown(test_block_version_named, rig_setup, rig_teardown),
        cmocka_unit_test_setup_teardown(test_bad_segments_dropped, rig_setup, rig_teardown),
        cmocka_unit_test_setup_teardown(test_table_crc_names_the_table, rig_setup, rig_teardown),
        cmocka_unit_test_setup_teardown(test_one_table_per_run, rig_setup, rig_teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
