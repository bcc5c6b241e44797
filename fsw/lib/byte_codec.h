/* SPDX-License-Identifier: Apache-2.0
 *
 * Byte codec: explicit little-endian encoding of fixed-width integers and IEEE-754 doubles.
 * Used by the FSW configuration table and the bus message codecs, so that every transport
 * carries the exact bits (docs/design.md §3: full doubles, never rounded). Embedded-safe.
 */
#ifndef EDL_BYTE_CODEC_H
#define EDL_BYTE_CODEC_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

/* Cursors over caller-owned buffers, one for writing and one for reading. Any access past cap
 * sets overflow and does nothing, so a codec runs to the end and checks one flag (Power of
 * Ten rule 7). */
typedef struct {
    uint8_t *buf;
    size_t cap;
    size_t pos;
    int overflow;
} byte_writer_t;

typedef struct {
    const uint8_t *buf;
    size_t cap;
    size_t pos;
    int overflow;
} byte_reader_t;

static inline byte_writer_t byte_writer(uint8_t *buf, size_t cap)
{
    byte_writer_t c = {buf, cap, 0u, 0};
    return c;
}

static inline byte_reader_t byte_reader(const uint8_t *buf, size_t len)
{
    byte_reader_t c = {buf, len, 0u, 0};
    return c;
}

/* Claims n bytes at *pos of a cap-byte buffer; 0 (and overflow set) if they are not there. */
static inline int byte_claim(size_t *pos, size_t cap, int *overflow, size_t n)
{
    if (*overflow != 0 || n > cap - *pos) {
        *overflow = 1;
        return 0;
    }
    return 1;
}

static inline void byte_put_u64(byte_writer_t *c, uint64_t v)
{
    if (byte_claim(&c->pos, c->cap, &c->overflow, 8u) != 0) {
        for (size_t i = 0u; i < 8u; i++) {
            c->buf[c->pos + i] = (uint8_t)(v >> (8u * i));
        }
        c->pos += 8u;
    }
}

static inline uint64_t byte_get_u64(byte_reader_t *c)
{
    uint64_t v = 0u;
    if (byte_claim(&c->pos, c->cap, &c->overflow, 8u) != 0) {
        for (size_t i = 0u; i < 8u; i++) {
            v |= (uint64_t)c->buf[c->pos + i] << (8u * i);
        }
        c->pos += 8u;
    }
    return v;
}

static inline void byte_put_u32(byte_writer_t *c, uint32_t v)
{
    if (byte_claim(&c->pos, c->cap, &c->overflow, 4u) != 0) {
        for (size_t i = 0u; i < 4u; i++) {
            c->buf[c->pos + i] = (uint8_t)(v >> (8u * i));
        }
        c->pos += 4u;
    }
}

static inline uint32_t byte_get_u32(byte_reader_t *c)
{
    uint32_t v = 0u;
    if (byte_claim(&c->pos, c->cap, &c->overflow, 4u) != 0) {
        for (size_t i = 0u; i < 4u; i++) {
            v |= (uint32_t)c->buf[c->pos + i] << (8u * i);
        }
        c->pos += 4u;
    }
    return v;
}

static inline void byte_put_u16(byte_writer_t *c, uint16_t v)
{
    if (byte_claim(&c->pos, c->cap, &c->overflow, 2u) != 0) {
        c->buf[c->pos] = (uint8_t)v;
        c->buf[c->pos + 1u] = (uint8_t)(v >> 8u);
        c->pos += 2u;
    }
}

static inline uint16_t byte_get_u16(byte_reader_t *c)
{
    uint16_t v = 0u;
    if (byte_claim(&c->pos, c->cap, &c->overflow, 2u) != 0) {
        v = (uint16_t)(c->buf[c->pos] | (uint16_t)(c->buf[c->pos + 1u] << 8u));
        c->pos += 2u;
    }
    return v;
}

static inline void byte_put_u8(byte_writer_t *c, uint8_t v)
{
    if (byte_claim(&c->pos, c->cap, &c->overflow, 1u) != 0) {
        c->buf[c->pos] = v;
        c->pos += 1u;
    }
}

static inline uint8_t byte_get_u8(byte_reader_t *c)
{
    uint8_t v = 0u;
    if (byte_claim(&c->pos, c->cap, &c->overflow, 1u) != 0) {
        v = c->buf[c->pos];
        c->pos += 1u;
    }
    return v;
}

static inline void byte_put_i64(byte_writer_t *c, int64_t v)
{
    byte_put_u64(c, (uint64_t)v);
}

static inline int64_t byte_get_i64(byte_reader_t *c)
{
    return (int64_t)byte_get_u64(c);
}

static inline void byte_put_f64(byte_writer_t *c, double v)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    byte_put_u64(c, bits);
}

static inline double byte_get_f64(byte_reader_t *c)
{
    uint64_t bits = byte_get_u64(c);
    double v;
    memcpy(&v, &bits, sizeof v);
    return v;
}

static inline void byte_put_f64v(byte_writer_t *c, const double *v, size_t n)
{
    for (size_t i = 0u; i < n; i++) {
        byte_put_f64(c, v[i]);
    }
}

static inline void byte_get_f64v(byte_reader_t *c, double *v, size_t n)
{
    for (size_t i = 0u; i < n; i++) {
        v[i] = byte_get_f64(c);
    }
}

/* IEEE-754 single precision (table samples whose source data have < 7 significant digits). */
static inline void byte_put_f32(byte_writer_t *c, float v)
{
    uint32_t bits;
    memcpy(&bits, &v, sizeof bits);
    byte_put_u32(c, bits);
}

static inline float byte_get_f32(byte_reader_t *c)
{
    uint32_t bits = byte_get_u32(c);
    float v;
    memcpy(&v, &bits, sizeof v);
    return v;
}

#endif
