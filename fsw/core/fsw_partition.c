/* SPDX-License-Identifier: Apache-2.0
 *
 * FSW partition frame logic (see fsw_partition.h). Embedded-safe.
 */
#include "fsw_partition.h"

#include <stddef.h>
#include <string.h>

fsw_status_t fsw_init(fsw_partition_t *p, const fsw_config_t *table)
{
    if (p == NULL || table == NULL) {
        return FSW_E_CONFIG;
    }
    memset(p, 0, sizeof *p);
    if (fsw_config_validate(table) != FSW_CONFIG_OK) {
        return FSW_E_CONFIG;
    }
    p->cfg = *table;
    p->nav_cfg.ellipsoid.eq_radius_m = table->eq_radius_m;
    p->nav_cfg.ellipsoid.polar_radius_m = table->polar_radius_m;
    p->nav_cfg.g0_mps2 = table->g0_mps2;
    bank_controller_config_t ctrl = bank_controller_config(table);
    if (guidance_init(&p->guidance, table) != GUIDANCE_OK ||
        bank_controller_init(&p->controller, &ctrl) != 0) {
        return FSW_E_CONFIG;
    }
    if (table->terminal_mode == (uint32_t)FSW_TERMINAL_GRAVITY_TURN &&
        gravity_turn_init(&p->gravity_turn, table) != 0) {
        return FSW_E_CONFIG;
    }
    sequencer_init(&p->sequencer, table);
    p->configured = true;
    return FSW_OK;
}

static bool engines_commanded(const fsw_partition_t *p)
{
    return p->gt_out.engine_on && p->sequencer.phase != FSW_PHASE_TOUCHDOWN;
}

/* NPC segment 4 (report §5.2.2): engines at PC_ENG_START, throttle PC_ENG_MULT. */
static bool npc_engines_commanded(const fsw_partition_t *p)
{
    return p->cfg.guidance_mode == (uint32_t)FSW_GUIDANCE_NPC &&
           p->guidance_out.npc.engine_on != 0u && p->sequencer.phase != FSW_PHASE_TOUCHDOWN;
}

static void fill_commands(const fsw_partition_t *p, fsw_commands_t *out)
{
    memset(out, 0, sizeof *out);
    out->bank_rad = p->controller.bank_rad;
    out->bank_rate_radps = p->controller.bank_rate_radps;
    out->alpha_rad = p->guidance_out.alpha_cmd_rad;
    out->use_trim = p->guidance_out.use_trim;
    if (engines_commanded(p)) {
        out->engine_on = 1u;
        out->throttle = p->gt_out.eta;
        memcpy(out->thrust_dir_pcpf, p->gt_out.thrust_dir_pcpf, sizeof out->thrust_dir_pcpf);
    } else if (npc_engines_commanded(p)) {
        /* thrust against the planet-relative velocity, from this frame's navigation */
        vec3_t d = vec3_scale(vec3_unit(p->nav.vel_pcpf_mps), -1.0);
        out->engine_on = 1u;
        out->throttle = p->guidance_out.npc.throttle;
        out->thrust_dir_pcpf[0] = d.x;
        out->thrust_dir_pcpf[1] = d.y;
        out->thrust_dir_pcpf[2] = d.z;
    }
    out->staging_request = p->staging_request;
    out->phase = (uint32_t)p->sequencer.phase;
    out->health = p->health;
}

static void fill_theoretical(const fsw_partition_t *p, fsw_telemetry_t *tlm)
{
    const theoretical_output_t *th = &p->guidance_out.th;
    tlm->th_total_range_m = p->th_range.total_range_m;
    tlm->th_crossrange_m = p->th_range.crossrange_m;
    tlm->th_downrang_m = p->th_range.downrange_m;
    tlm->th_targ_az_rad = p->th_range.targ_az_rad;
    tlm->th_delaz_rad = p->th_range.delaz_rad;
    tlm->th_guid_total_range_m = th->guid.total_range_m;
    tlm->th_guid_crossrange_m = th->guid.crossrange_m;
    tlm->th_guid_downrang_m = th->guid.downrange_m;
    tlm->th_guid_targ_az_rad = th->guid.targ_az_rad;
    tlm->th_guid_delaz_rad = th->guid.delaz_rad;
    tlm->th_bnkcmd_rad = th->bank_cmd_rad;
    tlm->th_lat_guid_init_rad = p->guidance.theoretical.init.lat_rad;
    tlm->th_lon_guid_init_rad = p->guidance.theoretical.init.lon_rad;
    tlm->th_drag_mps2 = th->drag_mps2;
    tlm->th_drag_ref_mps2 = th->drag_ref_mps2;
    tlm->th_reversals = th->reversals;
}

static void fill_gravity_turn(const fsw_partition_t *p, const fsw_sensors_t *in,
                              fsw_telemetry_t *tlm)
{
    const gravity_turn_output_t *gt = &p->gt_out;
    tlm->gt_mode = (uint32_t)gt->mode;
    tlm->eta = engines_commanded(p) ? gt->eta : 0.0;
    tlm->gt_accel_cmd_mps2 = gt->accel_cmd_mps2;
    tlm->gt_thrust_cmd_n = gt->thrust_cmd_n;
    tlm->gt_alt_loss_m = gt->alt_loss_m;
    tlm->gt_time_to_go_s = gt->time_to_go_s;
    tlm->gt_prop_pred_kg = gt->prop_pred_kg;
    tlm->gt_altitude_m = p->nav.geodetic.alt_m;
    tlm->gt_velr_mps = p->nav.velocity_mps;
    tlm->gt_mass_kg = p->nav.mass_kg;
    memcpy(tlm->gt_asmx_mps2, in->sensed_accel_pci_mps2, sizeof tlm->gt_asmx_mps2);
}

static void fill_hypas(const fsw_partition_t *p, fsw_telemetry_t *tlm)
{
    const hypas_output_t *hp = &p->guidance_out.hp;
    tlm->hp_ac_phase = hp->ac_phase;
    tlm->hp_flag1 = hp->flag1;
    tlm->hp_iflag_rev = hp->iflag_rev;
    tlm->hp_ibnknum = hp->ibnknum;
    tlm->hp_bnk_sum = hp->bnk_sum;
    tlm->hp_bnkcmd_rad = hp->bank_cmd_rad;
    tlm->hp_cos_phi_cmd = hp->cos_phi_cmd;
    tlm->hp_bnk_rate_radps = hp->bnk_rate_radps;
    tlm->hp_phi_no_wedge_rad = hp->phi_no_wedge_rad;
    tlm->hp_drag_ref_n = hp->drag_ref_n;
    tlm->hp_rdot_ref_mps = hp->rdot_ref_mps;
    tlm->hp_wedge_rad = hp->wedge_rad;
    tlm->hp_cp1 = hp->cp1;
    tlm->hp_cp2 = hp->cp2;
    tlm->hp_cp3 = hp->cp3;
    tlm->hp_aimin_rad = hp->aimin_rad;
    tlm->hp_aimax_rad = hp->aimax_rad;
    tlm->hp_rho_est_kgm3 = hp->rho_est_kgm3;
    tlm->hp_hs_est_m = hp->hs_est_m;
    tlm->hp_href_est_m = hp->href_est_m;
}

/* NPC outputs (report Table 5.2.2.3) of the last guidance cycle. */
static void fill_npc(const fsw_partition_t *p, fsw_telemetry_t *tlm)
{
    const npc_output_t *o = &p->guidance_out.npc;
    tlm->pc_segment = o->segment;
    tlm->pc_bnkcmd_rad = o->bank_cmd_rad;
    tlm->pc_alpha_cmd_rad = o->alpha_cmd_rad;
    tlm->pc_alt_lan_m = o->alt_lan_m;
    tlm->pc_ca = o->ca;
    tlm->pc_cn = o->cn;
    tlm->pc_cl = o->cl;
    tlm->pc_cd = o->cd;
    tlm->pc_drange_m = o->drange_m;
    tlm->pc_crange_m = o->crange_m;
    tlm->pc_trange_m = o->trange_m;
    tlm->pc_razimuth_rad = o->razimuth_rad;
    tlm->pc_pred_miss_m = o->pred_miss_m;
    tlm->pc_pred_crange_m = o->pred_crange_m;
    tlm->pc_k_rho = o->k_rho;
    tlm->pc_k_ld = o->k_ld;
    tlm->pc_iterations = o->iterations;
    tlm->pc_reversals = o->reversals;
    tlm->pc_engine_on = o->engine_on;
    tlm->pc_throttle = o->throttle;
}

static void fill_telemetry(const fsw_partition_t *p, const fsw_sensors_t *in, fsw_telemetry_t *tlm)
{
    memset(tlm, 0, sizeof *tlm);
    tlm->frame = p->frame;
    tlm->phase = (uint32_t)p->sequencer.phase;
    tlm->guidance_bank_cmd_rad = p->guidance_out.bank_cmd_rad;
    tlm->ctrl_bnkcmd_rad = p->controller.bank_cmd_rad;
    tlm->ctrl_bnkang_rad = p->controller.bank_rad;
    tlm->ctrl_bnkdot_radps = p->controller.bank_rate_radps;
    tlm->nav_altitude_m = p->nav.geodetic.alt_m;
    tlm->nav_velocity_mps = p->nav.velocity_mps;
    tlm->nav_sensed_accel_g = p->nav.sensed_accel_g;
    tlm->health = p->health;
    if (p->cfg.guidance_mode == (uint32_t)FSW_GUIDANCE_THEORETICAL) {
        fill_theoretical(p, tlm);
    }
    if (p->cfg.guidance_mode == (uint32_t)FSW_GUIDANCE_NPC) {
        fill_npc(p, tlm);
    }
    if (p->cfg.terminal_mode == (uint32_t)FSW_TERMINAL_GRAVITY_TURN) {
        fill_gravity_turn(p, in, tlm);
    }
    if (p->cfg.guidance_mode == (uint32_t)FSW_GUIDANCE_HYPAS) {
        fill_hypas(p, tlm);
    }
}

/* One guidance cycle: terminal guidance, then the sequencer, then entry guidance. */
static bool guidance_cycle(fsw_partition_t *p)
{
    double cycle_s = (double)p->cfg.frame_period_ns * 1.0e-9 * (double)p->cfg.guidance_divisor;
    if (p->cfg.terminal_mode == (uint32_t)FSW_TERMINAL_GRAVITY_TURN) {
        gravity_turn_step(&p->gravity_turn, &p->nav, cycle_s, &p->gt_out);
        if (p->gt_out.mode != FSW_GT_PREDICT) {
            p->staging_request |= p->cfg.gt_staging_mask;
        }
    }
    sequencer_input_t seq = {p->nav.velocity_mps, p->nav.geodetic.alt_m, p->nav.sensed_accel_mps2,
                             (uint32_t)p->gt_out.mode};
    fsw_phase_t phase = sequencer_step(&p->sequencer, &seq);
    return guidance_step(&p->guidance, &p->nav, phase, &p->guidance_out) == GUIDANCE_OK;
}

/* ---- The frame's parts, as the rate groups run them (fsw_partition.h). ---- */

void fsw_part_nav(fsw_partition_t *p, const fsw_sensors_t *in)
{
    p->health = 0u;
    p->nav_ok = nav_step(&p->nav_cfg, in, &p->nav) == NAV_OK;
    p->guidance_ran = false;
    if (!p->nav_ok) {
        p->health |= FSW_HEALTH_BAD_INPUT;
        p->bad_input_frames++;
    }
}

void fsw_part_guidance(fsw_partition_t *p)
{
    if (p->nav_ok) {
        p->guidance_ran = true;
        if (!guidance_cycle(p)) {
            p->health |= FSW_HEALTH_BAD_INPUT;
        }
    }
}

void fsw_part_control(fsw_partition_t *p)
{
    if (!p->nav_ok) {
        return;
    }
    guidance_outer_step(&p->guidance, &p->nav, &p->guidance_out); /* NPC between its cycles */
    if (p->cfg.guidance_mode == (uint32_t)FSW_GUIDANCE_THEORETICAL) {
        /* TH_* every frame; on a guidance frame they are the TH_GUID_* just computed */
        p->th_range = p->guidance_ran ? p->guidance_out.th.guid
                                      : theoretical_range(&p->guidance.theoretical, &p->nav);
    }
    if (p->frame == 0u && p->cfg.controller_mode == (uint32_t)FSW_CONTROLLER_PSEUDO) {
        /* the vehicle is flown to the first command before the run starts */
        bank_controller_reset(&p->controller, p->guidance_out.bank_cmd_rad);
    }
    bank_controller_step(&p->controller, p->guidance_out.bank_cmd_rad);
}

void fsw_part_telemetry(const fsw_partition_t *p, const fsw_sensors_t *in, fsw_telemetry_t *tlm)
{
    fill_telemetry(p, in, tlm);
}

void fsw_part_commands(fsw_partition_t *p, fsw_commands_t *out)
{
    fill_commands(p, out);
    p->frame++;
}

fsw_status_t fsw_step(fsw_partition_t *p, const fsw_sensors_t *in, fsw_commands_t *out,
                      fsw_telemetry_t *tlm, bool *tlm_due)
{
    if (p == NULL || in == NULL || out == NULL || tlm == NULL || tlm_due == NULL ||
        !p->configured) {
        return FSW_E_NOT_READY;
    }
    fsw_part_nav(p, in);
    if (p->frame % p->cfg.guidance_divisor == 0u) {
        fsw_part_guidance(p);
    }
    fsw_part_control(p);
    *tlm_due = (p->frame % p->cfg.telemetry_divisor) == 0u;
    if (*tlm_due) {
        fsw_part_telemetry(p, in, tlm);
    }
    fsw_part_commands(p, out);
    return FSW_OK;
}
