/* SPDX-License-Identifier: Apache-2.0
 *
 * FNPAG, the fully numerical predictor-corrector aerocapture guidance of Lu, Cerimele, Tigges &
 * Matz, "Optimal aerocapture guidance", JGCD 38(4), 2015 (docs/guidance/fnpag.md). Beyond the
 * report: its §5.2.1 flies HYPAS (fsw/guidance/hypas).
 *
 * Optimal structure (Lu et al. 2015, from the minimum-ΔV problem): the bank magnitude is
 * bang-bang, sigma_0 (lift up, the smallest bank allowed) until a switch, sigma_d (lift down,
 * the largest) after it; the switch is the only unknown. Here the switch is placed in the
 * inertial specific energy E = V^2/2 - mu/r, which falls monotonically along the pass:
 *   phase 1 (before the switch): solve E_s such that f(E_s) = 0, with the profile
 *     |sigma| = sigma_0 while E > E_s, sigma_d after;
 *   phase 2 (once E <= E_s): the final phase, solve a constant |sigma| in [sigma_0, sigma_d]
 *     for f(sigma) = 0 (Lu et al.'s second phase; it absorbs what the first phase missed).
 *   f = r_a,target / r_a - 1 at the predicted atmospheric exit, r_a = a (1 + e) the Keplerian
 *     apoapsis radius (fsw/lib/orbit.h), negative for an open orbit so that f is continuous
 *     across e = 1 (f -> -1 there); r_a,target / R_eq - 1 when the prediction does not leave
 *     the atmosphere (impact or the step/time limit). f grows with both unknowns (an earlier
 *     switch or more bank: more lift down, more drag, a lower apoapsis).
 * Corrector (fnpag_solver_t below): at most iter_max predictions per guidance call (2 iter_max in
 *   the cycle of the switch, which runs both correctors), from the
 *   last solution, a bracketing search then Illinois steps, within [E_lo, E_now] (E_lo =
 *   -mu / (r_a,target + R_eq), below every energy of a pass to the target: never switch) or
 *   [sigma_0, sigma_d]; the first search step is switch_trust_jpkg / bank_trust_deg, then twice
 *   the bracket the last call ended with (the solution moves little between calls). The switch
 *   corrector also stops once its bracket is narrower than switch_tol_jpkg: across the knife
 *   edge of the switch (open orbit on one side, impact on the other) |f| < tol is rarely met.
 * Predictor: RK4 of the inertial 3-DoF equations, in planet-centred inertial axes,
 *   r'' = g(r) + a_aero,   g: point mass + J2..J4 (referred to R_eq; plant/gravity/gravity.c's
 *   Legendre form),
 *   a_aero = D (-v_rel^) + (L/D) D l^,  D = k rho_tab(h) V_rel^2 / (2 beta),
 *   v_rel = v - omega x r, h the geodetic altitude on the navigation ellipsoid (Bowring's
 *   one-iteration formula, geodesy_altitude_fast_m: within 1.5e-8 m of the exact one), l^ the lift
 *   direction of the plant (plant/dynamics/dynamics.c): cos(sigma) up + sin(sigma) right, "up"
 *   the part of r^ normal to v_rel; rho_tab the on-board table of ln(mean density) (fsw/lib/lut.h,
 *   the top interval's scale height above it), k the density scale factor; the bank magnitude
 *   moves from the modelled current one towards the profile's at bank_rate_dps (the switch takes
 *   (sigma_d - sigma_0) / rate: seconds that matter at the bottom of the pass) and is held over
 *   each step at its value at the step's start. The step is step_s, or coarse_step_factor x
 *   step_s while the drag at the step's start is below coarse_decel (the thin air at both ends
 *   of the pass, where the drag changes the orbit little per step: docs/guidance/fnpag.md#cost);
 *   a step's first evaluation is made at the end of the step before and gives that step's end
 *   tests their altitude and drag (RK4's k1 there: the drag does not depend on the bank). The first
 * phase plans with sigma_d = bank_plan_deg (default bank_max_deg): below bank_max_deg, the final
 * phase keeps authority to bank further down (ours; Lu et al. plan with the limit). It ends at
 * atmospheric exit [climbing and above exit_altitude_m, or climbing with the drag below
 *   FNPAG_EXIT_DRAG_FRAC x start_decel: the rest of the climb is Keplerian to well below the
 *   apoapsis tolerance], at impact (h < the
 *   table's first altitude, or E below -mu / (R_eq + exit_altitude_m): drag only lowers E, so
 *   the vehicle can no longer climb out) or after max_time_s, at most FNPAG_STEPS_MAX steps.
 * Density scale factor: k_meas = rho_meas / rho_tab(h), rho_meas = 2 beta D_s / V_rel^2 with
 *   D_s = -a_s . v_rel^ the sensed drag; k += gain (k_meas - k), both clamped to
 *   [density_factor_min, density_factor_max]; from the first cycle with D_s >= start_decel.
 *   Fading memory (ours): the perturbations of the plant's atmosphere are a first-order Markov
 *   process in distance flown (plant/atmos/atmos_pert.c), whose expected value decays towards
 *   the mean; the predictor flies k(t) = k_b + (k - k_b) exp(-t / density_memory_s), t the
 *   predicted time, k_b a slow factor (the first k_meas, then k_b += density_bias_gain
 *   (k_meas - k_b): the persistent part, e.g. a ballistic-coefficient error or a 3-sigma
 *   atmosphere); density_memory_s = 0 holds k.
 * Final-phase reserve (ours): near sigma_d a density fall late in the pass saturates the constant
 *   bank, and the remaining authority is small there. The final phase's prediction therefore
 *   flies the unknown bank x for the first final_reserve_fraction of the energy still to lose
 *   (down to E_lo, about that of the target orbit, below) and x - R(x) after it, R(x) =
 *   final_reserve_deg (x - knee) / (sigma_d - knee) clamped to [0, final_reserve_deg]
 *   (knee = final_reserve_knee_deg; x - R >= sigma_0): a solution that nears sigma_d banks
 *   down harder now, while the bank has authority, and keeps R of lift-down in reserve for
 *   the end of the pass; x - R(x) grows with x (R' <= 1 for final_reserve_deg <= sigma_d -
 *   knee), so f still grows with x; below the knee the profile is the constant bank, and the
 *   reserve's energy window shrinks with what is left to lose, so it fades towards the exit.
 * L/D estimate (Lu et al.'s phase 2 uses one): (L/D)_meas = |a_s + D_s v_rel^| / D_s, the
 *   sensed lift over the sensed drag, clamped to [1/2, 2] x the nominal lift_drag and filtered
 *   with lift_drag_filter_gain (0: the nominal); the predictor flies the estimate.
 * Lateral channel: bank reversals on the inclination error in the HYPAS corridor
 *   (fsw/lib/bank_reversal.h, shared with HYPAS). Phases (FN_PHASE): 0 before the pass
 *   (sigma_0), 1 before the switch, 2 after it, 3 out of the atmosphere on the way up (the last
 *   command held). Embedded-safe: no heap, loops bounded by FNPAG_STEPS_MAX and iter_max.
 */
#ifndef EDL_FNPAG_H
#define EDL_FNPAG_H

#include <stdbool.h>
#include <stdint.h>

#include "bank_reversal.h"
#include "edl_blocks.h"
#include "geodesy.h"
#include "vec3.h"

#define FNPAG_STEPS_MAX      1500u /* predictor RK4 steps per prediction (loop bound) */
#define FNPAG_ITER_MAX       8u    /* predictions per guidance call (loop bound of iter_max) */
#define FNPAG_EXIT_DRAG_FRAC 0.01  /* exit: climbing with drag below this x start_decel */

typedef enum {
    FNPAG_PHASE_PRE = 0,
    FNPAG_PHASE_BEFORE_SWITCH = 1,
    FNPAG_PHASE_FINAL = 2,
    FNPAG_PHASE_EXIT = 3
} fnpag_phase_t;

typedef enum { FNPAG_END_EXIT = 0, FNPAG_END_IMPACT = 1, FNPAG_END_LIMIT = 2 } fnpag_end_t;

/* The FSW's models of the predictor: the block plus the navigation planet. */
typedef struct {
    fnpag_config_t cfg;
    ellipsoid_t ell;    /* navigation ellipsoid (the core's radii) */
    double omega_radps; /* planet rotation (the core's) */
} fnpag_models_t;

/* The bank profile a prediction flies. */
typedef struct {
    double e_switch_jpkg; /* |bank| = bank_0 while E > e_switch, bank_d after */
    double bank_0_rad;
    double bank_d_rad;
    double bank_now_rad; /* |bank| at the start: it moves to the profile's at bank_rate_dps */
    double sign;         /* +1 right, -1 left */
    double k_rho;        /* density scale factor at the start */
    double k_bias;       /* ... to which it fades over density_memory_s of predicted time */
    double lift_drag;    /* L/D flown */
} fnpag_profile_t;

typedef struct {
    vec3_t r_m, v_mps;    /* PCI state at the end */
    double time_s;        /* to the end */
    double switch_time_s; /* when the profile switched (-1: never) */
    uint32_t steps;
    uint32_t end;        /* fnpag_end_t */
    double apo_radius_m; /* Keplerian apoapsis at atmospheric exit: +inf open, 0 if none */
    double f;            /* corrector function, see above */
} fnpag_prediction_t;

typedef struct {
    fnpag_models_t mod;
    double cycle_s;
    uint32_t phase; /* fnpag_phase_t */
    double k_rho;   /* filtered density scale factor */
    double k_bias;  /* slow density factor (the persistent part) */
    bool k_valid;
    double lift_drag;        /* L/D estimate */
    double e_switch_jpkg;    /* phase 1 solution */
    double bank_final_rad;   /* phase 2 solution */
    double step_energy_jpkg; /* first search step of the next call (phase 1) */
    double step_bank_rad;    /* first search step of the next call (phase 2) */
    double bank_cmd_rad;     /* last command */
    double bank_model_rad;   /* |bank| flown, modelled: the command reached at bank_rate_dps */
    bank_reversal_t rev;
} fnpag_state_t;

typedef struct {
    uint32_t phase;
    double bank_cmd_rad;
    double e_switch_jpkg;
    double switch_time_s;
    double bank_final_rad;
    double pred_apo_alt_m;
    double pred_err;
    double k_rho;
    uint32_t iterations;
    uint32_t pred_steps;
    double wedge_rad;
    uint32_t bnk_sum;
} fnpag_output_t;

/* The corrector, driven one evaluation at a time (no function pointers in the FSW): start it
 * at a guess, evaluate f at fnpag_solver_x(), feed the value, repeat while feed returns true;
 * root then holds the estimate. f must grow with x. It marches from the guess against the sign
 * of f with a step doubling each time until f changes sign or a bound of [lo, hi] is reached (root:
 * that bound), then narrows the bracket by the Illinois (modified regula falsi) rule, which stays
 * inside it: the clipped plateaus of f (impact, open orbits) cannot throw it out. It stops at |f| <
 * tol, once the bracket is narrower than x_tol (0: never) or after n_max evaluations; root is then
 * the next Illinois point of the bracket. */
typedef struct {
    double lo, hi, step, tol, x_tol;
    uint32_t n, n_max;         /* evaluations fed, allowed */
    double x;                  /* the point to evaluate next */
    double x_a, f_a, x_b, f_b; /* bracket once bracketed (f_a, f_b of opposite signs) */
    int side;                  /* Illinois: the end replaced last (-1 a, 1 b, 0 none) */
    bool bracketed, converged;
    double root;
} fnpag_solver_t;

void fnpag_solver_start(fnpag_solver_t *s, double x_guess, double lo, double hi, double step,
                        double tol, double x_tol, uint32_t n_max);
double fnpag_solver_x(const fnpag_solver_t *s);
bool fnpag_solver_feed(fnpag_solver_t *s, double f);

/* 0 ok; -1 on bad arguments. */
int fnpag_init(fnpag_state_t *st, const fnpag_config_t *cfg, const ellipsoid_t *ell,
               double omega_radps, double cycle_s);

/* Table density (kg/m^3, scale factor 1) at geodetic altitude h. */
double fnpag_density(const fnpag_config_t *c, double alt_m);

/* Inertial acceleration (gravity + aerodynamics) of the predictor's models at (r, v) with the
 * bank angle bank_rad, the density factor k_rho and the lift-to-drag ratio lift_drag;
 * *drag_mps2 (may be NULL) the drag. */
vec3_t fnpag_accel(const fnpag_models_t *m, vec3_t r_m, vec3_t v_mps, double bank_rad, double k_rho,
                   double lift_drag, double *drag_mps2);

/* Inertial specific energy V^2/2 - mu/r. */
double fnpag_energy(const fnpag_config_t *c, vec3_t r_m, vec3_t v_mps);

/* Predicts from the PCI state (r, v) under the profile to the end condition. */
fnpag_prediction_t fnpag_predict(const fnpag_models_t *m, vec3_t r_m, vec3_t v_mps,
                                 const fnpag_profile_t *p);

/* Corrector function f of an end state (see above). */
double fnpag_apoapsis_error(const fnpag_config_t *c, double eq_radius_m, uint32_t end,
                            double apo_radius_m);

/* One update of the density factors and the L/D estimate from the sensed acceleration (PCI) at
 * the navigated state; returns true when the drag was high enough to use. */
bool fnpag_density_update(fnpag_state_t *st, vec3_t r_m, vec3_t v_mps, vec3_t accel_mps2,
                          double alt_m);

/* One guidance cycle from the navigated PCI state, altitude and sensed acceleration. */
void fnpag_step(fnpag_state_t *st, vec3_t r_m, vec3_t v_mps, vec3_t accel_mps2, double alt_m,
                fnpag_output_t *out);

#endif
