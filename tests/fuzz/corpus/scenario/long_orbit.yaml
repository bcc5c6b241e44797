# A run that lasts far longer than any test: the 400 km circular Earth orbit of
# scenarios/earth_circular_orbit.yaml flown at a 50 Hz FSW frame for 10^6 s (5*10^7 frames).
# The DDS process tests kill one side of it mid-run.
scenario: long_orbit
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
  frame_hz: 50
  guidance: {mode: none}
plant: {dt_s: 0.02}
stop: {time_s: 1000000}
output: {rate_hz: 10}
