/* SPDX-License-Identifier: Apache-2.0
 *
 * edl-candecode: decodes EDL-HIL CAN traffic into bus messages, from a candump -L log
 * (--log FILE, as `edl run --transport can --can-log FILE` or candump write it) or live from
 * an interface (--if IF, e.g. while canplayer replays a log). Each complete, CRC-checked
 * message prints one line: name, sender, run id, sequence, time and the CRC-32 of its payload
 * (so two decodings compare bit for bit); rejected frames are counted on stderr.
 * Exit status: 0 ok, 1 I/O error, 2 bad usage.
 */
#define _POSIX_C_SOURCE 200809L

#include <getopt.h>
#include <inttypes.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "can_codec.h"
#include "can_log.h"
#include "can_socket.h"
#include "cli_args.h"
#include "crc32.h"

typedef struct {
    can_reassembler_t from_plant, from_fsw;
    uint64_t frames, messages;
    uint32_t kernel_drops; /* frames the kernel dropped before we read them (live only) */
} decoder_t;

static void print_msg(const bus_msg_t *m, bus_role_t sender)
{
    const can_message_t *c = can_catalogue_find(m->type, sender);
    uint8_t payload[CAN_PAYLOAD_MAX];
    size_t len = can_payload_encode(c, m, payload);
    printf("%s from %s run=%" PRIu32 " seq=%" PRIu32 " t_ns=%" PRId64 " payload_crc=%08" PRIx32
           "\n",
           c->name, sender == BUS_ROLE_PLANT ? "plant" : "fsw", m->header.run_id, m->header.seq,
           m->header.t_ns, crc32_compute(payload, len));
}

static void take(decoder_t *d, const can_wire_frame_t *f)
{
    d->frames++;
    const can_message_t *c = can_catalogue_by_id(f->can_id);
    if (c == NULL) {
        d->from_plant.counters.unknown_id++;
        return;
    }
    can_reassembler_t *r = c->sender == BUS_ROLE_PLANT ? &d->from_plant : &d->from_fsw;
    bus_msg_t m;
    if (can_reassemble(r, f, &m) == 1) {
        d->messages++;
        print_msg(&m, c->sender);
    }
}

static int from_log(decoder_t *d, const char *path)
{
    FILE *in = strcmp(path, "-") == 0 ? stdin : fopen(path, "r");
    if (in == NULL) {
        perror(path);
        return 1;
    }
    char line[512];
    unsigned lineno = 0u;
    while (fgets(line, sizeof line, in) != NULL) {
        lineno++;
        can_wire_frame_t f;
        if (can_log_parse(line, &f) != 0) {
            fprintf(stderr, "%s:%u: not a candump -L line: %s", path, lineno, line);
            continue;
        }
        take(d, &f);
    }
    if (in != stdin) {
        fclose(in);
    }
    return 0;
}

static int from_interface(decoder_t *d, const char *ifname, bool fd, int64_t idle_ns)
{
    char err[256];
    int s = can_socket_open(ifname, fd, NULL, NULL, 0u, err, sizeof err);
    if (s < 0) {
        fprintf(stderr, "edl-candecode: %s\n", err);
        return 1;
    }
    (void)can_socket_set_rcvbuf(s, 8 << 20); /* a replayed log comes in bursts */
    int idle_ms = (int)(idle_ns / 1000000LL);
    for (;;) {
        can_wire_frame_t f;
        can_rx_info_t info;
        int r = can_socket_read(s, idle_ms, &f, &info);
        if (r <= 0) {
            close(s);
            return r < 0 ? 1 : 0; /* quiet for the idle time: done */
        }
        d->kernel_drops = info.rx_drops;
        if (!info.error_frame) {
            take(d, &f);
        }
    }
}

static void report(const decoder_t *d)
{
    const can_rx_counters_t *a = &d->from_plant.counters, *b = &d->from_fsw.counters;
    fprintf(stderr,
            "edl-candecode: %llu frames, %llu messages; rejected %llu CRC, %llu sequence, %llu "
            "length, %llu unknown id; %u dropped by the kernel\n",
            (unsigned long long)d->frames, (unsigned long long)d->messages,
            (unsigned long long)(a->rejected_crc + b->rejected_crc),
            (unsigned long long)(a->rejected_sequence + b->rejected_sequence),
            (unsigned long long)(a->rejected_length + b->rejected_length),
            (unsigned long long)(a->unknown_id + b->unknown_id), d->kernel_drops);
}

int main(int argc, char **argv)
{
    static const struct option longopts[] = {
        {"log", required_argument, NULL, 'l'}, {"if", required_argument, NULL, 'i'},
        {"classic", no_argument, NULL, 'c'},   {"idle-timeout", required_argument, NULL, 't'},
        {"help", no_argument, NULL, 'h'},      {NULL, 0, NULL, 0}};
    const char *log = NULL, *ifname = NULL;
    bool classic = false;
    int64_t idle_ns = 2000000000LL;
    char err[160];
    int c;
    while ((c = getopt_long(argc, argv, "h", longopts, NULL)) != -1) {
        if (c == 'l') {
            log = optarg;
        } else if (c == 'i') {
            ifname = optarg;
        } else if (c == 'c') {
            classic = true;
        } else if (c == 't' &&
                   cli_parse_seconds("--idle-timeout", optarg, &idle_ns, err, sizeof err) != 0) {
            fprintf(stderr, "edl-candecode: %s\n", err);
            return 2;
        } else if (c == 'h' || c == '?') {
            fputs("usage: edl-candecode (--log FILE | --if IF [--idle-timeout S]) [--classic]\n",
                  c == 'h' ? stdout : stderr);
            return c == 'h' ? 0 : 2;
        }
    }
    if ((log == NULL) == (ifname == NULL) || optind != argc) {
        fputs("usage: edl-candecode (--log FILE | --if IF [--idle-timeout S]) [--classic]\n",
              stderr);
        return 2;
    }
    static decoder_t d;
    can_reassembler_init(&d.from_plant, BUS_ROLE_PLANT, !classic);
    can_reassembler_init(&d.from_fsw, BUS_ROLE_FSW, !classic);
    int rc = log != NULL ? from_log(&d, log) : from_interface(&d, ifname, !classic, idle_ns);
    report(&d);
    return rc;
}
