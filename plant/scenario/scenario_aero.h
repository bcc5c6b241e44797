/* SPDX-License-Identifier: Apache-2.0
 *
 * vehicle.aero keys of the five vehicle databases (report §5.1.6 inputs, §5.4.2 trim), kept
 * apart from scenario_load.c: {model: mer|genesis|microprobe|ellipsled|hiad, xcg_m, ycg_m,
 * zcg_m, xcg_offset_m, drefr_m, drefp_m, drefy_m, lref_m, molecular_weight_kgmol,
 * molecule_diameter_m, body_flap_deg, speed_brake_deg, dispersions: {idisp, <coef>_unc<r>_
 * mult|add ...}, trim: {mode, alpha_lower_deg, alpha_upper_deg, beta_lower_deg,
 * beta_upper_deg}}.
 */
#ifndef EDL_SCENARIO_AERO_H
#define EDL_SCENARIO_AERO_H

#include "scenario.h"
#include "scenario_yaml.h"

/* NULL-terminated: every key vehicle.aero allows (constant, table and database forms). */
extern const char *const scn_aero_keys[];

/* Reads the database keys of vehicle.aero (model index `id`, an aero_db_id_t). */
void scn_load_aero_db(const scn_map_t *aero, int id, scenario_t *out);
/* Reports every database key present in a constant/table aero map. */
void scn_reject_aero_db(const scn_map_t *aero);

#endif
