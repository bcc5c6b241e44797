# Venus aerocapture with FNPAG guidance (fsw/guidance/fnpag; Lu, Cerimele, Tigges & Matz,
# "Optimal aerocapture guidance", JGCD 38(4), 2015) through the bank pseudo-controller: the
# vehicle, entry state, target orbit, bank limits and lateral corridor of venus_aerocapture.yaml
# (HYPAS), for the side-by-side comparison of docs/guidance/fnpag.md. Sources of the vehicle and
# entry state: venus_aerocapture.yaml. FNPAG's own settings (predictor step, rate, density
# filter) were tuned on the tuning set of docs/guidance/fnpag.md only.
scenario: venus_fnpag_aerocapture
planet: venus
rotation: true
gravity: {model: j2}
atmosphere:
  model: venus
vehicle:
  mass_kg: 917
  ref_area_m2: 5.5154
  ref_length_m: 2.65
  nose_radius_m: 0.66
  aero: {model: constant, cd: 1.458, cl: 0.3645}
initial:
  frame: inertial
  altitude_m: 150000
  latitude_deg: 0
  longitude_deg: 0
  velocity_mps: 11250
  fpa_deg: -5.5
  azimuth_deg: 0
fsw:
  frame_hz: 10
  guidance:
    mode: fnpag
    fnpag:
      lift_drag: 0.25
      ballistic_coeff_kgm2: 114
      bank_min_deg: 15
      bank_max_deg: 165
      bank_plan_deg: 122
      switch_tol_jpkg: 1.0e5
      density_memory_s: 60
      density_bias_gain: 0.02
      final_reserve_deg: 30
      final_reserve_fraction: 0.5
      final_reserve_knee_deg: 125
      corridor_deg: -0.6
      corridor_deg_per_kmps: 0.1
      exit_altitude_m: 150000
      target: {apoapsis_alt_m: 300000, periapsis_alt_m: 300000, inclination_deg: 90}
  controller: {mode: bank_pc, max_rate_dps: 30, max_accel_dps2: 10}
plant: {dt_s: 0.01}
stop: {exit_altitude_m: 150000, altitude_m: 0, time_s: 3000}
output: {rate_hz: 1}
