# Galileo-probe-like ballistic Jupiter entry from 450 km above 1 bar (entry interface) to parachute Mach 0.9.
# Where the numbers come from (published values, rounded): entry mass 339 kg, 1.26 m 45 deg
#   sphere-cone (nose radius 0.22 m), hypersonic C_D ~1.05, entry speed 47.4 km/s relative
#   to the atmosphere at flight-path angle -8.4 deg near 6.5 N: Seiff et al. 1998, JGR
#   103(E10):22857 (Galileo probe atmospheric structure); parachute near Mach 0.9.
# Approximations: constant mass and C_D (the real probe ablated ~80 kg of heat shield);
#   representative longitude; the Galileo ASI mean profile of data/atmos/jupiter_mean.txt with
#   its mean zonal wind; Sutton-Graves k for H2/He is approximate (data/planets.txt).
scenario: galileo_jupiter
planet: jupiter
rotation: true
gravity: {model: zonal}
atmosphere:
  model: jupiter
  winds: mean
vehicle:
  mass_kg: 339
  ref_area_m2: 1.2469          # pi/4 * 1.26^2
  ref_length_m: 1.26
  nose_radius_m: 0.22
  aero: {model: constant, cd: 1.05, cl: 0.0}
initial:
  frame: relative
  altitude_m: 450000
  latitude_deg: 6.5
  longitude_deg: 4.5
  velocity_mps: 47400
  fpa_deg: -8.4
  azimuth_deg: 90
fsw:
  frame_hz: 50
  guidance: {mode: none}
  controller: {mode: perfect}
plant: {dt_s: 0.002}
stop: {mach_below: 0.9, altitude_m: -10000, time_s: 1000}
output: {rate_hz: 10}
events:
  - {name: mach_5, mach_below: 5}
