/* SPDX-License-Identifier: Apache-2.0
 *
 * Aerodynamic trim in angle of attack and sideslip (NESC report §5.4.2, NPC(10) = 1/2/3 with
 * ITRIM = 6): finds alpha (pitch), beta (yaw) or both so that the pitching and yawing
 * moments at the cg vanish. A gradient (Newton) search starts from the last solution with a
 * step limit; if it fails, a bisection search over the whole TRIM_ALPHA/BETA range looks
 * for sign changes and prefers a statically stable root (dC_m/dalpha < 0, dC_n/dbeta > 0)
 * nearest the last solution; with no root the angle is set to the limit with the smaller
 * moment.
 */
#ifndef EDL_AERO_TRIM_H
#define EDL_AERO_TRIM_H

#include "aero_db.h"

typedef enum {
    AERO_TRIM_OFF = 0,
    AERO_TRIM_PITCH = 1,
    AERO_TRIM_YAW = 2,
    AERO_TRIM_BOTH = 3
} aero_trim_mode_t;

typedef struct {
    aero_trim_mode_t mode;                   /* NPC(10) */
    double alpha_lower_rad, alpha_upper_rad; /* TRIM_ALPHA_LOWER/UPPER (default -90/90 deg) */
    double beta_lower_rad, beta_upper_rad;   /* TRIM_BETA_LOWER/UPPER */
} aero_trim_config_t;

typedef enum { AERO_TRIM_GRADIENT = 0, AERO_TRIM_BISECTION, AERO_TRIM_LIMIT } aero_trim_method_t;

typedef struct {
    double alpha_rad, beta_rad;
    double cm, cw; /* residual pitching and yawing moments at the cg */
    aero_trim_method_t method;
    bool stable;
} aero_trim_result_t;

#define AERO_TRIM_TOL      1e-7                         /* |C_m|, |C_n| accepted as trimmed */
#define AERO_TRIM_STEP_MAX (5.0 * 0.017453292519943295) /* gradient step limit, rad */

void aero_trim_default_config(aero_trim_config_t *cfg, aero_trim_mode_t mode);

/* Solves at the flight condition q; q->alpha_rad/beta_rad are the starting point (the last
 * solution). The angle that is not trimmed keeps its value from q. */
void aero_trim_solve(const aero_db_t *db, const aero_trim_config_t *cfg, const aero_db_query_t *q,
                     aero_trim_result_t *out);

#endif
