# SPDX-License-Identifier: Apache-2.0
# Held-out robustness of HYPAS aerocapture guidance, for any of the five shipped aerocapture
# scenarios (earth, mars, neptune, titan, venus): edl mc scenarios/BODY_aerocapture.yaml
#   --dispersions scenarios/campaigns/hypas_heldout.yaml   (scripts/hypas-heldout runs all five)
# The HYPAS gains were tuned on each body's mean atmosphere at the nominal entry angle, and the
# robustness table of docs/guidance/hypas.md was flown on perturbation seeds 1-8 at that angle.
# None of these trials is one of those cases: every trial draws its own perturbation seed (a
# 32-bit value from the trial's stream), its entry angle and speed, and scales the density
# perturbations (rpscale) across the campaign; the aerodynamics and mass are dispersed too.
# Values (3 sigma): entry flight-path angle +-0.2 deg, speed +-3 m/s, C_D and C_L 5 %, mass 1 %
# (engineering values of the order of the published HYPAS Monte Carlo studies, not theirs).
set:
  atmosphere.perturbation: {mode: perturbed, seed: 1}
dispersions:
  atmosphere.perturbation.seed: per_trial
  atmosphere.perturbation.rpscale: {uniform: {min: 0.5, max: 1.5}}
  initial.fpa_deg: {normal: {sigma: 0.0667, truncate: 4}}
  initial.velocity_mps: {normal: {sigma: 1.0, truncate: 4}}
  vehicle.aero.cd: {normal: {sigma: 0.0167, relative: true, truncate: 4}}
  vehicle.aero.cl: {normal: {sigma: 0.0167, relative: true, truncate: 4}}
  vehicle.mass_kg: {normal: {sigma: 0.00333, relative: true, truncate: 4}}
success:
  - "aerocapture.outcome == captured"
  - "aerocapture.apoapsis_error_pct < 5"
  - "aerocapture.apoapsis_error_pct > -5"
aerocapture: {dv_budget_mps: 90}
trials: 500
seed: 9031
