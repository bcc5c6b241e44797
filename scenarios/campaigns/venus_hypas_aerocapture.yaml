# SPDX-License-Identifier: Apache-2.0
# Monte Carlo of the Venus HYPAS aerocapture: edl mc scenarios/venus_aerocapture.yaml
#   --dispersions scenarios/campaigns/venus_hypas_aerocapture.yaml  (full size: 2000 trials)
# Published result it is compared with: 100 % captured and 99.87 % within a 90 m/s correction
#   budget (Lockwood et al., "Aerocapture Systems Analysis for a Venus Mission",
#   NASA/TM-2006-214291, HYPAS Monte Carlo by Starr and Westhelle).
# Dispersions (3 sigma): entry flight-path angle +-0.2 deg, inertial speed +-3 m/s, the Venus
#   atmosphere perturbed (a new seed each trial) with +-3 sigma density scaling across the
#   campaign (rpscale), C_D and C_L 5 %, mass 1 %: of the order of that study's, which are not
#   all public; ours are engineering values, not its table.
set:
  atmosphere.perturbation: {mode: perturbed, seed: 1}
dispersions:
  atmosphere.perturbation.seed: per_trial
  atmosphere.perturbation.rpscale: {uniform: {min: 0.5, max: 1.5}}
  initial.fpa_deg: {normal: {sigma: 0.0667, truncate: 4}}
  initial.velocity_mps: {normal: {sigma: 1.0, truncate: 4}}
  vehicle.aero.cd: {normal: {sigma: 0.0167, relative: true, truncate: 4}}
  vehicle.aero.cl: {normal: {sigma: 0.0167, relative: true, truncate: 4}}
  vehicle.mass_kg: {normal: {sigma: 3.06, truncate: 4}}
success:
  - "aerocapture.outcome == captured"
  - "aerocapture.dv_total_mps <= 90"
aerocapture: {dv_budget_mps: 90}
trials: 2000
seed: 2006
