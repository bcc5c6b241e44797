/* SPDX-License-Identifier: Apache-2.0
 *
 * Codec and range checks of the NPC block of the FSW configuration table (report §5.2.2,
 * Tables 5.2.2.1-5.2.2.2). Called from fsw_config.c only; in its own file so the NPC fields
 * stay one separate block at the end of the image.
 */
#ifndef EDL_FSW_CONFIG_NPC_H
#define EDL_FSW_CONFIG_NPC_H

#include "byte_codec.h"
#include "fsw_config.h"

void fsw_config_npc_encode(byte_writer_t *c, const fsw_npc_config_t *n);
void fsw_config_npc_decode(byte_reader_t *c, fsw_npc_config_t *n);
/* 1 when valid (or when NPC is not the guidance mode: then the block is not checked). */
int fsw_config_npc_valid(const fsw_config_t *cfg);

#endif
