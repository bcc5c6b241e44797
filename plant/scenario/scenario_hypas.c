/* SPDX-License-Identifier: Apache-2.0
 *
 * Scenario keys of HYPAS aerocapture guidance (see scenario_hypas.h): the map
 * fsw.guidance.hypas, read when fsw.guidance.mode is hypas. Same conventions as
 * scenario_load.c: typed, range-checked, unknown keys rejected, errors with file:line:column
 * and the key path. Defaults are the public-study values of the guidance notes (K_q = 3,
 * K_hdot = 75 Pa s/m, equilibrium glide at 75 % lift down for the reference drag).
 */
#include "scenario.h"
#include "scenario_yaml.h"

#define PI         3.14159265358979323846
#define DEG_TO_RAD (PI / 180.0)
#define G_EARTH    9.80665 /* the g of capture_decel_g */

static const char *const HYPAS_KEYS[] = {"initial_phase",
                                         "limit_bank",
                                         "iflag_rev",
                                         "bnkdir",
                                         "phi_no_wedge_deg",
                                         "scale_height_m",
                                         "lift_drag",
                                         "ballistic_coeff_kgm2",
                                         "capture_decel_g",
                                         "reference_cos_bank",
                                         "drag_gain",
                                         "hdot_gain_pa_s_per_m",
                                         "exit_hdot_gain_pa_s_per_m",
                                         "density_filter_gain",
                                         "scale_height_update_m",
                                         "bank_min_deg",
                                         "bank_max_deg",
                                         "corridor_deg",
                                         "corridor_deg_per_kmps",
                                         "target",
                                         NULL};

static void load_target(const scn_map_t *h, scenario_hypas_t *t)
{
    static const char *const keys[] = {"apoapsis_alt_m", "periapsis_alt_m", "inclination_deg",
                                       NULL};
    static const scn_range_t alt = {0.0, 1e10, false, false}, inc = {0.0, 180.0, false, false};
    scn_map_t m;
    double inc_deg = 0.0;
    if (scn_get_map(h, "target", true, keys, &m) != SCN_OK) {
        return;
    }
    (void)scn_get_number(&m, "apoapsis_alt_m", true, alt, &t->target_apo_alt_m);
    t->target_peri_alt_m = t->target_apo_alt_m;
    if (scn_get_number(&m, "periapsis_alt_m", false, alt, &t->target_peri_alt_m) == SCN_OK &&
        t->target_peri_alt_m > t->target_apo_alt_m) {
        scn_error(m.ctx, scn_map_value(&m, "periapsis_alt_m"),
                  "fsw.guidance.hypas.target.periapsis_alt_m", "above the apoapsis altitude");
    }
    (void)scn_get_number(&m, "inclination_deg", true, inc, &inc_deg);
    t->target_inc_rad = inc_deg * DEG_TO_RAD;
}

void scn_hypas_load(const scn_map_t *guidance, scenario_t *out)
{
    static const char *const phases[] = {"entry", "capture", "exit", NULL};
    static const char *const dirs[] = {"left", "right", NULL};
    static const scn_range_t pos = {0.0, INFINITY, true, false};
    static const scn_range_t nonneg = {0.0, INFINITY, false, false};
    static const scn_range_t bank = {0.0, 180.0, false, false};
    static const scn_range_t corridor = {-180.0, 180.0, false, false};
    static const scn_range_t unit = {-1.0, 1.0, false, false};
    static const scn_range_t gain = {0.0, 1.0, true, false};
    scenario_hypas_t *t = &out->hypas;
    scn_map_t h;
    int phase = 0, dir = 1;
    double phi = 0.0, cap_g = 0.05, bmin = 0.0, bmax = 180.0, c0 = 180.0, c1 = 0.0;
    t->cos_ref = -0.75;
    t->gain_drag = 3.0;
    t->gain_hdot = 75.0;
    t->gain_hdot_exit = 75.0;
    t->rho_gain = 0.2;
    t->hs_dh_min_m = 1000.0;
    if (scn_get_map(guidance, "hypas", true, HYPAS_KEYS, &h) != SCN_OK) {
        return;
    }
    t->active = true;
    (void)scn_get_enum(&h, "initial_phase", false, phases, NULL, NULL, &phase);
    (void)scn_get_bool(&h, "limit_bank", false, &t->limit_bank);
    (void)scn_get_bool(&h, "iflag_rev", false, &t->iflag_rev);
    (void)scn_get_enum(&h, "bnkdir", false, dirs, NULL, NULL, &dir);
    (void)scn_get_number(&h, "phi_no_wedge_deg", false, bank, &phi);
    (void)scn_get_number(&h, "scale_height_m", true, pos, &t->hsguid_m);
    (void)scn_get_number(&h, "lift_drag", true, pos, &t->lift_drag);
    (void)scn_get_number(&h, "ballistic_coeff_kgm2", true, pos, &t->beta_kgm2);
    (void)scn_get_number(&h, "capture_decel_g", false, pos, &cap_g);
    (void)scn_get_number(&h, "reference_cos_bank", false, unit, &t->cos_ref);
    (void)scn_get_number(&h, "drag_gain", false, nonneg, &t->gain_drag);
    (void)scn_get_number(&h, "hdot_gain_pa_s_per_m", false, nonneg, &t->gain_hdot);
    (void)scn_get_number(&h, "exit_hdot_gain_pa_s_per_m", false, nonneg, &t->gain_hdot_exit);
    (void)scn_get_number(&h, "density_filter_gain", false, gain, &t->rho_gain);
    (void)scn_get_number(&h, "scale_height_update_m", false, pos, &t->hs_dh_min_m);
    (void)scn_get_number(&h, "bank_min_deg", false, bank, &bmin);
    if (scn_get_number(&h, "bank_max_deg", false, bank, &bmax) == SCN_OK && bmax < bmin) {
        scn_error(h.ctx, scn_map_value(&h, "bank_max_deg"), "fsw.guidance.hypas.bank_max_deg",
                  "below bank_min_deg");
    }
    (void)scn_get_number(&h, "corridor_deg", false, corridor, &c0);
    (void)scn_get_number(&h, "corridor_deg_per_kmps", false, nonneg, &c1);
    load_target(&h, t);
    t->initial_phase = (uint32_t)phase;
    t->bnkdir = dir == 0 ? -1 : 1;
    t->phi_no_wedge_rad = phi * DEG_TO_RAD;
    t->capture_decel_mps2 = cap_g * G_EARTH;
    t->bank_min_rad = bmin * DEG_TO_RAD;
    t->bank_max_rad = bmax * DEG_TO_RAD;
    t->corridor_c0_rad = c0 * DEG_TO_RAD;
    t->corridor_c1_radpmps = c1 * DEG_TO_RAD / 1000.0;
}
