/* SPDX-License-Identifier: Apache-2.0
 *
 * The bridge's passive DDS participant (docs/gds.md): readers on the Sensors, Commands and
 * FswTelemetry topics of one domain and no writer at all, so it can never publish on a
 * lockstep topic. Its readers are BEST_EFFORT (a RELIABLE writer matches them and never waits
 * for their acknowledgements), so a slow bridge costs the run nothing and may only miss samples.
 * One thread takes samples, decodes every field of the generated table EDL_GDS_FIELDS (sample =
 * Header, then the C body at the offsets edl_dds_map.h asserts), appends them to the history and
 * queues one JSON frame per sample for the WebSocket clients.
 */
#define _POSIX_C_SOURCE 200809L

#include <dds/dds.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bus.h"
#include "dds_loopback_config.h"
#include "edl.h"
#include "edl_desc.h"
#include "edl_gds_desc.h"
#include "gds.h"

#include "edl_dds_map.h"

static const dds_channel_t CHANNELS[] = {EDL_DDS_CHANNELS_INIT};
#define N_CHANNELS (sizeof CHANNELS / sizeof CHANNELS[0])
#define N_READERS  3u
#define FRAME_MAX  16384u
#define POLL_MS    10 /* the reader's period: adds at most this to the display's latency */

struct gds_dds {
    gds_store_t *store;
    uint32_t run_id; /* 0: the first run seen */
    gds_wake_fn wake;
    void *wake_ctx;
    dds_entity_t domain, participant, waitset, guard;
    dds_entity_t reader[N_READERS];
    const dds_channel_t *channel[N_READERS];
    pthread_t thread;
    int started;
};

static double field_value(const unsigned char *body, const edl_gds_field_t *f)
{
    const unsigned char *p = body + f->offset;
    switch (f->type) {
    case EDL_T_U8:
        return (double)*p;
    case EDL_T_U32: {
        uint32_t v;
        memcpy(&v, p, sizeof v);
        return (double)v;
    }
    case EDL_T_I32: {
        int32_t v;
        memcpy(&v, p, sizeof v);
        return (double)v;
    }
    case EDL_T_I64: {
        int64_t v;
        memcpy(&v, p, sizeof v);
        return (double)v;
    }
    case EDL_T_F32: {
        float v;
        memcpy(&v, p, sizeof v);
        return (double)v;
    }
    default: {
        double v;
        memcpy(&v, p, sizeof v);
        return v;
    }
    }
}

static const char *message_name(bus_msg_type_t t)
{
    return t == BUS_MSG_SENSORS ? "sensors" : t == BUS_MSG_COMMANDS ? "commands" : "fsw";
}

/* Appends every field of the sample to the history and queues its frame: one JSON object,
 * {"msg","run","seq","t","src_ns","values":{key: value}}, values with 17 significant digits
 * (a double round-trips) and null for a non-finite value. */
static void ingest(struct gds_dds *d, const dds_channel_t *ch, const void *sample, int64_t src_ns)
{
    bus_header_t h;
    memcpy(&h, sample, sizeof h);
    const unsigned char *body = (const unsigned char *)sample + sizeof h;
    gds_store_t *s = d->store;
    pthread_mutex_lock(&s->lock);
    bool listened = s->ws_clients > 0u; /* nobody watching: history only, no JSON */
    pthread_mutex_unlock(&s->lock);
    char *text = listened ? malloc(FRAME_MAX) : NULL;
    size_t n = 0u;
    double t_s = (double)h.t_ns * 1.0e-9;
    if (text != NULL) {
        n = (size_t)snprintf(text, FRAME_MAX,
                             "{\"msg\":\"%s\",\"run\":%u,\"seq\":%u,\"t\":%.17g,\"src_ns\":%lld,"
                             "\"values\":{",
                             message_name(ch->type), h.run_id, h.seq, t_s, (long long)src_ns);
    }
    pthread_mutex_lock(&s->lock);
    if (s->run_id == 0u) {
        s->run_id = h.run_id;
    }
    if (h.run_id != s->run_id) {
        s->foreign++;
        pthread_mutex_unlock(&s->lock);
        free(text);
        return;
    }
    s->samples++;
    s->t_last_s = t_s;
    bool first = true;
    for (size_t i = 0u; i < EDL_N_GDS_FIELDS; i++) {
        if (EDL_GDS_FIELDS[i].msg_type != (uint32_t)ch->type) {
            continue;
        }
        double v = field_value(body, &EDL_GDS_FIELDS[i]);
        gds_series_push(&s->series[i], t_s, v);
        if (text != NULL && n + 96u < FRAME_MAX) {
            n += (size_t)snprintf(text + n, FRAME_MAX - n,
                                  isfinite(v) ? "%s\"%s\":%.17g" : "%s\"%s\":null",
                                  first ? "" : ",", EDL_GDS_FIELDS[i].key, v);
            first = false;
        }
    }
    if (text != NULL) {
        n += (size_t)snprintf(text + n, FRAME_MAX - n, "}}");
        gds_store_queue(s, text, n,
                        ch->type == BUS_MSG_SENSORS    ? GDS_KIND_SENSORS
                        : ch->type == BUS_MSG_COMMANDS ? GDS_KIND_COMMANDS
                                                       : GDS_KIND_FSW);
    }
    pthread_mutex_unlock(&s->lock);
    if (listened && d->wake != NULL) {
        d->wake(d->wake_ctx);
    }
}

static void *reader_thread(void *arg)
{
    struct gds_dds *d = arg;
    dds_sample_t sample;
    void *ptrs[1] = {&sample};
    dds_sample_info_t info;
    for (;;) {
        bool triggered = false;
        (void)dds_read_guardcondition(d->guard, &triggered);
        if (triggered) {
            break;
        }
        for (unsigned r = 0u; r < N_READERS; r++) {
            while (dds_take(d->reader[r], ptrs, &info, 1, 1) == 1) {
                if (info.valid_data) {
                    ingest(d, d->channel[r], &sample, info.source_timestamp);
                }
            }
        }
        /* Batches of POLL_MS instead of a wake-up per sample: the lockstep pair keeps the
         * cores without this thread preempting it three times a frame. */
        dds_sleepfor(DDS_MSECS(POLL_MS));
    }
    return NULL;
}

static dds_qos_t *passive_qos(void)
{
    dds_qos_t *q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 4096);
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
    return q;
}

/* The topics' own QoS is the lockstep one (bus_dds.c): topics of one name agree on it. */
static dds_qos_t *topic_qos(void)
{
    dds_qos_t *q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
    return q;
}

static int create_readers(struct gds_dds *d, char *err, size_t err_len)
{
    dds_qos_t *tq = topic_qos(), *rq = passive_qos();
    unsigned nr = 0u;
    int rc = 0;
    for (size_t i = 0u; i < N_CHANNELS && rc == 0; i++) {
        const dds_channel_t *ch = &CHANNELS[i];
        if (ch->type != BUS_MSG_SENSORS && ch->type != BUS_MSG_COMMANDS &&
            ch->type != BUS_MSG_TELEMETRY) {
            continue;
        }
        dds_entity_t t = dds_create_topic(d->participant, ch->desc, ch->topic, tq, NULL);
        dds_entity_t r = t > 0 && nr < N_READERS ? dds_create_reader(d->participant, t, rq, NULL)
                                                 : (t > 0 ? DDS_RETCODE_ERROR : t);
        dds_entity_t c = r > 0 ? dds_create_readcondition(r, DDS_ANY_STATE) : r;
        dds_return_t a = c > 0 ? dds_waitset_attach(d->waitset, c, (dds_attach_t)nr) : c;
        if (a != DDS_RETCODE_OK) {
            snprintf(err, err_len, "dds: cannot read topic %s: %s", ch->topic,
                     dds_strretcode(a < 0 ? -a : a));
            rc = -1;
        } else {
            d->reader[nr] = r;
            d->channel[nr++] = ch;
        }
    }
    dds_delete_qos(tq);
    dds_delete_qos(rq);
    return rc;
}

int gds_dds_start(gds_store_t *s, uint32_t domain_id, uint32_t run_id, gds_wake_fn wake,
                  void *wake_ctx, gds_dds_t **out, char *err, size_t err_len)
{
    *out = NULL;
    struct gds_dds *d = calloc(1, sizeof *d);
    if (d == NULL) {
        snprintf(err, err_len, "out of memory");
        return -1;
    }
    d->store = s;
    d->run_id = run_id;
    s->run_id = run_id;
    d->wake = wake;
    d->wake_ctx = wake_ctx;
    const char *uri = getenv("CYCLONEDDS_URI");
    const char *config = uri != NULL && uri[0] != '\0' ? uri : EDL_DDS_LOOPBACK_CONFIG;
    d->domain = dds_create_domain((dds_domainid_t)domain_id, config);
    d->participant =
        d->domain > 0 ? dds_create_participant((dds_domainid_t)domain_id, NULL, NULL) : d->domain;
    d->waitset = d->participant > 0 ? dds_create_waitset(d->participant) : d->participant;
    d->guard = d->waitset > 0 ? dds_create_guardcondition(d->participant) : d->waitset;
    if (d->guard <= 0 || dds_waitset_attach(d->waitset, d->guard, (dds_attach_t)99) != 0) {
        snprintf(err, err_len, "dds: cannot join domain %u: %s", domain_id,
                 dds_strretcode(d->guard < 0 ? -d->guard : DDS_RETCODE_ERROR));
        gds_dds_stop(d);
        return -1;
    }
    if (create_readers(d, err, err_len) != 0) {
        gds_dds_stop(d);
        return -1;
    }
    if (pthread_create(&d->thread, NULL, reader_thread, d) != 0) {
        snprintf(err, err_len, "cannot start the DDS reader thread");
        gds_dds_stop(d);
        return -1;
    }
    d->started = 1;
    *out = d;
    return 0;
}

void gds_dds_stop(gds_dds_t *d)
{
    if (d == NULL) {
        return;
    }
    if (d->started) {
        (void)dds_set_guardcondition(d->guard, true);
        pthread_join(d->thread, NULL);
    }
    if (d->domain > 0) {
        dds_delete(d->domain);
    }
    free(d);
}
