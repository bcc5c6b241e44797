/* SPDX-License-Identifier: Apache-2.0
 *
 * FSW configuration table codec and range checks (see edl_table.h). Every loop is bounded by
 * a descriptor's length or by FSW_TABLE_BLOCKS_MAX. Embedded-safe: no heap, no stdio.
 */
#include "edl_table.h"

#include <math.h>
#include <string.h>

#include "byte_codec.h"
#include "crc32.h"

fsw_table_status_t fsw_table_status(fsw_table_code_t code)
{
    fsw_table_status_t s = {(uint32_t)code, 0u, 0u, 0u, -1};
    return s;
}

static fsw_table_status_t block_status(fsw_table_code_t code, uint16_t id, int32_t field)
{
    fsw_table_status_t s = fsw_table_status(code);
    s.block_id = id;
    s.field = field;
    return s;
}

const edl_block_t *fsw_block_find(uint16_t id)
{
    for (uint16_t i = 0u; i < EDL_N_BLOCKS; i++) {
        if (EDL_BLOCKS[i].id == id) {
            return &EDL_BLOCKS[i];
        }
    }
    return NULL;
}

const void *fsw_table_slot_config(const fsw_table_t *t, edl_slot_t slot)
{
    return (const uint8_t *)t + EDL_SLOT_OFFSET[slot];
}

void *fsw_table_slot_config_mut(fsw_table_t *t, edl_slot_t slot)
{
    return (uint8_t *)t + EDL_SLOT_OFFSET[slot];
}

/* ---- one element of a field, read or written as a double ---- */

typedef union {
    uint8_t u8;
    uint32_t u32;
    int32_t i32;
    int64_t i64;
    float f32;
    double f64;
} field_bits_t;

double fsw_field_element(const void *config, const edl_field_t *f, uint16_t i)
{
    uint32_t size = edl_type_bytes(f->type);
    field_bits_t v;
    memcpy(&v, (const uint8_t *)config + f->offset + (size_t)size * i, size);
    switch (f->type) {
    case EDL_T_U8:
        return (double)v.u8;
    case EDL_T_U32:
        return (double)v.u32;
    case EDL_T_I32:
        return (double)v.i32;
    case EDL_T_I64:
        return (double)v.i64;
    case EDL_T_F32:
        return (double)v.f32;
    default:
        return v.f64;
    }
}

void fsw_field_store(void *config, const edl_field_t *f, uint16_t i, double v)
{
    uint32_t size = edl_type_bytes(f->type);
    field_bits_t x;
    switch (f->type) {
    case EDL_T_U8:
        x.u8 = (uint8_t)v;
        break;
    case EDL_T_U32:
        x.u32 = (uint32_t)v;
        break;
    case EDL_T_I32:
        x.i32 = (int32_t)v;
        break;
    case EDL_T_I64:
        x.i64 = (int64_t)round(v);
        break;
    case EDL_T_F32:
        x.f32 = (float)v;
        break;
    default:
        x.f64 = v;
        break;
    }
    memcpy((uint8_t *)config + f->offset + (size_t)size * i, &x, size);
}

static int in_range(double v, const edl_field_t *f)
{
    int lo_ok = (f->flags & EDL_F_LO_OPEN) != 0u ? v > f->lo : v >= f->lo;
    int hi_ok = (f->flags & EDL_F_HI_OPEN) != 0u ? v < f->hi : v <= f->hi;
    if (!(isfinite(v) && lo_ok && hi_ok)) {
        return 0;
    }
    double bit = v - (double)f->enum_lo; /* in [0, 31] once within the range */
    return f->enum_mask == 0u || (bit == floor(bit) && bit >= 0.0 && bit < 32.0 &&
                                  (f->enum_mask & (1u << (uint32_t)bit)) != 0u);
}

int fsw_field_valid(const edl_block_t *b, const void *config, uint16_t k)
{
    const edl_field_t *f = &b->fields[k];
    uint16_t n = f->count;
    if (f->count_field >= 0) {
        double used = fsw_field_element(config, &b->fields[f->count_field], 0u);
        if (!(used >= 0.0 && used <= (double)f->count)) {
            return 0;
        }
        n = (uint16_t)used;
    }
    for (uint16_t i = 0u; i < n; i++) {
        if (!in_range(fsw_field_element(config, f, i), f)) {
            return 0;
        }
    }
    double v = fsw_field_element(config, f, 0u);
    int ge_ok = f->ge_field < 0 || v >= fsw_field_element(config, &b->fields[f->ge_field], 0u);
    int le_ok = f->le_field < 0 || v <= fsw_field_element(config, &b->fields[f->le_field], 0u);
    return ge_ok && le_ok;
}

fsw_table_status_t fsw_block_validate(const edl_block_t *block, const void *config)
{
    for (uint16_t k = 0u; k < block->n_fields; k++) {
        if (!fsw_field_valid(block, config, k)) {
            return block_status(FSW_TABLE_E_RANGE, block->id, (int32_t)k);
        }
    }
    return fsw_table_status(FSW_TABLE_OK);
}

fsw_table_status_t fsw_table_validate(const fsw_table_t *t)
{
    fsw_table_status_t s = fsw_block_validate(&EDL_BLOCKS[0], &t->core);
    for (uint32_t slot = 0u; s.code == FSW_TABLE_OK && slot < EDL_SLOT_COUNT; slot++) {
        if (t->module[slot] == 0u) {
            continue;
        }
        const edl_block_t *b = fsw_block_find(t->module[slot]);
        s = b == NULL || b->slot != slot
                ? block_status(FSW_TABLE_E_BLOCK_UNKNOWN, t->module[slot], -1)
                : fsw_block_validate(b, fsw_table_slot_config(t, (edl_slot_t)slot));
    }
    return s;
}

/* ---- encoding ---- */

static void put_element(byte_writer_t *w, const uint8_t *p, uint8_t type)
{
    uint64_t u64;
    uint32_t u32;
    switch (type) {
    case EDL_T_U8:
        byte_put_u8(w, *p);
        break;
    case EDL_T_I64:
    case EDL_T_F64:
        memcpy(&u64, p, sizeof u64); /* the 8 bytes, bit-exact */
        byte_put_u64(w, u64);
        break;
    default:
        memcpy(&u32, p, sizeof u32);
        byte_put_u32(w, u32);
        break;
    }
}

static void put_block(byte_writer_t *w, const edl_block_t *b, const void *config)
{
    byte_put_u16(w, b->id);
    byte_put_u16(w, b->version);
    byte_put_u32(w, b->wire_bytes);
    for (uint16_t k = 0u; k < b->n_fields; k++) {
        const edl_field_t *f = &b->fields[k];
        uint32_t size = edl_type_bytes(f->type);
        for (uint16_t i = 0u; i < f->count; i++) {
            put_element(w, (const uint8_t *)config + f->offset + (size_t)size * i, f->type);
        }
    }
}

size_t fsw_table_encode(const fsw_table_t *t, uint8_t *image, size_t cap)
{
    if (t == NULL || image == NULL) {
        return 0u;
    }
    const edl_block_t *blocks[FSW_TABLE_BLOCKS_MAX];
    const void *configs[FSW_TABLE_BLOCKS_MAX];
    uint32_t n = 0u;
    blocks[n] = &EDL_BLOCKS[0];
    configs[n++] = &t->core;
    for (uint32_t slot = 0u; slot < EDL_SLOT_COUNT; slot++) {
        if (t->module[slot] != 0u) {
            blocks[n] = fsw_block_find(t->module[slot]);
            configs[n] = fsw_table_slot_config(t, (edl_slot_t)slot);
            if (blocks[n] == NULL || blocks[n]->slot != slot) {
                return 0u;
            }
            n++;
        }
    }
    byte_writer_t w = byte_writer(image, cap);
    byte_put_u32(&w, FSW_TABLE_MAGIC);
    byte_put_u32(&w, FSW_TABLE_FORMAT_VERSION);
    byte_put_u32(&w, 0u); /* length, patched below */
    byte_put_u32(&w, n);
    for (uint32_t i = 0u; i < n; i++) {
        put_block(&w, blocks[i], configs[i]);
    }
    size_t len = w.pos + FSW_TABLE_CRC_BYTES;
    if (w.overflow != 0 || len > cap) {
        return 0u;
    }
    byte_writer_t at = byte_writer(image + 8u, 4u);
    byte_put_u32(&at, (uint32_t)len);
    byte_put_u32(&w, crc32_compute(image, w.pos));
    return len;
}

/* ---- decoding ---- */

static void get_element(byte_reader_t *r, uint8_t *p, uint8_t type)
{
    uint64_t u64;
    uint32_t u32;
    switch (type) {
    case EDL_T_U8:
        *p = byte_get_u8(r);
        break;
    case EDL_T_I64:
    case EDL_T_F64:
        u64 = byte_get_u64(r);
        memcpy(p, &u64, sizeof u64);
        break;
    default:
        u32 = byte_get_u32(r);
        memcpy(p, &u32, sizeof u32);
        break;
    }
}

static void get_fields(byte_reader_t *r, const edl_block_t *b, void *config)
{
    memset(config, 0, b->struct_bytes);
    for (uint16_t k = 0u; k < b->n_fields; k++) {
        const edl_field_t *f = &b->fields[k];
        uint32_t size = edl_type_bytes(f->type);
        for (uint16_t i = 0u; i < f->count; i++) {
            get_element(r, (uint8_t *)config + f->offset + (size_t)size * i, f->type);
        }
    }
}

/* Where block b's fields go in t; NULL when the layout forbids it there (core not first, a
 * slot given twice). */
static void *block_storage(fsw_table_t *t, const edl_block_t *b, uint32_t index)
{
    if (index == 0u || b->slot >= EDL_SLOT_COUNT) {
        return index == 0u && b->slot >= EDL_SLOT_COUNT ? (void *)&t->core : NULL;
    }
    if (t->module[b->slot] != 0u) {
        return NULL;
    }
    t->module[b->slot] = b->id;
    return fsw_table_slot_config_mut(t, (edl_slot_t)b->slot);
}

static fsw_table_status_t get_block(byte_reader_t *r, fsw_table_t *t, uint32_t index)
{
    uint16_t id = byte_get_u16(r);
    uint16_t version = byte_get_u16(r);
    uint32_t bytes = byte_get_u32(r);
    const edl_block_t *b = fsw_block_find(id);
    if (r->overflow != 0) {
        return fsw_table_status(FSW_TABLE_E_SIZE);
    }
    if (b == NULL) {
        return block_status(FSW_TABLE_E_BLOCK_UNKNOWN, id, -1);
    }
    if (version != b->version) {
        fsw_table_status_t s = block_status(FSW_TABLE_E_BLOCK_VERSION, id, -1);
        s.version_found = version;
        s.version_expected = b->version;
        return s;
    }
    if (bytes != b->wire_bytes) {
        return block_status(FSW_TABLE_E_BLOCK_SIZE, id, -1);
    }
    void *config = block_storage(t, b, index);
    if (config == NULL) {
        return block_status(FSW_TABLE_E_LAYOUT, id, -1);
    }
    get_fields(r, b, config);
    return r->overflow != 0 ? fsw_table_status(FSW_TABLE_E_SIZE) : fsw_block_validate(b, config);
}

/* Magic, format version and length; the block count is read for after the CRC. */
static fsw_table_status_t check_header(byte_reader_t *r, size_t len, uint32_t *blocks)
{
    if (byte_get_u32(r) != FSW_TABLE_MAGIC) {
        return fsw_table_status(FSW_TABLE_E_MAGIC);
    }
    uint32_t version = byte_get_u32(r);
    if (version != FSW_TABLE_FORMAT_VERSION) {
        fsw_table_status_t s = fsw_table_status(FSW_TABLE_E_VERSION);
        s.version_found = version;
        s.version_expected = FSW_TABLE_FORMAT_VERSION;
        return s;
    }
    if (byte_get_u32(r) != (uint32_t)len) {
        return fsw_table_status(FSW_TABLE_E_SIZE);
    }
    *blocks = byte_get_u32(r);
    return fsw_table_status(FSW_TABLE_OK);
}

fsw_table_status_t fsw_table_decode(const uint8_t *image, size_t len, fsw_table_t *t)
{
    if (image == NULL || t == NULL || len < FSW_TABLE_HEADER_BYTES + FSW_TABLE_CRC_BYTES ||
        len > FSW_TABLE_IMAGE_MAX) {
        return fsw_table_status(FSW_TABLE_E_SIZE);
    }
    memset(t, 0, sizeof *t);
    byte_reader_t r = byte_reader(image, len - FSW_TABLE_CRC_BYTES);
    uint32_t blocks = 0u;
    fsw_table_status_t s = check_header(&r, len, &blocks);
    if (s.code == FSW_TABLE_OK &&
        fsw_table_body_crc(image, len) != fsw_table_image_crc(image, len)) {
        s = fsw_table_status(FSW_TABLE_E_CRC);
    }
    if (s.code == FSW_TABLE_OK && (blocks < 1u || blocks > FSW_TABLE_BLOCKS_MAX)) {
        s = fsw_table_status(FSW_TABLE_E_LAYOUT);
    }
    for (uint32_t i = 0u; s.code == FSW_TABLE_OK && i < blocks; i++) {
        s = get_block(&r, t, i);
    }
    if (s.code == FSW_TABLE_OK && r.pos != len - FSW_TABLE_CRC_BYTES) {
        s = fsw_table_status(FSW_TABLE_E_SIZE);
    }
    return s;
}

uint32_t fsw_table_image_crc(const uint8_t *image, size_t len)
{
    if (image == NULL || len < FSW_TABLE_HEADER_BYTES + FSW_TABLE_CRC_BYTES) {
        return 0u;
    }
    byte_reader_t c = byte_reader(image + len - FSW_TABLE_CRC_BYTES, 4u);
    return byte_get_u32(&c);
}

uint32_t fsw_table_body_crc(const uint8_t *image, size_t len)
{
    return image == NULL || len < FSW_TABLE_CRC_BYTES
               ? 0u
               : crc32_compute(image, len - FSW_TABLE_CRC_BYTES);
}

const char *fsw_table_strerror(uint32_t code)
{
    static const char *const text[] = {
        "accepted",
        "table image has the wrong length",
        "not an FSW configuration table (bad magic)",
        "FSW table format version not supported by this build",
        "FSW table CRC-32 mismatch",
        "FSW table value out of range",
        "FSW table block of a module this build does not have",
        "FSW table block version not supported by this build",
        "FSW table block of the wrong length",
        "FSW table blocks out of order (core first, one block per slot)",
        "FSW table refused by its module's configuration check",
        "the FSW partition could not start on the table",
        "the FSW already runs on another table (one table per run)",
    };
    return code < sizeof text / sizeof text[0] ? text[code] : "unknown FSW table status";
}
