/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl atmos BODY --alt-km FROM:TO:STEP [--lat-deg X] [--lon-deg X] [--mode NAME] [--seed N]
 *  [--rpscale X] [--corlmin X] [--winds none|mean|perturbed] [--fminmax X]`: evaluates the
 * body's atmosphere model (plant/atmos, the same code the plant flies) along a vertical
 * profile and prints CSV with a header of name_unit columns (docs/command-line.md). In the
 * perturbed modes the perturbation state walks the profile from FROM to TO, so the printed
 * profile is one correlated sample of that seed. Altitudes outside the model's range are an
 * error (exit 2), not a silent clamp.
 */
#define _POSIX_C_SOURCE 200809L

#include "edl_atmos.h"
#include "scenario.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atmos.h"
#include "planet.h"

#define EXIT_BAD_INPUT 2
#define DEG_TO_RAD     (3.14159265358979323846 / 180.0)
#define MAX_ROWS       100000L

static const char *const BODIES[] = {"earth",  "mars",    "venus",  "titan", "neptune",
                                     "uranus", "jupiter", "saturn", NULL};
static const atmos_kind_t KINDS[] = {ATMOS_EARTH_US76,   ATMOS_MARS_MEAN,    ATMOS_VENUS_MEAN,
                                     ATMOS_TITAN_MEAN,   ATMOS_NEPTUNE_MEAN, ATMOS_URANUS_MEAN,
                                     ATMOS_JUPITER_MEAN, ATMOS_SATURN_MEAN};

typedef struct {
    double from_km, to_km, step_km, lat_deg, lon_deg;
    uint32_t seed;
} profile_args_t;

static void usage(FILE *f)
{
    fputs("usage: edl atmos BODY --alt-km FROM:TO:STEP [--lat-deg X] [--lon-deg X]\n"
          "                 [--mode NAME] [--seed N] [--rpscale X] [--corlmin X]\n"
          "                 [--winds none|mean|perturbed] [--fminmax X]\n"
          "  BODY   earth mars venus titan neptune uranus jupiter saturn\n"
          "  --mode mean perturbed low1 high1 cospar low1_perturbed high1_perturbed\n"
          "         cospar_perturbed low3 high3 (the report's IATMFL3 0-9; default mean)\n"
          "  prints CSV: altitude_m, density_kgm3, pressure_pa, temperature_k, "
          "speed_of_sound_mps, ...\n",
          f);
}

static int bad(const char *fmt, const char *what)
{
    fputs("edl atmos: ", stderr);
    fprintf(stderr, fmt, what);
    fputs("\n", stderr);
    return EXIT_BAD_INPUT;
}

static int index_of(const char *const *names, const char *s)
{
    for (int i = 0; names[i] != NULL; i++) {
        if (strcmp(names[i], s) == 0) {
            return i;
        }
    }
    return -1;
}

static int parse_number(const char *s, double *out)
{
    char *end = NULL;
    *out = strtod(s, &end);
    return (end != s && *end == '\0' && isfinite(*out)) ? 0 : -1;
}

static int parse_range(const char *s, profile_args_t *a)
{
    char *end = NULL;
    a->from_km = strtod(s, &end);
    if (end == s || *end != ':') {
        return -1;
    }
    s = end + 1;
    a->to_km = strtod(s, &end);
    if (end == s || *end != ':') {
        return -1;
    }
    s = end + 1;
    a->step_km = strtod(s, &end);
    if (end == s || *end != '\0' || !isfinite(a->from_km + a->to_km + a->step_km) ||
        !(a->step_km > 0.0) || a->to_km < a->from_km ||
        (a->to_km - a->from_km) / a->step_km > (double)MAX_ROWS) {
        return -1;
    }
    return 0;
}

static void print_header(void)
{
    puts("altitude_m,density_kgm3,pressure_pa,temperature_k,speed_of_sound_mps,"
         "density_mean_kgm3,density_low3_kgm3,density_low1_kgm3,density_high1_kgm3,"
         "density_high3_kgm3,density_ratio,wind_east_mps,wind_north_mps,mol_weight_kgkmol,"
         "pressure_scale_height_m,density_scale_height_m,sigma_density_frac,h2_mole_pct,"
         "he_mole_pct,ch4_mole_pct,n2_mole_pct,o2_mole_pct,ar_mole_pct,co2_mole_pct");
}

static void print_profile(const atmos_model_t *m, const profile_args_t *a)
{
    const double lat = a->lat_deg * DEG_TO_RAD;
    const double lon = a->lon_deg * DEG_TO_RAD;
    atmos_pert_t pert;
    atmos_pert_init(&pert, a->seed);
    print_header();
    const long n = (long)floor((a->to_km - a->from_km) / a->step_km + 1e-9);
    for (long i = 0; i <= n; i++) {
        const double h = (a->from_km + (double)i * a->step_km) * 1e3;
        atmos_point_t p;
        atmos_envelope_t e;
        atmos_pert_step(&pert, m, h, lat, lon, 0.0);
        atmos_eval_perturbed(m, &pert, h, lat, lon, &p);
        atmos_envelope(m, h, lat, lon, &e);
        printf("%.6g,%.6e,%.6e,%.3f,%.3f,%.6e,%.6e,%.6e,%.6e,%.6e,%.6f,%.3f,%.3f,%.5g,%.6g,%.6g,"
               "%.5f",
               h, p.density_kgm3, p.pressure_pa, p.temperature_k, p.speed_of_sound_mps,
               p.density_mean_kgm3, e.density_low3_kgm3, e.density_low1_kgm3, e.density_high1_kgm3,
               e.density_high3_kgm3,
               p.density_mean_kgm3 > 0.0 ? p.density_kgm3 / p.density_mean_kgm3 : 0.0,
               p.wind_east_mps, p.wind_north_mps, e.mol_weight_kgkmol, e.pressure_scale_height_m,
               e.density_scale_height_m, e.sigma_frac);
        for (int k = 0; k < ATMOS_N_SPECIES; k++) {
            printf(",%.4g", e.mole_pct[k]);
        }
        putchar('\n');
    }
}

/* Parses the options into cfg and a; 0 ok, else the exit status. */
static int parse_options(int argc, char **argv, atmos_config_t *cfg, profile_args_t *a)
{
    static const struct option longopts[] = {{"alt-km", required_argument, NULL, 'a'},
                                             {"lat-deg", required_argument, NULL, 'l'},
                                             {"lon-deg", required_argument, NULL, 'o'},
                                             {"mode", required_argument, NULL, 'm'},
                                             {"seed", required_argument, NULL, 's'},
                                             {"rpscale", required_argument, NULL, 'r'},
                                             {"corlmin", required_argument, NULL, 'c'},
                                             {"winds", required_argument, NULL, 'w'},
                                             {"fminmax", required_argument, NULL, 'f'},
                                             {"help", no_argument, NULL, 'h'},
                                             {NULL, 0, NULL, 0}};
    int have_alt = 0;
    int c;
    double seed = 1.0;
    optind = 1;
    while ((c = getopt_long(argc, argv, "h", longopts, NULL)) != -1) {
        int ok = 0;
        int idx = -1;
        switch (c) {
        case 'a':
            ok = parse_range(optarg, a) == 0;
            have_alt = ok;
            break;
        case 'l':
            ok = parse_number(optarg, &a->lat_deg) == 0 && fabs(a->lat_deg) <= 90.0;
            break;
        case 'o':
            ok = parse_number(optarg, &a->lon_deg) == 0;
            break;
        case 'm':
            idx = index_of(SCENARIO_ATMOS_MODE_NAMES, optarg);
            cfg->mode = (atmos_mode_t)idx;
            ok = idx >= 0;
            break;
        case 's':
            ok = parse_number(optarg, &seed) == 0 && seed >= 0.0 && seed <= 4294967295.0 &&
                 seed == floor(seed);
            a->seed = (uint32_t)seed;
            break;
        case 'r':
            ok = parse_number(optarg, &cfg->rpscale) == 0;
            break;
        case 'c':
            ok = parse_number(optarg, &cfg->corlmin) == 0;
            break;
        case 'w':
            idx = index_of(SCENARIO_WIND_MODE_NAMES, optarg);
            cfg->winds = (atmos_winds_t)idx;
            ok = idx >= 0;
            break;
        case 'f':
            ok = parse_number(optarg, &cfg->fminmax) == 0;
            break;
        case 'h':
            usage(stdout);
            return -1;
        default:
            usage(stderr);
            return EXIT_BAD_INPUT;
        }
        if (!ok) {
            fprintf(stderr, "edl atmos: --%s %s: bad value\n",
                    longopts[c == 'a'   ? 0
                             : c == 'l' ? 1
                             : c == 'o' ? 2
                             : c == 'm' ? 3
                             : c == 's' ? 4
                             : c == 'r' ? 5
                             : c == 'c' ? 6
                             : c == 'w' ? 7
                                        : 8]
                        .name,
                    optarg);
            return EXIT_BAD_INPUT;
        }
    }
    if (!have_alt) {
        usage(stderr);
        return bad("%s", "--alt-km FROM:TO:STEP is required");
    }
    if (argc - optind != 1) {
        usage(stderr);
        return bad("%s", "expected one BODY");
    }
    return 0;
}

/* Sets up the model of body b in *model and prints the profile of a; exit status. */
static int profile(const char *body, int b, atmos_config_t *cfg, const profile_args_t *a,
                   const char *data_dir, atmos_model_t *model)
{
    planet_t planet;
    char err[600];
    if (planet_load(data_dir, body, &planet, err, sizeof err) != 0) {
        return bad("%s", err);
    }
    cfg->kind = KINDS[b];
    cfg->body_radius_m = planet.eq_radius_m;
    if (atmos_init(model, cfg, data_dir, err, sizeof err) != 0) {
        return bad("%s", err);
    }
    double lo_m, hi_m;
    atmos_alt_range(model, &lo_m, &hi_m);
    if (a->from_km * 1e3 < lo_m - 1e-6 || a->to_km * 1e3 > hi_m + 1e-6) {
        char msg[160];
        (void)snprintf(msg, sizeof msg, "--alt-km: the %s model covers %.0f to %.0f km", body,
                       lo_m * 1e-3, hi_m * 1e-3);
        return bad("%s", msg);
    }
    print_profile(model, a);
    if (fflush(stdout) != 0) {
        return bad("%s", "write to stdout failed");
    }
    return 0;
}

int edl_atmos_main(int argc, char **argv, const char *data_dir)
{
    atmos_config_t cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.rpscale = 1.0;
    profile_args_t a = {0.0, 0.0, 0.0, 0.0, 0.0, 1u};
    int rc = parse_options(argc, argv, &cfg, &a);
    if (rc != 0) {
        return rc < 0 ? 0 : rc;
    }
    const char *body = argv[optind];
    const int b = index_of(BODIES, body);
    if (b < 0) {
        return bad("unknown body '%s' (earth mars venus titan neptune uranus jupiter saturn)",
                   body);
    }
    atmos_model_t *model = calloc(1u, sizeof *model); /* about 65 KB of tables */
    if (model == NULL) {
        fputs("edl atmos: out of memory\n", stderr);
        return 1;
    }
    rc = profile(body, b, &cfg, &a, data_dir, model);
    free(model);
    return rc;
}
