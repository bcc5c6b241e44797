/* SPDX-License-Identifier: Apache-2.0
 *
 * The atmosphere: mapping of a scenario (docs/scenarios.md): the model (none,
 * exponential, or one of the eight body models), and the GRAM-style inputs of report section
 * 5.5.1 mapped to keys: perturbation {mode (IATMFL3 0-9 by name), seed (IATMFL2; the same
 * seed gives the same, correlated atmosphere - IATMFL1), rpscale (RPSCALE), corlmin
 * (CORLMIN)}, winds (NPC(6) = 4 with IATMFL4), fminmax (FMINMAX, Titan and Neptune) and an
 * auxiliary profile {file, near_deg, far_deg} (PROFILE, PROFNEAR, PROFFAR).
 */
#include "scenario_yaml.h"

#include <string.h>

#define DEG_TO_RAD (3.14159265358979323846 / 180.0)

/* Names of perturbation.mode in IATMFL3 order (0..9), and of winds (IATMFL4-style). */
const char *const SCENARIO_ATMOS_MODE_NAMES[] = {"mean",
                                                 "perturbed",
                                                 "low1",
                                                 "high1",
                                                 "cospar",
                                                 "low1_perturbed",
                                                 "high1_perturbed",
                                                 "cospar_perturbed",
                                                 "low3",
                                                 "high3",
                                                 NULL};
const char *const SCENARIO_WIND_MODE_NAMES[] = {"none", "mean", "perturbed", NULL};

/* Model names in scenario_atmos_t order; the body models need that planet. */
static const char *const MODELS[] = {"none",    "exponential", "earth",   "mars",
                                     "venus",   "titan",       "neptune", "uranus",
                                     "jupiter", "saturn",      NULL};

static void load_perturbation(const scn_map_t *atmos, scenario_t *out)
{
    static const char *const keys[] = {"mode", "seed", "rpscale", "corlmin", NULL};
    static const scn_range_t unit = {0.0, 1.0, false, false};
    static const scn_range_t rpscale = {0.0, 2.0, false, false};
    scn_map_t p;
    if (scn_get_map(atmos, "perturbation", false, keys, &p) != SCN_OK) {
        return;
    }
    (void)scn_get_enum(&p, "mode", false, SCENARIO_ATMOS_MODE_NAMES, NULL, NULL,
                       &out->atmosphere.mode);
    (void)scn_get_uint32(&p, "seed", false, &out->atmosphere.seed);
    (void)scn_get_number(&p, "rpscale", false, rpscale, &out->atmosphere.rpscale);
    (void)scn_get_number(&p, "corlmin", false, unit, &out->atmosphere.corlmin);
}

static void load_profile(const scn_map_t *atmos, scenario_t *out)
{
    static const char *const keys[] = {"file", "near_deg", "far_deg", NULL};
    static const scn_range_t angle = {0.0, 180.0, false, false};
    scn_map_t p;
    if (scn_get_map(atmos, "profile", false, keys, &p) != SCN_OK) {
        return;
    }
    double near_deg = 0.0;
    double far_deg = 0.0;
    (void)scn_get_file(&p, "file", true, out->source_path, out->atmosphere.profile_file,
                       sizeof out->atmosphere.profile_file);
    if (scn_get_number(&p, "near_deg", true, angle, &near_deg) == SCN_OK &&
        scn_get_number(&p, "far_deg", true, angle, &far_deg) == SCN_OK && far_deg < near_deg) {
        scn_error(p.ctx, scn_map_value(&p, "far_deg"), "atmosphere.profile.far_deg",
                  "must be >= near_deg");
    }
    out->atmosphere.profile_near_rad = near_deg * DEG_TO_RAD;
    out->atmosphere.profile_far_rad = far_deg * DEG_TO_RAD;
}

/* Keys that only mean something for a body model. */
static void load_gram(const scn_map_t *a, int model, scenario_t *out)
{
    static const scn_range_t fminmax = {-1.0, 1.0, false, false};
    const bool body = model != SCN_ATMOS_NONE && model != SCN_ATMOS_EXPONENTIAL;
    if (!body) {
        scn_only_with(a, "winds", "a body model (earth, mars, venus, ...)");
        scn_only_with(a, "profile", "a body model (earth, mars, venus, ...)");
    }
    if (model != SCN_ATMOS_TITAN && model != SCN_ATMOS_NEPTUNE) {
        scn_only_with(a, "fminmax", "model: titan or neptune");
    }
    load_perturbation(a, out);
    if (!body && out->atmosphere.mode != 0) {
        scn_error(a->ctx, scn_map_value(a, "perturbation"), "atmosphere.perturbation.mode",
                  "modes other than mean need a body model (earth, mars, venus, ...)");
    }
    int w = 0;
    if (scn_get_enum(a, "winds", false, SCENARIO_WIND_MODE_NAMES, NULL, NULL, &w) == SCN_OK) {
        out->atmosphere.winds = (scenario_winds_t)w;
    }
    (void)scn_get_number(a, "fminmax", false, fminmax, &out->atmosphere.fminmax);
    load_profile(a, out);
}

void scn_load_atmosphere(const scn_map_t *root, scenario_t *out)
{
    static const char *const keys[] = {"model",         "rho0_kgm3",    "scale_height_m",
                                       "temperature_k", "perturbation", "winds",
                                       "fminmax",       "profile",      NULL};
    static const scn_range_t positive = {0.0, INFINITY, true, false};
    scn_map_t a;
    if (scn_get_map(root, "atmosphere", true, keys, &a) != SCN_OK) {
        return;
    }
    int model = 0;
    if (scn_get_enum(&a, "model", true, MODELS, NULL, NULL, &model) != SCN_OK) {
        return;
    }
    out->atmosphere.model = (scenario_atmos_t)model;
    if (model == SCN_ATMOS_EXPONENTIAL) {
        (void)scn_get_number(&a, "rho0_kgm3", true, positive, &out->atmosphere.rho0_kgm3);
        (void)scn_get_number(&a, "scale_height_m", true, positive, &out->atmosphere.scale_height_m);
        (void)scn_get_number(&a, "temperature_k", false, positive, &out->atmosphere.temperature_k);
    } else {
        scn_only_with(&a, "rho0_kgm3", "model: exponential");
        scn_only_with(&a, "scale_height_m", "model: exponential");
        scn_only_with(&a, "temperature_k", "model: exponential");
    }
    if (model >= SCN_ATMOS_EARTH && strcmp(MODELS[model], out->planet) != 0 &&
        out->planet[0] != '\0') {
        scn_error(a.ctx, scn_map_value(&a, "model"), "atmosphere.model",
                  "the %s model needs planet: %s (planet is %s)", MODELS[model], MODELS[model],
                  out->planet);
    }
    load_gram(&a, model, out);
}
