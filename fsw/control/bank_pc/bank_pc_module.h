/* SPDX-License-Identifier: Apache-2.0
 *
 * The bank pseudo-controller (report §5.4.1) as the module of the control slot
 * (fsw/core/fsw_module.h): the second-order bank dynamics of fsw/control/bank_controller.h
 * at CTRL_DT. On the first frame the vehicle is taken to be flying the first command already
 * (the run starts at rest on it). CTRL_OSMODE -1 flies the perfect controller.
 */
#ifndef EDL_BANK_PC_MODULE_H
#define EDL_BANK_PC_MODULE_H

#include "bank_controller.h"
#include "fsw_module.h"

typedef struct {
    bank_pc_config_t cfg;
    bank_controller_state_t ctrl;
} bank_pc_module_t;

int bank_pc_module_init(bank_pc_module_t *m, const bank_pc_config_t *cfg,
                        const fsw_core_config_t *core);
void bank_pc_module_reset(bank_pc_module_t *m);
void bank_pc_module_step(bank_pc_module_t *m, const fsw_control_in_t *in, fsw_control_out_t *out);
/* CTRL_DT divides the base frame into at most FSW_CTRL_SUBSTEPS_MAX steps. */
int32_t bank_pc_config_check(const bank_pc_config_t *cfg, const fsw_core_config_t *core);

#endif
