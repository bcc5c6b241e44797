/* SPDX-License-Identifier: Apache-2.0
 * test_planet.c - cmocka tests of plant/planet: all nine bodies load from data/planets.txt
 * with the published constants (data/planets.txt header) and consistent derived values; an
 * unknown body and malformed copies of the file (written to a temporary directory)
 * produce "unknown planet 'x'" and "path:line: message" errors.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "planet.h"

#define ERR_LEN 512

static const char *data_dir(void)
{
    const char *dir = getenv("EDL_DATA_DIR");
    return dir != NULL ? dir : EDL_SOURCE_DIR "/data";
}

typedef struct {
    const char *name;
    double gm_m3s2, eq_radius_m, omega_radps, j2, g_surface_mps2;
} expected_t;

/* GM, R_eq, omega, J2 as published (parsed exactly, so compared with ==); surface gravity
 * GM/R^2 evaluated independently and rounded to 6 digits, so checked to 1e-5 relative. */
static const expected_t BODIES[] = {
    {"earth", 3.986004418e14, 6378137.0, 7.292115e-5, 1.0826269e-3, 9.79829},
    {"mars", 4.2828375816e13, 3396190.0, 7.0882181e-5, 1.9555e-3, 3.71319},
    {"venus", 3.24858592e14, 6051800.0, -2.99237e-7, 4.40e-6, 8.87003},
    {"moon", 4.90280007e12, 1737151.0, 2.6617e-6, 2.032e-4, 1.62468},
    {"titan", 8.9781383e12, 2574760.0, 4.5608e-6, 3.1808e-5, 1.35429},
    {"jupiter", 1.26686534e17, 71492000.0, 1.7585327e-4, 1.46965735e-2, 24.7865},
    {"saturn", 3.7931206234e16, 60268000.0, 1.6378e-4, 1.6290573e-2, 10.4429},
    {"uranus", 5.7945564e15, 25559000.0, -1.01237e-4, 3.51068e-3, 8.87018},
    {"neptune", 6.8365271e15, 24764000.0, 1.083382e-4, 3.4084285e-3, 11.1479},
};

static void check_body(const expected_t *x)
{
    planet_t p;
    char err[ERR_LEN];
    int rc = planet_load(data_dir(), x->name, &p, err, sizeof err);
    if (rc != 0) {
        print_error("%s\n", err);
    }
    assert_int_equal(rc, 0);
    assert_string_equal(p.name, x->name);
    assert_true(p.gm_m3s2 == x->gm_m3s2 && p.eq_radius_m == x->eq_radius_m);
    assert_true(p.omega_radps == x->omega_radps && p.j_coeff[2] == x->j2);
    assert_true(fabs(p.surface_gravity_mps2 - x->g_surface_mps2) < 1e-5 * x->g_surface_mps2);
    assert_true(p.polar_radius_m > 0.9 * p.eq_radius_m && p.polar_radius_m <= p.eq_radius_m);
    for (int n = 2; n <= PLANET_J_MAX; ++n) {
        /* each non-zero J_n has its own reference radius within 5 % of R_eq */
        if (p.j_coeff[n] != 0.0) {
            assert_true(fabs(p.j_ref_radius_m[n] / p.eq_radius_m - 1.0) < 0.05);
        }
    }
    ellipsoid_t e = planet_ellipsoid(&p);
    assert_true(e.eq_radius_m == p.eq_radius_m && e.polar_radius_m == p.polar_radius_m);
}

static void test_all_bodies(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof BODIES / sizeof BODIES[0]; ++i) {
        check_body(&BODIES[i]);
    }
}

/* Report gas constants (REDLAS MARSGAM 1.29, Earth/Mars diameters, Sutton-Graves k). */
static void test_gas_constants(void **state)
{
    (void)state;
    planet_t p;
    char err[ERR_LEN];
    assert_int_equal(planet_load(data_dir(), "Mars", &p, err, sizeof err), 0);
    assert_true(p.gamma == 1.29 && p.molecule_diameter_m == 4.64e-10);
    assert_true(p.sutton_graves_k_si == 1.9027e-4 && planet_has_atmosphere(&p));
    assert_true(p.j_coeff[3] == 3.15e-5 && p.j_coeff[4] == -1.54e-5);
    assert_int_equal(planet_load(data_dir(), "earth", &p, err, sizeof err), 0);
    assert_true(p.gamma == 1.4 && p.mol_weight_kgkmol == 28.9644);
    assert_true(p.sutton_graves_k_si == 1.7415e-4 && p.molecule_diameter_m == 3.78e-10);
    assert_int_equal(planet_load(data_dir(), "moon", &p, err, sizeof err), 0);
    assert_false(planet_has_atmosphere(&p));
    assert_int_equal(planet_load(data_dir(), "jupiter", &p, err, sizeof err), 0);
    assert_true(p.gamma == 1.4348 && p.j_coeff[3] == 0.0 && p.j_coeff[4] == -5.86609e-4);
}

static void test_unknown_planet(void **state)
{
    (void)state;
    planet_t p;
    char err[ERR_LEN];
    assert_int_equal(planet_load(data_dir(), "pluto", &p, err, sizeof err), -1);
    assert_string_equal(err, "unknown planet 'pluto'");
    assert_int_equal(planet_load("/nonexistent-dir", "mars", &p, err, sizeof err), -1);
    assert_non_null(strstr(err, "/nonexistent-dir/planets.txt: cannot open"));
}

/* Line number (1-based) of the first line of data/planets.txt starting with prefix. */
static long source_line_of(const char *prefix)
{
    char src[1024], line[1024];
    (void)snprintf(src, sizeof src, "%s/planets.txt", data_dir());
    FILE *in = fopen(src, "r");
    assert_non_null(in);
    long ln = 0, hit = 0;
    while (hit == 0 && fgets(line, sizeof line, in) != NULL) {
        ++ln;
        if (strncmp(line, prefix, strlen(prefix)) == 0) {
            hit = ln;
        }
    }
    assert_int_equal(fclose(in), 0);
    assert_true(hit > 0);
    return hit;
}

/* Copies data/planets.txt into dir, replacing the line at line_no by `replacement`
 * (so the line numbering of the copy is that of the original). */
static void write_modified_copy(const char *dir, long line_no, const char *replacement)
{
    char src[1024], dst[1200], line[1024];
    (void)snprintf(src, sizeof src, "%s/planets.txt", data_dir());
    (void)snprintf(dst, sizeof dst, "%s/planets.txt", dir);
    FILE *in = fopen(src, "r");
    FILE *out = fopen(dst, "w");
    assert_non_null(in);
    assert_non_null(out);
    long ln = 0;
    while (fgets(line, sizeof line, in) != NULL) {
        ++ln;
        if (ln == line_no) {
            assert_true(fprintf(out, "%s\n", replacement) > 0);
        } else {
            assert_true(fputs(line, out) >= 0);
        }
    }
    assert_int_equal(fclose(in), 0);
    assert_int_equal(fclose(out), 0);
}

/* Replaces the line starting with `match`, loads `body` and expects exactly
 * "<dir>/planets.txt:<N>: message", N the line starting with `reported` (NULL: `match`). */
static void expect_error(const char *match, const char *replacement, const char *body,
                         const char *message, const char *reported)
{
    char dir[] = "/tmp/edl_planet_XXXXXX";
    assert_non_null(mkdtemp(dir));
    write_modified_copy(dir, source_line_of(match), replacement);
    long ln = source_line_of(reported != NULL ? reported : match);
    planet_t p;
    char err[ERR_LEN], expected[ERR_LEN + 64], path[1200];
    assert_int_equal(planet_load(dir, body, &p, err, sizeof err), -1);
    (void)snprintf(expected, sizeof expected, "%s/planets.txt:%ld: %s", dir, ln, message);
    assert_string_equal(err, expected);
    (void)snprintf(path, sizeof path, "%s/planets.txt", dir);
    assert_int_equal(unlink(path), 0);
    assert_int_equal(rmdir(dir), 0);
}

static void test_malformed_lines(void **state)
{
    (void)state;
    /* a bad number in Mars is reported even when loading Earth: the whole file is checked */
    expect_error("gm_m3s2 = 4.28", "gm_m3s2 = 4.28x13", "earth",
                 "bad number '4.28x13' for key 'gm_m3s2'", NULL);
    expect_error("gamma = 1.29", "gama = 1.29", "mars", "unknown key 'gama'", NULL);
    expect_error("[venus]", "[venus", "venus", "malformed section header '[venus'", NULL);
    expect_error("omega_radps = -2.99", "omega_radps = 5.0", "venus",
                 "omega_radps = 5 outside [-0.01, 0.01]", NULL);
    expect_error("gm_m3s2 = 3.986", "   # GM removed", "earth", "body 'earth' lacks key 'gm_m3s2'",
                 "[earth]");
    /* a body-level error is reported at the body's header line */
    expect_error("j2_ref_radius_m = 2575000", "", "titan", "body 'titan': j2 needs j2_ref_radius_m",
                 "[titan]");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_all_bodies),
        cmocka_unit_test(test_gas_constants),
        cmocka_unit_test(test_unknown_planet),
        cmocka_unit_test(test_malformed_lines),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
