# Mars aerocapture with HYPAS guidance through the bank pseudo-controller (report §5.2.1).
# Where the numbers come from (published values, rounded): Mars aerocapture studies with
#   HYPAS (CNES Mars Sample Return Orbiter / Premier; Hall, Noca & Bailey 2005, J. Spacecraft
#   Rockets 42:309): 70 deg sphere-cone, L/D 0.25, ballistic coefficient ~100 kg/m^2, entry
#   ~5.7 km/s inertial at 125 km, low circular target orbit (here 400 km).
# Approximations: constant C_D, C_L (2.65 m diameter, mass 810 kg); entry flight-path angle
#   (-10.0 deg, the centre of the full lift-up / lift-down corridor -10.78 ... -9.22 deg) and
#   gains ours; a-priori scale height 8 km, the mean profile's near the 44 km pull-out (the
#   11.1 km often quoted is the surface value); the mean Mars profile of
#   data/atmos/mars_mean.txt, no winds.
scenario: mars_aerocapture
planet: mars
rotation: true
gravity: {model: zonal}
atmosphere:
  model: mars
vehicle:
  mass_kg: 810
  ref_area_m2: 5.5154
  ref_length_m: 2.65
  nose_radius_m: 0.66
  aero: {model: constant, cd: 1.4686, cl: 0.36715}
initial:
  frame: inertial
  altitude_m: 125000
  latitude_deg: 0
  longitude_deg: 0
  velocity_mps: 5700
  fpa_deg: -10.0
  azimuth_deg: 45
fsw:
  frame_hz: 10
  guidance:
    mode: hypas
    hypas:
      scale_height_m: 8000
      lift_drag: 0.25
      ballistic_coeff_kgm2: 100
      capture_decel_g: 0.002
      hdot_gain_pa_s_per_m: 30
      exit_hdot_gain_pa_s_per_m: 200
      limit_bank: true
      bank_min_deg: 15
      bank_max_deg: 165
      corridor_deg: -0.2
      corridor_deg_per_kmps: 0.1
      target: {apoapsis_alt_m: 400000, periapsis_alt_m: 400000, inclination_deg: 45}
  controller: {mode: bank_pc, max_rate_dps: 30, max_accel_dps2: 10}
plant: {dt_s: 0.01}
stop: {exit_altitude_m: 125000, altitude_m: 0, time_s: 3000}
output: {rate_hz: 1}
