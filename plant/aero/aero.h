/* SPDX-License-Identifier: Apache-2.0
 *
 * Plant aerodynamics, first models: constant coefficients (C_D/C_L or C_A/C_N) and a table of
 * C_A, C_N versus Mach (and angle of attack) read from a data file. Body-axis coefficients
 * turn into wind-axis ones by the usual rotation through alpha:
 *   C_D = C_A cos a + C_N sin a,  C_L = C_N cos a - C_A sin a.
 * Queries outside a table are clipped to its edge and counted (the envelope monitor the
 * report says the originals lack, docs/design.md §6). A table may carry C_Y as a fifth column (the
 * report's NPC(8)=1 input tables). AERO_DATABASE evaluates one of the report's five vehicle
 * databases (aero_db.h) and flies its dispersed coefficients at the cg.
 * A loaded model is read-only: the counts go to the caller's aero_envelope_t, so runs in
 * several threads can share one model, each with its own counts.
 */
#ifndef EDL_AERO_H
#define EDL_AERO_H

#include <stddef.h>
#include <stdint.h>

#include "aero_db.h"

#define AERO_TABLE_MACH_MAX  128
#define AERO_TABLE_ALPHA_MAX 64

typedef enum { AERO_CONSTANT_CDCL = 0, AERO_CONSTANT_CACN, AERO_TABLE, AERO_DATABASE } aero_kind_t;

typedef struct {
    aero_kind_t kind;
    double c1, c2; /* constant: (cd, cl) or (ca, cn) */
    size_t n_mach, n_alpha;
    double mach[AERO_TABLE_MACH_MAX];
    double alpha_rad[AERO_TABLE_ALPHA_MAX];
    double ca[AERO_TABLE_MACH_MAX][AERO_TABLE_ALPHA_MAX];
    double cn[AERO_TABLE_MACH_MAX][AERO_TABLE_ALPHA_MAX];
    double cy[AERO_TABLE_MACH_MAX][AERO_TABLE_ALPHA_MAX]; /* 0 when the file has 4 columns */
    const aero_db_t *db; /* AERO_DATABASE: the vehicle database (not owned) */
} aero_model_t;

/* Envelope counts of one run. */
typedef struct {
    uint64_t table_clipped; /* AERO_TABLE: queries outside its Mach or alpha range */
    aero_db_envelope_t db;  /* AERO_DATABASE: queries outside its envelope, per variable */
} aero_envelope_t;

typedef struct {
    double ca, cn, cy; /* body axes */
    double cd, cl;     /* wind axes */
} aero_coeffs_t;

/* Flight condition of one evaluation. */
typedef struct {
    double mach;
    double velocity_mps; /* planet-relative speed */
    double alpha_rad, beta_rad;
    double density_kgm3; /* for the Knudsen number */
    double dynamic_pressure_pa;
} aero_query_t;

void aero_init_constant(aero_model_t *m, aero_kind_t kind, double c1, double c2);

/* Points m at a loaded database (kind AERO_DATABASE). */
void aero_init_database(aero_model_t *m, const aero_db_t *db);

/* Reads a table file: '#' comment lines, then rows "mach alpha_deg ca cn [cy]" forming a full
 * grid (Mach ascending; within each Mach the same ascending alpha list). 0 ok; -1 with
 * "path:line: message" in err. */
int aero_load_table(aero_model_t *m, const char *path, char *err, size_t err_len);

/* Coefficients at q; envelope violations are added to *count (NULL: not counted, e.g. the
 * samples taken at set-up). */
void aero_eval(const aero_model_t *m, const aero_query_t *q, aero_envelope_t *count,
               aero_coeffs_t *out);

/* Envelope violations of any kind (table clipping or database envelope counts). */
uint64_t aero_envelope_total(const aero_envelope_t *count);

#endif
