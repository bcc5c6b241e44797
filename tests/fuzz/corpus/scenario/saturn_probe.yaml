# Notional Saturn atmospheric probe: ballistic entry from 1000 km above 1 bar to Mach 0.9.
# Where the numbers come from: a Galileo-class 45 deg sphere-cone probe (Seiff et al. 1998:
#   1.26 m, nose radius 0.22 m, C_D ~1.05), 300 kg; entry speed 26000 m/s relative to the
#   atmosphere at -19 deg, of the order of the outer-planet probe studies (NASA Ice Giants
#   Pre-Decadal Survey Mission Study, 2017; Saturn probe studies for the 2013 Decadal Survey).
# Approximations: notional vehicle and entry state; constant C_D; the mean profile of
#   data/atmos/saturn_mean.txt with its equatorial mean zonal wind; Sutton-Graves k for H2/He
#   is approximate (data/planets.txt).
scenario: saturn_probe
planet: saturn
rotation: true
gravity: {model: zonal}
atmosphere:
  model: saturn
  winds: mean
vehicle:
  mass_kg: 300
  ref_area_m2: 1.2469          # pi/4 * 1.26^2
  ref_length_m: 1.26
  nose_radius_m: 0.22
  aero: {model: constant, cd: 1.05, cl: 0.0}
initial:
  frame: relative
  altitude_m: 1000000
  latitude_deg: 5.0
  longitude_deg: 0.0
  velocity_mps: 26000
  fpa_deg: -19
  azimuth_deg: 90
fsw:
  frame_hz: 50
  guidance: {mode: none}
  controller: {mode: perfect}
plant: {dt_s: 0.005}
stop: {mach_below: 0.9, altitude_m: -10000, time_s: 2000}
output: {rate_hz: 10}
events:
  - {name: mach_5, mach_below: 5}
