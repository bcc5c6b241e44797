/* SPDX-License-Identifier: Apache-2.0
 *
 * Bank pseudo-controller module (see bank_pc_module.h). Embedded-safe.
 */
#include "bank_pc_module.h"

#include <stddef.h>
#include <string.h>

int bank_pc_module_init(bank_pc_module_t *m, const bank_pc_config_t *cfg,
                        const fsw_core_config_t *core)
{
    if (m == NULL || cfg == NULL || core == NULL || bank_pc_config_check(cfg, core) >= 0) {
        return -1;
    }
    memset(m, 0, sizeof *m);
    m->cfg = *cfg;
    bool pseudo = cfg->osmode >= 0;
    bank_controller_config_t c;
    c.mode = pseudo ? FSW_CONTROLLER_PSEUDO : FSW_CONTROLLER_PERFECT;
    c.frame_s = (double)core->frame_period_ns * 1.0e-9;
    c.substeps = pseudo ? (uint32_t)(core->frame_period_ns / cfg->dt_ns) : 1u;
    c.dt_s = pseudo ? (double)cfg->dt_ns * 1.0e-9 : c.frame_s;
    c.max_accel_radps2 = cfg->maxaccel_radps2;
    c.max_rate_radps = cfg->maxrate_radps;
    c.osmode = pseudo ? (fsw_ctrl_osmode_t)cfg->osmode : FSW_CTRL_OS_NORMAL;
    c.idir = cfg->idir;
    return bank_controller_init(&m->ctrl, &c);
}

void bank_pc_module_reset(bank_pc_module_t *m)
{
    bank_controller_config_t c = m->ctrl.cfg;
    (void)bank_controller_init(&m->ctrl, &c); /* accepted once: cannot fail now */
}

void bank_pc_module_step(bank_pc_module_t *m, const fsw_control_in_t *in, fsw_control_out_t *out)
{
    if (in->frame == 0u && m->ctrl.cfg.mode == FSW_CONTROLLER_PSEUDO) {
        /* the vehicle is flown to the first command before the run starts */
        bank_controller_reset(&m->ctrl, in->bank_cmd_rad);
    }
    bank_controller_step(&m->ctrl, in->bank_cmd_rad);
    out->bank_rad = m->ctrl.bank_rad;
    out->bank_rate_radps = m->ctrl.bank_rate_radps;
    out->bank_cmd_rad = m->ctrl.bank_cmd_rad;
}

int32_t bank_pc_config_check(const bank_pc_config_t *cfg, const fsw_core_config_t *core)
{
    int64_t frame = core->frame_period_ns;
    bool divides = cfg->dt_ns > 0 && cfg->dt_ns <= frame && frame % cfg->dt_ns == 0 &&
                   frame / cfg->dt_ns <= (int64_t)FSW_CTRL_SUBSTEPS_MAX;
    return cfg->osmode < 0 || divides ? -1 : (int32_t)BANK_PC_F_DT_NS;
}
