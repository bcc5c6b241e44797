# Circular low Earth orbit without atmosphere, one revolution: a two-body check of the plant.
# Numbers: a 400 km circular orbit (equatorial radius 6378.137 km + 400 km) at 51.6 deg
# inclination (ISS-like), started over the equator. Circular speed sqrt(GM/r) with
# GM = 3.986004418e14 m^3/s^2 (data/planets.txt): 7668.56 m/s; period 2 pi sqrt(r^3/GM) =
# 5553.6 s. Azimuth for that inclination at the equator: asin(cos 51.6 deg) = 38.40 deg.
# Point-mass gravity, so apoapsis and periapsis should stay at 400 km (summary.json orbit{}).
scenario: earth_circular_orbit
planet: earth
rotation: true
gravity: {model: point}
atmosphere:
  model: none
vehicle:
  mass_kg: 1000
  ref_area_m2: 1.0
  ref_length_m: 1.0
  nose_radius_m: 1.0
  aero: {model: constant, cd: 2.2, cl: 0.0}
initial:
  frame: inertial
  altitude_m: 400000
  latitude_deg: 0
  longitude_deg: 0
  velocity_mps: 7668.56
  fpa_deg: 0
  azimuth_deg: 38.40
fsw:
  frame_hz: 10
  guidance: {mode: none}
plant: {dt_s: 0.1}
stop: {time_s: 5553.6}
output: {rate_hz: 1}
