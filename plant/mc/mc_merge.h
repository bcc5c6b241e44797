/* SPDX-License-Identifier: Apache-2.0
 *
 * Merging shards (docs/monte-carlo.md): the folders below a campaign directory that each hold
 * one complete trial range of the same campaign (edl mc --trial-range A:B, e.g. one Slurm
 * array task each) become that directory's trials.csv, traj.bin and manifest.json, byte for
 * byte those of the campaign flown in one go. The ranges must cover 0..trials without gap or
 * overlap.
 */
#ifndef EDL_MC_MERGE_H
#define EDL_MC_MERGE_H

#include <stddef.h>

#include "mc_store.h"

#define MC_SHARDS_MAX 4096

/* Merges the shards below dir; *whole receives the merged campaign's manifest. 0, or -1
 * with a message. */
int mc_merge(const char *dir, mc_manifest_t *whole, char *err, size_t len);

#endif
