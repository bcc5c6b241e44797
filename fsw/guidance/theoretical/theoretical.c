/* SPDX-License-Identifier: Apache-2.0
 *
 * Theoretical entry guidance (see theoretical.h for the law and its sources). Embedded-safe.
 */
#include "theoretical.h"

#include <math.h>
#include <stddef.h>

#include "angle.h"

#include "range.h"

int theoretical_init(theoretical_state_t *st, const theoretical_config_t *cfg,
                     const ellipsoid_t *ellipsoid)
{
    if (st == NULL || cfg == NULL || ellipsoid == NULL || !(cfg->decel_target_mps2 > 0.0) ||
        !(cfg->lift_drag > 0.0) || !(cfg->scale_height_m > 0.0) || !(cfg->omega_n_radps > 0.0)) {
        return -1;
    }
    st->cfg = *cfg;
    st->ellipsoid = *ellipsoid;
    st->d_star_mps2 = cfg->decel_target_mps2 / sqrt(1.0 + cfg->lift_drag * cfg->lift_drag);
    double w = cfg->omega_n_radps, d = st->d_star_mps2;
    st->k_d = w * w * cfg->scale_height_m / (d * d);
    st->k_hdot = 2.0 * cfg->zeta * w / d;
    st->bank_sign = cfg->bnkdir < 0 ? -1.0 : 1.0;
    st->have_init = false;
    st->reversals = 0u;
    return 0;
}

theoretical_range_t theoretical_range(const theoretical_state_t *st, const nav_state_t *nav)
{
    const theoretical_config_t *c = &st->cfg;
    ellipsoid_t e = st->ellipsoid;
    geodetic_t target = {c->target_lat_rad, c->target_lon_rad, 0.0};
    const geodetic_t *ref = st->have_init ? &st->init : &nav->geodetic;
    range_split_t s = range_split(&e, ref, &target, &nav->geodetic);
    theoretical_range_t r;
    r.total_range_m = s.total_range_m;
    r.crossrange_m = s.crossrange_m - c->crrng_offset_m;
    r.downrange_m = s.downrange_m;
    /* Divert: aim at the point offset to the right of the track by TH_GUID_CRRNG_OFFSET. */
    r.targ_az_rad = s.target_azimuth_rad + atan2(c->crrng_offset_m, fmax(s.total_range_m, 1.0));
    r.delaz_rad = angle_wrap_pi(nav->azimuth_rad - r.targ_az_rad);
    if (c->set_delaz_past_targ != 0u && s.downrange_m < 0.0) {
        r.delaz_rad = 0.0;
    }
    return r;
}

/* Bank magnitude of the constant-deceleration law, docs/guidance/theoretical.md. */
static double decel_hold_bank(const theoretical_state_t *st, const nav_state_t *nav,
                              theoretical_output_t *out)
{
    const theoretical_config_t *c = &st->cfg;
    double v = fmax(nav->velocity_mps, 1.0);
    double g = c->gm_m3s2 / (nav->radius_m * nav->radius_m);
    double d = nav->sensed_accel_mps2 / sqrt(1.0 + c->lift_drag * c->lift_drag);
    double hdot_ref = -2.0 * c->scale_height_m * st->d_star_mps2 / v;
    double u = (g - v * v / nav->radius_m) / st->d_star_mps2 + st->k_d * (d - st->d_star_mps2) -
               st->k_hdot * (nav->altitude_rate_mps - hdot_ref);
    out->drag_mps2 = d;
    out->hdot_ref_mps = hdot_ref;
    return acos(fmax(-1.0, fmin(1.0, u / c->lift_drag)));
}

/* Lateral logic: bank towards the target; reverse when |delaz| leaves the deadband with the
 * bank still turning away from it (positive bank turns the heading right). */
static void lateral(theoretical_state_t *st, double delaz_rad)
{
    bool away = st->bank_sign * delaz_rad > 0.0;
    if (away && fabs(delaz_rad) > st->cfg.delaz_deadband_rad) {
        st->bank_sign = -st->bank_sign;
        st->reversals++;
    }
}

static double heading_alignment_bank(const theoretical_config_t *c, double delaz_rad)
{
    double b = -c->bank_gain_ha * delaz_rad;
    return fmax(-c->bank_limit_ha_rad, fmin(c->bank_limit_ha_rad, b));
}

void theoretical_step(theoretical_state_t *st, const nav_state_t *nav, fsw_phase_t phase,
                      theoretical_output_t *out)
{
    const theoretical_config_t *c = &st->cfg;
    if (!st->have_init) {
        st->init = nav->geodetic; /* TH_LAT/LON_GUID_INIT: guidance active from the first cycle */
        st->have_init = true;
        theoretical_range_t r0 = theoretical_range(st, nav);
        if (c->guid_pick_bnkdir != 0u) {
            st->bank_sign = r0.delaz_rad > 0.0 ? -1.0 : 1.0;
        }
    }
    out->guid = theoretical_range(st, nav);
    out->drag_ref_mps2 = st->d_star_mps2;
    out->drag_mps2 = nav->sensed_accel_mps2 / sqrt(1.0 + c->lift_drag * c->lift_drag);
    out->hdot_ref_mps = 0.0;
    switch (phase) {
    case FSW_PHASE_DECEL_HOLD:
        lateral(st, out->guid.delaz_rad);
        out->bank_cmd_rad = st->bank_sign * decel_hold_bank(st, nav, out);
        break;
    case FSW_PHASE_LIFT_UP:
        out->bank_cmd_rad = 0.0;
        break;
    case FSW_PHASE_HEADING_ALIGN:
        out->bank_cmd_rad = heading_alignment_bank(c, out->guid.delaz_rad);
        break;
    case FSW_PHASE_POWERED_DESCENT:
    case FSW_PHASE_TERMINAL_HOLD:
    case FSW_PHASE_TOUCHDOWN:
        out->bank_cmd_rad =
            c->lock_azim_pd != 0u ? 0.0 : heading_alignment_bank(c, out->guid.delaz_rad);
        break;
    default: /* init and entry before capture: the initial bank */
        out->bank_cmd_rad = st->bank_sign * fabs(c->bank_init_rad);
        break;
    }
    out->reversals = st->reversals;
}
