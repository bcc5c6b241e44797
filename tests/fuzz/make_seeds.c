/* SPDX-License-Identifier: Apache-2.0
 *
 * Writes the generated part of the fuzz seed corpora (tests/fuzz/corpus, docs/testing.md#fuzzing)
 * from the shipped scenarios: each scenario's FSW table image (plant_setup, as edl-plant sends
 * it), and for a few scenarios the lockstep messages of a run's start (Hello both ways, the
 * TableLoad segments, TableAck, Sensors of the initial state in the full and the CAN short form
 * (can_catalogue.h), the FSW's Commands and
 * FswTelemetry of frame 0 from the real partition, Stop), as CAN payloads, FD and classic
 * frames, candump -L lines and SLCAN text, and as a bus recording (bus_record.h). Run by hand after
 * a message or table change: fuzz_make_seeds SOURCE_DIR OUT_DIR   (OUT_DIR: the corpus folder;
 * files are overwritten) The YAML corpora (scenarios, dispersion files) are copies of shipped files
 * (scripts/fuzz).
 */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bus_record.h"
#include "can_codec.h"
#include "can_log.h"
#include "fsw_partition.h"
#include "plant_setup.h"
#include "slcan.h"

static const char *out_dir;
static bool with_log_lines; /* candump seeds from the first two runs only (a few dozen) */

static void write_file(const char *harness, const char *name, const void *buf, size_t len)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s/%s", out_dir, harness, name);
    FILE *f = fopen(path, "wb");
    if (f == NULL || fwrite(buf, 1u, len, f) != len || fclose(f) != 0) {
        fprintf(stderr, "make_seeds: cannot write %s\n", path);
        exit(1);
    }
}

static int setup(const char *src_dir, const char *name, plant_setup_t *ps)
{
    char path[1024], data[1024], err[4096];
    static scenario_t scn;
    static scenario_errors_t errs;
    snprintf(path, sizeof path, "%s/scenarios/%s.yaml", src_dir, name);
    snprintf(data, sizeof data, "%s/data", src_dir);
    if (scenario_load(path, &scn, &errs) != 0 ||
        plant_setup(ps, &scn, data, err, sizeof err) != 0) {
        fprintf(stderr, "make_seeds: %s: %s%s\n", name, errs.text, err);
        return -1;
    }
    return 0;
}

/* The start of a run: n messages into msgs (at most 40). */
static size_t run_start(const plant_setup_t *ps, bus_msg_t *msgs)
{
    size_t n = 0u;
    uint32_t crc = fsw_table_body_crc(ps->fsw_table, ps->fsw_table_len);
    bus_msg_t m;
    memset(&m, 0, sizeof m);
    m.header.run_id = 0x5EED0001u;
    m.type = BUS_MSG_HELLO;
    m.body.hello = (bus_hello_t){BUS_ROLE_PLANT, BUS_PROTOCOL_VERSION, BUS_MSG_LAYOUT_ID,
                                 (uint32_t)ps->fsw_table_len, crc};
    msgs[n++] = m;
    m.body.hello = (bus_hello_t){BUS_ROLE_FSW, BUS_PROTOCOL_VERSION, BUS_MSG_LAYOUT_ID, 0u, 0u};
    msgs[n++] = m;
    uint32_t count =
        (uint32_t)((ps->fsw_table_len + BUS_TABLE_SEGMENT_BYTES - 1u) / BUS_TABLE_SEGMENT_BYTES);
    for (uint32_t i = 0u; i < count && n < 30u; i++) {
        memset(&m.body, 0, sizeof m.body);
        m.type = BUS_MSG_TABLE_LOAD;
        m.header.seq = i;
        bus_table_load_t *tl = &m.body.table_load;
        size_t off = (size_t)i * BUS_TABLE_SEGMENT_BYTES, rest = ps->fsw_table_len - off;
        *tl = (bus_table_load_t){
            (uint32_t)ps->fsw_table_len,
            crc,
            i,
            count,
            (uint32_t)(rest < BUS_TABLE_SEGMENT_BYTES ? rest : BUS_TABLE_SEGMENT_BYTES),
            {0}};
        memcpy(tl->bytes, ps->fsw_table + off, tl->segment_len);
        msgs[n++] = m;
    }
    memset(&m.body, 0, sizeof m.body);
    m.type = BUS_MSG_TABLE_ACK;
    m.header.seq = 0u;
    m.body.table_ack = (bus_table_ack_t){crc, 0u, 0u, 0u, 0u, -1};
    msgs[n++] = m;
    memset(&m.body, 0, sizeof m.body);
    m.type = BUS_MSG_SENSORS;
    fsw_sensors_t *s = &m.body.sensors;
    const dyn_state_t *x = &ps->initial;
    double r[3] = {x->r_m.x, x->r_m.y, x->r_m.z}, v[3] = {x->v_mps.x, x->v_mps.y, x->v_mps.z};
    memcpy(s->pos_pci_m, r, sizeof r);
    memcpy(s->vel_pci_mps, v, sizeof v);
    memcpy(s->pos_pcpf_m, r, sizeof r);
    memcpy(s->vel_pcpf_mps, v, sizeof v);
    s->mass_kg = x->mass_kg;
    msgs[n++] = m;
    static fsw_table_t t;
    static fsw_partition_t p;
    if (fsw_table_decode(ps->fsw_table, ps->fsw_table_len, &t).code == FSW_TABLE_OK &&
        fsw_init(&p, &t) == FSW_OK) {
        bus_msg_t c = m, tl = m;
        memset(&c.body, 0, sizeof c.body);
        memset(&tl.body, 0, sizeof tl.body);
        bool due = false;
        (void)fsw_step(&p, s, &c.body.commands.cmd, &tl.body.telemetry, &due);
        c.type = BUS_MSG_COMMANDS;
        c.body.commands.telemetry_follows = due ? 1u : 0u;
        tl.type = BUS_MSG_TELEMETRY;
        msgs[n++] = c;
        msgs[n++] = tl;
    }
    memset(&m.body, 0, sizeof m.body);
    m.type = BUS_MSG_STOP;
    m.header.seq = 1u;
    m.body.stop.reason = BUS_STOP_COMPLETE;
    msgs[n++] = m;
    return n;
}

static const can_message_t *entry_of(const bus_msg_t *m, size_t *index)
{
    size_t n_cat;
    const can_message_t *cat = can_catalogue(&n_cat);
    bus_role_t sender = BUS_ROLE_PLANT;
    if (m->type == BUS_MSG_COMMANDS || m->type == BUS_MSG_TELEMETRY ||
        m->type == BUS_MSG_TABLE_ACK ||
        (m->type == BUS_MSG_HELLO && m->body.hello.role == BUS_ROLE_FSW)) {
        sender = BUS_ROLE_FSW;
    }
    const can_message_t *e = can_catalogue_find(m->type, sender);
    *index = (size_t)(e - cat);
    return e;
}

/* One scenario's messages, as seeds of bus_decode, can_reassembly and can_log. */
static void message_seeds(const char *tag, const bus_msg_t *msgs, size_t n)
{
    static uint8_t buf[16384];
    char name[128];
    size_t rlen[2] = {1u, 1u}; /* reassembly streams: plant's messages, FSW's */
    static uint8_t stream[2][16384];
    stream[0][0] = 1u;           /* FD, peer plant */
    stream[1][0] = 2u;           /* classic, peer FSW */
    static uint8_t proto[16384]; /* lockstep_fsw: the plant's messages but Stop, in order */
    size_t plen = 0u;
    for (size_t i = 0u; i < n; i++) {
        size_t k;
        const can_message_t *e = entry_of(&msgs[i], &k);
        buf[0] = (uint8_t)k;
        size_t len = 1u + can_payload_encode(e, &msgs[i], buf + 1);
        if (i < 4u || msgs[i].type != BUS_MSG_TABLE_LOAD) {
            snprintf(name, sizeof name, "%s-%02zu-%s-%s", tag, i, e->name,
                     e->sender == BUS_ROLE_PLANT ? "plant" : "fsw");
            write_file("bus_decode", name, buf, len);
        }
        /* the short form too where the wire carries it (Sensors without IMU or radar data) */
        const can_message_t *wire = can_catalogue_for(&msgs[i], e->sender);
        if (wire != e) {
            size_t n_cat;
            buf[0] = (uint8_t)(wire - can_catalogue(&n_cat));
            size_t wlen = 1u + can_payload_encode(wire, &msgs[i], buf + 1);
            snprintf(name, sizeof name, "%s-%02zu-%s-short-plant", tag, i, e->name);
            write_file("bus_decode", name, buf, wlen);
        }
        int side = e->sender == BUS_ROLE_PLANT ? 0 : 1;
        if (side == 0 && msgs[i].type != BUS_MSG_STOP && plen + 1u + len < sizeof proto) {
            memcpy(&proto[plen], buf, len);
            plen += len;
        }
        bool fd = side == 0;
        can_wire_frame_t frames[CAN_ID_STRIDE];
        size_t nf = can_segment(e, &msgs[i], fd, (uint8_t)i, frames, CAN_ID_STRIDE);
        /* reassembly: the first messages as raw frames, the rest as transfer records */
        uint8_t *st = stream[side];
        for (size_t j = 0u; j < nf && i < 3u && rlen[side] + 70u < sizeof stream[0]; j++) {
            st[rlen[side]++] = 0u;
            st[rlen[side]++] = (uint8_t)frames[j].can_id;
            st[rlen[side]++] = (uint8_t)(frames[j].can_id >> 8);
            st[rlen[side]++] = (uint8_t)((fd ? 0x80u : 0u) | frames[j].len);
            memcpy(&st[rlen[side]], frames[j].data, frames[j].len);
            rlen[side] += frames[j].len;
        }
        if (i >= 3u && rlen[side] + 3u + CAN_PAYLOAD_MAX < sizeof stream[0]) {
            st[rlen[side]++] = (uint8_t)(0x80u | (i % 4u) | (uint8_t)(i << 2));
            st[rlen[side]++] = (uint8_t)k;
            st[rlen[side]++] = (uint8_t)i;
            rlen[side] += can_payload_encode(e, &msgs[i], &st[rlen[side]]);
        }
        /* candump lines: the first and last frame of each message, FD and classic */
        for (int variant = 0;
             with_log_lines && variant < 2 && (msgs[i].type != BUS_MSG_TABLE_LOAD || i < 4u);
             variant++) {
            can_wire_frame_t lf[CAN_ID_STRIDE];
            size_t nl = can_segment(e, &msgs[i], variant == 0, (uint8_t)i, lf, CAN_ID_STRIDE);
            char line[300];
            int ll = can_log_format(line, sizeof line - 1u, 1700000000000000000LL + (int64_t)i,
                                    variant == 0 ? "vcan0" : "can1", &lf[nl - 1u]);
            if (variant == 1) {
                line[ll++] = '\n';
            }
            snprintf(name, sizeof name, "%s-%02zu-%s-%s", tag, i, e->name,
                     variant == 0 ? "fd" : "classic");
            write_file("can_log", name, line, (size_t)ll);
        }
        /* SLCAN: a classic transfer as serial-line text (bus_decode's last decoder) */
        if (msgs[i].type == BUS_MSG_SENSORS || msgs[i].type == BUS_MSG_COMMANDS ||
            msgs[i].type == BUS_MSG_STOP) {
            size_t n_cat;
            (void)can_catalogue(&n_cat);
            size_t sl = 0u;
            buf[sl++] = (uint8_t)n_cat;
            memcpy(&buf[sl], "O\r", 2u);
            sl += 2u;
            can_wire_frame_t cf[CAN_ID_STRIDE];
            size_t nc = can_segment(e, &msgs[i], false, (uint8_t)i, cf, CAN_ID_STRIDE);
            for (size_t j = 0u; j < nc && sl + SLCAN_FRAME_TEXT_MAX < sizeof buf; j++) {
                sl += slcan_encode(&cf[j], (char *)&buf[sl]);
            }
            snprintf(name, sizeof name, "%s-%02zu-%s-slcan", tag, i, e->name);
            write_file("bus_decode", name, buf, sl);
        }
    }
    snprintf(name, sizeof name, "%s-plant", tag);
    write_file("lockstep_fsw", name, proto, plen);
    snprintf(name, sizeof name, "%s-plant-fd", tag);
    write_file("can_reassembly", name, stream[0], rlen[0]);
    snprintf(name, sizeof name, "%s-fsw-classic", tag);
    write_file("can_reassembly", name, stream[1], rlen[1]);
}

/* The same messages as the recording a plant would write (edl-plant --record). */
static void recording_seed(const char *tag, const plant_setup_t *ps, const bus_msg_t *msgs,
                           size_t n)
{
    static uint8_t buf[BUS_RECORD_HEADER_BYTES + 40u * BUS_RECORD_MAX_BYTES];
    bus_record_header_t h = bus_record_header(msgs[0].header.run_id, ps->scenario.digest_crc32,
                                              fsw_table_body_crc(ps->fsw_table, ps->fsw_table_len),
                                              (uint32_t)ps->fsw_table_len);
    bus_record_header_encode(&h, buf);
    size_t len = BUS_RECORD_HEADER_BYTES;
    for (size_t i = 0u; i < n; i++) {
        size_t k;
        len += bus_record_encode(&msgs[i], entry_of(&msgs[i], &k)->sender, buf + len);
    }
    len += bus_record_end_encode(n, buf + len);
    write_file("bus_record", tag, buf, len);
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: %s SOURCE_DIR OUT_DIR\n", argv[0]);
        return 2;
    }
    out_dir = argv[2];
    static const char *const tables[] = {
        "earth_aerocapture",    "ellipsled_mars_entry",      "galileo_jupiter",
        "hiad_mars_entry",      "mars_aerocapture",          "mars_human_entry_to_touchdown",
        "mars_human_npc_entry", "mars_human_npc_terminal",   "mer_aero_db",
        "mer_ballistic",        "msl_npc_precision_landing", "msl_trim_lifting",
        "neptune_aerocapture",  "titan_aerocapture",         "venus_aerocapture"};
    static const char *const runs[] = {"mer_ballistic", "msl_npc_precision_landing",
                                       "mars_human_entry_to_touchdown", "venus_aerocapture"};
    static plant_setup_t ps;
    for (size_t i = 0u; i < sizeof tables / sizeof tables[0]; i++) {
        if (setup(argv[1], tables[i], &ps) != 0) {
            return 1;
        }
        static uint8_t img[1u + FSW_TABLE_IMAGE_MAX];
        img[0] = 0u; /* CRC as sent */
        memcpy(img + 1, ps.fsw_table, ps.fsw_table_len);
        write_file("fsw_table", tables[i], img, 1u + ps.fsw_table_len);
    }
    for (size_t i = 0u; i < sizeof runs / sizeof runs[0]; i++) {
        if (setup(argv[1], runs[i], &ps) != 0) {
            return 1;
        }
        static bus_msg_t msgs[40];
        size_t n = run_start(&ps, msgs);
        with_log_lines = i < 2u;
        message_seeds(runs[i], msgs, n);
        recording_seed(runs[i], &ps, msgs, n);
    }
    return 0;
}
