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

#define CONFIG_HEADER_BYTES 12u
#define CONFIG_CRC_BYTES    4u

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

fsw_config_status_t fsw_config_validate(const fsw_config_t *cfg)
{
    const double pi = 3.14159265358979323846;
    int ok = cfg->frame_period_ns > 0 && cfg->frame_period_ns <= 1000000000 &&
             cfg->telemetry_divisor >= 1u && cfg->guidance_divisor >= 1u &&
             cfg->guidance_mode <= (uint32_t)FSW_GUIDANCE_CONSTANT_BANK &&
             cfg->controller_mode == (uint32_t)FSW_CONTROLLER_PERFECT &&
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
