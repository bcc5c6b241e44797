/* SPDX-License-Identifier: Apache-2.0
 *
 * edl-mc: `edl mc` over MPI (docs/monte-carlo.md): mpirun -n K edl-mc SCENARIO --dispersions
 * FILE ... flies the same campaign on K ranks. Trial i goes to rank (i - s) mod K, s the
 * first trial not yet in the campaign directory; each rank flies its trials with its own
 * worker threads (--jobs) and sends each record, in its index order, to rank 0, which takes
 * them in campaign order (a blocking receive from the rank that owns the next index; the
 * senders use synchronous sends, so no rank runs more than its window ahead) and writes the
 * directory exactly as one process would. Every rank ends its stream with a stop record.
 * Only rank 0 touches files. MPI is called from each rank's main thread only
 * (MPI_THREAD_FUNNELED), and waits by polling a non-blocking request with a short sleep:
 * OpenMPI's blocking calls spin, which would take a core from the trials.
 */
#define _POSIX_C_SOURCE 200809L

#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "edl_mc_cli.h"
#include "mc_campaign.h"
#include "mc_runner.h"
#include "mc_store.h"
#include "run_common.h"

#define TAG_RECORD 1
#define STOP_INDEX 0xFFFFFFFFu
#define POLL_NS    200000L /* between tests of a pending request */

static void wait_for(MPI_Request *req)
{
    const struct timespec pause = {0, POLL_NS};
    for (int done = 0; MPI_Test(req, &done, MPI_STATUS_IGNORE) == MPI_SUCCESS && !done;) {
        nanosleep(&pause, NULL);
    }
}

/* A record to rank 0, returning once rank 0 has started to receive it (synchronous mode). */
static void send_record(const mc_record_t *rec)
{
    MPI_Request req;
    MPI_Issend(rec, (int)sizeof *rec, MPI_BYTE, 0, TAG_RECORD, MPI_COMM_WORLD, &req);
    wait_for(&req);
}

static void recv_record(mc_record_t *rec, int from)
{
    MPI_Request req;
    MPI_Irecv(rec, (int)sizeof *rec, MPI_BYTE, from, TAG_RECORD, MPI_COMM_WORLD, &req);
    wait_for(&req);
}

typedef struct {
    int rank, size;
    mc_campaign_t *c;
    mc_record_t *rec;
    char *err;
} mpi_run_t;

/* Ranks other than 0: fly, send, then the stop record. */
static void serve(mpi_run_t *m, uint32_t start)
{
    mc_runner_t *r = mc_runner_start(&m->c->ctx, start + (uint32_t)m->rank, (uint32_t)m->size,
                                     m->c->end, m->c->opt.jobs);
    while (r != NULL && mc_runner_next(r, m->rec, m->err, ERR_MAX) == 1) {
        send_record(m->rec);
    }
    mc_runner_stop(r);
    m->rec->index = STOP_INDEX;
    send_record(m->rec);
}

/* Rank 0: the next record in campaign order (index i), from its own runner or its owner. */
static bool take(mpi_run_t *m, mc_runner_t *own, uint32_t start, uint32_t i, bool *stopped)
{
    int owner = (int)((i - start) % (uint32_t)m->size);
    if (owner == 0) {
        return mc_runner_next(own, m->rec, m->err, ERR_MAX) == 1;
    }
    recv_record(m->rec, owner);
    if (m->rec->index == STOP_INDEX) {
        stopped[owner] = true;
        snprintf(m->err, ERR_MAX, "rank %d stopped before trial %u (interrupted or failed)", owner,
                 i);
        return false;
    }
    return true;
}

/* Rank 0: receive, in order, and write; then wait for every rank's stop record. */
static mc_status_t collect(mpi_run_t *m, mc_store_t *store)
{
    uint32_t start = m->c->first + store->done;
    bool *stopped = calloc((size_t)m->size, sizeof *stopped);
    mc_runner_t *own = stopped != NULL ? mc_runner_start(&m->c->ctx, start, (uint32_t)m->size,
                                                         m->c->end, m->c->opt.jobs)
                                       : NULL;
    bool ok = own != NULL;
    for (uint32_t i = start; ok && i < m->c->end; i++) {
        ok =
            take(m, own, start, i, stopped) && mc_store_append(store, m->rec, m->err, ERR_MAX) == 0;
    }
    mc_runner_stop(own);
    for (int r = 1; stopped != NULL && r < m->size; r++) {
        while (!stopped[r]) { /* what a rank flew past a failure is dropped, not written */
            recv_record(m->rec, r);
            stopped[r] = m->rec->index == STOP_INDEX;
        }
    }
    free(stopped);
    return ok ? MC_OK : MC_FAILED;
}

static mc_status_t run(mpi_run_t *m)
{
    mc_store_t store;
    long start = -1;
    mc_status_t st = MC_OK;
    if (m->rank == 0) {
        mc_store_info_t info = mc_campaign_store_info(m->c, m->c->opt.out_dir);
        start = mc_store_open(&store, &info, m->c->opt.resume, m->err, ERR_MAX) == 0
                    ? (long)(m->c->first + store.done)
                    : -1;
    }
    MPI_Bcast(&start, 1, MPI_LONG, 0, MPI_COMM_WORLD);
    if (start < 0) {
        return MC_FAILED;
    }
    if (m->rank != 0) {
        serve(m, (uint32_t)start);
        return MC_OK;
    }
    st = collect(m, &store);
    bool complete = store.done == m->c->end - m->c->first;
    mc_store_close(&store);
    if (st == MC_OK && complete &&
        mc_campaign_stats(m->c, m->c->opt.out_dir, m->err, ERR_MAX) == 0) {
        printf("edl-mc: %u trials on %d ranks in %s (trials.csv, campaign.json)\n",
               m->c->end - m->c->first, m->size, m->c->opt.out_dir);
        return MC_OK;
    }
    return MC_FAILED;
}

int main(int argc, char **argv)
{
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    mpi_run_t m = {0, 1, calloc(1u, sizeof(mc_campaign_t)), malloc(sizeof(mc_record_t)),
                   calloc(1u, ERR_MAX)};
    MPI_Comm_rank(MPI_COMM_WORLD, &m.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m.size);
    edl_mc_cli_t cli;
    int rc = edl_mc_parse(argc, argv, run_data_dir(), &cli);
    if (rc == 0 && (cli.have_trial || cli.emit_slurm || cli.merge_dir != NULL)) {
        fprintf(stderr, "edl-mc: --trial, --emit-slurm and --merge are edl mc's (no MPI)\n");
        rc = EXIT_BAD_INPUT;
    }
    if (rc == 0 && (m.c == NULL || m.rec == NULL || m.err == NULL)) {
        rc = EXIT_RUN_FAILED;
    }
    if (rc == 0) {
        cli.mc.progress = cli.mc.progress && m.rank == 0;
        mc_status_t st = mc_campaign_prepare(m.c, &cli.mc, m.err, ERR_MAX);
        if (st == MC_OK) {
            snprintf(m.c->opt_out_dir, sizeof m.c->opt_out_dir, "%s",
                     cli.mc.out_dir != NULL ? cli.mc.out_dir : "out/mc");
            if (cli.mc.out_dir == NULL) {
                snprintf(m.c->opt_out_dir, sizeof m.c->opt_out_dir, "out/mc_%s", m.c->name);
            }
            m.c->opt.out_dir = m.c->opt_out_dir;
            st = run(&m);
        }
        rc = st == MC_OK ? 0 : m.rank == 0 ? edl_mc_report(st, m.err) : EXIT_RUN_FAILED;
    }
    if (m.c != NULL) {
        mc_campaign_free(m.c);
    }
    free(m.c);
    free(m.rec);
    free(m.err);
    MPI_Finalize();
    return rc;
}
