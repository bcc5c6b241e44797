# Titan aerocapture with FNPAG guidance (fsw/guidance/fnpag; Lu, Cerimele, Tigges & Matz,
# "Optimal aerocapture guidance", JGCD 38(4), 2015) through the bank pseudo-controller: the
# vehicle, entry state, target orbit, bank limits and lateral corridor of titan_aerocapture.yaml
# (HYPAS, sources there), for the side-by-side comparison of docs/guidance/fnpag.md. FNPAG's
# own settings were tuned on the tuning set of docs/guidance/fnpag.md only.
scenario: titan_fnpag_aerocapture
planet: titan
rotation: true
gravity: {model: j2}
atmosphere:
  model: titan
vehicle:
  mass_kg: 883
  ref_area_m2: 11.045
  ref_length_m: 3.75
  nose_radius_m: 0.94
  aero: {model: constant, cd: 0.889, cl: 0.2223}
initial:
  frame: inertial
  altitude_m: 1000000
  latitude_deg: 0
  longitude_deg: 0
  velocity_mps: 6500
  fpa_deg: -36
  azimuth_deg: 80
fsw:
  frame_hz: 10
  guidance:
    mode: fnpag
    fnpag:
      lift_drag: 0.25
      ballistic_coeff_kgm2: 90
      bank_min_deg: 15
      bank_max_deg: 165
      bank_plan_deg: 120
      switch_tol_jpkg: 1.0e5
      density_memory_s: 60
      density_bias_gain: 0.02
      final_reserve_deg: 30
      final_reserve_fraction: 0.5
      final_reserve_knee_deg: 125
      corridor_deg: -0.4
      corridor_deg_per_kmps: 0.35
      exit_altitude_m: 1000000
      max_time_s: 3000
      step_s: 4
      rate_hz: 0.5
      target: {apoapsis_alt_m: 1700000, periapsis_alt_m: 1700000, inclination_deg: 10}
  controller: {mode: bank_pc, max_rate_dps: 30, max_accel_dps2: 10}
plant: {dt_s: 0.01}
stop: {exit_altitude_m: 1000000, altitude_m: 0, time_s: 6000}
output: {rate_hz: 1}
