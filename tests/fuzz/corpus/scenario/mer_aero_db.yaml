# MER-like ballistic Mars entry on the 70 deg sphere-cone database (vehicle.aero model mer),
# from entry interface to parachute-deploy Mach 1.8. Same vehicle and entry state as
# mer_ballistic.yaml (published MER-A "Spirit" values: Desai & Knocke, AIAA 2004-5092):
#   entry mass 827 kg, 2.65 m aeroshell, nose radius 0.66 m, inertial 5.63 km/s at -11.49 deg.
# cg on the axis 0.27 D aft of the nose (MER-like x_cg/D; no radial offset: ballistic, alpha 0).
# Approximations: representative entry latitude/longitude/azimuth; the engineering 70 deg
# database of data/aero/mer.txt (not the NASA MER database); Mars mean atmosphere.
scenario: mer_aero_db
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
  aero: {model: mer, xcg_m: 0.7155}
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
  - {name: mach_12, mach_below: 12}
  - {name: mach_8, mach_below: 8}
