/* SPDX-License-Identifier: Apache-2.0
 *
 * Scenario keys of the numerical predictor-corrector guidance (host side): fsw.guidance
 * {mode: npc, npc: {...}}, the inputs of report Tables 5.2.2.1-5.2.2.2 (names in the README).
 * Planet constants, mass and reference area default to the plant's (the FSW gets copies in
 * its table); the aero (PC_CAT/CNT/CLT/CDT) and atmosphere tables are sampled from the plant's
 * models at setup (plant/app/plant_setup_npc.c), unless cl and cd are given: then PC_CLT and
 * PC_CDT are those constants (what the FSW believes when the plant's aero is dispersed). Parsed by
 * scenario_npc.c.
 */
#ifndef EDL_SCENARIO_NPC_H
#define EDL_SCENARIO_NPC_H

#include <stdbool.h>
#include <stdint.h>

/* Numeric keys, SI (angles in rad); the order is the key table's in scenario_npc.c. */
typedef enum {
    SCN_NPC_TARGET_LAT = 0,
    SCN_NPC_TARGET_LON,
    SCN_NPC_GRE,
    SCN_NPC_GRP,
    SCN_NPC_GMU,
    SCN_NPC_GJ2,
    SCN_NPC_GJ3,
    SCN_NPC_GJ4,
    SCN_NPC_GOMEGA,
    SCN_NPC_GGO,
    SCN_NPC_MASS,
    SCN_NPC_GSREF,
    SCN_NPC_SEG1_ACCEL,
    SCN_NPC_SEG3_VEL,
    SCN_NPC_BANK_NOM,
    SCN_NPC_BANK_MIN,
    SCN_NPC_BANK_MAX,
    SCN_NPC_GVRC1,
    SCN_NPC_DALT,
    SCN_NPC_DALTD,
    SCN_NPC_DVELTD,
    SCN_NPC_ENG_START,
    SCN_NPC_ENG_MULT,
    SCN_NPC_GALPHA,
    SCN_NPC_RNG_RES,
    SCN_NPC_AZI_RES_GAIN,
    SCN_NPC_BCONTROL,
    SCN_NPC_DELZT,
    SCN_NPC_DUSTTAU,
    SCN_NPC_GJDATE,
    SCN_NPC_ALPHA,
    SCN_NPC_STEP,
    SCN_NPC_TRUST,
    SCN_NPC_TOL,
    SCN_NPC_EST_GAIN,
    SCN_NPC_EST_MIN,
    SCN_NPC_EST_MAX,
    SCN_NPC_EST_ACCEL_MIN,
    SCN_NPC_MAXRATE_PC,
    SCN_NPC_MAXACCEL_PC,
    SCN_NPC_GTVAC,
    SCN_NPC_GISPV,
    SCN_NPC_GAEXIT,
    SCN_NPC_RATE,
    SCN_NPC_CL,
    SCN_NPC_CD,
    SCN_NPC_OUTER_GAIN,
    SCN_NPC_OUTER_DCOS_MAX,
    SCN_NPC_NUM_COUNT
} scenario_npc_num_t;

typedef struct {
    double num[SCN_NPC_NUM_COUNT];
    bool given[SCN_NPC_NUM_COUNT]; /* false: default (planet/vehicle ones come from the plant) */
    int32_t bnkmode_pc;            /* BNKMODE_PC -2..2 */
    int32_t pseudo_ctrl_pc;        /* PSEUDO_CTRL_PC -1..2 */
    uint32_t iter_max;
    bool flgvelr, profile_alt_vel, rcalc_set;
    int32_t bank_sign;         /* +1 right, -1 left */
    uint32_t guidance_divisor; /* FSW frames per NPC cycle (frame_hz / rate_hz) */
} scenario_npc_t;

#endif
