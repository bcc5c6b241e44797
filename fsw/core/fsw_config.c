/* SPDX-License-Identifier: Apache-2.0
 *
 * FSW configuration table codec and checks (DESIGN §5). Image layout, little-endian:
 *   u32 magic, u32 version, u32 image length, body fields in declaration order, u32 CRC-32
 * where the CRC (IEEE 802.3) covers every byte before it. Embedded-safe: no heap, no stdio.
 */
#include "fsw_config.h"

#include <math.h>

#include "byte_codec.h"
#include "crc32.h"
#include "fsw_config_npc.h"

#define CONFIG_HEADER_BYTES 12u
#define CONFIG_CRC_BYTES    4u

static void encode_theoretical(byte_writer_t *c, const fsw_config_t *cfg)
{
    byte_put_f64(c, cfg->th_bank_init_rad);
    byte_put_f64(c, cfg->th_decel_target_mps2);
    byte_put_f64(c, cfg->th_capture_decel_mps2);
    byte_put_f64(c, cfg->th_omega_n_radps);
    byte_put_f64(c, cfg->th_zeta);
    byte_put_f64(c, cfg->th_scale_height_m);
    byte_put_f64(c, cfg->th_lift_drag);
    byte_put_f64(c, cfg->th_vel_liftup_mps);
    byte_put_f64(c, cfg->th_vel_ha_mps);
    byte_put_f64(c, cfg->th_bank_gain_ha);
    byte_put_f64(c, cfg->th_bank_limit_ha_rad);
    byte_put_f64(c, cfg->th_target_lat_rad);
    byte_put_f64(c, cfg->th_target_lon_rad);
    byte_put_f64(c, cfg->th_crrng_offset_m);
    byte_put_f64(c, cfg->th_delaz_deadband_rad);
    byte_put_f64(c, cfg->th_gm_m3s2);
    byte_put_u32(c, cfg->th_guid_pick_bnkdir);
    byte_put_u32(c, (uint32_t)cfg->th_bnkdir);
    byte_put_u32(c, cfg->th_ha_init);
    byte_put_u32(c, cfg->th_lock_azim_pd);
    byte_put_u32(c, cfg->th_set_delaz_past_targ);
}

static void decode_theoretical(byte_reader_t *c, fsw_config_t *cfg)
{
    cfg->th_bank_init_rad = byte_get_f64(c);
    cfg->th_decel_target_mps2 = byte_get_f64(c);
    cfg->th_capture_decel_mps2 = byte_get_f64(c);
    cfg->th_omega_n_radps = byte_get_f64(c);
    cfg->th_zeta = byte_get_f64(c);
    cfg->th_scale_height_m = byte_get_f64(c);
    cfg->th_lift_drag = byte_get_f64(c);
    cfg->th_vel_liftup_mps = byte_get_f64(c);
    cfg->th_vel_ha_mps = byte_get_f64(c);
    cfg->th_bank_gain_ha = byte_get_f64(c);
    cfg->th_bank_limit_ha_rad = byte_get_f64(c);
    cfg->th_target_lat_rad = byte_get_f64(c);
    cfg->th_target_lon_rad = byte_get_f64(c);
    cfg->th_crrng_offset_m = byte_get_f64(c);
    cfg->th_delaz_deadband_rad = byte_get_f64(c);
    cfg->th_gm_m3s2 = byte_get_f64(c);
    cfg->th_guid_pick_bnkdir = byte_get_u32(c);
    cfg->th_bnkdir = (int32_t)byte_get_u32(c);
    cfg->th_ha_init = byte_get_u32(c);
    cfg->th_lock_azim_pd = byte_get_u32(c);
    cfg->th_set_delaz_past_targ = byte_get_u32(c);
}

static void encode_gravity_turn(byte_writer_t *c, const fsw_config_t *cfg)
{
    byte_put_f64(c, cfg->gt_g_mps2);
    byte_put_f64(c, cfg->gt_htarg_m);
    byte_put_f64(c, cfg->gt_vtarg_mps);
    byte_put_f64(c, cfg->gt_isp_s);
    byte_put_f64(c, cfg->gt_min_thrust_n);
    byte_put_f64(c, cfg->gt_max_thrust_n);
    byte_put_f64(c, cfg->gt_profile_c0);
    byte_put_f64(c, cfg->gt_profile_c1);
    byte_put_f64(c, cfg->gt_arm_velocity_mps);
    byte_put_u32(c, cfg->terminal_mode);
    byte_put_u32(c, cfg->gt_mode);
    byte_put_u32(c, cfg->gt_thrust_profile);
    byte_put_u32(c, cfg->gt_thrust_type);
    byte_put_u32(c, cfg->gt_staging_mask);
}

static void decode_gravity_turn(byte_reader_t *c, fsw_config_t *cfg)
{
    cfg->gt_g_mps2 = byte_get_f64(c);
    cfg->gt_htarg_m = byte_get_f64(c);
    cfg->gt_vtarg_mps = byte_get_f64(c);
    cfg->gt_isp_s = byte_get_f64(c);
    cfg->gt_min_thrust_n = byte_get_f64(c);
    cfg->gt_max_thrust_n = byte_get_f64(c);
    cfg->gt_profile_c0 = byte_get_f64(c);
    cfg->gt_profile_c1 = byte_get_f64(c);
    cfg->gt_arm_velocity_mps = byte_get_f64(c);
    cfg->terminal_mode = byte_get_u32(c);
    cfg->gt_mode = byte_get_u32(c);
    cfg->gt_thrust_profile = byte_get_u32(c);
    cfg->gt_thrust_type = byte_get_u32(c);
    cfg->gt_staging_mask = byte_get_u32(c);
}

static void encode_hypas(byte_writer_t *c, const fsw_config_t *cfg)
{
    byte_put_u32(c, cfg->hp_ac_phase);
    byte_put_u32(c, cfg->hp_flag1);
    byte_put_u32(c, cfg->hp_iflag_rev);
    byte_put_u32(c, (uint32_t)cfg->hp_bnkdir);
    byte_put_f64(c, cfg->hp_phi_no_wedge_rad);
    byte_put_f64(c, cfg->hp_hsguid_m);
    byte_put_f64(c, cfg->hp_lift_drag);
    byte_put_f64(c, cfg->hp_beta_kgm2);
    byte_put_f64(c, cfg->hp_gm_m3s2);
    byte_put_f64(c, cfg->hp_target_apo_radius_m);
    byte_put_f64(c, cfg->hp_target_inc_rad);
    byte_put_f64(c, cfg->hp_capture_decel_mps2);
    byte_put_f64(c, cfg->hp_cos_ref);
    byte_put_f64(c, cfg->hp_gain_drag);
    byte_put_f64(c, cfg->hp_gain_hdot);
    byte_put_f64(c, cfg->hp_gain_hdot_exit);
    byte_put_f64(c, cfg->hp_rho_gain);
    byte_put_f64(c, cfg->hp_hs_dh_min_m);
    byte_put_f64(c, cfg->hp_bank_min_rad);
    byte_put_f64(c, cfg->hp_bank_max_rad);
    byte_put_f64(c, cfg->hp_corridor_c0_rad);
    byte_put_f64(c, cfg->hp_corridor_c1_radpmps);
}

static void decode_hypas(byte_reader_t *c, fsw_config_t *cfg)
{
    cfg->hp_ac_phase = byte_get_u32(c);
    cfg->hp_flag1 = byte_get_u32(c);
    cfg->hp_iflag_rev = byte_get_u32(c);
    cfg->hp_bnkdir = (int32_t)byte_get_u32(c);
    cfg->hp_phi_no_wedge_rad = byte_get_f64(c);
    cfg->hp_hsguid_m = byte_get_f64(c);
    cfg->hp_lift_drag = byte_get_f64(c);
    cfg->hp_beta_kgm2 = byte_get_f64(c);
    cfg->hp_gm_m3s2 = byte_get_f64(c);
    cfg->hp_target_apo_radius_m = byte_get_f64(c);
    cfg->hp_target_inc_rad = byte_get_f64(c);
    cfg->hp_capture_decel_mps2 = byte_get_f64(c);
    cfg->hp_cos_ref = byte_get_f64(c);
    cfg->hp_gain_drag = byte_get_f64(c);
    cfg->hp_gain_hdot = byte_get_f64(c);
    cfg->hp_gain_hdot_exit = byte_get_f64(c);
    cfg->hp_rho_gain = byte_get_f64(c);
    cfg->hp_hs_dh_min_m = byte_get_f64(c);
    cfg->hp_bank_min_rad = byte_get_f64(c);
    cfg->hp_bank_max_rad = byte_get_f64(c);
    cfg->hp_corridor_c0_rad = byte_get_f64(c);
    cfg->hp_corridor_c1_radpmps = byte_get_f64(c);
}

static void encode_body(byte_writer_t *c, const fsw_config_t *cfg)
{
    byte_put_i64(c, cfg->frame_period_ns);
    byte_put_u32(c, cfg->telemetry_divisor);
    byte_put_u32(c, cfg->guidance_mode);
    byte_put_u32(c, cfg->guidance_divisor);
    byte_put_f64(c, cfg->bank_cmd_rad);
    byte_put_f64(c, cfg->alpha_cmd_rad);
    byte_put_u32(c, cfg->controller_mode);
    byte_put_f64(c, cfg->eq_radius_m);
    byte_put_f64(c, cfg->polar_radius_m);
    byte_put_f64(c, cfg->omega_radps);
    byte_put_f64(c, cfg->g0_mps2);
    byte_put_u32(c, cfg->use_trim);
    byte_put_i64(c, cfg->ctrl_dt_ns);
    byte_put_f64(c, cfg->ctrl_maxaccel_radps2);
    byte_put_f64(c, cfg->ctrl_maxrate_radps);
    byte_put_u32(c, cfg->ctrl_osmode);
    byte_put_u32(c, (uint32_t)cfg->ctrl_idir);
    encode_theoretical(c, cfg);
    encode_gravity_turn(c, cfg);
    encode_hypas(c, cfg);
    fsw_config_npc_encode(c, &cfg->npc); /* NPC block, last */
}

static void decode_body(byte_reader_t *c, fsw_config_t *cfg)
{
    cfg->frame_period_ns = byte_get_i64(c);
    cfg->telemetry_divisor = byte_get_u32(c);
    cfg->guidance_mode = byte_get_u32(c);
    cfg->guidance_divisor = byte_get_u32(c);
    cfg->bank_cmd_rad = byte_get_f64(c);
    cfg->alpha_cmd_rad = byte_get_f64(c);
    cfg->controller_mode = byte_get_u32(c);
    cfg->eq_radius_m = byte_get_f64(c);
    cfg->polar_radius_m = byte_get_f64(c);
    cfg->omega_radps = byte_get_f64(c);
    cfg->g0_mps2 = byte_get_f64(c);
    cfg->use_trim = byte_get_u32(c);
    cfg->ctrl_dt_ns = byte_get_i64(c);
    cfg->ctrl_maxaccel_radps2 = byte_get_f64(c);
    cfg->ctrl_maxrate_radps = byte_get_f64(c);
    cfg->ctrl_osmode = byte_get_u32(c);
    cfg->ctrl_idir = (int32_t)byte_get_u32(c);
    decode_theoretical(c, cfg);
    decode_gravity_turn(c, cfg);
    decode_hypas(c, cfg);
    fsw_config_npc_decode(c, &cfg->npc); /* NPC block, last */
}

size_t fsw_config_encode(const fsw_config_t *cfg, uint8_t *image, size_t cap)
{
    if (cfg == NULL || image == NULL) {
        return 0u;
    }
    byte_writer_t c = byte_writer(image, cap);
    byte_put_u32(&c, FSW_CONFIG_MAGIC);
    byte_put_u32(&c, FSW_CONFIG_VERSION);
    byte_put_u32(&c, 0u); /* length, patched below */
    encode_body(&c, cfg);
    size_t len = c.pos + CONFIG_CRC_BYTES;
    byte_writer_t len_at = byte_writer(image + 8u, cap < CONFIG_HEADER_BYTES ? 0u : 4u);
    byte_put_u32(&len_at, (uint32_t)len);
    byte_put_u32(&c, crc32_compute(image, c.pos));
    return c.overflow != 0 ? 0u : len;
}

uint32_t fsw_config_image_crc(const uint8_t *image, size_t len)
{
    if (image == NULL || len < CONFIG_HEADER_BYTES + CONFIG_CRC_BYTES) {
        return 0u;
    }
    byte_reader_t c = byte_reader(image + len - CONFIG_CRC_BYTES, 4u);
    return byte_get_u32(&c);
}

fsw_config_status_t fsw_config_decode(const uint8_t *image, size_t len, fsw_config_t *cfg)
{
    if (image == NULL || cfg == NULL || len < CONFIG_HEADER_BYTES + CONFIG_CRC_BYTES ||
        len > FSW_CONFIG_IMAGE_MAX) {
        return FSW_CONFIG_E_SIZE;
    }
    byte_reader_t c = byte_reader(image, len);
    if (byte_get_u32(&c) != FSW_CONFIG_MAGIC) {
        return FSW_CONFIG_E_MAGIC;
    }
    if (byte_get_u32(&c) != FSW_CONFIG_VERSION) {
        return FSW_CONFIG_E_VERSION;
    }
    if (byte_get_u32(&c) != (uint32_t)len) {
        return FSW_CONFIG_E_SIZE;
    }
    if (crc32_compute(image, len - CONFIG_CRC_BYTES) != fsw_config_image_crc(image, len)) {
        return FSW_CONFIG_E_CRC;
    }
    decode_body(&c, cfg);
    if (c.overflow != 0 || c.pos != len - CONFIG_CRC_BYTES) {
        return FSW_CONFIG_E_SIZE;
    }
    return fsw_config_validate(cfg);
}

static int finite_in(double v, double lo, double hi)
{
    return isfinite(v) && v >= lo && v <= hi;
}

/* Pseudo-controller limits (report Table 5.4.1.1): CTRL_DT divides the base frame. */
static int controller_valid(const fsw_config_t *cfg)
{
    if (cfg->controller_mode == (uint32_t)FSW_CONTROLLER_PERFECT) {
        return 1;
    }
    return cfg->controller_mode == (uint32_t)FSW_CONTROLLER_PSEUDO && cfg->ctrl_dt_ns > 0 &&
           cfg->ctrl_dt_ns <= cfg->frame_period_ns && cfg->frame_period_ns % cfg->ctrl_dt_ns == 0 &&
           cfg->frame_period_ns / cfg->ctrl_dt_ns <= FSW_CTRL_SUBSTEPS_MAX &&
           finite_in(cfg->ctrl_maxaccel_radps2, 1e-6, 1e6) &&
           finite_in(cfg->ctrl_maxrate_radps, 1e-6, 1e6) &&
           cfg->ctrl_osmode <= (uint32_t)FSW_CTRL_OS_NO_WRONG_WAY && cfg->ctrl_idir >= -2 &&
           cfg->ctrl_idir <= 2;
}

static int theoretical_valid(const fsw_config_t *cfg)
{
    const double pi = 3.14159265358979323846;
    if (cfg->guidance_mode != (uint32_t)FSW_GUIDANCE_THEORETICAL) {
        return 1;
    }
    return finite_in(cfg->th_bank_init_rad, -pi, pi) &&
           finite_in(cfg->th_decel_target_mps2, 0.01, 1000.0) &&
           finite_in(cfg->th_capture_decel_mps2, 0.0, 1000.0) &&
           finite_in(cfg->th_omega_n_radps, 1e-4, 10.0) && finite_in(cfg->th_zeta, 0.0, 10.0) &&
           finite_in(cfg->th_scale_height_m, 10.0, 1e6) &&
           finite_in(cfg->th_lift_drag, 0.01, 5.0) && finite_in(cfg->th_vel_liftup_mps, 0.0, 1e5) &&
           finite_in(cfg->th_vel_ha_mps, 0.0, 1e5) && finite_in(cfg->th_bank_gain_ha, 0.0, 1e3) &&
           finite_in(cfg->th_bank_limit_ha_rad, 0.0, pi) &&
           finite_in(cfg->th_target_lat_rad, -pi / 2, pi / 2) &&
           finite_in(cfg->th_target_lon_rad, -2 * pi, 2 * pi) &&
           finite_in(cfg->th_crrng_offset_m, -1e7, 1e7) &&
           finite_in(cfg->th_delaz_deadband_rad, 0.0, pi) &&
           finite_in(cfg->th_gm_m3s2, 1e3, 1e20) && cfg->th_guid_pick_bnkdir <= 1u &&
           (cfg->th_bnkdir == 1 || cfg->th_bnkdir == -1) && cfg->th_ha_init <= 1u &&
           cfg->th_lock_azim_pd <= 1u && cfg->th_set_delaz_past_targ <= 1u;
}

static int gravity_turn_valid(const fsw_config_t *cfg)
{
    if (cfg->terminal_mode == (uint32_t)FSW_TERMINAL_NONE) {
        return 1;
    }
    return cfg->terminal_mode == (uint32_t)FSW_TERMINAL_GRAVITY_TURN &&
           cfg->gt_mode <= (uint32_t)FSW_GT_HOLD &&
           cfg->gt_thrust_profile <= (uint32_t)FSW_GT_PROFILE_LINEAR &&
           cfg->gt_thrust_type <= (uint32_t)FSW_GT_TYPE_THRUST_TO_WEIGHT &&
           finite_in(cfg->gt_g_mps2, 0.01, 100.0) && finite_in(cfg->gt_htarg_m, -1e4, 1e6) &&
           finite_in(cfg->gt_vtarg_mps, 0.0, 1e4) && finite_in(cfg->gt_isp_s, 1.0, 1e5) &&
           finite_in(cfg->gt_max_thrust_n, 1.0, 1e9) &&
           finite_in(cfg->gt_min_thrust_n, 0.0, cfg->gt_max_thrust_n) &&
           finite_in(cfg->gt_profile_c0, 0.0, 1e3) && finite_in(cfg->gt_profile_c1, -1e3, 1e3) &&
           finite_in(cfg->gt_arm_velocity_mps, 0.0, 1e5);
}

static int hypas_valid(const fsw_config_t *cfg)
{
    const double pi = 3.14159265358979323846;
    if (cfg->guidance_mode != (uint32_t)FSW_GUIDANCE_HYPAS) {
        return 1;
    }
    return cfg->hp_ac_phase <= 2u && cfg->hp_flag1 <= 1u && cfg->hp_iflag_rev <= 1u &&
           (cfg->hp_bnkdir == 1 || cfg->hp_bnkdir == -1) &&
           finite_in(cfg->hp_phi_no_wedge_rad, 0.0, pi) && finite_in(cfg->hp_hsguid_m, 10.0, 1e6) &&
           finite_in(cfg->hp_lift_drag, 0.01, 5.0) && finite_in(cfg->hp_beta_kgm2, 0.1, 1e5) &&
           finite_in(cfg->hp_gm_m3s2, 1e3, 1e20) &&
           finite_in(cfg->hp_target_apo_radius_m, cfg->eq_radius_m, 1e12) &&
           finite_in(cfg->hp_target_inc_rad, 0.0, pi) &&
           finite_in(cfg->hp_capture_decel_mps2, 1e-4, 1000.0) &&
           finite_in(cfg->hp_cos_ref, -1.0, 1.0) && finite_in(cfg->hp_gain_drag, 0.0, 1e3) &&
           finite_in(cfg->hp_gain_hdot, 0.0, 1e6) && finite_in(cfg->hp_gain_hdot_exit, 0.0, 1e6) &&
           finite_in(cfg->hp_rho_gain, 1e-6, 1.0) && finite_in(cfg->hp_hs_dh_min_m, 1.0, 1e5) &&
           finite_in(cfg->hp_bank_min_rad, 0.0, pi) &&
           finite_in(cfg->hp_bank_max_rad, cfg->hp_bank_min_rad, pi) &&
           finite_in(cfg->hp_corridor_c0_rad, -pi, pi) &&
           finite_in(cfg->hp_corridor_c1_radpmps, 0.0, 1.0);
}

fsw_config_status_t fsw_config_validate(const fsw_config_t *cfg)
{
    const double pi = 3.14159265358979323846;
    int ok = controller_valid(cfg) && theoretical_valid(cfg) && gravity_turn_valid(cfg) &&
             hypas_valid(cfg) && fsw_config_npc_valid(cfg) && cfg->frame_period_ns > 0 &&
             cfg->frame_period_ns <= 1000000000 && cfg->telemetry_divisor >= 1u &&
             cfg->guidance_divisor >= 1u && cfg->guidance_mode <= (uint32_t)FSW_GUIDANCE_NPC &&
             finite_in(cfg->bank_cmd_rad, -pi, pi) &&
             finite_in(cfg->alpha_cmd_rad, -pi / 2, pi / 2) &&
             finite_in(cfg->eq_radius_m, 1.0e3, 1.0e9) &&
             finite_in(cfg->polar_radius_m, 0.5 * cfg->eq_radius_m, cfg->eq_radius_m) &&
             finite_in(cfg->omega_radps, -1.0e-2, 1.0e-2) && finite_in(cfg->g0_mps2, 0.01, 100.0) &&
             cfg->use_trim <= 1u;
    return ok ? FSW_CONFIG_OK : FSW_CONFIG_E_RANGE;
}

const char *fsw_config_strerror(fsw_config_status_t status)
{
    switch (status) {
    case FSW_CONFIG_OK:
        return "ok";
    case FSW_CONFIG_E_SIZE:
        return "table image has the wrong length";
    case FSW_CONFIG_E_MAGIC:
        return "not an FSW configuration table (bad magic)";
    case FSW_CONFIG_E_VERSION:
        return "FSW configuration table version not supported by this build";
    case FSW_CONFIG_E_CRC:
        return "FSW configuration table CRC-32 mismatch";
    case FSW_CONFIG_E_RANGE:
        return "FSW configuration table value out of range";
    }
    return "unknown FSW configuration status";
}
