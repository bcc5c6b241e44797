/* SPDX-License-Identifier: Apache-2.0
 *
 * Entry guidance dispatcher: one state struct holding every guidance module's state and an
 * enum selecting the active one (no function pointers inside the partition, STYLE P10-9).
 * Modes: none (wings level, zero alpha), constant_bank (report §5.2: the open-loop reference
 * every guidance is compared against) and theoretical (report §5.2.3), which follows the
 * sequencer's phase, HYPAS aerocapture (report §5.2.1) with its own phases, and npc (report
 * §5.2.2, fsw/guidance/npc) with its own segments.
 */
#ifndef EDL_GUIDANCE_H
#define EDL_GUIDANCE_H

#include "constant_bank.h"
#include "fsw_config.h"
#include "fsw_types.h"
#include "nav.h"
#include "npc.h"
#include "theoretical.h"
#include "hypas.h"

typedef struct {
    double bank_cmd_rad;     /* bank angle asked of the controller */
    double alpha_cmd_rad;    /* angle of attack command */
    uint32_t use_trim;       /* 1: let the plant fly its trim alpha */
    theoretical_output_t th; /* theoretical mode internals (zero otherwise) */
    hypas_output_t hp;       /* HYPAS internals (zero otherwise) */
    npc_output_t npc;        /* npc mode internals (zero otherwise) */
} guidance_output_t;

typedef struct {
    fsw_guidance_mode_t mode;
    constant_bank_state_t constant_bank;
    uint32_t use_trim; /* constant_bank: from the table */
    theoretical_state_t theoretical;
    hypas_state_t hypas;
    npc_state_t npc;
} guidance_state_t;

typedef enum { GUIDANCE_OK = 0, GUIDANCE_E_MODE, GUIDANCE_E_CONFIG } guidance_status_t;

guidance_status_t guidance_init(guidance_state_t *st, const fsw_config_t *cfg);
guidance_status_t guidance_step(guidance_state_t *st, const nav_state_t *nav, fsw_phase_t phase,
                                guidance_output_t *out);

/* Every FSW frame, after guidance_step on a guidance frame: the per-frame outer loops (npc:
 * npc_outer, the actual-versus-predicted range correction of the bank); other modes keep the
 * last cycle's command. */
void guidance_outer_step(const guidance_state_t *st, const nav_state_t *nav,
                         guidance_output_t *out);

#endif
