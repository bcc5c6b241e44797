/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl mc ... --emit-slurm`: the scripts that fly a campaign as a Slurm job array
 * (docs/monte-carlo.md): DIR/slurm/trials.sbatch (task i flies trial range i of K into
 * DIR/shard-A), DIR/slurm/merge.sbatch (edl mc --merge DIR) and DIR/slurm/submit.sh, which
 * submits the array and the merge after it (sbatch --dependency=afterok).
 */
#ifndef EDL_MC_SLURM_H
#define EDL_MC_SLURM_H

#include <stddef.h>
#include <stdint.h>

#include "mc_campaign.h"

/* Writes the scripts; 0, or -1 with a message. */
int edl_mc_emit_slurm(const mc_campaign_t *c, const char *dir, uint32_t shards, uint32_t jobs,
                      char *err, size_t len);

#endif
