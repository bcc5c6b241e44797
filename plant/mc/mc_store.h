/* SPDX-License-Identifier: Apache-2.0
 *
 * A campaign directory (docs/monte-carlo.md): manifest.json (what campaign this is: its
 * config hash, scenario, dispersions, seed, trial range and columns), trials.csv and
 * traj.bin, appended one trial at a time in index order, each trial with one write per
 * file (its trajectory first, then its row). After a kill, at most a partial tail is left:
 * opening for a resume cuts both files back to the trials they both hold whole, so nothing
 * is lost or kept twice. A directory holding another campaign is refused, and so is one that
 * another process has open (a lock on DIR/lock, released by the kernel however that process
 * ends).
 */
#ifndef EDL_MC_STORE_H
#define EDL_MC_STORE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "mc_record.h"
#include "scenario.h"

typedef struct {
    char dir[512];
    char config_hash[9]; /* 8 hex digits */
    const char *scenario_path, *dispersions_path;
    uint32_t seed, trials;
    uint32_t first, end; /* trial range of this directory */
    const char *header;  /* the trials.csv header line */
} mc_store_info_t;

typedef struct {
    mc_store_info_t info;
    int lock_fd; /* DIR/lock, write-locked while the campaign is open (one process at a time) */
    int csv_fd, traj_fd;
    uint32_t done; /* trials held: first .. first + done - 1 */
} mc_store_t;

/* What a campaign directory's manifest.json says. */
typedef struct {
    char config_hash[9];
    char scenario[SCENARIO_PATH_MAX], dispersions[SCENARIO_PATH_MAX];
    uint32_t seed, trials, first, end;
    char header[MC_ROW_MAX];
} mc_manifest_t;

/* Reads dir/manifest.json; 0, or -1 when there is none or it is not a campaign's. */
int mc_manifest_read(const char *dir, mc_manifest_t *m);

/* Writes dir/manifest.json for info (atomically); 0, or -1 with a message. */
int mc_manifest_write(const mc_store_info_t *info, char *err, size_t len);

/* Opens (creating) dir for the campaign: a new directory, or with resume one holding this
 * campaign (same config hash and header), cut back to its whole trials. 0, or -1 with a
 * message. */
int mc_store_open(mc_store_t *s, const mc_store_info_t *info, bool resume, char *err, size_t len);

/* Appends one record (its index must be first + done). 0, or -1 with a message. */
int mc_store_append(mc_store_t *s, const mc_record_t *rec, char *err, size_t len);

void mc_store_close(mc_store_t *s);

/* The CRC-32 (8 hex digits) that names a campaign: of the version, the scenario's and the
 * dispersion file's bytes and the seed (not the trial count, so a campaign can grow). */
void mc_config_hash(uint32_t scenario_crc, uint32_t dispersions_crc, uint32_t seed, char out[9]);

#endif
