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
    p->configured = true;
    return FSW_OK;
}

static void fill_commands(const fsw_partition_t *p, fsw_commands_t *out)
{
    memset(out, 0, sizeof *out);
    out->bank_rad = p->controller.bank_rad;
    out->bank_rate_radps = p->controller.bank_rate_radps;
    out->alpha_rad = p->guidance_out.alpha_cmd_rad;
    out->use_trim = p->guidance_out.use_trim;
    out->phase = (uint32_t)FSW_PHASE_ENTRY;
    out->health = p->health;
}

static void fill_telemetry(const fsw_partition_t *p, fsw_telemetry_t *tlm)
{
    memset(tlm, 0, sizeof *tlm);
    tlm->frame = p->frame;
    tlm->phase = (uint32_t)FSW_PHASE_ENTRY;
    tlm->guidance_bank_cmd_rad = p->guidance_out.bank_cmd_rad;
    tlm->ctrl_bnkcmd_rad = p->controller.bank_cmd_rad;
    tlm->ctrl_bnkang_rad = p->controller.bank_rad;
    tlm->ctrl_bnkdot_radps = p->controller.bank_rate_radps;
    tlm->nav_altitude_m = p->nav.geodetic.alt_m;
    tlm->nav_velocity_mps = p->nav.velocity_mps;
    tlm->nav_sensed_accel_g = p->nav.sensed_accel_g;
    tlm->health = p->health;
}

fsw_status_t fsw_step(fsw_partition_t *p, const fsw_sensors_t *in, fsw_commands_t *out,
                      fsw_telemetry_t *tlm, bool *tlm_due)
{
    if (p == NULL || in == NULL || out == NULL || tlm == NULL || tlm_due == NULL ||
        !p->configured) {
        return FSW_E_NOT_READY;
    }
    p->health = 0u;
    if (nav_step(&p->nav_cfg, in, &p->nav) != NAV_OK) {
        p->health |= FSW_HEALTH_BAD_INPUT;
        p->bad_input_frames++;
    } else {
        if (p->frame % p->cfg.guidance_divisor == 0u &&
            guidance_step(&p->guidance, &p->nav, &p->guidance_out) != GUIDANCE_OK) {
            p->health |= FSW_HEALTH_BAD_INPUT;
        }
        bank_controller_step(&p->controller, p->guidance_out.bank_cmd_rad);
    }
    fill_commands(p, out);
    *tlm_due = (p->frame % p->cfg.telemetry_divisor) == 0u;
    if (*tlm_due) {
        fill_telemetry(p, tlm);
    }
    p->frame++;
    return FSW_OK;
}
