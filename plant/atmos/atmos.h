/* SPDX-License-Identifier: Apache-2.0
 *
 * Plant atmosphere models: none, exponential, US Standard Atmosphere 1976 (Earth, 0-1000 km)
 * and engineering mean profiles of Mars, Venus, Titan, Neptune, Uranus, Jupiter and Saturn
 * (data/atmos/<body>_mean.txt), with GRAM-style variability (report section 5.5.1): 1-sigma
 * and 3-sigma density envelopes, the IATMFL3 density modes, correlated perturbations along the
 * path (atmos_pert_t), mean and perturbed winds and an auxiliary profile that overrides the
 * model near a site. Equations and sources: plant/atmos/README.md.
 * The model struct is fixed size: tables are loaded into it at init, nothing is allocated.
 */
#ifndef EDL_PLANT_ATMOS_H
#define EDL_PLANT_ATMOS_H

#include <stddef.h>
#include <stdint.h>

/* Rows a tabulated model can hold (us76_upper.txt has 27, the <body>_mean.txt files 161-262,
 * an auxiliary profile up to this many). */
#define ATMOS_MAX_ROWS 512
/* Lowest altitude any model extrapolates to; below it the values at this altitude are
 * returned (clamp). Between it and each model's 0 m the model's lowest layer is continued
 * hydrostatically (see atmos_eval). */
#define ATMOS_MIN_ALT_M (-10000.0)
/* US76 86-1000 km: at most this many table segments, each split in ATMOS_US76_SUB parts. */
#define ATMOS_US76_MAX_SEG 32
#define ATMOS_US76_SUB     16

typedef enum {
    ATMOS_NONE = 0,
    ATMOS_EXPONENTIAL,
    ATMOS_EARTH_US76,
    ATMOS_MARS_MEAN,
    ATMOS_VENUS_MEAN,
    ATMOS_TITAN_MEAN,
    ATMOS_NEPTUNE_MEAN,
    ATMOS_URANUS_MEAN,
    ATMOS_JUPITER_MEAN,
    ATMOS_SATURN_MEAN
} atmos_kind_t;

/* Density modes, numbered as the report's IATMFL3. The Mars-only COSPAR modes (4, 7) have no
 * COSPAR tables here: 4 behaves as 0 and 7 as 1 (docs/models.md). In every mode but 0 temperature
 * and pressure stay mean and the speed of sound is sqrt(gamma P_mean / rho). */
typedef enum {
    ATMOS_MODE_MEAN = 0,
    ATMOS_MODE_PERTURBED = 1,
    ATMOS_MODE_LOW1 = 2,
    ATMOS_MODE_HIGH1 = 3,
    ATMOS_MODE_COSPAR = 4,
    ATMOS_MODE_LOW1_PERTURBED = 5,
    ATMOS_MODE_HIGH1_PERTURBED = 6,
    ATMOS_MODE_COSPAR_PERTURBED = 7,
    ATMOS_MODE_LOW3 = 8,
    ATMOS_MODE_HIGH3 = 9
} atmos_mode_t;

/* Winds (report NPC(6) = 4 on/off and IATMFL4 0/1). */
typedef enum { ATMOS_WINDS_NONE = 0, ATMOS_WINDS_MEAN, ATMOS_WINDS_PERTURBED } atmos_winds_t;

#define ATMOS_AUX_PATH_MAX 512

/* Species of the composition output (atmos_envelope_t.mole_pct): H2 He CH4 N2 O2 Ar CO2. */
#define ATMOS_N_SPECIES 7

typedef struct {
    atmos_kind_t kind;
    double rho0_kgm3;            /* exponential: density at 0 m */
    double scale_height_m;       /* exponential */
    double temperature_k;        /* exponential: isothermal T for speed of sound; 0 = derive
                                    T = H g0 M / R* */
    double surface_gravity_mps2; /* exponential: g0 used to derive T from H */
    double gamma;                /* ratio of specific heats of the body (Earth 1.4, Mars 1.29 ...);
                                    0 = the body default (the report's value, atmos_var.c) */
    double mol_weight_kgkmol;    /* mean molecular weight of the body's atmosphere; exponential:
                                    required; the body models fix it and write it into
                                    atmos_model_t.cfg: US76 28.9644 (M0), the tabulated
                                    bodies rho R* T / P of the table's first row */
    atmos_mode_t mode;           /* IATMFL3 */
    double rpscale;              /* RPSCALE, 0..2: scale of the random density perturbation */
    double corlmin;              /* CORLMIN, 0..1: update the perturbation only once the relative
                                    distance travelled exceeds it (0 = every step) */
    atmos_winds_t winds;         /* NPC(6) = 4 with IATMFL4 */
    double fminmax;              /* FMINMAX, -1..1 (Titan, Neptune): mean profile between the low
                                    (-1) and high (+1) envelopes; 0 elsewhere */
    double body_radius_m;        /* for the horizontal distance of the perturbation (0 = none) */
    char aux_profile[ATMOS_AUX_PATH_MAX]; /* PROFILE: auxiliary profile file, "" = none */
    double aux_near_rad, aux_far_rad;     /* PROFNEAR, PROFFAR (great-circle angle) */
} atmos_config_t;

typedef struct {
    double density_kgm3, pressure_pa, temperature_k, speed_of_sound_mps;
    double density_mean_kgm3;             /* DENSMEAN (with FMINMAX/auxiliary profile) */
    double wind_east_mps, wind_north_mps; /* WINDEW, WINDNS: 0 unless winds are on */
} atmos_point_t;

/* The state of the correlated perturbations along one vehicle's path (report section 5.5.1,
 * IATMFL1/IATMFL2: the same seed gives the same atmosphere). Owned by the caller. */
typedef struct {
    uint64_t rng;                   /* splitmix64 state */
    double r_rho, r_u, r_v;         /* normalised perturbations, N(0,1) */
    double s;                       /* relative distance since the last update */
    double alt_m, lat_rad, lon_rad; /* last position */
    int started;
} atmos_pert_t;

/* The envelope and derived quantities of the report's output list at one point. */
typedef struct {
    double sigma_frac; /* 1-sigma density / mean - 1 */
    double density_low3_kgm3, density_low1_kgm3, density_high1_kgm3, density_high3_kgm3;
    double mol_weight_kgkmol;       /* MOLWEIGHT */
    double pressure_scale_height_m; /* ZHPRES = -dz / dln P */
    double density_scale_height_m;  /* ZHRHO = -dz / dln rho */
    double lz_m, lh_m;              /* perturbation correlation scales */
    double sigma_wind_east_mps, sigma_wind_north_mps;
    double mole_pct[ATMOS_N_SPECIES]; /* composition by volume, H2 He CH4 N2 O2 Ar CO2 (report's
                                         H2MOLE, HEMOLE, CH4MOLE, N2MOLE, O2MOLE, ARMOLE,
                                         CO2MOLE); homosphere values, 0 = not present */
} atmos_envelope_t;

typedef struct {
    size_t n_rows;
    double alt_m[ATMOS_MAX_ROWS];
    double lat_rad[ATMOS_MAX_ROWS], lon_rad[ATMOS_MAX_ROWS];
    double temperature_k[ATMOS_MAX_ROWS], ln_pressure[ATMOS_MAX_ROWS];
    double ln_density[ATMOS_MAX_ROWS];
    double wind_east_mps[ATMOS_MAX_ROWS], wind_north_mps[ATMOS_MAX_ROWS];
} atmos_aux_t;

/* A tabulated profile. Columns not used by a model stay zero. */
typedef struct {
    size_t n_rows;
    double alt_m[ATMOS_MAX_ROWS];
    double temperature_k[ATMOS_MAX_ROWS]; /* tabulated bodies: from the file */
    double pressure_pa[ATMOS_MAX_ROWS];
    double density_kgm3[ATMOS_MAX_ROWS];
    double mol_weight_kgkmol[ATMOS_MAX_ROWS]; /* US76 > 86 km: M = rho R* T / P at the row */
    double hydro_integral[ATMOS_MAX_ROWS];    /* US76 > 86 km: integral of M g / (R* T) dz
                                                 from row i to row i+1 (dimensionless) */
} atmos_table_t;

typedef struct {
    atmos_config_t cfg;              /* as given, with gamma and mol weight defaults filled in */
    double exp_temperature_k;        /* exponential: the isothermal temperature used */
    double us76_base_pressure_pa[8]; /* US76: pressure at each 0-86 km layer base */
    atmos_table_t table;             /* US76: 86-1000 km rows; profiles: the whole profile */
    /* US76 above 86 km: the in-segment hydrostatic integral and its integrand at
     * ATMOS_US76_SUB + 1 equally spaced points of each segment (cubic Hermite between them). */
    double us76_sub_integral[ATMOS_US76_MAX_SEG][ATMOS_US76_SUB + 1];
    double us76_sub_integrand_pm[ATMOS_US76_MAX_SEG][ATMOS_US76_SUB + 1];
    const struct atmos_var_spec *var; /* the body's variability and winds (atmos_var.c) */
    int needs_var;                    /* mode, winds, FMINMAX or aux profile in use */
    atmos_aux_t aux;                  /* auxiliary profile (aux.n_rows 0 = none) */
} atmos_model_t;

/* Loads any data file the model needs from data_dir (data_dir/atmos/us76_upper.txt,
 * data_dir/atmos/<body>_mean.txt) and the auxiliary profile cfg->aux_profile. Returns 0 on success;
 * -1 with a message in err: for a data file "path:line: what is wrong" (line 0 when the file cannot
 * be opened or is too short), for a bad configuration "atmos: what is wrong". On failure *m is
 * zeroed (ATMOS_NONE). */
int atmos_init(atmos_model_t *m, const atmos_config_t *cfg, const char *data_dir, char *err,
               size_t err_len);

/* alt_m is geometric altitude above the reference ellipsoid; lat/lon (geodetic) matter only
 * for the auxiliary profile (the mean profiles have no horizontal dependence). ATMOS_NONE
 * returns all zeros (speed of sound 0: the caller treats Mach as 0). Above the model top
 * (US76 1000 km, the tables' top rows) density and pressure are 0, temperature and speed of
 * sound keep their values at the top. Below: US76 and exponential continue their lowest layer
 * down to ATMOS_MIN_ALT_M and clamp there, the tables clamp to their bottom row. Speed of
 * sound is sqrt(gamma P / rho) with the config's gamma. The mode's density without
 * perturbation (r = 0) and mean winds, if on. A NaN altitude, or a model whose atmos_init
 * failed, gives all zeros as ATMOS_NONE does. */
void atmos_eval(const atmos_model_t *m, double alt_m, double lat_rad, double lon_rad,
                atmos_point_t *out);

/* atmos_eval with the perturbation state pert (NULL: r = 0, i.e. the mode's unperturbed
 * density and mean winds). Perturbed modes: rho = base + r sigma rho_mean RPSCALE, clamped to
 * 0.1..10 rho_mean; perturbed winds add r_u sigma_u, r_v sigma_v; the total wind is limited to
 * the speed of sound. */
void atmos_eval_perturbed(const atmos_model_t *m, const atmos_pert_t *pert, double alt_m,
                          double lat_rad, double lon_rad, atmos_point_t *out);

/* Envelopes, molecular weight, scale heights and correlation scales at a point (not for the
 * hot path: the scale heights are finite differences of the mean profile). */
void atmos_envelope(const atmos_model_t *m, double alt_m, double lat_rad, double lon_rad,
                    atmos_envelope_t *out);

/* The altitudes the model tabulates or defines: [lo_m, hi_m] (none: 0, 0; exponential:
 * ATMOS_MIN_ALT_M to infinity). Outside, atmos_eval clamps below and returns vacuum above. */
void atmos_alt_range(const atmos_model_t *m, double *lo_m, double *hi_m);

/* Starts a perturbation state from seed (initial r values are the first N(0,1) draws). */
void atmos_pert_init(atmos_pert_t *p, uint32_t seed);

/* Moves the perturbation state to a new position (report's Markov process in distance):
 * s += |R dlat|/L_h + |R cos(lat) dlon|/L_h + |dh|/L_z + |V_wind| dt/L_h; when s >= CORLMIN
 * r <- A r + sqrt(1 - A^2) N(0,1) with A = exp(-s), and s <- 0. The first call only records
 * the position. */
void atmos_pert_step(atmos_pert_t *p, const atmos_model_t *m, double alt_m, double lat_rad,
                     double lon_rad, double dt_s);

#endif /* EDL_PLANT_ATMOS_H */
