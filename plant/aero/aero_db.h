/* SPDX-License-Identifier: Apache-2.0
 *
 * The report's five vehicle aerodynamic databases (NESC report §5.1.1-5.1.5) as engineering
 * models, with the §5.1.6 inputs and outputs:
 *   mer        70 deg sphere-cone: velocity-indexed above Mach 12, Mach-indexed below 8,
 *              linear blend 8-12; static data floored at Mach 1.48; damping defined to
 *              Mach 1 and linearly extrapolated below.
 *   genesis    60 deg sphere-cone: Mach only; Newtonian (Mach-independent) above Mach 12.
 *   microprobe 45 deg sphere-cone: low-speed set Mach 0.2-5, modified Newtonian
 *              (Cp,max 1.9) from Mach 10, linear blend 5-10; damping from a Viking-like set
 *              above Mach 1.4 and a Pioneer-Venus-like set below 1.24, blended between.
 *   ellipsled  mid-L/D 30 x 10 m body: Mach 1.3-50, alpha 0-90 deg, dynamic pressure
 *              1e-7-0.75 bar, body-flap and speed-brake increments; every index is clipped
 *              to its range (no extrapolation), as the report states.
 *   hiad       23 m Apollo-like heat shield: Mach 0.3-50, total alpha 0-33 deg, linear blend
 *              between the Mach 0.95 and Mach 1.3 data.
 * The NASA databases are not public: the numbers in data/aero/<model>.txt come from
 * tools/gen/gen_aero.c (modified-Newtonian and free-molecular panel integration over each
 * shape plus stated low-speed and damping trends); tests check the files equal its output.
 *
 * Conventions: body axes x forward (out of the nose), y right, z down; C_A positive aft,
 * C_N positive up (-z), C_Y along +y; moments positive about +x, +y, +z (C_l, C_m, C_n).
 * Axisymmetric shapes are tabulated against the total angle of attack and resolved into
 * the (alpha, beta) planes. Totals (CAT, CNT, CMT ...) are about the reference point (the
 * nose); the standard coefficients are transferred to the cg:
 *   M_cg = M_ref - r_cg x F,  r_cg = (-(xcg + xcg_offset), ycg, zcg)  (xcg aft of the nose).
 * Rarefied bridging (Mars Pathfinder / Stardust DSMC practice):
 *   C = C_cont + (C_fm - C_cont) sin^2[pi (3 + log10 Kn) / 8],  1e-3 <= Kn <= 10,
 *   Kn = lambda / LREF,  lambda = k_B T / (sqrt(2) pi d^2 P) = M_w / (N_A sqrt(2) pi d^2 rho).
 */
#ifndef EDL_AERO_DB_H
#define EDL_AERO_DB_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define AERO_GRID_X_MAX 24
#define AERO_GRID_Y_MAX 40
#define AERO_GRID_C_MAX 3
#define AERO_DB_GRIDS   6

typedef enum {
    AERO_DB_MER = 0,
    AERO_DB_GENESIS,
    AERO_DB_MICROPROBE,
    AERO_DB_ELLIPSLED,
    AERO_DB_HIAD,
    AERO_DB_COUNT
} aero_db_id_t;

/* Envelope monitor variables (counted per query outside the model's populated range). */
typedef enum {
    AERO_ENV_MACH = 0,
    AERO_ENV_VELOCITY,
    AERO_ENV_ALPHA,
    AERO_ENV_DYNAMIC_PRESSURE,
    AERO_ENV_DEFLECTION,
    AERO_ENV_COUNT
} aero_env_var_t;

/* One tabulated function of two indices (x, y) with nc values per point. */
typedef struct {
    char name[24];
    size_t nx, ny, nc;
    double x[AERO_GRID_X_MAX];
    double y[AERO_GRID_Y_MAX];
    double y_step_inv; /* > 0 when y is uniformly spaced: direct indexing instead of a search */
    double v[AERO_GRID_X_MAX][AERO_GRID_Y_MAX][AERO_GRID_C_MAX];
} aero_grid_t;

/* Coefficients of one set (totals at the reference point, or standard at the cg). */
typedef struct {
    double ca, cn, cy;  /* axial, normal, side force */
    double cll, cm, cw; /* rolling, pitching, yawing moment (report names CLL, CM, CW) */
    double cmq, cwr;    /* pitch damping due to pitch rate, yaw damping due to yaw rate */
    double cllp, cllr;  /* roll damping due to roll rate, rolling moment due to yaw rate */
    double cwp;         /* yawing moment due to roll rate */
} aero_set_t;

/* §5.1.6 dispersion inputs: [regime][coefficient] for regimes UNC1 free molecular, UNC2
 * hypersonic continuum, UNC3 supersonic continuum. */
typedef enum {
    AERO_UNC_CA = 0,
    AERO_UNC_CN,
    AERO_UNC_CM,
    AERO_UNC_CY,
    AERO_UNC_CW,
    AERO_UNC_N
} aero_unc_coef_t;

typedef struct {
    int idisp; /* IDISP_AERO: 0 nominal, 1 disperse totals at the reference point, 2 at the cg */
    double mult[3][AERO_UNC_N]; /* <X>_UNC<r>_MULT: coefficient * (1 + value) */
    double add[3][AERO_UNC_N];  /* <X>_UNC<r>_ADD: coefficient + value */
    double cmq_cwr_add[3];      /* CMQ_CWR_UNC<r>_ADD */
    double cmq_cwr_unc3_mult;   /* CMQ_CWR_UNC3_MULT (supersonic only) */
} aero_disp_t;

/* Regime limits of §5.1.6 (see aero_db.c for the reading of the text). */
#define AERO_DISP_KN_FM        1000.0 /* free molecular at and above */
#define AERO_DISP_KN_CONT      1.0e-3 /* continuum at and below */
#define AERO_DISP_MACH_HYP     10.0   /* static: hypersonic at and above */
#define AERO_DISP_MACH_SUP     5.0    /* static: supersonic at and below */
#define AERO_DISP_DYN_MACH_HYP 6.0    /* dynamic derivatives */
#define AERO_DISP_DYN_MACH_SUP 3.0

typedef struct {
    double xcg_m, ycg_m, zcg_m; /* cg: xcg aft of the reference origin, y right, z down */
    double xcg_offset_m;        /* XCG_OFFSET: reference origin aft of the nose */
    double shape_length_m; /* length the tables are made dimensionless with (the D of the shape) */
    double drefr_m, drefp_m, drefy_m;      /* moment reference lengths roll, pitch, yaw */
    double lref_m;                         /* LREF for the Knudsen number */
    double molecular_weight_kgmol;         /* MOLECULAR_WEIGHT */
    double molecule_diameter_m;            /* NOMINAL_MOLECULE_DIAMETER */
    double body_flap_deg, speed_brake_deg; /* ellipsled control deflections */
    aero_disp_t disp;
} aero_db_config_t;

/* A loaded database: read-only once loaded, so runs in several threads can share one. */
typedef struct {
    aero_db_id_t id;
    size_t n_grids;
    aero_grid_t grid[AERO_DB_GRIDS];
    aero_db_config_t cfg;
} aero_db_t;

/* Envelope counts of one run: queries outside the populated range, per variable. */
typedef struct {
    uint64_t n[AERO_ENV_COUNT];
} aero_db_envelope_t;

typedef struct {
    double mach;
    double velocity_mps;
    double alpha_rad, beta_rad;
    double knudsen; /* aero_db_knudsen(), or given directly */
    double dynamic_pressure_pa;
} aero_db_query_t;

typedef struct {
    aero_set_t total_nom, nom; /* CAT_NOM ...; CA_NOM ... (at the cg) */
    aero_set_t total_dis, dis; /* CAT_DIS ...; CA_DIS ... (what flies) */
    double knudsen;
    double xcg_over_d; /* XCG_OVER_D: cg aft of the nose / DREFP */
    double alpha_total_rad;
} aero_db_result_t;

/* Published-facts sheet of a model (for `edl aero --info`). */
typedef struct {
    const char *name, *file, *shape, *ranges, *rules, *sources, *fidelity;
} aero_db_info_t;

const aero_db_info_t *aero_db_info(aero_db_id_t id);
/* Model id from its name; -1 if unknown. */
int aero_db_lookup(const char *name);
const char *aero_env_var_name(aero_env_var_t v);

/* Default configuration for a vehicle of reference length d_m: all reference lengths d_m, cg
 * at the nose, no dispersions, Mars or Earth gas constants by `mars`. */
void aero_db_default_config(aero_db_config_t *cfg, double d_m, bool mars);

/* Loads data_dir/aero/<model>.txt; 0 ok, -1 with "path:line: message". */
int aero_db_load(aero_db_t *db, aero_db_id_t id, const char *data_dir, const aero_db_config_t *cfg,
                 char *err, size_t err_len);
/* Parses one file into db (used by aero_db_load and the tests). */
int aero_db_load_file(aero_db_t *db, aero_db_id_t id, const char *path, char *err, size_t err_len);

double aero_db_knudsen(const aero_db_config_t *cfg, double density_kgm3);

/* Evaluates the model without counting envelope violations (trim searches use this). */
void aero_db_eval_pure(const aero_db_t *db, const aero_db_query_t *q, aero_db_result_t *out);
/* A bit mask of the variables outside the envelope at q, also added to *count unless count is
 * NULL. */
unsigned aero_db_check_envelope(const aero_db_t *db, const aero_db_query_t *q,
                                aero_db_envelope_t *count);
/* aero_db_check_envelope() then aero_db_eval_pure(). */
void aero_db_eval(const aero_db_t *db, const aero_db_query_t *q, aero_db_envelope_t *count,
                  aero_db_result_t *out);

/* The §5.1.6 regime weights: fraction of UNC1 (free molecular), and within the continuum the
 * fraction of UNC2 (hypersonic), for static (dynamic = false) or dynamic derivatives. */
void aero_disp_weights(double knudsen, double mach, bool dynamic, double *w_fm, double *w_hyp);

uint64_t aero_db_envelope_total(const aero_db_envelope_t *count);

#endif
