/* SPDX-License-Identifier: Apache-2.0
 *
 * Database keys of vehicle.aero (see scenario_aero.h). Lengths default to 0 here meaning
 * "the vehicle's ref_length_m", gas constants 0 meaning "the planet's" (plant_setup.c).
 * Dispersion names are the report's (Table 5.1.6.1) in lower case: cat/cnt/cmt/cy/cw with
 * _unc1/2/3 and _mult/_add, cmq_cwr_unc1/2/3_add and cmq_cwr_unc3_mult.
 */
#include "scenario_aero.h"

#include <math.h>

const char *const scn_aero_keys[] = {"model",
                                     "cd",
                                     "cl",
                                     "ca",
                                     "cn",
                                     "file",
                                     "xcg_m",
                                     "ycg_m",
                                     "zcg_m",
                                     "xcg_offset_m",
                                     "drefr_m",
                                     "drefp_m",
                                     "drefy_m",
                                     "lref_m",
                                     "molecular_weight_kgmol",
                                     "molecule_diameter_m",
                                     "body_flap_deg",
                                     "speed_brake_deg",
                                     "dispersions",
                                     "trim",
                                     NULL};

static const scn_range_t LENGTH = {-1e3, 1e3, false, false};
static const scn_range_t POS_LENGTH = {0.0, 1e3, true, false};
static const scn_range_t ANGLE = {-90.0, 90.0, false, false};

/* dispersions: keys: idisp, then per coefficient (cat cnt cmt cy cw) and regime 1..3
 * _unc<r>_mult and _unc<r>_add, then cmq_cwr_unc1..3_add and cmq_cwr_unc3_mult. */
static const char *const disp_keys[] = {"idisp",
                                        "cat_unc1_mult",
                                        "cat_unc1_add",
                                        "cat_unc2_mult",
                                        "cat_unc2_add",
                                        "cat_unc3_mult",
                                        "cat_unc3_add",
                                        "cnt_unc1_mult",
                                        "cnt_unc1_add",
                                        "cnt_unc2_mult",
                                        "cnt_unc2_add",
                                        "cnt_unc3_mult",
                                        "cnt_unc3_add",
                                        "cmt_unc1_mult",
                                        "cmt_unc1_add",
                                        "cmt_unc2_mult",
                                        "cmt_unc2_add",
                                        "cmt_unc3_mult",
                                        "cmt_unc3_add",
                                        "cy_unc1_mult",
                                        "cy_unc1_add",
                                        "cy_unc2_mult",
                                        "cy_unc2_add",
                                        "cy_unc3_mult",
                                        "cy_unc3_add",
                                        "cw_unc1_mult",
                                        "cw_unc1_add",
                                        "cw_unc2_mult",
                                        "cw_unc2_add",
                                        "cw_unc3_mult",
                                        "cw_unc3_add",
                                        "cmq_cwr_unc1_add",
                                        "cmq_cwr_unc2_add",
                                        "cmq_cwr_unc3_add",
                                        "cmq_cwr_unc3_mult",
                                        NULL};
_Static_assert(sizeof disp_keys / sizeof disp_keys[0] == 1 + AERO_UNC_N * 6 + 3 + 1 + 1,
               "one key per dispersion input, in the order load_dispersions reads them");

static void load_dispersions(const scn_map_t *aero, aero_disp_t *d)
{
    static const scn_range_t mult = {-1.0, 10.0, true, false};
    static const scn_range_t add = {-10.0, 10.0, false, false};
    scn_map_t m;
    if (scn_get_map(aero, "dispersions", false, disp_keys, &m) != SCN_OK) {
        return;
    }
    double idisp = 0.0;
    static const scn_range_t modes = {0.0, 2.0, false, false};
    if (scn_get_number(&m, "idisp", true, modes, &idisp) == SCN_OK) {
        if (idisp != floor(idisp)) {
            char path[SCN_KEYPATH_MAX];
            scn_join(path, sizeof path, m.path, "idisp");
            scn_error(m.ctx, scn_map_value(&m, "idisp"), path, "must be 0, 1 or 2");
        }
        d->idisp = (int)idisp;
    }
    size_t n = 1;
    for (int k = 0; k < AERO_UNC_N; k++) {
        for (int r = 0; r < 3; r++) {
            (void)scn_get_number(&m, disp_keys[n++], false, mult, &d->mult[r][k]);
            (void)scn_get_number(&m, disp_keys[n++], false, add, &d->add[r][k]);
        }
    }
    for (int r = 0; r < 3; r++) {
        (void)scn_get_number(&m, disp_keys[n++], false, add, &d->cmq_cwr_add[r]);
    }
    (void)scn_get_number(&m, disp_keys[n], false, mult, &d->cmq_cwr_unc3_mult);
}

static void load_trim(const scn_map_t *aero, aero_trim_config_t *t)
{
    static const char *const keys[] = {"mode",           "alpha_lower_deg", "alpha_upper_deg",
                                       "beta_lower_deg", "beta_upper_deg",  NULL};
    static const char *const modes[] = {"off", "pitch", "yaw", "both", NULL};
    scn_map_t m;
    int mode = 0;
    aero_trim_default_config(t, AERO_TRIM_OFF);
    if (scn_get_map(aero, "trim", false, keys, &m) != SCN_OK ||
        scn_get_enum(&m, "mode", true, modes, NULL, NULL, &mode) != SCN_OK) {
        return;
    }
    double lim[4] = {-90.0, 90.0, -90.0, 90.0};
    for (int i = 0; i < 4; i++) {
        (void)scn_get_number(&m, keys[i + 1], false, ANGLE, &lim[i]);
    }
    if (lim[0] >= lim[1] || lim[2] >= lim[3]) {
        scn_error(m.ctx, m.node, m.path, "each lower limit must be below its upper limit");
    }
    const double deg = 3.14159265358979323846 / 180.0;
    t->mode = (aero_trim_mode_t)mode;
    t->alpha_lower_rad = lim[0] * deg;
    t->alpha_upper_rad = lim[1] * deg;
    t->beta_lower_rad = lim[2] * deg;
    t->beta_upper_rad = lim[3] * deg;
}

void scn_load_aero_db(const scn_map_t *aero, int id, scenario_t *out)
{
    static const scn_range_t deflection = {-90.0, 90.0, false, false};
    static const scn_range_t mol_weight = {0.001, 1.0, false, false};
    static const scn_range_t diameter = {1e-11, 1e-8, false, false};
    aero_db_config_t *c = &out->vehicle.aero_db_cfg;
    out->vehicle.aero = SCN_AERO_DATABASE;
    out->vehicle.aero_db = id;
    (void)scn_get_number(aero, "xcg_m", false, LENGTH, &c->xcg_m);
    (void)scn_get_number(aero, "ycg_m", false, LENGTH, &c->ycg_m);
    (void)scn_get_number(aero, "zcg_m", false, LENGTH, &c->zcg_m);
    (void)scn_get_number(aero, "xcg_offset_m", false, LENGTH, &c->xcg_offset_m);
    (void)scn_get_number(aero, "drefr_m", false, POS_LENGTH, &c->drefr_m);
    (void)scn_get_number(aero, "drefp_m", false, POS_LENGTH, &c->drefp_m);
    (void)scn_get_number(aero, "drefy_m", false, POS_LENGTH, &c->drefy_m);
    (void)scn_get_number(aero, "lref_m", false, POS_LENGTH, &c->lref_m);
    (void)scn_get_number(aero, "molecular_weight_kgmol", false, mol_weight,
                         &c->molecular_weight_kgmol);
    (void)scn_get_number(aero, "molecule_diameter_m", false, diameter, &c->molecule_diameter_m);
    (void)scn_get_number(aero, "body_flap_deg", false, deflection, &c->body_flap_deg);
    (void)scn_get_number(aero, "speed_brake_deg", false, deflection, &c->speed_brake_deg);
    if (id != AERO_DB_ELLIPSLED) {
        scn_only_with(aero, "body_flap_deg", "model: ellipsled");
        scn_only_with(aero, "speed_brake_deg", "model: ellipsled");
    }
    load_dispersions(aero, &c->disp);
    load_trim(aero, &out->vehicle.aero_trim);
}

#define FIRST_DB_KEY 6 /* scn_aero_keys[6...]: the database keys */

void scn_reject_aero_db(const scn_map_t *aero)
{
    for (size_t i = FIRST_DB_KEY; scn_aero_keys[i] != NULL; i++) {
        scn_only_with(aero, scn_aero_keys[i],
                      "a database model (mer|genesis|microprobe|ellipsled|hiad)");
    }
}
