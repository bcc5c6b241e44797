# Earth aerocapture with HYPAS guidance through the bank pseudo-controller (report §5.2.1):
# the Aeroassist Flight Experiment (AFE) return from geosynchronous transfer, HYPAS's origin.
# Where the numbers come from (published values, rounded): AFE (Cerimele & Gamble 1985,
#   AIAA 85-0348; Gamble et al. 1988): L/D ~0.28, ballistic coefficient ~45 kg/m^2 (mass
#   1700 kg), entry ~9.9 km/s inertial at 122 km, exit to a ~300 km apoapsis.
# Approximations: constant C_D, C_L; entry flight-path angle, gains ours; entry azimuth 61.5 deg
#   puts the entry in the 28.5 deg target plane (the approach targets the plane); the US76 model
#   (data/atmos/us76_upper.txt above 86 km), no winds.
scenario: earth_aerocapture
planet: earth
rotation: true
gravity: {model: zonal}
atmosphere:
  model: earth
vehicle:
  mass_kg: 1700
  ref_area_m2: 27.0
  ref_length_m: 4.25
  nose_radius_m: 2.0
  aero: {model: constant, cd: 1.4, cl: 0.392}
initial:
  frame: inertial
  altitude_m: 122000
  latitude_deg: 0
  longitude_deg: 0
  velocity_mps: 9900
  fpa_deg: -4.6
  azimuth_deg: 61.5
fsw:
  frame_hz: 10
  guidance:
    mode: hypas
    hypas:
      scale_height_m: 7000
      lift_drag: 0.28
      ballistic_coeff_kgm2: 45
      capture_decel_g: 0.002
      hdot_gain_pa_s_per_m: 30
      exit_hdot_gain_pa_s_per_m: 100
      limit_bank: true
      bank_min_deg: 15
      bank_max_deg: 165
      corridor_deg: -0.6
      corridor_deg_per_kmps: 0.1
      target: {apoapsis_alt_m: 300000, periapsis_alt_m: 300000, inclination_deg: 28.5}
  controller: {mode: bank_pc, max_rate_dps: 30, max_accel_dps2: 10}
plant: {dt_s: 0.01}
stop: {exit_altitude_m: 122000, altitude_m: 0, time_s: 3000}
output: {rate_hz: 1}
