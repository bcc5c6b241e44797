/* SPDX-License-Identifier: Apache-2.0
 *
 * Scenario keys of HYPAS aerocapture guidance (fsw.guidance {mode: hypas, hypas: {...}}, report
 * Table 5.2.1.1) and of the target orbit the plant scores the exit against (apoapsis and
 * periapsis altitude, inclination). scenario_hypas.c parses and range-checks them.
 */
#ifndef EDL_SCENARIO_HYPAS_H
#define EDL_SCENARIO_HYPAS_H

#include <stdbool.h>
#include <stdint.h>

typedef struct {
    bool active;                /* mode: hypas */
    uint32_t initial_phase;     /* HP_AC_PHASE: entry|capture|exit */
    bool limit_bank;            /* HP_FLAG1 */
    bool iflag_rev;             /* HP_IFLAG_REV at start */
    int32_t bnkdir;             /* initial bank side: right 1, left -1 */
    double phi_no_wedge_rad;    /* HP_PHI_NO_WEDGE: entry-phase bank */
    double hsguid_m;            /* HP_HSGUID: scale_height_m */
    double lift_drag;           /* guidance L/D */
    double beta_kgm2;           /* guidance ballistic coefficient */
    double capture_decel_mps2;  /* capture_decel_g */
    double cos_ref;             /* reference_cos_bank */
    double gain_drag;           /* drag_gain */
    double gain_hdot;           /* hdot_gain_pa_s_per_m */
    double gain_hdot_exit;      /* exit_hdot_gain_pa_s_per_m */
    double rho_gain;            /* density_filter_gain */
    double hs_dh_min_m;         /* scale_height_update_m */
    double bank_min_rad;        /* bank_min_deg */
    double bank_max_rad;        /* bank_max_deg */
    double corridor_c0_rad;     /* corridor_deg */
    double corridor_c1_radpmps; /* corridor_deg_per_kmps */
    double target_apo_alt_m;    /* target.apoapsis_alt_m */
    double target_peri_alt_m;   /* target.periapsis_alt_m (default: the apoapsis) */
    double target_inc_rad;      /* target.inclination_deg */
} scenario_hypas_t;

#endif
