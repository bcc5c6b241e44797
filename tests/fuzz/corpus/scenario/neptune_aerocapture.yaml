# Neptune aerocapture with HYPAS guidance through the bank pseudo-controller (report §5.2.1).
# Where the numbers come from (published values, rounded): Neptune aerocapture systems
#   analysis (Lockwood et al. 2006, NASA/TM-2006-214300; HYPAS: Starr 2004, AIAA 2004-4955):
#   ellipsled, L/D 0.8, ballistic coefficient ~895 kg/m^2, entry ~29 km/s inertial at
#   1000 km, target apoapsis ~430 000 km (Triton science orbit).
# Approximations: constant C_D, C_L; mass 2720 kg on C_D S = 3.04 m^2 gives beta 895; entry
#   flight-path angle (-12.8 deg, the centre of the corridor -13.94 ... -11.71 deg) and gains
#   ours; the mean Neptune profile of data/atmos/neptune_mean.txt, no winds.
scenario: neptune_aerocapture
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
    mode: hypas
    hypas:
      scale_height_m: 50000
      lift_drag: 0.8
      ballistic_coeff_kgm2: 895
      capture_decel_g: 0.002
      hdot_gain_pa_s_per_m: 30
      exit_hdot_gain_pa_s_per_m: 500
      limit_bank: true
      bank_min_deg: 15
      bank_max_deg: 165
      corridor_deg: -1.6
      corridor_deg_per_kmps: 0.08
      target: {apoapsis_alt_m: 430000000, periapsis_alt_m: 3000000, inclination_deg: 20}
  controller: {mode: bank_pc, max_rate_dps: 30, max_accel_dps2: 10}
plant: {dt_s: 0.01}
stop: {exit_altitude_m: 1000000, altitude_m: 0, time_s: 4000}
output: {rate_hz: 1}
