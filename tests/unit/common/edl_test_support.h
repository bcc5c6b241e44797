/* SPDX-License-Identifier: Apache-2.0
 *
 * Helpers shared by the cmocka unit tests (include after <cmocka.h>): loading a body from
 * the shipped data/planets.txt, and a valid constant-bank FSW table on the Mars ellipsoid
 * (IAU WGCCRE 2015 radii, Mars rotation rate from data/planets.txt), and re-sealing an
 * edited table image.
 */
#ifndef EDL_TEST_SUPPORT_H
#define EDL_TEST_SUPPORT_H

#include <stdlib.h>
#include <string.h>

#ifdef EDL_TEST_WITH_PLANET
#include "planet.h"

/* Loads `name` from $EDL_DATA_DIR (or the source tree's data/); fails the test otherwise. */
static inline void edl_test_load_planet(const char *name, planet_t *p)
{
    const char *dir = getenv("EDL_DATA_DIR");
    char err[512];
    int rc = planet_load(dir != NULL ? dir : EDL_SOURCE_DIR "/data", name, p, err, sizeof err);
    if (rc != 0) {
        print_error("%s\n", err);
    }
    assert_int_equal(rc, 0);
}
#endif

#ifdef EDL_TEST_WITH_FSW_CONFIG
#include "edl_blocks.h"
#include "edl_table.h"

/* Rewrites an image's trailing CRC (little-endian) so that a deliberately edited image is
 * otherwise consistent. */
static inline void edl_test_reseal(uint8_t *image, size_t len)
{
    uint32_t crc = fsw_table_body_crc(image, len);
    for (size_t i = 0u; i < 4u; i++) {
        image[len - 4u + i] = (uint8_t)(crc >> (8u * i));
    }
}

/* Encodes t into an image and decodes it into *d, asserting that both succeed. */
static inline void edl_test_table_round_trip(const fsw_table_t *t, fsw_table_t *d)
{
    uint8_t image[FSW_TABLE_IMAGE_MAX];
    size_t len = fsw_table_encode(t, image, sizeof image);
    assert_true(len > 0u && len <= FSW_TABLE_IMAGE_MAX);
    assert_int_equal(fsw_table_decode(image, len, d).code, FSW_TABLE_OK);
}

/* Core block of the Mars ellipsoid with the given frame, telemetry divisor and guidance every
 * frame. */
static inline fsw_core_config_t edl_test_core(int64_t period_ns, uint32_t tlm_divisor)
{
    fsw_core_config_t c;
    memset(&c, 0, sizeof c);
    c.frame_period_ns = period_ns;
    c.telemetry_divisor = tlm_divisor;
    c.guidance_divisor = 1u;
    c.eq_radius_m = 3396190.0;
    c.polar_radius_m = 3376200.0;
    c.omega_radps = 7.088218e-5;
    c.g0_mps2 = 9.80665;
    return c;
}

/* A table flying constant bank and alpha with the perfect controller. */
static inline fsw_table_t edl_test_constant_bank_table(int64_t period_ns, uint32_t tlm_divisor,
                                                       double bank_rad, double alpha_rad)
{
    fsw_table_t t;
    memset(&t, 0, sizeof t);
    t.core = edl_test_core(period_ns, tlm_divisor);
    t.module[EDL_SLOT_GUIDANCE] = EDL_MODULE_CONSTANT_BANK;
    t.guidance.constant_bank.bank_rad = bank_rad;
    t.guidance.constant_bank.alpha_rad = alpha_rad;
    return t;
}
#endif

#endif
