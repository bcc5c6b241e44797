# Venus aerocapture with HYPAS guidance through the bank pseudo-controller (report §5.2.1).
# Where the numbers come from (published values, rounded): Venus aerocapture systems analysis
#   (Lockwood et al. 2006, NASA/TM-2006-214291; HYPAS and pseudo-controller Monte Carlo:
#   Starr & Westhelle): 70 deg sphere-cone, L/D 0.25, ballistic coefficient 114 kg/m^2, entry
#   ~11.25 km/s inertial at 150 km, 300 km circular polar science orbit; published result
#   100 % captured, 99.87 % within a 90 m/s correction budget.
# Approximations: constant C_D, C_L (2.65 m diameter, mass 917 kg, C_D 1.458 give beta 114);
#   entry flight-path angle, gains ours (tuned on the mean atmosphere); the mean Venus
#   profile of data/atmos/venus_mean.txt, no winds.
scenario: venus_aerocapture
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
    mode: hypas
    hypas:
      scale_height_m: 4500
      lift_drag: 0.25
      ballistic_coeff_kgm2: 114
      capture_decel_g: 0.002
      hdot_gain_pa_s_per_m: 75
      exit_hdot_gain_pa_s_per_m: 150
      limit_bank: true
      bank_min_deg: 15
      bank_max_deg: 165
      corridor_deg: -0.6
      corridor_deg_per_kmps: 0.1
      target: {apoapsis_alt_m: 300000, periapsis_alt_m: 300000, inclination_deg: 90}
  controller: {mode: bank_pc, max_rate_dps: 30, max_accel_dps2: 10}
plant: {dt_s: 0.01}
stop: {exit_altitude_m: 150000, altitude_m: 0, time_s: 3000}
output: {rate_hz: 1}
