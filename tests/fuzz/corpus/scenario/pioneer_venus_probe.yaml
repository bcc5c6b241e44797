# Pioneer Venus Large Probe-like ballistic Venus entry to parachute-deploy Mach.
# Where the numbers come from (published values, rounded): entry mass 316 kg, 1.42 m 45 deg
#   sphere-cone (nose radius 0.367 m), hypersonic C_D ~1.05, entry speed ~11.5 km/s relative to
#   the atmosphere at flight-path angle ~-32 deg, 200 km: Seiff et al. 1980, JGR 85(A13):7903
#   (Pioneer Venus probe structure measurements); parachute deployment near Mach 0.8.
# Approximations: constant C_D; representative latitude/longitude/azimuth; the VIRA-based
#   mean profile of data/atmos/venus_mean.txt with its mean (superrotating) winds.
scenario: pioneer_venus_probe
planet: venus
rotation: true
gravity: {model: j2}
atmosphere:
  model: venus
  winds: mean
vehicle:
  mass_kg: 316
  ref_area_m2: 1.5837          # pi/4 * 1.42^2
  ref_length_m: 1.42
  nose_radius_m: 0.367
  aero: {model: constant, cd: 1.05, cl: 0.0}
initial:
  frame: relative
  altitude_m: 200000
  latitude_deg: 4.4
  longitude_deg: 304.0
  velocity_mps: 11540
  fpa_deg: -32.4
  azimuth_deg: 270
fsw:
  frame_hz: 50
  guidance: {mode: none}
  controller: {mode: perfect}
plant: {dt_s: 0.005}
stop: {mach_below: 0.8, altitude_m: 0, time_s: 1000}
output: {rate_hz: 10}
events:
  - {name: mach_5, mach_below: 5}
