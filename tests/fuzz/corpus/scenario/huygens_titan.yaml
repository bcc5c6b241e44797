# Huygens-like ballistic Titan entry from 1270 km to pilot-chute Mach 1.5.
# Where the numbers come from (published values, rounded): entry mass 319 kg, 2.7 m 60 deg
#   sphere-cone front shield (nose radius 1.25 m), hypersonic C_D ~1.5 (ballistic coefficient
#   ~37 kg/m^2), entry speed ~6.0 km/s relative at flight-path angle ~-65 deg, 1270 km:
#   Lebreton et al. 2005, Nature 438:758; Kazeminejad et al. 2007, Planet. Space Sci. 55:1845
#   (Huygens entry and descent trajectory reconstruction); pilot chute near Mach 1.5.
# Approximations: constant C_D; representative azimuth; the Yelle-recommended-based mean
#   profile of data/atmos/titan_mean.txt, no winds.
scenario: huygens_titan
planet: titan
rotation: true
gravity: {model: j2}
atmosphere:
  model: titan
vehicle:
  mass_kg: 319
  ref_area_m2: 5.7256          # pi/4 * 2.7^2
  ref_length_m: 2.7
  nose_radius_m: 1.25
  aero: {model: constant, cd: 1.5, cl: 0.0}
initial:
  frame: relative
  altitude_m: 1270000
  latitude_deg: -10.3
  longitude_deg: 192.3
  velocity_mps: 6000
  fpa_deg: -65.4
  azimuth_deg: 90
fsw:
  frame_hz: 50
  guidance: {mode: none}
  controller: {mode: perfect}
plant: {dt_s: 0.01}
stop: {mach_below: 1.5, altitude_m: 0, time_s: 3000}
output: {rate_hz: 10}
events:
  - {name: mach_5, mach_below: 5}
