/* SPDX-License-Identifier: Apache-2.0
 *
 * A Monte Carlo dispersion file (docs/monte-carlo.md): values set for the whole campaign,
 * which scenario keys vary and how, correlated blocks given by a covariance, the success
 * criteria and the campaign defaults.
 *
 *   set:                                                        # every trial and the nominal
 *     atmosphere.perturbation: {mode: perturbed, seed: 1}
 *   dispersions:
 *     initial.fpa_deg: {normal: {sigma: 0.1}}                   # nominal + x
 *     vehicle.aero.cd: {normal: {sigma: 0.03, relative: true}}  # nominal x (1 + x)
 *     vehicle.mass_kg: {uniform: {delta: 10}}                   # nominal + U(-10, 10)
 *     atmosphere.perturbation.seed: per_trial
 *     initial.azimuth_deg: {list: [94, 95, 96]}                  # trial k: value k mod 3
 *   correlated:
 *     - keys: [initial.altitude_m, initial.fpa_deg]
 *       covariance: [[100, 0.1], [0.1, 0.0004]]                 # or sigma: + correlation:
 *   success: ["peak.sensed_accel_g < 8"]
 *
 * Errors are "file:line:col: key: message", every one of the file at once; nothing runs.
 */
#ifndef EDL_MC_SPEC_H
#define EDL_MC_SPEC_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "scenario.h"
#include "scenario_source.h"

#define MC_DISPERSIONS_MAX 64 /* keys that vary, correlated ones included */
#define MC_CHOICES_MAX     32
#define MC_GROUPS_MAX      4 /* correlated blocks */
#define MC_GROUP_KEYS_MAX  8 /* keys in one block */
#define MC_CRITERIA_MAX    16
#define MC_PATH_MAX        128
#define MC_TEXT_MAX        96
#define MC_SETS_MAX        16

typedef enum {
    MC_NORMAL = 0, /* sigma, optionally truncated at +-truncate sigma */
    MC_UNIFORM,    /* [lo, hi]: about the nominal (delta) or absolute (min, max) */
    MC_CHOICE,     /* one of the values, by weight */
    MC_LIST,       /* the values in turn: trial k takes value (k / every) mod n (grids, sweeps) */
    MC_PER_TRIAL,  /* a seed drawn per trial, in [1, 2^31 - 1] */
    MC_CORRELATED  /* a row of a correlated block */
} mc_kind_t;

typedef struct {
    char path[MC_PATH_MAX]; /* the scenario key */
    mc_kind_t kind;
    bool relative;      /* nominal x (1 + x) instead of nominal + x */
    bool about_nominal; /* normal, uniform delta, correlated: the draw is added to the nominal */
    double sigma, truncate_sigmas; /* normal (truncate 0: none) */
    double lo, hi;                 /* uniform */
    size_t n_choices;
    char choices[MC_CHOICES_MAX][MC_TEXT_MAX]; /* choice, list: YAML text of each value */
    bool choice_is_yaml[MC_CHOICES_MAX];       /* ... a mapping or list (replaces a whole key) */
    double cum_weight[MC_CHOICES_MAX];         /* choice: cumulative weights, the last 1 */
    uint32_t every;                            /* list: trials per value */
    size_t group, row;                         /* correlated: the block and the key's row in it */
    double nominal;                            /* the scenario's value (about_nominal) */
    bool add_missing;                          /* the key may be absent from the scenario */
    scenario_loc_t at;                         /* in the dispersion file */
} mc_dispersion_t;

typedef struct {
    size_t n;                                          /* keys */
    size_t first;                                      /* their first entry in disp[] */
    double chol[MC_GROUP_KEYS_MAX][MC_GROUP_KEYS_MAX]; /* lower Cholesky factor of the covariance */
} mc_group_t;

/* A value set for the whole campaign (any YAML value; the key may be new to its mapping). */
typedef struct {
    char path[MC_PATH_MAX];
    char text[MC_TEXT_MAX];
    bool is_yaml; /* a mapping or list */
    scenario_loc_t at;
} mc_set_t;

typedef enum { MC_LT = 0, MC_LE, MC_GT, MC_GE, MC_EQ, MC_NE } mc_op_t;

typedef struct {
    char text[MC_PATH_MAX + MC_TEXT_MAX]; /* as written */
    char metric[MC_PATH_MAX];             /* summary.json dotted name */
    mc_op_t op;
    bool is_number;
    double number;
    char word[MC_TEXT_MAX]; /* == / != against a text metric */
} mc_criterion_t;

typedef struct {
    char path[SCENARIO_PATH_MAX]; /* the dispersion file */
    uint32_t digest_crc32;        /* of its bytes */
    size_t n_sets;
    mc_set_t set[MC_SETS_MAX];
    size_t n;
    mc_dispersion_t disp[MC_DISPERSIONS_MAX];
    size_t n_groups;
    mc_group_t group[MC_GROUPS_MAX];
    size_t n_success;
    mc_criterion_t success[MC_CRITERIA_MAX];
    bool have_trials, have_seed;
    uint32_t trials, seed;
    double dv_budget_mps; /* aerocapture.dv_budget_mps: the campaign's dV budget (0: none) */
} mc_spec_t;

/* Reads and checks the dispersion file, then each key against the scenario src (present, a
 * number where the draw is added to it). 0, or -1 with every message in errs. */
int mc_spec_load(const char *path, const scenario_source_t *src, mc_spec_t *out,
                 scenario_errors_t *errs);

/* The overrides of the set: section, in file order, into out (MC_SETS_MAX); their count. */
size_t mc_set_overrides(const mc_spec_t *s, scenario_override_t *out);

/* Whether a criterion holds for a metric value (text NULL: a number). */
bool mc_criterion_holds(const mc_criterion_t *c, double number, const char *text);

#endif
