# Titan aerocapture with HYPAS guidance through the bank pseudo-controller (report §5.2.1).
# Where the numbers come from (published values, rounded): Titan Explorer aerocapture systems
#   analysis (Lockwood et al. 2003, NASA/TM-2003-212275; guidance: Way 2003, "Titan
#   aerocapture guidance", HYPAS): 70 deg sphere-cone aeroshell, L/D 0.25, ballistic
#   coefficient ~90 kg/m^2, entry ~6.5 km/s inertial at the 1000 km interface, target
#   apoapsis 1700 km; bank rate 30 deg/s.
# Approximations: constant C_D, C_L (C_L/C_D = 0.25); mass 883 kg and a 3.75 m diameter give
#   beta = 883 / (0.889 * 11.04) = 90 kg/m^2; entry flight-path angle -36 deg (inside the
#   published corridor); target inclination within 0.2 deg of the entry plane; the mean
#   Titan profile of data/atmos/titan_mean.txt, no winds.
scenario: titan_aerocapture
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
    mode: hypas
    hypas:
      scale_height_m: 40000
      hdot_gain_pa_s_per_m: 30
      exit_hdot_gain_pa_s_per_m: 100
      lift_drag: 0.25
      ballistic_coeff_kgm2: 90
      capture_decel_g: 0.002
      limit_bank: true
      bank_min_deg: 15
      bank_max_deg: 165
      corridor_deg: -0.4
      corridor_deg_per_kmps: 0.35
      target: {apoapsis_alt_m: 1700000, periapsis_alt_m: 1700000, inclination_deg: 10}
  controller: {mode: bank_pc, max_rate_dps: 30, max_accel_dps2: 10}
plant: {dt_s: 0.01}
stop: {exit_altitude_m: 1000000, altitude_m: 0, time_s: 6000}
output: {rate_hz: 1}
