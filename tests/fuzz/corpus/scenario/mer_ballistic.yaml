# MER-like ballistic Mars entry, from entry interface to parachute-deploy Mach.
# Where the numbers come from (published MER-A "Spirit" values, rounded):
#   entry mass 827 kg, 2.65 m aeroshell (70 deg sphere-cone, nose radius 0.66 m),
#   hypersonic C_D ~1.68 (ballistic coefficient ~90 kg/m^2), inertial entry speed 5.63 km/s at
#   inertial flight-path angle -11.49 deg, entry interface ~125 km altitude:
#   Desai & Knocke, "Mars Exploration Rovers Entry, Descent, and Landing Trajectory Analysis",
#   AIAA 2004-5092; MER parachute deployment near Mach 1.8 (same paper).
# Approximations: the entry interface latitude/longitude/azimuth are representative (not the
# flown values); constant C_D (the 70 deg database comes with the aero models); the Mars mean
# atmosphere of data/atmos/mars_mean.txt (one season and place, not Mars-GRAM).
scenario: mer_ballistic
planet: mars
rotation: true
gravity: {model: zonal}
atmosphere:
  model: mars
vehicle:
  mass_kg: 827
  ref_area_m2: 5.5155          # pi/4 * 2.65^2
  ref_length_m: 2.65
  nose_radius_m: 0.66
  aero: {model: constant, cd: 1.68, cl: 0.0}
initial:
  frame: inertial
  altitude_m: 125000
  latitude_deg: -10.0
  longitude_deg: 160.0
  velocity_mps: 5630
  fpa_deg: -11.49
  azimuth_deg: 95
fsw:
  frame_hz: 50
  guidance: {mode: constant_bank, bank_deg: 0}
  controller: {mode: perfect}
plant: {dt_s: 0.01}
stop: {mach_below: 1.8, altitude_m: 0, time_s: 1000}
output: {rate_hz: 10}
events:
  - {name: peak_heating_region, dynamic_pressure_above_pa: 5000}
  - {name: mach_5, mach_below: 5}
