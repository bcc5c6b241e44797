/* SPDX-License-Identifier: Apache-2.0
 *
 * fsw.guidance.npc keys (see scenario_npc.h): a key table gives each numeric key its unit
 * scale, range and default; the enumerations and flags follow. Same conventions as
 * scenario_load.c: typed, range-checked, unknown keys rejected, errors with file:line:column.
 */
#include "scenario.h"
#include "scenario_yaml.h"

#include <math.h>
#include <string.h>

#define PI  3.14159265358979323846
#define DEG (PI / 180.0)
#define INF INFINITY

typedef struct {
    const char *key;
    double lo, hi; /* range, in the key's unit */
    double scale;  /* to SI */
    double def;    /* default, in the key's unit (NAN: required or from the plant) */
    bool required;
} npc_key_t;

/* Indexed by scenario_npc_num_t. */
static const npc_key_t NUM_KEYS[SCN_NPC_NUM_COUNT] = {
    {"target_lat_deg", -90.0, 90.0, DEG, NAN, true},     /* GVRC(3), geocentric */
    {"target_lon_deg", -360.0, 360.0, DEG, NAN, true},   /* GVRC(4) */
    {"gre_m", 1e3, 1e9, 1.0, NAN, false},                /* PC_GRE */
    {"grp_m", 1e3, 1e9, 1.0, NAN, false},                /* PC_GRP */
    {"gmu_m3s2", 1.0, 1e21, 1.0, NAN, false},            /* PC_GMU */
    {"gj2", -0.1, 0.1, 1.0, NAN, false},                 /* PC_GJ2 */
    {"gj3", -0.1, 0.1, 1.0, NAN, false},                 /* PC_GJ3 */
    {"gj4", -0.1, 0.1, 1.0, NAN, false},                 /* PC_GJ4 */
    {"gomega_radps", -1e-2, 1e-2, 1.0, NAN, false},      /* PC_GOMEGA */
    {"ggo_mps2", 0.01, 100.0, 1.0, 9.80665, false},      /* PC_GGO */
    {"mass_kg", 1.0, 1e7, 1.0, NAN, false},              /* nominal mass */
    {"gsref_m2", 1e-3, 1e4, 1.0, NAN, false},            /* PC_GSREF */
    {"seg1_accel_g", 0.0, 20.0, 1.0, 1.25, false},       /* segment 1 -> 2 */
    {"seg3_velocity_mps", 0.0, 1e5, 1.0, 2000.0, false}, /* segment 2 -> 3 */
    {"bank_nominal_deg", 0.0, 180.0, DEG, 70.0, false},
    {"bank_min_deg", 0.0, 180.0, DEG, 15.0, false},
    {"bank_max_deg", 0.0, 180.0, DEG, 165.0, false},
    {"max_bank_rate_dps", 0.0, 500.0, DEG, 0.0, false}, /* GVRC(1) */
    {"dalt_m", -1e4, 1e6, 1.0, NAN, true},              /* PC_DALT */
    {"daltd_mps", -1e4, 1e4, 1.0, 0.0, false},          /* PC_DALTD */
    {"dveltd_mps", 0.0, 1e4, 1.0, 0.0, false},          /* PC_DVELTD */
    {"eng_start_m", 0.0, 1e7, 1.0, NAN, true},          /* PC_ENG_START */
    {"eng_mult", 0.0, 1.0, 1.0, 1.0, false},            /* PC_ENG_MULT */
    {"galpha_deg", 0.0, 90.0, DEG, 0.0, false},         /* PC_GALPHA */
    {"rng_res_m", 0.0, 1e7, 1.0, 500.0, false},         /* PC_RNG_RES */
    {"azi_res_gain", 0.0, 100.0, 1.0, 0.0, false},      /* PC_AZI_RES_GAIN */
    {"bcontrol", -10.0, 10.0, 1.0, 0.0, false},         /* PC_BCONTROL */
    {"delzt_deg", 0.0, 90.0, DEG, 1.0, false},          /* PC_DELZT */
    {"dusttau", 0.0, 10.0, 1.0, 0.0, false},            /* PC_DUSTTAU */
    {"gjdate_days", 0.0, 1e7, 1.0, 0.0, false},         /* PC_GJDATE */
    {"alpha_deg", -180.0, 180.0, DEG, 0.0, false},      /* table alpha without trim */
    {"step_s", 0.01, 10.0, 1.0, 2.0, false},            /* predictor RK4 step */
    {"trust_deg", 0.01, 180.0, DEG, 10.0, false},       /* corrector trust region */
    {"tol_m", 0.0, 1e6, 1.0, 100.0, false},             /* corrector tolerance */
    {"est_gain", 1e-6, 1.0, 1.0, 0.1, false},           /* estimator filter gain */
    {"est_min", 0.01, 1.0, 1.0, 0.5, false},            /* estimator bounds */
    {"est_max", 1.0, 100.0, 1.0, 2.0, false},
    {"est_accel_min_g", 0.0, 100.0, 1.0, 0.05, false},  /* estimators above this |a| (ggo) */
    {"maxrate_pc_dps", 0.0, 500.0, DEG, 20.0, false},   /* MAXRATE_PC */
    {"maxaccel_pc_dps2", 0.0, 5000.0, DEG, 5.0, false}, /* MAXACCEL_PC */
    {"gtvac_n", 0.0, 1e9, 1.0, 0.0, false},             /* PC_GTVAC(1) */
    {"gispv_s", 1.0, 1e11, 1.0, 1e10, false},           /* PC_GISPV(1) */
    {"gaexit_m2", 0.0, 1e3, 1.0, 0.0, false},           /* PC_GAEXIT(1) */
    {"rate_hz", 0.01, 1000.0, 1.0, 1.0, false},         /* guidance cycle rate */
    {"cl", -10.0, 10.0, 1.0, NAN, false},               /* constant PC_CLT (with cd) */
    {"cd", 0.001, 10.0, 1.0, NAN, false},               /* constant PC_CDT (with cl) */
    {"outer_gain", 0.0, 1.0, 1.0, 0.0, false},          /* outer loop gain (0: off) */
    {"outer_dcos_max", 0.0, 1.0, 1.0, 0.1, false},      /* outer loop cos(bank) bound */
};

static const char *const ENUM_KEYS[] = {"bnkmode_pc",      "pseudo_ctrl_pc", "iter_max",  "flgvelr",
                                        "profile_alt_vel", "rcalc_set",      "bank_sign", NULL};

/* The allowed keys: every numeric key, then the enumerations and flags. */
static const char *const *npc_keys(void)
{
    static const char *keys[SCN_NPC_NUM_COUNT + 8];
    size_t n = 0u;
    for (size_t i = 0u; i < SCN_NPC_NUM_COUNT; i++) {
        keys[n++] = NUM_KEYS[i].key;
    }
    for (size_t i = 0u; ENUM_KEYS[i] != NULL; i++) {
        keys[n++] = ENUM_KEYS[i];
    }
    keys[n] = NULL;
    return keys;
}

void scn_npc_load(const scn_map_t *guidance, scenario_t *out)
{
    static const char *const dirs[] = {"under", "left", "shortest", "right", "over", NULL};
    static const char *const osm[] = {"perfect", "normal", "no_overshoot", "no_wrong_way", NULL};
    static const char *const sides[] = {"left", "right", NULL};
    scenario_npc_t *p = &out->npc;
    scn_map_t m;
    if (scn_get_map(guidance, "npc", true, npc_keys(), &m) != SCN_OK) {
        return;
    }
    for (size_t i = 0u; i < SCN_NPC_NUM_COUNT; i++) {
        const npc_key_t *k = &NUM_KEYS[i];
        scn_range_t r = {k->lo, k->hi, false, false};
        double v = k->def;
        p->given[i] = scn_get_number(&m, k->key, k->required, r, &v) == SCN_OK;
        p->num[i] = v * k->scale;
    }
    p->num[SCN_NPC_EST_ACCEL_MIN] *= p->num[SCN_NPC_GGO]; /* est_accel_min_g in PC_GGO */
    int dir = 2, os = 1, side = 1;
    (void)scn_get_enum(&m, "bnkmode_pc", false, dirs, NULL, NULL, &dir);
    (void)scn_get_enum(&m, "pseudo_ctrl_pc", false, osm, NULL, NULL, &os);
    (void)scn_get_enum(&m, "bank_sign", false, sides, NULL, NULL, &side);
    p->bnkmode_pc = dir - 2;
    p->pseudo_ctrl_pc = os - 1;
    p->bank_sign = side == 0 ? -1 : 1;
    p->iter_max = 4u;
    if (scn_get_uint32(&m, "iter_max", false, &p->iter_max) == SCN_OK &&
        (p->iter_max < 1u || p->iter_max > 8u)) {
        scn_error(m.ctx, scn_map_value(&m, "iter_max"), "fsw.guidance.npc.iter_max",
                  "must be 1..8 (the FSW loop bound)");
    }
    (void)scn_get_bool(&m, "flgvelr", false, &p->flgvelr);
    (void)scn_get_bool(&m, "profile_alt_vel", false, &p->profile_alt_vel);
    (void)scn_get_bool(&m, "rcalc_set", false, &p->rcalc_set);
    double div = out->fsw.frame_hz / p->num[SCN_NPC_RATE];
    p->guidance_divisor = (uint32_t)llround(div);
    if (out->fsw.frame_hz > 0.0 && (fabs(div - round(div)) > 1e-9 || p->guidance_divisor < 1u)) {
        scn_error(m.ctx, scn_map_value(&m, "rate_hz"), "fsw.guidance.npc.rate_hz",
                  "must divide fsw.frame_hz");
        p->guidance_divisor = 1u;
    }
    if (p->given[SCN_NPC_CL] != p->given[SCN_NPC_CD]) {
        scn_error(m.ctx, scn_map_value(&m, p->given[SCN_NPC_CL] ? "cl" : "cd"), "fsw.guidance.npc",
                  "cl and cd go together (a constant FSW aero table)");
    }
    double lo = p->num[SCN_NPC_BANK_MIN], hi = p->num[SCN_NPC_BANK_MAX];
    double nom = p->num[SCN_NPC_BANK_NOM];
    if (!(lo <= nom && nom <= hi)) {
        scn_error(m.ctx, scn_map_value(&m, "bank_nominal_deg"), "fsw.guidance.npc",
                  "needs bank_min_deg <= bank_nominal_deg <= bank_max_deg");
    }
}
