/* SPDX-License-Identifier: Apache-2.0
 *
 * Scenario keys of the entry-to-touchdown GN&C (see scenario_gnc.h): fsw.controller,
 * fsw.guidance mode theoretical, fsw.terminal_guidance, propulsion. Same conventions as
 * scenario_load.c: typed, range-checked, unknown keys rejected, every error reported with
 * file:line:column and the key path. Report names (CTRL_*, TH_*, GT_*) are in the README.
 */
#include "scenario.h"
#include "scenario_yaml.h"

#include <string.h>

#define PI         3.14159265358979323846
#define DEG_TO_RAD (PI / 180.0)
#define G_EARTH    9.80665 /* the "g" of decel_target_g (DRA 5.0 crew limits are Earth g) */

static const scn_range_t NONNEG = {0.0, INFINITY, false, false};
static const scn_range_t POS = {0.0, INFINITY, true, false};
static const scn_range_t BANK_DEG = {-180.0, 180.0, false, false};

static const char *const CONTROLLER_KEYS[] = {
    "mode", "max_accel_dps2", "max_rate_dps", "dt_s", "overshoot", "direction", NULL};
static const char *const PC_ONLY[] = {"max_accel_dps2", "max_rate_dps", "dt_s",
                                      "overshoot",      "direction",    NULL};

void scn_gnc_load_controller(const scn_map_t *fsw, scenario_t *out)
{
    static const char *const modes[] = {"perfect", "bank_pc", NULL};
    static const char *const overshoot[] = {"normal", "no_overshoot", "no_wrong_way", "perfect",
                                            NULL};
    static const char *const direction[] = {"under", "left", "shortest", "right", "over", NULL};
    scenario_gnc_t *g = &out->gnc;
    g->max_accel_radps2 = 5.0 * DEG_TO_RAD;
    g->max_rate_radps = 20.0 * DEG_TO_RAD;
    scn_map_t c;
    int mode = 0, os = 0, dir = 2;
    if (scn_get_map(fsw, "controller", false, CONTROLLER_KEYS, &c) != SCN_OK ||
        scn_get_enum(&c, "mode", true, modes, NULL, NULL, &mode) != SCN_OK) {
        return;
    }
    if (mode == 0) {
        for (int i = 0; PC_ONLY[i] != NULL; i++) {
            scn_only_with(&c, PC_ONLY[i], "mode: bank_pc");
        }
        return;
    }
    double accel = 5.0, rate = 20.0, dt_s = 0.0;
    (void)scn_get_number(&c, "max_accel_dps2", false, POS, &accel);
    (void)scn_get_number(&c, "max_rate_dps", false, POS, &rate);
    (void)scn_get_enum(&c, "overshoot", false, overshoot, NULL, NULL, &os);
    (void)scn_get_enum(&c, "direction", false, direction, NULL, NULL, &dir);
    g->max_accel_radps2 = accel * DEG_TO_RAD;
    g->max_rate_radps = rate * DEG_TO_RAD;
    g->idir = dir - 2;
    g->dt_ns = out->fsw.frame_period_ns;
    if (scn_get_number(&c, "dt_s", false, POS, &dt_s) == SCN_OK) {
        double ns = dt_s * 1e9;
        int64_t frame = out->fsw.frame_period_ns;
        if (fabs(ns - round(ns)) > 1e-6 || llround(ns) < 1 ||
            (frame > 0 && (llround(ns) > frame || frame % llround(ns) != 0))) {
            scn_error(c.ctx, scn_map_value(&c, "dt_s"), "fsw.controller.dt_s",
                      "CTRL_DT must be whole nanoseconds and divide the FSW frame");
        } else {
            g->dt_ns = llround(ns);
        }
    }
    /* overshoot: perfect is the report's CTRL_OSMODE -1: the perfect controller */
    out->fsw.controller = os == 3 ? SCN_CONTROLLER_PERFECT : SCN_CONTROLLER_BANK_PC;
    g->pseudo = os != 3;
    g->osmode = os == 3 ? 0u : (uint32_t)os;
}

/* The keys of fsw.guidance that belong to the theoretical guidance. */
#define THEORETICAL_KEY_NAMES                                                                      \
    "bank_init_deg", "decel_target_g", "capture_decel_g", "natural_frequency_radps", "damping",    \
        "scale_height_m", "lift_drag", "vel_liftup_mps", "vel_ha_mps", "bank_gain_ha",             \
        "bank_limit_ha_deg", "guid_pick_bnkdir", "bnkdir", "ha_init", "lock_azim_pd",              \
        "set_delaz_past_targ", "target", "crossrange_offset_m", "delaz_deadband_deg"

static const char *const THEORETICAL_KEYS[] = {THEORETICAL_KEY_NAMES, NULL};

/* fsw.guidance accepts the constant_bank keys and these. */
const char *const SCN_GNC_GUIDANCE_KEYS[] = {
    "mode", "npc", "bank_deg", "alpha_deg", "use_trim", THEORETICAL_KEY_NAMES, "hypas", NULL};

void scn_gnc_not_theoretical(const scn_map_t *g)
{
    for (int i = 0; THEORETICAL_KEYS[i] != NULL; i++) {
        scn_only_with(g, THEORETICAL_KEYS[i], "mode: theoretical");
    }
}

static void load_target(const scn_map_t *g, scenario_gnc_t *t)
{
    static const char *const keys[] = {"latitude_deg", "longitude_deg", NULL};
    static const scn_range_t lat = {-90.0, 90.0, false, false}, lon = {-360.0, 360.0, false, false};
    scn_map_t m;
    double la = 0.0, lo = 0.0;
    if (scn_get_map(g, "target", true, keys, &m) == SCN_OK) {
        (void)scn_get_number(&m, "latitude_deg", true, lat, &la);
        (void)scn_get_number(&m, "longitude_deg", true, lon, &lo);
    }
    t->target_lat_rad = la * DEG_TO_RAD;
    t->target_lon_rad = lo * DEG_TO_RAD;
}

void scn_gnc_load_theoretical(const scn_map_t *g, scenario_t *out)
{
    static const char *const dirs[] = {"left", "right", NULL};
    static const scn_range_t limit = {0.0, 180.0, false, false};
    scenario_gnc_t *t = &out->gnc;
    double bank = 0.0, target_g = 2.0, capture_g = -1.0, lim = 0.0, db = 180.0;
    t->omega_n_radps = 0.036; /* Apollo-equivalent gains at Mars (guidance notes §3) */
    t->zeta = 0.9;
    (void)scn_get_number(g, "bank_init_deg", false, BANK_DEG, &bank);
    (void)scn_get_number(g, "decel_target_g", false, POS, &target_g);
    (void)scn_get_number(g, "capture_decel_g", false, NONNEG, &capture_g);
    (void)scn_get_number(g, "natural_frequency_radps", false, POS, &t->omega_n_radps);
    (void)scn_get_number(g, "damping", false, NONNEG, &t->zeta);
    (void)scn_get_number(g, "scale_height_m", true, POS, &t->scale_height_m);
    t->has_lift_drag = scn_get_number(g, "lift_drag", false, POS, &t->lift_drag) == SCN_OK;
    (void)scn_get_number(g, "vel_liftup_mps", false, NONNEG, &t->vel_liftup_mps);
    (void)scn_get_number(g, "vel_ha_mps", false, NONNEG, &t->vel_ha_mps);
    (void)scn_get_number(g, "bank_gain_ha", false, NONNEG, &t->bank_gain_ha);
    (void)scn_get_number(g, "bank_limit_ha_deg", false, limit, &lim);
    (void)scn_get_bool(g, "guid_pick_bnkdir", false, &t->guid_pick_bnkdir);
    int dir = 1;
    (void)scn_get_enum(g, "bnkdir", false, dirs, NULL, NULL, &dir);
    (void)scn_get_bool(g, "ha_init", false, &t->ha_init);
    (void)scn_get_bool(g, "lock_azim_pd", false, &t->lock_azim_pd);
    (void)scn_get_bool(g, "set_delaz_past_targ", false, &t->set_delaz_past_targ);
    load_target(g, t);
    (void)scn_get_number(g, "crossrange_offset_m", false, (scn_range_t){-1e7, 1e7, false, false},
                         &t->crossrange_offset_m);
    (void)scn_get_number(g, "delaz_deadband_deg", false, limit, &db);
    t->bank_init_rad = bank * DEG_TO_RAD;
    t->decel_target_mps2 = target_g * G_EARTH;
    t->capture_decel_mps2 = (capture_g >= 0.0 ? capture_g : target_g) * G_EARTH;
    t->bank_limit_ha_rad = lim * DEG_TO_RAD;
    t->delaz_deadband_rad = db * DEG_TO_RAD;
    t->bnkdir = dir == 0 ? -1 : 1;
}

static const char *const TERMINAL_KEYS[] = {"mode",
                                            "g_mps2",
                                            "htarg_m",
                                            "vtarg_mps",
                                            "isp_s",
                                            "min_thrust_n",
                                            "initial_mode",
                                            "thrust_profile",
                                            "thrust_type",
                                            "profile_c0",
                                            "profile_c1_per_s",
                                            "arm_velocity_mps",
                                            "ignition_staging_bit",
                                            NULL};

static void load_gravity_turn(const scn_map_t *m, scenario_gnc_t *t)
{
    static const char *const gt_modes[] = {"predict", "execute", "hold", NULL};
    static const char *const profiles[] = {"constant", "linear", NULL};
    static const char *const types[] = {"thrust_to_mass", "thrust_to_weight", NULL};
    static const scn_range_t bit = {0.0, 31.0, false, false};
    int mode = 0, profile = 0, type = 1;
    t->gravity_turn = true;
    t->has_gt_g = scn_get_number(m, "g_mps2", false, POS, &t->gt_g_mps2) == SCN_OK;
    (void)scn_get_number(m, "htarg_m", true, (scn_range_t){-1e4, 1e6, false, false},
                         &t->gt_htarg_m);
    (void)scn_get_number(m, "vtarg_mps", true, NONNEG, &t->gt_vtarg_mps);
    t->has_gt_isp = scn_get_number(m, "isp_s", false, POS, &t->gt_isp_s) == SCN_OK;
    t->has_gt_min_thrust =
        scn_get_number(m, "min_thrust_n", false, NONNEG, &t->gt_min_thrust_n) == SCN_OK;
    (void)scn_get_enum(m, "initial_mode", false, gt_modes, NULL, NULL, &mode);
    (void)scn_get_enum(m, "thrust_profile", false, profiles, NULL, NULL, &profile);
    (void)scn_get_enum(m, "thrust_type", false, types, NULL, NULL, &type);
    (void)scn_get_number(m, "profile_c0", true, POS, &t->gt_c0);
    (void)scn_get_number(m, "profile_c1_per_s", false, (scn_range_t){-1e3, 1e3, false, false},
                         &t->gt_c1);
    t->gt_arm_velocity_mps = 1e5;
    (void)scn_get_number(m, "arm_velocity_mps", false, NONNEG, &t->gt_arm_velocity_mps);
    double b = -1.0;
    if (scn_get_number(m, "ignition_staging_bit", false, bit, &b) == SCN_OK) {
        if (b != floor(b)) {
            scn_error(m->ctx, scn_map_value(m, "ignition_staging_bit"),
                      "fsw.terminal_guidance.ignition_staging_bit", "expected an integer 0..31");
        } else {
            t->ignition_staging_mask = 1u << (unsigned)b;
        }
    }
    if (profile == 0) {
        scn_only_with(m, "profile_c1_per_s", "thrust_profile: linear");
    }
    t->gt_mode = (uint32_t)mode;
    t->gt_profile = (uint32_t)profile;
    t->gt_type = (uint32_t)type;
}

void scn_gnc_load_terminal(const scn_map_t *fsw, scenario_t *out)
{
    static const char *const modes[] = {"none", "gravity_turn", NULL};
    scn_map_t m;
    int mode = 0;
    if (scn_get_map(fsw, "terminal_guidance", false, TERMINAL_KEYS, &m) != SCN_OK ||
        scn_get_enum(&m, "mode", true, modes, NULL, NULL, &mode) != SCN_OK) {
        return;
    }
    if (mode == 1) {
        load_gravity_turn(&m, &out->gnc);
    } else {
        for (int i = 1; TERMINAL_KEYS[i] != NULL; i++) {
            scn_only_with(&m, TERMINAL_KEYS[i], "mode: gravity_turn");
        }
    }
}

void scn_gnc_load_propulsion(const scn_map_t *root, scenario_t *out)
{
    static const char *const keys[] = {
        "engines",      "thrust_per_engine_n", "isp_s", "throttle_min",
        "throttle_max", "propellant_kg",       NULL};
    static const scn_range_t unit = {0.0, 1.0, false, false};
    scenario_gnc_t *p = &out->gnc;
    scn_map_t m;
    if (scn_get_map(root, "propulsion", false, keys, &m) != SCN_OK) {
        return;
    }
    p->has_propulsion = true;
    p->throttle_max = 1.0;
    (void)scn_get_uint32(&m, "engines", true, &p->engines);
    (void)scn_get_number(&m, "thrust_per_engine_n", true, POS, &p->thrust_per_engine_n);
    (void)scn_get_number(&m, "isp_s", true, POS, &p->isp_s);
    (void)scn_get_number(&m, "throttle_min", false, unit, &p->throttle_min);
    (void)scn_get_number(&m, "throttle_max", false, unit, &p->throttle_max);
    (void)scn_get_number(&m, "propellant_kg", true, NONNEG, &p->propellant_kg);
    if (p->engines == 0u || p->engines > 64u) {
        scn_error(m.ctx, scn_map_value(&m, "engines"), "propulsion.engines", "expected 1..64");
    }
    if (p->throttle_min > p->throttle_max) {
        scn_error(m.ctx, scn_map_value(&m, "throttle_min"), "propulsion.throttle_min",
                  "greater than throttle_max");
    }
    if (p->propellant_kg >= out->vehicle.mass_kg && out->vehicle.mass_kg > 0.0) {
        scn_error(m.ctx, scn_map_value(&m, "propellant_kg"), "propulsion.propellant_kg",
                  "must be less than vehicle.mass_kg");
    }
}

/* The node of fsw.<key> (for messages about cross-section problems), or the root. */
static yaml_node_t *fsw_node(const scn_map_t *root, const char *key)
{
    scn_map_t fsw = {root->ctx, scn_map_value(root, "fsw"), "fsw"};
    yaml_node_t *n =
        fsw.node != NULL && fsw.node->type == YAML_MAPPING_NODE ? scn_map_value(&fsw, key) : NULL;
    return n != NULL ? n : root->node;
}

/* Checks across sections, after everything is read. */
void scn_gnc_check(const scn_map_t *root, scenario_t *out)
{
    scenario_gnc_t *g = &out->gnc;
    if (g->gravity_turn && !g->has_propulsion) {
        scn_error(root->ctx, fsw_node(root, "terminal_guidance"), "fsw.terminal_guidance",
                  "gravity_turn needs a propulsion section (engines)");
    }
    if (g->gravity_turn && out->fsw.guidance != SCN_GUIDANCE_THEORETICAL) {
        scn_error(root->ctx, fsw_node(root, "terminal_guidance"), "fsw.terminal_guidance",
                  "the sequencer hands over to gravity_turn from guidance mode theoretical only");
    }
    if (out->fsw.guidance == SCN_GUIDANCE_THEORETICAL && !g->has_lift_drag) {
        if (out->vehicle.aero == SCN_AERO_CONSTANT_CDCL && out->vehicle.cd > 0.0) {
            g->lift_drag = out->vehicle.cl / out->vehicle.cd; /* guidance knows the vehicle */
        } else {
            scn_error(root->ctx, fsw_node(root, "guidance"), "fsw.guidance.lift_drag",
                      "needed unless vehicle.aero is constant cd/cl");
        }
    }
}
