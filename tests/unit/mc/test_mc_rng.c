/* SPDX-License-Identifier: Apache-2.0
 *
 * Philox4x32-10 against the known-answer vectors of its authors' Random123 distribution
 * (kat_vectors: counter and key all zero, all ones, and the digits of pi), and the stream
 * properties the campaigns rely on: a draw depends only on (seed, trial, name, draw), and
 * the uniforms and normals have the moments they should.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "mc_rng.h"

static void check_kat(const uint32_t ctr[4], const uint32_t key[2], const uint32_t want[4])
{
    uint32_t out[4];
    mc_philox4x32_10(ctr, key, out);
    for (int i = 0; i < 4; i++) {
        assert_int_equal(out[i], want[i]);
    }
}

static void test_known_answers(void **state)
{
    (void)state;
    const uint32_t z[4] = {0, 0, 0, 0}, zk[2] = {0, 0};
    const uint32_t z_out[4] = {0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u};
    check_kat(z, zk, z_out);
    const uint32_t f[4] = {0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu};
    const uint32_t fk[2] = {0xffffffffu, 0xffffffffu};
    const uint32_t f_out[4] = {0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu};
    check_kat(f, fk, f_out);
    const uint32_t pi[4] = {0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u};
    const uint32_t pik[2] = {0xa4093822u, 0x299f31d0u};
    const uint32_t pi_out[4] = {0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u};
    check_kat(pi, pik, pi_out);
}

/* The same (seed, trial, name) gives the same numbers in any order; any change of one of
 * them gives others. */
static void test_streams_are_addressed(void **state)
{
    (void)state;
    mc_stream_t a = mc_stream(7u, 41u, "initial.fpa_deg");
    double first = mc_uniform(&a), second = mc_uniform(&a);
    mc_stream_t b = mc_stream(7u, 41u, "initial.fpa_deg");
    assert_true(mc_uniform(&b) == first);
    assert_true(mc_uniform(&b) == second);
    mc_stream_t other_trial = mc_stream(7u, 42u, "initial.fpa_deg");
    mc_stream_t other_name = mc_stream(7u, 41u, "vehicle.mass_kg");
    mc_stream_t other_seed = mc_stream(8u, 41u, "initial.fpa_deg");
    mc_stream_t high_seed = mc_stream(7u | (1ull << 40), 41u, "initial.fpa_deg");
    assert_true(mc_uniform(&other_trial) != first);
    assert_true(mc_uniform(&other_name) != first);
    assert_true(mc_uniform(&other_seed) != first);
    assert_true(mc_uniform(&high_seed) != first);
    assert_int_equal(mc_name_hash(""), 2166136261u);  /* FNV-1a offset basis */
    assert_int_equal(mc_name_hash("a"), 0xe40c292cu); /* FNV-1a 32 of "a" */
}

/* 200 000 draws: mean and variance within 5 standard errors of 1/2, 1/12 and 0, 1; the
 * normals' fraction beyond 3 sigma within 5 standard errors of 0.27 %. */
static void test_moments(void **state)
{
    (void)state;
    const int n = 200000;
    double su = 0.0, suu = 0.0, sz = 0.0, szz = 0.0;
    int tails = 0;
    for (int i = 0; i < n; i++) {
        mc_stream_t s = mc_stream(3u, (uint32_t)i, "moments");
        double u = mc_uniform(&s), z = mc_normal(&s);
        assert_true(u >= 0.0 && u < 1.0);
        su += u;
        suu += u * u;
        sz += z;
        szz += z * z;
        tails += fabs(z) > 3.0 ? 1 : 0;
    }
    double mu = su / n, vu = suu / n - mu * mu, mz = sz / n, vz = szz / n - mz * mz;
    assert_true(fabs(mu - 0.5) < 5.0 * sqrt(1.0 / 12.0 / n));
    assert_true(fabs(vu - 1.0 / 12.0) < 5.0 * sqrt(1.0 / 180.0 / n));
    assert_true(fabs(mz) < 5.0 / sqrt(n));
    assert_true(fabs(vz - 1.0) < 5.0 * sqrt(2.0 / n));
    double p3 = 0.0026997960632601866, se = sqrt(p3 * (1.0 - p3) / n);
    assert_true(fabs((double)tails / n - p3) < 5.0 * se);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_known_answers),
        cmocka_unit_test(test_streams_are_addressed),
        cmocka_unit_test(test_moments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
