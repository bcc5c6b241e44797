/* SPDX-License-Identifier: Apache-2.0
 * test_fsw_config.c - cmocka tests of fsw/core/fsw_config: the FSW table codec and checks.
 * Layout under test (fsw_config.c header): u32 magic "EDLC", u32 version, u32 length, the
 * body fields in declaration order (72 bytes), u32 CRC-32 of everything before it.
 * CRC-32/ISO-HDLC check value 0xCBF43926 from Williams (1993) and the CRC RevEng catalogue.
 * Mars ellipsoid and rotation rate: IAU WGCCRE 2015 (3396.19 km, 3376.20 km, 350.891983
 * deg/day = 7.088218e-5 rad/s); g0 = 9.80665 m/s^2 (CGPM 1901).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "crc32.h"
#include "fsw_config.h"

#define PI 3.14159265358979323846

/* 12 header bytes + body + 4 CRC bytes. Body: core i64 + 3 u32 + 2 f64 + u32 + 4 f64 (72);
 * use_trim u32 (4); pseudo-controller i64 + 2 f64 + 2 u32 (32); theoretical 16 f64 + 5 u32
 * (148); gravity turn 9 f64 + 5 u32 (92). */
#define IMAGE_BYTES 1372u /* 364 + the HYPAS block (160) + the NPC block (848) */

static fsw_config_t mars_config(void)
{
    fsw_config_t c;
    memset(&c, 0, sizeof c);
    c.frame_period_ns = 20000000; /* 50 Hz */
    c.telemetry_divisor = 5u;
    c.guidance_mode = (uint32_t)FSW_GUIDANCE_CONSTANT_BANK;
    c.guidance_divisor = 2u;
    c.bank_cmd_rad = -1.0 / 3.0; /* not representable in few bits: any rounding shows */
    c.alpha_cmd_rad = nextafter(0.2, 1.0);
    c.controller_mode = (uint32_t)FSW_CONTROLLER_PERFECT;
    c.eq_radius_m = 3396190.0;
    c.polar_radius_m = 3376200.0;
    c.omega_radps = 7.088218e-5;
    c.g0_mps2 = 9.80665;
    c.use_trim = 1u;
    return c;
}

static int same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static size_t encode_ok(const fsw_config_t *c, uint8_t *image, size_t cap)
{
    size_t len = fsw_config_encode(c, image, cap);
    assert_int_equal(len, IMAGE_BYTES);
    return len;
}

static uint32_t get_u32_le(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static void put_u32_le(uint8_t *p, uint32_t v)
{
    for (int i = 0; i < 4; i++) {
        p[i] = (uint8_t)(v >> (8 * i));
    }
}

/* Rewrites the trailing CRC so that a deliberately edited image is otherwise consistent. */
static void reseal(uint8_t *image, size_t len)
{
    put_u32_le(image + len - 4u, crc32_compute(image, len - 4u));
}

static void test_crc32_check_value(void **state)
{
    (void)state;
    assert_int_equal(crc32_compute("123456789", 9u), 0xCBF43926u);
}

static void test_round_trip_bit_exact(void **state)
{
    (void)state;
    fsw_config_t in = mars_config();
    uint8_t image[FSW_CONFIG_IMAGE_MAX];
    size_t len = encode_ok(&in, image, sizeof image);
    /* Header fields, little-endian: "EDLC", version 1, the image length itself. */
    assert_memory_equal(image, "EDLC", 4u);
    assert_int_equal(get_u32_le(image + 4), FSW_CONFIG_VERSION);
    assert_int_equal(get_u32_le(image + 8), len);
    fsw_config_t out;
    memset(&out, 0x5A, sizeof out);
    assert_int_equal(fsw_config_decode(image, len, &out), FSW_CONFIG_OK);
    assert_int_equal(out.frame_period_ns, in.frame_period_ns);
    assert_int_equal(out.telemetry_divisor, in.telemetry_divisor);
    assert_int_equal(out.guidance_mode, in.guidance_mode);
    assert_int_equal(out.guidance_divisor, in.guidance_divisor);
    assert_int_equal(out.controller_mode, in.controller_mode);
    /* Doubles must come back with the identical bit pattern (DESIGN §3: never rounded). */
    assert_true(same_bits(out.bank_cmd_rad, in.bank_cmd_rad));
    assert_true(same_bits(out.alpha_cmd_rad, in.alpha_cmd_rad));
    assert_true(same_bits(out.eq_radius_m, in.eq_radius_m));
    assert_true(same_bits(out.polar_radius_m, in.polar_radius_m));
    assert_true(same_bits(out.omega_radps, in.omega_radps));
    assert_true(same_bits(out.g0_mps2, in.g0_mps2));
    assert_int_equal(out.use_trim, in.use_trim);
}

static void test_negative_zero_survives(void **state)
{
    (void)state;
    fsw_config_t in = mars_config();
    in.bank_cmd_rad = -0.0; /* equal to +0.0 by ==, so only a bit comparison can tell */
    uint8_t image[FSW_CONFIG_IMAGE_MAX];
    size_t len = encode_ok(&in, image, sizeof image);
    fsw_config_t out;
    assert_int_equal(fsw_config_decode(image, len, &out), FSW_CONFIG_OK);
    assert_true(same_bits(out.bank_cmd_rad, -0.0));
    assert_false(same_bits(out.bank_cmd_rad, 0.0));
}

static void test_image_crc_is_crc_of_prefix(void **state)
{
    (void)state;
    fsw_config_t in = mars_config();
    uint8_t image[FSW_CONFIG_IMAGE_MAX];
    size_t len = encode_ok(&in, image, sizeof image);
    uint32_t crc = crc32_compute(image, len - 4u);
    assert_int_equal(fsw_config_image_crc(image, len), crc);
    assert_int_equal(get_u32_le(image + len - 4u), crc);    /* stored little-endian */
    assert_int_equal(fsw_config_image_crc(image, 15u), 0u); /* shorter than header + CRC */
}

/* Every single-byte change must be caught: CRC-32 detects all error bursts of <= 32 bits, so
 * the only acceptable answers are the header checks (which run first) or the CRC check. */
static fsw_config_status_t expected_for_byte(size_t i)
{
    if (i < 4u) {
        return FSW_CONFIG_E_MAGIC;
    }
    if (i < 8u) {
        return FSW_CONFIG_E_VERSION;
    }
    if (i < 12u) {
        return FSW_CONFIG_E_SIZE;
    }
    return FSW_CONFIG_E_CRC;
}

static void test_every_byte_flip_detected(void **state)
{
    (void)state;
    static const uint8_t masks[] = {0x01u, 0x80u, 0xFFu, 0x5Au};
    fsw_config_t in = mars_config();
    uint8_t image[FSW_CONFIG_IMAGE_MAX];
    size_t len = encode_ok(&in, image, sizeof image);
    for (size_t i = 0u; i < len; i++) {
        for (size_t m = 0u; m < sizeof masks; m++) {
            uint8_t bad[FSW_CONFIG_IMAGE_MAX];
            memcpy(bad, image, len);
            bad[i] ^= masks[m];
            fsw_config_t out;
            fsw_config_status_t st = fsw_config_decode(bad, len, &out);
            if (st != expected_for_byte(i)) {
                fail_msg("byte %zu ^ 0x%02x: status %d, expected %d", i, masks[m], (int)st,
                         (int)expected_for_byte(i));
            }
        }
    }
}

static void test_wrong_version(void **state)
{
    (void)state;
    fsw_config_t in = mars_config();
    uint8_t image[FSW_CONFIG_IMAGE_MAX];
    size_t len = encode_ok(&in, image, sizeof image);
    put_u32_le(image + 4, FSW_CONFIG_VERSION + 1u);
    reseal(image, len); /* a well-formed table of a newer version */
    fsw_config_t out;
    assert_int_equal(fsw_config_decode(image, len, &out), FSW_CONFIG_E_VERSION);
    put_u32_le(image + 4, 0u);
    reseal(image, len);
    assert_int_equal(fsw_config_decode(image, len, &out), FSW_CONFIG_E_VERSION);
}

static void test_truncated_and_oversized(void **state)
{
    (void)state;
    fsw_config_t in = mars_config();
    uint8_t image[FSW_CONFIG_IMAGE_MAX + 8u];
    memset(image, 0, sizeof image);
    size_t len = encode_ok(&in, image, sizeof image);
    fsw_config_t out;
    assert_int_equal(fsw_config_decode(image, 0u, &out), FSW_CONFIG_E_SIZE);
    assert_int_equal(fsw_config_decode(image, 15u, &out), FSW_CONFIG_E_SIZE);
    assert_int_equal(fsw_config_decode(image, len - 1u, &out), FSW_CONFIG_E_SIZE);
    assert_int_equal(fsw_config_decode(image, len - 4u, &out), FSW_CONFIG_E_SIZE);
    assert_int_equal(fsw_config_decode(image, len + 1u, &out), FSW_CONFIG_E_SIZE);
    assert_int_equal(fsw_config_decode(image, FSW_CONFIG_IMAGE_MAX + 1u, &out), FSW_CONFIG_E_SIZE);
    /* A header that claims the truncated length, resealed: the body is then short. */
    uint8_t cut[IMAGE_BYTES];
    memcpy(cut, image, len);
    put_u32_le(cut + 8, (uint32_t)(len - 8u));
    reseal(cut, len - 8u);
    assert_int_equal(fsw_config_decode(cut, len - 8u, &out), FSW_CONFIG_E_SIZE);
    assert_int_equal(fsw_config_decode(NULL, len, &out), FSW_CONFIG_E_SIZE);
    assert_int_equal(fsw_config_decode(image, len, NULL), FSW_CONFIG_E_SIZE);
}

static void test_encode_capacity(void **state)
{
    (void)state;
    fsw_config_t in = mars_config();
    uint8_t buf[IMAGE_BYTES + 16u];
    assert_int_equal(fsw_config_encode(&in, buf, IMAGE_BYTES - 1u), 0u);
    assert_int_equal(fsw_config_encode(&in, buf, IMAGE_BYTES), IMAGE_BYTES);
    assert_int_equal(fsw_config_encode(NULL, buf, sizeof buf), 0u);
    /* A capacity below the header must not be written past: bytes from cap on stay as set. */
    for (size_t cap = 0u; cap < 16u; cap++) {
        memset(buf, 0xA5, sizeof buf);
        assert_int_equal(fsw_config_encode(&in, buf, cap), 0u);
        for (size_t i = cap; i < sizeof buf; i++) {
            if (buf[i] != 0xA5u) {
                fail_msg("cap %zu: byte %zu written", cap, i);
            }
        }
    }
}

static void expect_range(const fsw_config_t *c)
{
    assert_int_equal(fsw_config_validate(c), FSW_CONFIG_E_RANGE);
    /* The codec must not let a well-sealed image with a bad value through either. */
    uint8_t image[FSW_CONFIG_IMAGE_MAX];
    size_t len = encode_ok(c, image, sizeof image);
    fsw_config_t out;
    assert_int_equal(fsw_config_decode(image, len, &out), FSW_CONFIG_E_RANGE);
}

static void test_out_of_range(void **state)
{
    (void)state;
    fsw_config_t base = mars_config();
    assert_int_equal(fsw_config_validate(&base), FSW_CONFIG_OK);
    fsw_config_t c = base;
    c.polar_radius_m = c.eq_radius_m + 1.0; /* prolate: b > a */
    expect_range(&c);
    c = base;
    c.frame_period_ns = 0;
    expect_range(&c);
    c = base;
    c.frame_period_ns = -20000000;
    expect_range(&c);
    c = base;
    c.telemetry_divisor = 0u;
    expect_range(&c);
    c = base;
    c.guidance_divisor = 0u;
    expect_range(&c);
    c = base;
    c.guidance_mode = (uint32_t)FSW_GUIDANCE_CONSTANT_BANK + 1u;
    expect_range(&c);
    c = base;
    c.controller_mode = 1u;
    expect_range(&c);
    c = base;
    c.bank_cmd_rad = NAN;
    expect_range(&c);
    c = base;
    c.alpha_cmd_rad = nextafter(PI / 2, 4.0);
    expect_range(&c);
    c = base;
    c.g0_mps2 = 0.0;
    expect_range(&c);
    c = base;
    c.eq_radius_m = INFINITY;
    expect_range(&c);
}

static void test_boundaries_accepted(void **state)
{
    (void)state;
    fsw_config_t c = mars_config();
    c.polar_radius_m = c.eq_radius_m; /* a sphere is a valid ellipsoid */
    c.bank_cmd_rad = PI;
    c.alpha_cmd_rad = -PI / 2;
    c.frame_period_ns = 1000000000; /* 1 Hz, the slowest allowed */
    assert_int_equal(fsw_config_validate(&c), FSW_CONFIG_OK);
    uint8_t image[FSW_CONFIG_IMAGE_MAX];
    size_t len = encode_ok(&c, image, sizeof image);
    fsw_config_t out;
    assert_int_equal(fsw_config_decode(image, len, &out), FSW_CONFIG_OK);
}

static void test_strerror_names_crc(void **state)
{
    (void)state;
    assert_non_null(strstr(fsw_config_strerror(FSW_CONFIG_E_CRC), "CRC"));
    assert_string_equal(fsw_config_strerror(FSW_CONFIG_OK), "ok");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc32_check_value),
        cmocka_unit_test(test_round_trip_bit_exact),
        cmocka_unit_test(test_negative_zero_survives),
        cmocka_unit_test(test_image_crc_is_crc_of_prefix),
        cmocka_unit_test(test_every_byte_flip_detected),
        cmocka_unit_test(test_wrong_version),
        cmocka_unit_test(test_truncated_and_oversized),
        cmocka_unit_test(test_encode_capacity),
        cmocka_unit_test(test_out_of_range),
        cmocka_unit_test(test_boundaries_accepted),
        cmocka_unit_test(test_strerror_names_crc),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
