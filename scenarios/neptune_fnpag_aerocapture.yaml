# Neptune aerocapture with FNPAG guidance (fsw/guidance/fnpag; Lu, Cerimele, Tigges & Matz,
# "Optimal aerocapture guidance", JGCD 38(4), 2015) through the bank pseudo-controller: the
# vehicle, entry state, target orbit, bank limits and lateral corridor of neptune_aerocapture.yaml
# (HYPAS, sources there), for the side-by-side comparison of docs/guidance/fnpag.md. FNPAG's
# own settings were tuned on the tuning set of docs/guidance/fnpag.md only.
scenario: neptune_fnpag_aerocapture
planet: neptune
rotation: true
gravity: {model: zonal}
atmosphere:
  model: neptune
vehicle:
  mass_kg: 2720
  ref_area_m2: 3.04
  ref_length_m: 5.0
  nose_radius_m: 1.0
  aero: {model: constant, cd: 1.0, cl: 0.8}
initial:
  frame: inertial
  altitude_m: 1000000
  latitude_deg: 0
  longitude_deg: 0
  velocity_mps: 29000
  fpa_deg: -12.8
  azimuth_deg: 70
fsw:
  frame_hz: 10
  guidance:
    mode: fnpag
    fnpag:
      lift_drag: 0.8
      ballistic_coeff_kgm2: 895
      bank_min_deg: 15
      bank_max_deg: 165
      bank_plan_deg: 120
      switch_tol_jpkg: 1.0e6
      density_memory_s: 60
      density_bias_gain: 0.02
      corridor_deg: -1.6
      corridor_deg_per_kmps: 0.08
      exit_altitude_m: 1000000
      max_time_s: 3000
      step_s: 2
      coarse_step_factor: 1 # its 430,000 km apoapsis is too sensitive: 4 moves it by 41 km
      target: {apoapsis_alt_m: 430000000, periapsis_alt_m: 3000000, inclination_deg: 20}
  controller: {mode: bank_pc, max_rate_dps: 30, max_accel_dps2: 10}
plant: {dt_s: 0.01}
stop: {exit_altitude_m: 1000000, altitude_m: 0, time_s: 4000}
output: {rate_hz: 1}
