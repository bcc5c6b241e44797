/* SPDX-License-Identifier: Apache-2.0
 *
 * Eclipse Cyclone DDS backend of the bus API (docs/design.md §3-§4; the IDL generated from
 * idl/messages.toml). One participant per endpoint; one keyless topic per message and direction;
 * the endpoint writes the topics of its role and reads the peer's. QoS, set explicitly on both
 * ends: RELIABLE, KEEP_ALL, VOLATILE -- nothing is ever dropped or overwritten, and the lockstep
 * protocol bounds what is in flight (one Sensors, one Commands, one FswTelemetry; a table of at
 * most BUS_TABLE_SEGMENTS_MAX = 23 segments). A display-only topic (PlantTrajectory) is written by
 * its role and read by nobody here: only the ground display (tools/gds) subscribes to it. Samples
 * are converted to bus_msg_t by copying the header and the body, whose layouts are the IDL's one
 * for one: both are generated from idl/messages.toml, and edl_dds_map.h asserts every member's
 * offset at compile time. Domains and participants come from bus_dds_participant.c: the
 * loopback-only configuration (receive sockets tied to lo) unless CYCLONEDDS_URI says otherwise,
 * and DDS Security with --dds-security DIR.
 */
#define _POSIX_C_SOURCE 200809L

#include "bus_backend.h"

#include <dds/dds.h>
#include <pthread.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bus_dds_participant.h"
#include "edl.h"

/* The topics and the layout checks are generated from idl/messages.toml with the IDL itself. */
#include "edl_dds_map.h"

_Static_assert(edl_PROTOCOL_VERSION == BUS_PROTOCOL_VERSION, "protocol version");
_Static_assert(edl_TABLE_SEGMENT_BYTES == BUS_TABLE_SEGMENT_BYTES, "table segment size");

static const dds_channel_t CHANNELS[] = {EDL_DDS_CHANNELS_INIT};
#define N_CHANNELS        (sizeof CHANNELS / sizeof CHANNELS[0])
#define N_READS           4u   /* each role reads four of the eight channels */
#define CLOSE_ACK_WAIT_MS 3000 /* at close, for the peer's acks of Stop (at once when prompt) */

typedef struct {
    bus_t bus;
    bus_role_t role;
    uint32_t domain_id;
    dds_entity_t participant;
    dds_entity_t waitset;
    dds_entity_t writer[N_CHANNELS]; /* 0 where this role does not write */
    dds_entity_t reader[N_READS];
    const dds_channel_t *read_channel[N_READS];
    unsigned next_read; /* round-robin start, so no topic can starve another */
} dds_end_t;

/* Domains this process created, shared by its endpoints (a test may open both ends). The one
 * mutable static of the bus: a DDS domain is a process-wide resource (Cyclone allows one
 * dds_create_domain per id), so the registry is process-wide too, guarded by domain_lock;
 * each endpoint holds a use count, so runs on several threads stay independent. */
typedef struct {
    uint32_t domain_id;
    dds_entity_t domain;
    unsigned users;
} dds_domain_use_t;

static pthread_mutex_t domain_lock = PTHREAD_MUTEX_INITIALIZER;
static dds_domain_use_t domains[8];

static dds_end_t *end_of(bus_t *bus)
{
    return (dds_end_t *)bus->impl;
}

static const dds_channel_t *write_channel(const dds_end_t *e, bus_msg_type_t type, size_t *index)
{
    for (size_t i = 0u; i < N_CHANNELS; i++) {
        if (CHANNELS[i].type == type && CHANNELS[i].sender == e->role) {
            *index = i;
            return &CHANNELS[i];
        }
    }
    return NULL;
}

static bus_status_t dds_send(bus_t *bus, const bus_msg_t *msg)
{
    dds_end_t *e = end_of(bus);
    size_t i = 0u;
    const dds_channel_t *ch = write_channel(e, msg->type, &i);
    if (ch == NULL) {
        return BUS_E_ARG;
    }
    dds_sample_t sample;
    memset(&sample, 0, sizeof sample);
    memcpy(&sample, &msg->header, sizeof msg->header);
    memcpy((unsigned char *)&sample + sizeof msg->header, &msg->body, ch->body_size);
    return dds_write(e->writer[i], &sample) == DDS_RETCODE_OK ? BUS_OK : BUS_E_TRANSPORT;
}

/* Takes one valid sample from any reader, starting after the last one served. */
static int take_one(dds_end_t *e, bus_msg_t *msg)
{
    for (unsigned n = 0u; n < N_READS; n++) {
        unsigned r = (e->next_read + n) % N_READS;
        dds_sample_t sample;
        void *ptrs[1] = {&sample};
        dds_sample_info_t info;
        while (dds_take(e->reader[r], ptrs, &info, 1, 1) == 1) {
            if (!info.valid_data) {
                continue; /* a writer went away: no data in this sample */
            }
            const dds_channel_t *ch = e->read_channel[r];
            memset(msg, 0, sizeof *msg);
            msg->type = ch->type;
            memcpy(&msg->header, &sample, sizeof msg->header);
            memcpy(&msg->body, (unsigned char *)&sample + sizeof msg->header, ch->body_size);
            e->next_read = (r + 1u) % N_READS;
            return 1;
        }
    }
    return 0;
}

static bus_status_t dds_recv(bus_t *bus, bus_msg_t *msg, int64_t timeout_ns)
{
    dds_end_t *e = end_of(bus);
    int64_t deadline = bus_monotonic_ns() + timeout_ns;
    for (;;) {
        if (take_one(e, msg)) {
            return BUS_OK;
        }
        int64_t left = deadline - bus_monotonic_ns();
        if (left <= 0) {
            return BUS_E_TIMEOUT;
        }
        if (dds_waitset_wait(e->waitset, NULL, 0, left) < 0) {
            return BUS_E_TRANSPORT;
        }
    }
}

static void release_domain(uint32_t domain_id)
{
    pthread_mutex_lock(&domain_lock);
    for (size_t i = 0u; i < sizeof domains / sizeof domains[0]; i++) {
        if (domains[i].users > 0u && domains[i].domain_id == domain_id &&
            --domains[i].users == 0u) {
            dds_delete(domains[i].domain);
        }
    }
    pthread_mutex_unlock(&domain_lock);
}

/* Creates the domain (bus_dds_participant.c) the first time this process uses it. */
static int acquire_domain(uint32_t domain_id, char *err, size_t err_len)
{
    pthread_mutex_lock(&domain_lock);
    dds_domain_use_t *slot = NULL;
    for (size_t i = 0u; i < sizeof domains / sizeof domains[0]; i++) {
        if (domains[i].users > 0u && domains[i].domain_id == domain_id) {
            domains[i].users++;
            pthread_mutex_unlock(&domain_lock);
            return 0;
        }
        if (slot == NULL && domains[i].users == 0u) {
            slot = &domains[i];
        }
    }
    dds_entity_t d = 0;
    if (slot == NULL) {
        snprintf(err, err_len, "dds: cannot create domain %u: too many domains in one process",
                 domain_id);
    } else {
        d = bus_dds_create_domain(domain_id, err, err_len);
    }
    if (d > 0) {
        slot->domain_id = domain_id;
        slot->domain = d;
        slot->users = 1u;
    }
    pthread_mutex_unlock(&domain_lock);
    return d > 0 ? 0 : -1;
}

static void dds_close_end(bus_t *bus)
{
    dds_end_t *e = end_of(bus);
    for (size_t i = 0u; i < N_CHANNELS; i++) {
        if (e->writer[i] > 0) {
            /* One bounded wait for the whole publisher lets a last message (Stop) reach a live
             * peer; a dead peer costs this timeout once. */
            (void)dds_wait_for_acks(dds_get_publisher(e->writer[i]), DDS_MSECS(CLOSE_ACK_WAIT_MS));
            break;
        }
    }
    dds_delete(e->participant);
    release_domain(e->domain_id);
    free(e);
}

static dds_qos_t *lockstep_qos(void)
{
    dds_qos_t *q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
    return q;
}

static int create_endpoints(dds_end_t *e, char *err, size_t err_len)
{
    dds_qos_t *qos = lockstep_qos();
    /* The table's writer also keeps what it sent for a late reader that asks for it
     * (TRANSIENT_LOCAL): a ground display that joins after the start still gets the table.
     * The FSW's readers are VOLATILE, so the lockstep exchange is unchanged. */
    dds_qos_t *table_qos = lockstep_qos();
    dds_qset_durability(table_qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    unsigned nr = 0u;
    int rc = 0;
    for (size_t i = 0u; i < N_CHANNELS && rc == 0; i++) {
        const dds_channel_t *ch = &CHANNELS[i];
        if (ch->display && ch->sender != e->role) {
            continue; /* a display topic the peer writes: not even created (DDS Security) */
        }
        dds_entity_t topic = dds_create_topic(e->participant, ch->desc, ch->topic, qos, NULL);
        dds_entity_t ent = topic;
        if (topic > 0 && ch->sender == e->role) {
            ent = e->writer[i] = dds_create_writer(
                e->participant, topic, ch->type == BUS_MSG_TABLE_LOAD ? table_qos : qos, NULL);
        } else if (topic > 0 && nr < N_READS) {
            ent = e->reader[nr] = dds_create_reader(e->participant, topic, qos, NULL);
            e->read_channel[nr] = ch;
            dds_entity_t cond = ent > 0 ? dds_create_readcondition(ent, DDS_ANY_STATE) : ent;
            ent = cond > 0 ? dds_waitset_attach(e->waitset, cond, (dds_attach_t)nr) : cond;
            ent = ent == DDS_RETCODE_OK ? 1 : ent;
            nr++;
        }
        if (ent <= 0) {
            snprintf(err, err_len, "dds: cannot create the endpoint of topic %s: %s", ch->topic,
                     dds_strretcode(-ent));
            rc = -1;
        }
    }
    dds_delete_qos(qos);
    dds_delete_qos(table_qos);
    return rc;
}

static bus_status_t dds_wait_peer(bus_t *bus, int64_t timeout_ns);
static bus_status_t dds_wait_display(bus_t *bus, int64_t timeout_ns);
static const bus_ops_t DDS_OPS = {"dds",         dds_send,      dds_recv,
                                  dds_wait_peer, dds_close_end, dds_wait_display};

bus_status_t bus_dds_open(const bus_dds_options_t *opt, bus_t **out, char *err, size_t err_len)
{
    *out = NULL;
    if (opt->role != BUS_ROLE_PLANT && opt->role != BUS_ROLE_FSW) {
        snprintf(err, err_len, "dds: bad role %d", (int)opt->role);
        return BUS_E_ARG;
    }
    if (opt->domain_id > BUS_DDS_DOMAIN_MAX) {
        snprintf(err, err_len, "dds: domain id %u out of range 0..%u", opt->domain_id,
                 BUS_DDS_DOMAIN_MAX);
        return BUS_E_ARG;
    }
    dds_end_t *e = calloc(1, sizeof *e);
    if (e == NULL) {
        snprintf(err, err_len, "dds: out of memory");
        return BUS_E_NOMEM;
    }
    e->role = opt->role;
    e->domain_id = opt->domain_id;
    if (acquire_domain(opt->domain_id, err, err_len) != 0) {
        free(e);
        return BUS_E_TRANSPORT;
    }
    e->participant =
        bus_dds_create_participant(opt->domain_id, opt->security_dir,
                                   opt->role == BUS_ROLE_PLANT ? "plant" : "fsw", err, err_len);
    e->waitset = e->participant > 0 ? dds_create_waitset(e->participant) : e->participant;
    if (e->participant > 0 && e->waitset <= 0) {
        snprintf(err, err_len, "dds: cannot create a waitset on domain %u: %s", opt->domain_id,
                 dds_strretcode(-e->waitset));
    }
    if (e->waitset <= 0 || create_endpoints(e, err, err_len) != 0) {
        if (e->participant > 0) {
            dds_delete(e->participant);
        }
        release_domain(opt->domain_id);
        free(e);
        return BUS_E_TRANSPORT;
    }
    e->bus.ops = &DDS_OPS;
    e->bus.impl = e;
    *out = &e->bus;
    return BUS_OK;
}

/* Every writer has a reader and every reader a writer: volatile samples are no longer lost. */
static bool all_matched(const dds_end_t *e)
{
    for (size_t i = 0u; i < N_CHANNELS; i++) {
        dds_publication_matched_status_t ps;
        if (e->writer[i] > 0 && !CHANNELS[i].display &&
            (dds_get_publication_matched_status(e->writer[i], &ps) != 0 ||
             ps.current_count == 0u)) {
            return false;
        }
    }
    for (size_t r = 0u; r < N_READS; r++) {
        dds_subscription_matched_status_t ss;
        if (dds_get_subscription_matched_status(e->reader[r], &ss) != 0 || ss.current_count == 0u) {
            return false;
        }
    }
    return true;
}

static bus_status_t dds_wait_peer(bus_t *bus, int64_t timeout_ns)
{
    const dds_end_t *e = end_of(bus);
    int64_t deadline = bus_monotonic_ns() + timeout_ns;
    while (!all_matched(e)) {
        if (bus_monotonic_ns() >= deadline) {
            return BUS_E_TIMEOUT;
        }
        dds_sleepfor(DDS_MSECS(1));
    }
    return BUS_OK;
}

/* A display-only writer (PlantTrajectory) has a reader: a ground display has joined. */
static bus_status_t dds_wait_display(bus_t *bus, int64_t timeout_ns)
{
    const dds_end_t *e = end_of(bus);
    int64_t deadline = bus_monotonic_ns() + timeout_ns;
    for (;;) {
        for (size_t i = 0u; i < N_CHANNELS; i++) {
            dds_publication_matched_status_t ps;
            if (e->writer[i] > 0 && CHANNELS[i].display &&
                dds_get_publication_matched_status(e->writer[i], &ps) == 0 &&
                ps.current_count > 0u) {
                return BUS_OK;
            }
        }
        if (bus_monotonic_ns() >= deadline) {
            return BUS_E_TIMEOUT;
        }
        dds_sleepfor(DDS_MSECS(1));
    }
}
