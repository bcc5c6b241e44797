# SPDX-License-Identifier: Apache-2.0
# Monte Carlo of the MER-like ballistic entry: edl mc scenarios/mer_ballistic.yaml
#   --dispersions scenarios/campaigns/mer_entry.yaml  (full size: 2000 trials)
# Metrics of interest: peak g (peak.sensed_accel_g), the parachute-deploy altitude and Mach
#   (the run stops at Mach 1.8: final.altitude_m, final.mach), the Mach 5 altitude.
# Dispersions (3 sigma): entry flight-path angle +-0.12 deg (MER's delivery, Desai & Knocke,
#   "Mars Exploration Rovers Entry, Descent, and Landing Trajectory Analysis", AIAA
#   2004-5092), inertial speed +-2 m/s; the Mars atmosphere perturbed (a new seed each trial)
#   with perturbed winds; C_D 5 % (relative), mass 1 %: the last three engineering values.
set:
  atmosphere.perturbation: {mode: perturbed, seed: 1}
  atmosphere.winds: perturbed
dispersions:
  atmosphere.perturbation.seed: per_trial
  initial.fpa_deg: {normal: {sigma: 0.04, truncate: 4}}
  initial.velocity_mps: {normal: {sigma: 0.667, truncate: 4}}
  vehicle.aero.cd: {normal: {sigma: 0.0167, relative: true, truncate: 4}}
  vehicle.mass_kg: {normal: {sigma: 2.76, truncate: 4}}
success:
  - "peak.sensed_accel_g < 10"
  - "final.altitude_m > 5000"
trials: 2000
seed: 2004
