/* SPDX-License-Identifier: Apache-2.0
 *
 * Plant set-up: scenario -> planet constants, gravity, atmosphere, aerodynamics, initial state
 * and the FSW configuration table image (DESIGN §5: the table is built on the host).
 */
#include "plant_setup.h"
#include "plant_setup_npc.h"

#include <stdio.h>
#include <string.h>

#include "initial_state.h"

static gravity_model_t gravity_of(scenario_gravity_t g)
{
    switch (g) {
    case SCN_GRAVITY_NONE:
        return GRAVITY_NONE;
    case SCN_GRAVITY_POINT:
        return GRAVITY_POINT;
    case SCN_GRAVITY_J2:
        return GRAVITY_J2;
    case SCN_GRAVITY_ZONAL:
        return GRAVITY_ZONAL;
    }
    return GRAVITY_ZONAL;
}

static int setup_atmosphere(plant_setup_t *ps, const char *data_dir, char *err, size_t err_len)
{
    const scenario_t *s = &ps->scenario;
    atmos_config_t cfg;
    memset(&cfg, 0, sizeof cfg);
    /* In scenario_atmos_t order. */
    static const atmos_kind_t kinds[] = {ATMOS_NONE,         ATMOS_EXPONENTIAL, ATMOS_EARTH_US76,
                                         ATMOS_MARS_MEAN,    ATMOS_VENUS_MEAN,  ATMOS_TITAN_MEAN,
                                         ATMOS_NEPTUNE_MEAN, ATMOS_URANUS_MEAN, ATMOS_JUPITER_MEAN,
                                         ATMOS_SATURN_MEAN};
    static const atmos_winds_t winds[] = {ATMOS_WINDS_NONE, ATMOS_WINDS_MEAN,
                                          ATMOS_WINDS_PERTURBED};
    cfg.kind = kinds[s->atmosphere.model];
    cfg.rho0_kgm3 = s->atmosphere.rho0_kgm3;
    cfg.scale_height_m = s->atmosphere.scale_height_m;
    cfg.temperature_k = s->atmosphere.temperature_k;
    cfg.surface_gravity_mps2 = ps->planet.surface_gravity_mps2;
    cfg.gamma = ps->planet.gamma > 0.0 ? ps->planet.gamma : 1.4;
    cfg.mol_weight_kgkmol =
        ps->planet.mol_weight_kgkmol > 0.0 ? ps->planet.mol_weight_kgkmol : 28.9644;
    cfg.mode = (atmos_mode_t)s->atmosphere.mode;
    cfg.rpscale = s->atmosphere.rpscale;
    cfg.corlmin = s->atmosphere.corlmin;
    cfg.winds = winds[s->atmosphere.winds];
    cfg.fminmax = s->atmosphere.fminmax;
    cfg.body_radius_m = ps->planet.eq_radius_m;
    (void)snprintf(cfg.aux_profile, sizeof cfg.aux_profile, "%s", s->atmosphere.profile_file);
    cfg.aux_near_rad = s->atmosphere.profile_near_rad;
    cfg.aux_far_rad = s->atmosphere.profile_far_rad;
    if (atmos_init(&ps->atmos, &cfg, data_dir, err, err_len) != 0) {
        char why[400];
        const char *own = "atmos: "; /* configuration messages: named by the scenario key */
        (void)snprintf(why, sizeof why, "%s",
                       strncmp(err, own, strlen(own)) == 0 ? err + strlen(own) : err);
        (void)snprintf(err, err_len, "%s: atmosphere: %s", s->source_path, why);
        return -1;
    }
    return 0;
}

/* Database configuration: scenario values, with 0 meaning the vehicle's reference length
 * (DREFR/P/Y, LREF) or the planet's gas (MOLECULAR_WEIGHT, NOMINAL_MOLECULE_DIAMETER). */
static int setup_aero_database(plant_setup_t *ps, const char *data_dir, char *err, size_t err_len)
{
    const scenario_t *s = &ps->scenario;
    aero_db_config_t cfg;
    aero_db_default_config(&cfg, s->vehicle.ref_length_m, strcmp(s->planet, "mars") == 0);
    const aero_db_config_t *in = &s->vehicle.aero_db_cfg;
    double gas_w = cfg.molecular_weight_kgmol, gas_d = cfg.molecule_diameter_m;
    double len = s->vehicle.ref_length_m;
    cfg = *in;
    cfg.shape_length_m = len;
    cfg.drefr_m = in->drefr_m > 0.0 ? in->drefr_m : len;
    cfg.drefp_m = in->drefp_m > 0.0 ? in->drefp_m : len;
    cfg.drefy_m = in->drefy_m > 0.0 ? in->drefy_m : len;
    cfg.lref_m = in->lref_m > 0.0 ? in->lref_m : len;
    cfg.molecular_weight_kgmol =
        in->molecular_weight_kgmol > 0.0 ? in->molecular_weight_kgmol : gas_w;
    cfg.molecule_diameter_m = in->molecule_diameter_m > 0.0 ? in->molecule_diameter_m : gas_d;
    if (aero_db_load(&ps->aero_db, (aero_db_id_t)s->vehicle.aero_db, data_dir, &cfg, err,
                     err_len) != 0) {
        return -1;
    }
    aero_init_database(&ps->aero, &ps->aero_db);
    return 0;
}

static int setup_aero(plant_setup_t *ps, const char *data_dir, char *err, size_t err_len)
{
    const scenario_t *s = &ps->scenario;
    switch (s->vehicle.aero) {
    case SCN_AERO_CONSTANT_CDCL:
        aero_init_constant(&ps->aero, AERO_CONSTANT_CDCL, s->vehicle.cd, s->vehicle.cl);
        return 0;
    case SCN_AERO_CONSTANT_CACN:
        aero_init_constant(&ps->aero, AERO_CONSTANT_CACN, s->vehicle.ca, s->vehicle.cn);
        return 0;
    case SCN_AERO_TABLE:
        return aero_load_table(&ps->aero, s->vehicle.aero_file, err, err_len);
    case SCN_AERO_DATABASE:
        break;
    }
    return setup_aero_database(ps, data_dir, err, err_len);
}

/* Bank pseudo-controller and theoretical guidance fields (report Tables 5.4.1.1, 5.2.3.1). */
static void build_fsw_entry(const scenario_t *s, const planet_t *planet, fsw_config_t *c)
{
    const scenario_gnc_t *g = &s->gnc;
    c->controller_mode = g->pseudo && s->fsw.controller == SCN_CONTROLLER_BANK_PC
                             ? FSW_CONTROLLER_PSEUDO
                             : FSW_CONTROLLER_PERFECT;
    c->ctrl_dt_ns = g->dt_ns;
    c->ctrl_maxaccel_radps2 = g->max_accel_radps2;
    c->ctrl_maxrate_radps = g->max_rate_radps;
    c->ctrl_osmode = g->osmode;
    c->ctrl_idir = g->idir;
    c->th_bank_init_rad = g->bank_init_rad;
    c->th_decel_target_mps2 = g->decel_target_mps2;
    c->th_capture_decel_mps2 = g->capture_decel_mps2;
    c->th_omega_n_radps = g->omega_n_radps;
    c->th_zeta = g->zeta;
    c->th_scale_height_m = g->scale_height_m;
    c->th_lift_drag = g->lift_drag;
    c->th_vel_liftup_mps = g->vel_liftup_mps;
    c->th_vel_ha_mps = g->vel_ha_mps;
    c->th_bank_gain_ha = g->bank_gain_ha;
    c->th_bank_limit_ha_rad = g->bank_limit_ha_rad;
    c->th_target_lat_rad = g->target_lat_rad;
    c->th_target_lon_rad = g->target_lon_rad;
    c->th_crrng_offset_m = g->crossrange_offset_m;
    c->th_delaz_deadband_rad = g->delaz_deadband_rad;
    c->th_gm_m3s2 = planet->gm_m3s2;
    c->th_guid_pick_bnkdir = g->guid_pick_bnkdir ? 1u : 0u;
    c->th_bnkdir = g->bnkdir;
    c->th_ha_init = g->ha_init ? 1u : 0u;
    c->th_lock_azim_pd = g->lock_azim_pd ? 1u : 0u;
    c->th_set_delaz_past_targ = g->set_delaz_past_targ ? 1u : 0u;
}

/* HYPAS aerocapture fields (report Table 5.2.1.1). */
static void build_fsw_hypas(const scenario_t *s, const planet_t *planet, fsw_config_t *c)
{
    const scenario_hypas_t *h = &s->hypas;
    c->hp_ac_phase = h->initial_phase;
    c->hp_flag1 = h->limit_bank ? 1u : 0u;
    c->hp_iflag_rev = h->iflag_rev ? 1u : 0u;
    c->hp_bnkdir = h->bnkdir;
    c->hp_phi_no_wedge_rad = h->phi_no_wedge_rad;
    c->hp_hsguid_m = h->hsguid_m;
    c->hp_lift_drag = h->lift_drag;
    c->hp_beta_kgm2 = h->beta_kgm2;
    c->hp_gm_m3s2 = planet->gm_m3s2;
    c->hp_target_apo_radius_m = planet->eq_radius_m + h->target_apo_alt_m;
    c->hp_target_inc_rad = h->target_inc_rad;
    c->hp_capture_decel_mps2 = h->capture_decel_mps2;
    c->hp_cos_ref = h->cos_ref;
    c->hp_gain_drag = h->gain_drag;
    c->hp_gain_hdot = h->gain_hdot;
    c->hp_gain_hdot_exit = h->gain_hdot_exit;
    c->hp_rho_gain = h->rho_gain;
    c->hp_hs_dh_min_m = h->hs_dh_min_m;
    c->hp_bank_min_rad = h->bank_min_rad;
    c->hp_bank_max_rad = h->bank_max_rad;
    c->hp_corridor_c0_rad = h->corridor_c0_rad;
    c->hp_corridor_c1_radpmps = h->corridor_c1_radpmps;
}

/* Gravity-turn fields (report Table 5.2.3.3); defaults from the planet and the engines. */
static void build_fsw_terminal(const scenario_t *s, const planet_t *planet, fsw_config_t *c)
{
    const scenario_gnc_t *g = &s->gnc;
    double max_thrust = g->engines * g->thrust_per_engine_n;
    c->terminal_mode = g->gravity_turn ? FSW_TERMINAL_GRAVITY_TURN : FSW_TERMINAL_NONE;
    c->gt_mode = g->gt_mode;
    c->gt_thrust_profile = g->gt_profile;
    c->gt_thrust_type = g->gt_type;
    c->gt_g_mps2 = g->has_gt_g ? g->gt_g_mps2 : planet->surface_gravity_mps2;
    c->gt_htarg_m = g->gt_htarg_m;
    c->gt_vtarg_mps = g->gt_vtarg_mps;
    c->gt_isp_s = g->has_gt_isp ? g->gt_isp_s : g->isp_s;
    c->gt_max_thrust_n = max_thrust * g->throttle_max;
    c->gt_min_thrust_n = g->has_gt_min_thrust ? g->gt_min_thrust_n : max_thrust * g->throttle_min;
    c->gt_profile_c0 = g->gt_c0;
    c->gt_profile_c1 = g->gt_c1;
    c->gt_arm_velocity_mps = g->gt_arm_velocity_mps;
    c->gt_staging_mask = g->ignition_staging_mask;
}

static void build_fsw_config(plant_setup_t *ps)
{
    const scenario_t *s = &ps->scenario;
    fsw_config_t *c = &ps->fsw_config;
    memset(c, 0, sizeof *c);
    c->frame_period_ns = s->fsw.frame_period_ns;
    c->telemetry_divisor = (uint32_t)s->output.frames_per_sample;
    c->guidance_divisor = 1u;
    static const fsw_guidance_mode_t modes[] = {FSW_GUIDANCE_NONE, FSW_GUIDANCE_CONSTANT_BANK,
                                                FSW_GUIDANCE_THEORETICAL, FSW_GUIDANCE_HYPAS,
                                                FSW_GUIDANCE_NPC};
    c->guidance_mode = (uint32_t)modes[s->fsw.guidance];
    c->bank_cmd_rad = s->fsw.bank_rad;
    c->alpha_cmd_rad = s->fsw.alpha_rad;
    build_fsw_entry(s, &ps->planet, c);
    build_fsw_terminal(s, &ps->planet, c);
    if (s->hypas.active) {
        build_fsw_hypas(s, &ps->planet, c);
    }
    c->use_trim = s->fsw.use_trim ? 1u : 0u;
    c->eq_radius_m = ps->planet.eq_radius_m;
    c->polar_radius_m = ps->planet.polar_radius_m;
    c->omega_radps = ps->env.omega_radps;
    c->g0_mps2 = DYN_G0_MPS2;
}

static int setup_initial_state(plant_setup_t *ps, char *err, size_t err_len)
{
    const scenario_t *s = &ps->scenario;
    initial_conditions_t ic = {s->initial.frame == SCN_FRAME_RELATIVE ? INITIAL_FRAME_RELATIVE
                                                                      : INITIAL_FRAME_INERTIAL,
                               s->initial.altitude_m,
                               s->initial.latitude_rad,
                               s->initial.longitude_rad,
                               s->initial.velocity_mps,
                               s->initial.fpa_rad,
                               s->initial.azimuth_rad};
    ps->initial.mass_kg = s->vehicle.mass_kg;
    if (initial_state_build(&ps->env.ellipsoid, ps->env.omega_radps, &ic, &ps->initial.r_m,
                            &ps->initial.v_mps) != 0) {
        snprintf(err, err_len, "%s: initial: cannot build the initial state", s->source_path);
        return -1;
    }
    return 0;
}

int plant_setup(plant_setup_t *ps, const scenario_t *scn, const char *data_dir, char *err,
                size_t err_len)
{
    memset(ps, 0, sizeof *ps);
    ps->scenario = *scn;
    if (planet_load(data_dir, scn->planet, &ps->planet, err, err_len) != 0 ||
        setup_atmosphere(ps, data_dir, err, err_len) != 0 ||
        setup_aero(ps, data_dir, err, err_len) != 0) {
        return -1;
    }
    dyn_env_t *e = &ps->env;
    e->planet = &ps->planet;
    e->gravity = gravity_of(scn->gravity);
    e->omega_radps = scn->rotation ? ps->planet.omega_radps : 0.0;
    e->ellipsoid = planet_ellipsoid(&ps->planet);
    e->atmos = &ps->atmos;
    e->aero = &ps->aero;
    e->ref_area_m2 = scn->vehicle.ref_area_m2;
    e->nose_radius_m = scn->vehicle.nose_radius_m;
    if (scn->gnc.has_propulsion) {
        const scenario_gnc_t *g = &scn->gnc;
        e->engines = (dyn_engines_t){g->engines * g->thrust_per_engine_n, g->isp_s, g->throttle_min,
                                     g->throttle_max};
    }
    if (setup_initial_state(ps, err, err_len) != 0) {
        return -1;
    }
    if (scn->fsw.use_trim &&
        (scn->vehicle.aero != SCN_AERO_DATABASE || scn->vehicle.aero_trim.mode == AERO_TRIM_OFF)) {
        snprintf(err, err_len,
                 "%s: fsw.guidance.use_trim: needs a database vehicle.aero with trim.mode set",
                 scn->source_path);
        return -1;
    }
    build_fsw_config(ps);
    if (scn->fsw.guidance == SCN_GUIDANCE_NPC) {
        plant_setup_npc(ps);
    }
    if (fsw_config_validate(&ps->fsw_config) != FSW_CONFIG_OK) {
        snprintf(err, err_len, "%s: fsw: %s", scn->source_path,
                 fsw_config_strerror(FSW_CONFIG_E_RANGE));
        return -1;
    }
    ps->fsw_table_len = fsw_config_encode(&ps->fsw_config, ps->fsw_table, sizeof ps->fsw_table);
    if (ps->fsw_table_len == 0u) {
        snprintf(err, err_len, "FSW table does not fit its %u-byte image", FSW_CONFIG_IMAGE_MAX);
        return -1;
    }
    return 0;
}
