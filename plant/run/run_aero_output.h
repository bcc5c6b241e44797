/* SPDX-License-Identifier: Apache-2.0
 *
 * aero.csv of a database run (report Table 5.1.6.2 outputs at the output rate): time, Mach,
 * speed, alpha, beta, total alpha, KNUDSEN, XCG_OVER_D and the nominal and dispersed
 * coefficient sets (standard at the cg and totals at the nose). The row re-evaluates the
 * database at the sampled state without counting envelope violations.
 */
#ifndef EDL_RUN_AERO_OUTPUT_H
#define EDL_RUN_AERO_OUTPUT_H

#include "aero_db.h"
#include "run_output.h"

/* Opens aero.csv with its header when db is not NULL, else removes a stale one. */
int run_aero_output_open(run_output_t *o, const aero_db_t *db, char *err, size_t err_len);
void run_aero_output_row(run_output_t *o, const aero_db_t *db, int64_t t_ns, const dyn_aux_t *aux,
                         const dyn_controls_t *u);

#endif
