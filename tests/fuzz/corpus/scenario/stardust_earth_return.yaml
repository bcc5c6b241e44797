# Earth capsule return: a Stardust-like ballistic sample-return capsule, entry interface to
# drogue-deploy Mach.
# Where the numbers come from (published Stardust SRC values, rounded):
#   mass 45.8 kg, diameter 0.811 m (60 deg sphere-cone), nose radius 0.2202 m, continuum
#   C_D ~1.45 (the 60 deg cone of docs/models.md), inertial entry speed
#   12.9 km/s at inertial flight-path angle -8.2 deg, entry interface 125 km altitude:
#   Desai, Lyons, Tooley & Kangas, "Entry, Descent, and Landing Operations Analysis for the
#   Stardust Entry Capsule", JSR 45(6), 2008; drogue deployment near Mach 1.4 (same paper).
# Approximations: representative entry-interface latitude/longitude/azimuth; constant C_D for
# all regimes (the 60 deg database comes with the aero models); US Standard Atmosphere 1976.
scenario: stardust_earth_return
planet: earth
rotation: true
gravity: {model: zonal}
atmosphere:
  model: earth
vehicle:
  mass_kg: 45.8
  ref_area_m2: 0.51657         # pi/4 * 0.811^2
  ref_length_m: 0.811
  nose_radius_m: 0.2202
  aero: {model: constant, cd: 1.45, cl: 0.0}
initial:
  frame: inertial
  altitude_m: 125000
  latitude_deg: 42.0
  longitude_deg: -128.0
  velocity_mps: 12900
  fpa_deg: -8.2
  azimuth_deg: 122
fsw:
  frame_hz: 50
  guidance: {mode: constant_bank, bank_deg: 0}
plant: {dt_s: 0.01}
stop: {mach_below: 1.4, altitude_m: 0, time_s: 1000}
output: {rate_hz: 10}
events:
  - {name: below_60km, altitude_below_m: 60000}
