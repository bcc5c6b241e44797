/* SPDX-License-Identifier: Apache-2.0
 *
 * Theoretical entry guidance (report §5.2.3, Tables 5.2.3.1-2): the realizable DRA 5.0
 * pseudo-guidance. Initial bank until the deceleration is captured, then a constant
 * deceleration D_ref held by linear feedback on the bank (docs/guidance/theoretical.md):
 *   u = (g - V^2/r) / D_ref + K_D (D - D_ref) - K_hdot (hdot - hdot_ref),
 *   hdot_ref = -2 H D_ref / V,  K_D = w_n^2 H / D_ref^2,  K_hdot = 2 zeta w_n / D_ref,
 *   cos(bank) = u / (L/D), clipped to [-1, 1],
 * which makes the linearised drag loop  dh'' + D_ref K_hdot dh' + (D_ref^2 K_D / H) dh = 0  a
 * second-order system with the chosen natural frequency and damping. "Deceleration" is the
 * sensed g-load (the DRA 5.0 crew limit): D = |a_sensed| / sqrt(1 + (L/D)^2). Then full lift
 * up, heading alignment bank = -TH_BANK_GAIN_HA * TH_GUID_DELAZ limited to TH_BANK_LIMIT_HA,
 * and wings level at powered descent when TH_LOCK_AZIM_PD. Bank sign: TH_BNKDIR or picked
 * by guidance (towards the target), reversed when |delaz| leaves a deadband while the bank
 * turns away from the target. Ranges and azimuth to the target on the oblate planet
 * (fsw/lib/range), about the track from the guidance-initiation point to the target, the
 * target moved by TH_GUID_CRRNG_OFFSET for a divert. Reconstruction from the report text and
 * the DRA 5.0 description; the POST2 source (thguid.f) was not available.
 */
#ifndef EDL_THEORETICAL_H
#define EDL_THEORETICAL_H

#include <stdbool.h>
#include <stdint.h>

#include "edl_blocks.h"
#include "edl_msg.h"
#include "geodesy.h"
#include "nav.h"

typedef struct {
    double total_range_m; /* TH_TOTAL_RANGE */
    double crossrange_m;  /* TH_CROSSRANGE (+ right of the track) */
    double downrange_m;   /* TH_DOWNRANG (to go) */
    double targ_az_rad;   /* TH_TARG_AZ */
    double delaz_rad;     /* TH_DELAZ = azimuth - azimuth to target, (-pi, pi] */
} theoretical_range_t;

typedef struct {
    theoretical_config_t cfg; /* its table block (TH_* inputs) */
    ellipsoid_t ellipsoid;    /* the navigation ellipsoid the ranges are measured on */
    double k_d;               /* K_D [1/(m/s^2)] */
    double k_hdot;            /* K_hdot [1/(m/s)] */
    double d_star_mps2;       /* drag target D* */
    double bank_sign;         /* +1 right, -1 left */
    bool have_init;           /* guidance-initiation point recorded */
    geodetic_t init;          /* TH_LAT_GUID_INIT, TH_LON_GUID_INIT */
    uint32_t reversals;
} theoretical_state_t;

typedef struct {
    double bank_cmd_rad;      /* TH_BNKCMD */
    double drag_mps2;         /* D used by the law */
    double drag_ref_mps2;     /* D* */
    double hdot_ref_mps;      /* hdot* */
    theoretical_range_t guid; /* TH_GUID_* */
    uint32_t reversals;
} theoretical_output_t;

/* 0 ok; -1 on bad configuration (non-positive gains). */
int theoretical_init(theoretical_state_t *st, const theoretical_config_t *cfg,
                     const ellipsoid_t *ellipsoid);

/* Range, crossrange, downrange, azimuth to target and delaz at the navigated state
 * (TH_* of motion.f); the track starts at the guidance-initiation point once recorded. */
theoretical_range_t theoretical_range(const theoretical_state_t *st, const nav_state_t *nav);

/* One guidance cycle in the given sequencer phase. */
void theoretical_step(theoretical_state_t *st, const nav_state_t *nav, fsw_phase_t phase,
                      theoretical_output_t *out);

#endif
