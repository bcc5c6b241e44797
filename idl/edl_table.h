/* SPDX-License-Identifier: Apache-2.0
 *
 * The FSW configuration table image (docs/icd.md, the tables in docs/generated/icd-blocks.md):
 *   u32 magic "EDLC", u32 format version, u32 image length, u32 block count,
 *   blocks: u16 module id, u16 block version, u32 payload length, the fields,
 *   u32 CRC-32 (IEEE 802.3) of every byte before it,
 * all little-endian. The core block comes first, then at most one block per slot; only the
 * modules in use travel. Encoding, decoding and the range checks walk the generated block
 * descriptors (edl_desc.h), so each field is described once. Embedded-safe: no heap, no stdio.
 * The modules' own cross-field checks run in the FSW partition (fsw_table_check).
 */
#ifndef EDL_TABLE_H
#define EDL_TABLE_H

#include <stddef.h>
#include <stdint.h>

#include "edl_blocks.h"

/* TableAck.status (docs/icd.md). 0-5 keep the meaning they had in format versions 1-7. */
typedef enum {
    FSW_TABLE_OK = 0,
    FSW_TABLE_E_SIZE = 1,          /* image too short, too long, or its length field disagrees */
    FSW_TABLE_E_MAGIC = 2,         /* not an FSW configuration table */
    FSW_TABLE_E_VERSION = 3,       /* table format version this build does not know */
    FSW_TABLE_E_CRC = 4,           /* CRC-32 mismatch */
    FSW_TABLE_E_RANGE = 5,         /* a field outside its range (block_id, field) */
    FSW_TABLE_E_BLOCK_UNKNOWN = 6, /* a module this build does not have (block_id) */
    FSW_TABLE_E_BLOCK_VERSION = 7, /* a block version this build does not know (block_id) */
    FSW_TABLE_E_BLOCK_SIZE = 8,    /* a block's payload length is not its layout's (block_id) */
    FSW_TABLE_E_LAYOUT = 9,        /* no core block first, two blocks for one slot, or a count
                                      that disagrees with the blocks */
    FSW_TABLE_E_CHECK = 10,        /* a module's own check refused a field (block_id, field) */
    FSW_TABLE_E_START = 11,        /* the partition could not start on the table */
    FSW_TABLE_E_CONFIGURED = 12    /* another table after one was accepted (one per run) */
} fsw_table_code_t;

/* A verdict with its details: what TableAck carries. */
typedef struct {
    uint32_t code;             /* fsw_table_code_t */
    uint32_t block_id;         /* the block concerned (0: the core block, or none) */
    uint32_t version_found;    /* E_VERSION / E_BLOCK_VERSION: the version in the image */
    uint32_t version_expected; /* ... and the one this build knows */
    int32_t field;             /* E_RANGE / E_CHECK: field index in the block, else -1 */
} fsw_table_status_t;

/* Encodes t (the core block, then the slots in use) into image; returns the length, or 0 if
 * cap is too small or a slot names a module this build does not have. */
size_t fsw_table_encode(const fsw_table_t *t, uint8_t *image, size_t cap);

/* Decodes and checks an image: size, magic, format version, length, CRC, block layout and
 * versions, then every field's range. On failure *t is unspecified. */
fsw_table_status_t fsw_table_decode(const uint8_t *image, size_t len, fsw_table_t *t);

/* 1 when field k of block is valid: every element in use (arrays with a count field: the first
 * count rows) finite and in range, and the value within its >= / <= fields. */
int fsw_field_valid(const edl_block_t *block, const void *config, uint16_t k);

/* Element i of field f in config, as a double (integers converted exactly up to 2^53). */
double fsw_field_element(const void *config, const edl_field_t *f, uint16_t i);

/* Stores v as element i of field f in config, converted to the field's type (i64 rounded to
 * nearest, other integers truncated; the caller has range-checked v). */
void fsw_field_store(void *config, const edl_field_t *f, uint16_t i, double v);

/* The field ranges (with their >= / <= links and array counts) of one block. */
fsw_table_status_t fsw_block_validate(const edl_block_t *block, const void *config);

/* The range checks of the core block and of every slot in use. */
fsw_table_status_t fsw_table_validate(const fsw_table_t *t);

/* The descriptor of a module's block (EDL_MODULE_CORE for the core block), or NULL. */
const edl_block_t *fsw_block_find(uint16_t id);

/* The configuration of slot in t (the union member of the module in use). */
const void *fsw_table_slot_config(const fsw_table_t *t, edl_slot_t slot);
void *fsw_table_slot_config_mut(fsw_table_t *t, edl_slot_t slot);

/* CRC-32 stored in an encoded image (its last four bytes); 0 for a too-short image. */
uint32_t fsw_table_image_crc(const uint8_t *image, size_t len);

/* A table's identity in the handshake (Hello, TableLoad, TableAck.table_crc): the CRC-32 of
 * every byte before the trailing CRC, which for an intact image equals its stored CRC. (The
 * CRC-32 of a whole image, trailer included, would be the same residue 0x2144DF1C for every
 * intact image, so it could not tell two tables apart.) 0 for an image shorter than a CRC. */
uint32_t fsw_table_body_crc(const uint8_t *image, size_t len);

/* A status with no details. */
fsw_table_status_t fsw_table_status(fsw_table_code_t code);

const char *fsw_table_strerror(uint32_t code);

#endif
