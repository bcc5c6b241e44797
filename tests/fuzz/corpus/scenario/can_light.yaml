# tools/bench/dds_light.yaml cut to 10 s (1000 frames of one plant step each) for the CAN
# benchmark figures inside the emulated vcan VM.
scenario: can_light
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
  frame_hz: 100
  guidance: {mode: none}
plant: {dt_s: 0.01}
stop: {time_s: 10}
output: {rate_hz: 1}
