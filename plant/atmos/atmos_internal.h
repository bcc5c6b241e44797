/* SPDX-License-Identifier: Apache-2.0
 *
 * Private interface between the atmosphere model files (not part of atmos.h): the data-file
 * reader, the per-model init/eval functions and the table interpolation helper. Constants
 * and equations are cited where they are used (atmos_us76.c, atmos_profile.c, atmos_var.c,
 * atmos_pert.c, atmos_aux.c).
 */
#ifndef EDL_PLANT_ATMOS_INTERNAL_H
#define EDL_PLANT_ATMOS_INTERNAL_H

#include "atmos.h"

#include <stddef.h>

/* Body defaults: US76 sea-level mean molecular weight and the gamma it uses for the speed of
 * sound (US76 section 1.3.12). Every body's gamma is in atmos_var.c. */
#define ATMOS_US76_M0_KGKMOL 28.9644
/* Universal gas constant for the exponential model, J/(kmol K) (CODATA). */
#define ATMOS_RSTAR_JKMOLK 8314.46

/* Reads a whitespace-separated numeric table: '#' lines and blank lines are skipped, every
 * other line must hold exactly n_cols numbers; the first column must increase strictly and
 * every other column c whose bit (1 << c) is set in positive_mask must be > 0. cols[c][row]
 * receives column c scaled by scale[c]. Returns 0, or -1 with "path:line: message" in err. */
#define ATMOS_ALL_POSITIVE 0xFFu
int atmos_read_table(const char *path, size_t n_cols, double *const cols[], const double scale[],
                     unsigned positive_mask, size_t *n_rows, long *row_line, char *err,
                     size_t err_len);

/* Index i of the table segment [alt_m[i], alt_m[i+1]] holding alt_m (clamped to the ends). */
size_t atmos_table_segment(const atmos_table_t *t, double alt_m);

/* Joins data_dir and a relative name into out; -1 with a message if it does not fit. */
int atmos_data_path(char *out, size_t out_len, const char *data_dir, const char *name, char *err,
                    size_t err_len);

int atmos_us76_init(atmos_model_t *m, const char *data_dir, char *err, size_t err_len);
void atmos_us76_eval(const atmos_model_t *m, double alt_m, atmos_point_t *out);

/* Tabulated mean profile data_dir/atmos/<name>_mean.txt; sets cfg.mol_weight_kgkmol. */
int atmos_profile_init(atmos_model_t *m, const char *data_dir, const char *name, char *err,
                       size_t err_len);
void atmos_profile_eval(const atmos_model_t *m, double alt_m, atmos_point_t *out);

/* A piecewise-linear curve of altitude (km, increasing), held constant outside its nodes. */
#define ATMOS_CURVE_MAX 12
typedef struct {
    size_t n;
    struct {
        double alt_km, value;
    } node[ATMOS_CURVE_MAX];
} atmos_curve_t;

/* A body's GRAM-style variability and winds (atmos_var.c, sources there and in docs/models.md). */
struct atmos_var_spec {
    atmos_kind_t kind;
    const char *body;
    double gamma;                                /* the report's <BODY>GAM */
    atmos_curve_t sigma_pct;                     /* 1-sigma density, percent of the mean */
    atmos_curve_t lz_km;                         /* vertical correlation scale L_z */
    double lh_over_lz;                           /* L_h = lh_over_lz L_z */
    atmos_curve_t wind_east_mps, wind_north_mps; /* mean winds */
    atmos_curve_t sigma_east_mps;                /* 1-sigma east wind */
    double sigma_north_over_east;                /* 1-sigma north wind / east */
    int has_fminmax;                             /* FMINMAX applies (Titan, Neptune) */
    double mole_pct[ATMOS_N_SPECIES];            /* homosphere composition, % by volume */
};

double atmos_curve_eval(const atmos_curve_t *c, double alt_m);
const struct atmos_var_spec *atmos_var_find(atmos_kind_t kind);

/* Auxiliary profile file (altitude_m latitude_deg longitude_deg temperature_k pressure_pa
 * density_kgm3 wind_east_mps wind_north_mps); "path:line: message" errors. */
int atmos_aux_load(atmos_aux_t *aux, const char *path, char *err, size_t err_len);
/* Blends the auxiliary profile into *p (mean state): weight 1 within PROFNEAR of the
 * profile's site at that height, 0 beyond PROFFAR or outside the profile's heights. */
void atmos_aux_blend(const atmos_model_t *m, double alt_m, double lat_rad, double lon_rad,
                     atmos_point_t *p);

/* The variability layer on top of the mean state in *out (atmos_pert.c). */
void atmos_gram_apply(const atmos_model_t *m, const atmos_pert_t *pert, double alt_m,
                      double lat_rad, double lon_rad, atmos_point_t *out);

#endif /* EDL_PLANT_ATMOS_INTERNAL_H */
