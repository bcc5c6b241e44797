/* SPDX-License-Identifier: Apache-2.0
 *
 * Host-side construction of the NPC block of the FSW table (report §5.2.2): scenario keys,
 * planet constants copied from the plant's planet, and the FSW-side aero and atmosphere
 * tables sampled from the plant's models at setup (see plant_setup_npc.c). The FSW never
 * calls the plant: it only gets these samples.
 */
#ifndef EDL_PLANT_SETUP_NPC_H
#define EDL_PLANT_SETUP_NPC_H

#include <stddef.h>

#include "plant_setup.h"

/* Fills ps->fsw_config.npc from the scenario and the plant's models. */
void plant_setup_npc(plant_setup_t *ps);

#endif
