/* SPDX-License-Identifier: Apache-2.0
 *
 * GRAM-style variability (plant/atmos/atmos_pert.c): the IATMFL3 modes against their
 * definitions, perturbation statistics over many seeds (sample sigma of density within 5 % of
 * the model sigma; correlation after a distance s L follows exp(-s)), reproducibility by seed,
 * RPSCALE = 0 gives the mean, CORLMIN holds the perturbation, the 0.1..10 clamp, winds (mean
 * curve, perturbed sigma, limit to the speed of sound), FMINMAX and the auxiliary profile.
 */
#include "atmos_test_util.h"

#include <string.h>

#define N_SEEDS 4000
#define PI_D    3.14159265358979323846

static atmos_model_t *model(atmos_kind_t kind, atmos_mode_t mode, double rpscale,
                            atmos_winds_t winds)
{
    const atmos_config_t cfg = {
        .kind = kind, .mode = mode, .rpscale = rpscale, .winds = winds, .body_radius_m = 6371e3};
    return atmos_test_model(&cfg);
}

static void test_modes(void **state)
{
    (void)state;
    static const struct {
        atmos_mode_t mode;
        double k_sigma; /* density = mean (1 + k_sigma sigma) */
    } k_modes[] = {{ATMOS_MODE_MEAN, 0},   {ATMOS_MODE_LOW1, -1}, {ATMOS_MODE_HIGH1, 1},
                   {ATMOS_MODE_COSPAR, 0}, {ATMOS_MODE_LOW3, -3}, {ATMOS_MODE_HIGH3, 3}};
    atmos_model_t *ref = model(ATMOS_VENUS_MEAN, ATMOS_MODE_MEAN, 1.0, ATMOS_WINDS_NONE);
    for (size_t i = 0; i < sizeof k_modes / sizeof k_modes[0]; i++) {
        atmos_model_t *m = model(ATMOS_VENUS_MEAN, k_modes[i].mode, 1.0, ATMOS_WINDS_NONE);
        for (double km = 0.0; km <= 150.0; km += 10.0) {
            atmos_point_t p, mean;
            atmos_envelope_t e;
            atmos_eval(m, km * 1e3, 0, 0, &p);
            atmos_eval(ref, km * 1e3, 0, 0, &mean);
            atmos_envelope(ref, km * 1e3, 0, 0, &e);
            const double want = mean.density_kgm3 * (1.0 + k_modes[i].k_sigma * e.sigma_frac);
            assert_true(rel_err(p.density_kgm3, want) < 1e-12);
            assert_true(p.pressure_pa == mean.pressure_pa && p.temperature_k == mean.temperature_k);
            assert_true(rel_err(p.speed_of_sound_mps,
                                sqrt(1.45 * mean.pressure_pa / p.density_kgm3)) < 1e-12);
        }
        free(m);
    }
    free(ref);
    /* 3-sigma low never goes below 10 % of the mean (Mars at 130 km: 1 - 3 * 0.45 < 0.1). */
    atmos_model_t *mars = model(ATMOS_MARS_MEAN, ATMOS_MODE_LOW3, 1.0, ATMOS_WINDS_NONE);
    atmos_point_t p;
    atmos_eval(mars, 140e3, 0, 0, &p);
    assert_true(rel_err(p.density_kgm3, 0.1 * p.density_mean_kgm3) < 1e-12);
    free(mars);
}

/* Density ratio of one seed at one altitude (the state as initialised: r = first draw). */
static double ratio_at(const atmos_model_t *m, uint32_t seed, double alt_m)
{
    atmos_pert_t pert;
    atmos_pert_init(&pert, seed);
    atmos_point_t p;
    atmos_eval_perturbed(m, &pert, alt_m, 0, 0, &p);
    return p.density_kgm3 / p.density_mean_kgm3;
}

/* Sample sigma over 4000 seeds within 5 % of the model sigma (its standard error is 1.1 %),
 * for several bodies and altitudes; the sample mean within 4 standard errors of 1. */
static void test_sigma_statistics(void **state)
{
    (void)state;
    static const struct {
        atmos_kind_t kind;
        double alt_m, rpscale;
    } k_cases[] = {{ATMOS_EARTH_US76, 50e3, 1.0},
                   {ATMOS_MARS_MEAN, 60e3, 1.0},
                   {ATMOS_VENUS_MEAN, 100e3, 1.0},
                   {ATMOS_TITAN_MEAN, 60e3, 0.5},
                   {ATMOS_NEPTUNE_MEAN, 200e3, 2.0}};
    for (size_t c = 0; c < sizeof k_cases / sizeof k_cases[0]; c++) {
        atmos_model_t *m =
            model(k_cases[c].kind, ATMOS_MODE_PERTURBED, k_cases[c].rpscale, ATMOS_WINDS_NONE);
        atmos_envelope_t e;
        atmos_envelope(m, k_cases[c].alt_m, 0, 0, &e);
        const double want = e.sigma_frac * k_cases[c].rpscale;
        double sum = 0.0, sum2 = 0.0;
        for (uint32_t s = 1; s <= N_SEEDS; s++) {
            const double x = ratio_at(m, s, k_cases[c].alt_m) - 1.0;
            sum += x;
            sum2 += x * x;
        }
        const double mean = sum / N_SEEDS;
        const double sd = sqrt(sum2 / N_SEEDS - mean * mean);
        print_message("kind %d at %.0f km: sample sigma %.5f, model %.5f (%+.2f %%)\n",
                      (int)k_cases[c].kind, k_cases[c].alt_m * 1e-3, sd, want,
                      100.0 * (sd / want - 1.0));
        assert_true(fabs(sd / want - 1.0) < 0.05);
        assert_true(fabs(mean) < 4.0 * want / sqrt((double)N_SEEDS));
        free(m);
    }
}

/* Correlation of the normalised density perturbation after a path of x L in 100 steps,
 * over 4000 seeds. */
static double correlation_after(const atmos_model_t *m, double x, int horizontal)
{
    const double lz_m = 10e3;         /* Earth: L_z = 10 km at all heights */
    const double lh_m = 100.0 * lz_m; /* L_h = 100 L_z */
    double sxy = 0.0, sxx = 0.0, syy = 0.0;
    for (uint32_t s = 1; s <= N_SEEDS; s++) {
        atmos_pert_t p;
        atmos_pert_init(&p, s);
        const double r0 = p.r_rho;
        for (int i = 0; i <= 100; i++) {
            const double d = i * x / 100.0;
            if (horizontal) {
                atmos_pert_step(&p, m, 30e3, d * lh_m / 6371e3, 0.0, 0.0);
            } else {
                atmos_pert_step(&p, m, 20e3 + d * lz_m, 0, 0, 0.0);
            }
        }
        sxy += r0 * p.r_rho;
        sxx += r0 * r0;
        syy += p.r_rho * p.r_rho;
    }
    return sxy / sqrt(sxx * syy);
}

/* Climbing x L_z or flying north x L_h: corr(r0, r) = exp(-x) within 0.05 (standard error
 * ~0.016 for 4000 seeds). */
static void test_correlation_vs_distance(void **state)
{
    (void)state;
    atmos_model_t *m = model(ATMOS_EARTH_US76, ATMOS_MODE_PERTURBED, 1.0, ATMOS_WINDS_NONE);
    static const double k_x[] = {0.25, 1.0, 2.0};
    for (int horizontal = 0; horizontal <= 1; horizontal++) {
        for (size_t k = 0; k < 3; k++) {
            const double corr = correlation_after(m, k_x[k], horizontal);
            print_message("%s %.2f L: correlation %.4f, exp(-s) %.4f\n",
                          horizontal ? "north" : "up   ", k_x[k], corr, exp(-k_x[k]));
            assert_true(fabs(corr - exp(-k_x[k])) < 0.05);
        }
    }
    free(m);
}

/* Same seed, same path -> same profile; another seed -> another; RPSCALE 0 -> the mean. */
static void test_reproducible_and_rpscale(void **state)
{
    (void)state;
    atmos_model_t *m = model(ATMOS_MARS_MEAN, ATMOS_MODE_PERTURBED, 1.0, ATMOS_WINDS_PERTURBED);
    atmos_model_t *zero = model(ATMOS_MARS_MEAN, ATMOS_MODE_PERTURBED, 0.0, ATMOS_WINDS_NONE);
    atmos_pert_t a, b, c, z;
    atmos_pert_init(&a, 42);
    atmos_pert_init(&b, 42);
    atmos_pert_init(&c, 43);
    atmos_pert_init(&z, 42);
    int differ = 0;
    for (int i = 0; i < 200; i++) {
        const double h = 100e3 - 500.0 * i;
        atmos_pert_step(&a, m, h, 0.01 * i, 0.02 * i, 0.1);
        atmos_pert_step(&b, m, h, 0.01 * i, 0.02 * i, 0.1);
        atmos_pert_step(&c, m, h, 0.01 * i, 0.02 * i, 0.1);
        atmos_pert_step(&z, zero, h, 0.01 * i, 0.02 * i, 0.1);
        atmos_point_t pa, pb, pc, pz;
        atmos_eval_perturbed(m, &a, h, 0, 0, &pa);
        atmos_eval_perturbed(m, &b, h, 0, 0, &pb);
        atmos_eval_perturbed(m, &c, h, 0, 0, &pc);
        atmos_eval_perturbed(zero, &z, h, 0, 0, &pz);
        assert_memory_equal(&pa, &pb, sizeof pa);
        differ += pa.density_kgm3 != pc.density_kgm3;
        assert_true(pz.density_kgm3 == pz.density_mean_kgm3);
    }
    assert_true(differ > 190);
    free(m);
    free(zero);
}

/* CORLMIN 0.5 with steps of 0.1 L_z: r changes once every 5 steps, not in between. */
static void test_corlmin(void **state)
{
    (void)state;
    atmos_config_t cfg = {.kind = ATMOS_EARTH_US76,
                          .mode = ATMOS_MODE_PERTURBED,
                          .rpscale = 1.0,
                          .corlmin = 0.5,
                          .body_radius_m = 6371e3};
    atmos_model_t *m = atmos_test_model(&cfg);
    atmos_pert_t p;
    atmos_pert_init(&p, 7);
    int changes = 0;
    double last = p.r_rho;
    for (int i = 0; i <= 50; i++) {
        atmos_pert_step(&p, m, 30e3 + 1e3 * i, 0, 0, 0.0);
        changes += p.r_rho != last;
        last = p.r_rho;
    }
    assert_int_equal(changes, 10);
    free(m);
}

/* RPSCALE 2 at Mars 130 km (sigma 45 %): the total stays within 0.1..10 of the mean and the
 * lower clamp is reached by some seeds. */
static void test_density_clamp(void **state)
{
    (void)state;
    atmos_model_t *m = model(ATMOS_MARS_MEAN, ATMOS_MODE_HIGH1_PERTURBED, 2.0, ATMOS_WINDS_NONE);
    atmos_model_t *lo = model(ATMOS_MARS_MEAN, ATMOS_MODE_LOW1_PERTURBED, 2.0, ATMOS_WINDS_NONE);
    int at_floor = 0;
    for (uint32_t s = 1; s <= 1000; s++) {
        const double r = ratio_at(m, s, 130e3);
        const double q = ratio_at(lo, s, 130e3);
        assert_true(r >= 0.1 - 1e-12 && r <= 10.0 && q >= 0.1 - 1e-12 && q <= 10.0);
        at_floor += fabs(q - 0.1) < 1e-12;
    }
    assert_true(at_floor > 0);
    free(m);
    free(lo);
}

/* Mean winds are the body curve (Venus: -100 m/s at 65 km), zero with winds off; perturbed
 * east winds have the model sigma within 5 %; the total never exceeds the speed of sound. */
static void test_winds(void **state)
{
    (void)state;
    atmos_model_t *off = model(ATMOS_VENUS_MEAN, ATMOS_MODE_MEAN, 1.0, ATMOS_WINDS_NONE);
    atmos_model_t *mean = model(ATMOS_VENUS_MEAN, ATMOS_MODE_MEAN, 1.0, ATMOS_WINDS_MEAN);
    atmos_model_t *pert = model(ATMOS_VENUS_MEAN, ATMOS_MODE_MEAN, 1.0, ATMOS_WINDS_PERTURBED);
    atmos_point_t p;
    atmos_eval(off, 65e3, 0, 0, &p);
    assert_true(p.wind_east_mps == 0.0 && p.wind_north_mps == 0.0);
    atmos_eval(mean, 65e3, 0, 0, &p);
    assert_true(p.wind_east_mps == -100.0 && p.wind_north_mps == 0.0);
    atmos_envelope_t e;
    atmos_envelope(pert, 40e3, 0, 0, &e);
    double sum = 0.0, sum2 = 0.0;
    for (uint32_t s = 1; s <= N_SEEDS; s++) {
        atmos_pert_t st;
        atmos_pert_init(&st, s);
        atmos_eval_perturbed(pert, &st, 40e3, 0, 0, &p);
        const double du = p.wind_east_mps + 45.0;
        sum += du;
        sum2 += du * du;
        assert_true(hypot(p.wind_east_mps, p.wind_north_mps) <= p.speed_of_sound_mps);
    }
    const double sd = sqrt(sum2 / N_SEEDS - (sum / N_SEEDS) * (sum / N_SEEDS));
    assert_true(fabs(sd / e.sigma_wind_east_mps - 1.0) < 0.05);
    free(off);
    free(mean);
    free(pert);
    /* Saturn's 400 m/s equatorial wind stays below the speed of sound and is not touched. */
    atmos_model_t *sat = model(ATMOS_SATURN_MEAN, ATMOS_MODE_MEAN, 1.0, ATMOS_WINDS_MEAN);
    atmos_eval(sat, 100e3, 0, 0, &p);
    assert_true(p.wind_east_mps == 400.0 && p.speed_of_sound_mps > 400.0);
    free(sat);
}

/* A profile jet of 600 m/s east, 300 m/s north on Mars (a ~ 230 m/s): limited to the speed of
 * sound along the same direction. */
static void test_wind_limit(void **state)
{
    (void)state;
    atmos_config_t cfg = {.kind = ATMOS_MARS_MEAN,
                          .winds = ATMOS_WINDS_MEAN,
                          .aux_near_rad = 0.1,
                          .aux_far_rad = 0.2};
    (void)snprintf(cfg.aux_profile, sizeof cfg.aux_profile, "%s",
                   EDL_SOURCE_DIR "/tests/unit/atmos/fixtures/aux/jet.txt");
    atmos_model_t *m = atmos_test_model(&cfg);
    atmos_point_t p;
    atmos_eval(m, 5e3, 10.0 * PI_D / 180.0, 20.0 * PI_D / 180.0, &p);
    assert_true(p.speed_of_sound_mps > 200.0 && p.speed_of_sound_mps < 300.0);
    assert_true(rel_err(hypot(p.wind_east_mps, p.wind_north_mps), p.speed_of_sound_mps) < 1e-12);
    assert_true(rel_err(p.wind_east_mps / p.wind_north_mps, 2.0) < 1e-12);
    free(m);
}

/* FMINMAX +-1 moves the Titan mean onto its 3-sigma envelopes, T unchanged. */
static void test_fminmax(void **state)
{
    (void)state;
    atmos_config_t cfg = {.kind = ATMOS_TITAN_MEAN, .fminmax = 1.0};
    atmos_model_t *hi = atmos_test_model(&cfg);
    cfg.fminmax = -1.0;
    atmos_model_t *lo = atmos_test_model(&cfg);
    atmos_model_t *ref = model(ATMOS_TITAN_MEAN, ATMOS_MODE_MEAN, 1.0, ATMOS_WINDS_NONE);
    atmos_point_t ph, pl, pr;
    atmos_envelope_t e;
    atmos_eval(hi, 60e3, 0, 0, &ph);
    atmos_eval(lo, 60e3, 0, 0, &pl);
    atmos_eval(ref, 60e3, 0, 0, &pr);
    atmos_envelope(ref, 60e3, 0, 0, &e);
    assert_true(rel_err(ph.density_kgm3, e.density_high3_kgm3) < 1e-12);
    assert_true(rel_err(pl.density_kgm3, e.density_low3_kgm3) < 1e-12);
    assert_true(ph.temperature_k == pr.temperature_k);
    free(hi);
    free(lo);
    free(ref);
    /* Only Titan and Neptune have FMINMAX. */
    char err[256];
    atmos_model_t *m = malloc(sizeof *m);
    cfg.kind = ATMOS_VENUS_MEAN;
    assert_int_equal(atmos_init(m, &cfg, atmos_test_data_dir(), err, sizeof err), -1);
    assert_string_equal(err, "atmos: fminmax exists only for titan and neptune");
    free(m);
}

static atmos_model_t *aux_model(double near_deg, double far_deg)
{
    atmos_config_t cfg = {.kind = ATMOS_MARS_MEAN,
                          .winds = ATMOS_WINDS_MEAN,
                          .aux_near_rad = near_deg * PI_D / 180.0,
                          .aux_far_rad = far_deg * PI_D / 180.0};
    (void)snprintf(cfg.aux_profile, sizeof cfg.aux_profile, "%s",
                   EDL_SOURCE_DIR "/tests/unit/atmos/fixtures/aux/site.txt");
    return atmos_test_model(&cfg);
}

/* Inside PROFNEAR the profile replaces the model, beyond PROFFAR the model is untouched,
 * half way the log-density is the average; outside the profile's heights, the model. */
static void test_aux_profile(void **state)
{
    (void)state;
    atmos_model_t *m = aux_model(1.0, 3.0);
    atmos_model_t *ref = model(ATMOS_MARS_MEAN, ATMOS_MODE_MEAN, 1.0, ATMOS_WINDS_MEAN);
    const double d2r = PI_D / 180.0;
    atmos_point_t p, r;
    atmos_eval(m, 5e3, 10.5 * d2r, 20.0 * d2r, &p);
    assert_true(rel_err(p.density_kgm3, 0.01 * exp(-0.5)) < 1e-6);
    assert_true(fabs(p.temperature_k - 200.0) < 1e-9);
    assert_true(fabs(p.wind_east_mps - 10.0) < 1e-9 && fabs(p.wind_north_mps + 5.0) < 1e-9);
    atmos_eval(m, 5e3, 10.0 * d2r, 24.0 * d2r, &p);
    atmos_eval(ref, 5e3, 10.0 * d2r, 24.0 * d2r, &r);
    assert_memory_equal(&p, &r, sizeof p);
    atmos_eval(m, 5e3, 12.0 * d2r, 20.0 * d2r, &p);
    assert_true(fabs(log(p.density_kgm3) - 0.5 * (log(0.01 * exp(-0.5)) + log(r.density_kgm3))) <
                1e-6);
    atmos_eval(m, 30e3, 10.0 * d2r, 20.0 * d2r, &p);
    atmos_eval(ref, 30e3, 10.0 * d2r, 20.0 * d2r, &r);
    assert_memory_equal(&p, &r, sizeof p);
    free(m);
    free(ref);
}

static void test_aux_profile_errors(void **state)
{
    (void)state;
    atmos_config_t cfg = {.kind = ATMOS_MARS_MEAN, .aux_near_rad = 0.0, .aux_far_rad = 0.1};
    (void)snprintf(cfg.aux_profile, sizeof cfg.aux_profile, "%s",
                   EDL_SOURCE_DIR "/tests/unit/atmos/fixtures/aux/bad_row.txt");
    atmos_model_t *m = malloc(sizeof *m);
    char err[512];
    assert_int_equal(atmos_init(m, &cfg, atmos_test_data_dir(), err, sizeof err), -1);
    assert_non_null(strstr(err, "bad_row.txt:3: expected 8 numbers, column 8 is missing"));
    assert_int_equal(m->cfg.kind, ATMOS_NONE);
    (void)snprintf(cfg.aux_profile, sizeof cfg.aux_profile, "%s",
                   EDL_SOURCE_DIR "/tests/unit/atmos/fixtures/aux/bad_latitude.txt");
    assert_int_equal(atmos_init(m, &cfg, atmos_test_data_dir(), err, sizeof err), -1);
    assert_non_null(strstr(err, "bad_latitude.txt:4: column 2 (latitude_deg) outside -90..90"));
    /* Modes need a body model: not the exponential one. */
    atmos_config_t e = {.kind = ATMOS_EXPONENTIAL,
                        .rho0_kgm3 = 1.0,
                        .scale_height_m = 7e3,
                        .temperature_k = 250.0,
                        .gamma = 1.4,
                        .mol_weight_kgkmol = 29.0,
                        .mode = ATMOS_MODE_PERTURBED,
                        .rpscale = 1.0};
    assert_int_equal(atmos_init(m, &e, NULL, err, sizeof err), -1);
    assert_non_null(strstr(err, "need a body model"));
    free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_modes),
        cmocka_unit_test(test_sigma_statistics),
        cmocka_unit_test(test_correlation_vs_distance),
        cmocka_unit_test(test_reproducible_and_rpscale),
        cmocka_unit_test(test_corlmin),
        cmocka_unit_test(test_density_clamp),
        cmocka_unit_test(test_winds),
        cmocka_unit_test(test_wind_limit),
        cmocka_unit_test(test_fminmax),
        cmocka_unit_test(test_aux_profile),
        cmocka_unit_test(test_aux_profile_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
