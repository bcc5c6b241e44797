# Light lockstep scenario for the DDS benchmark (tools/bench/dds_bench.sh): one plant step per
# FSW frame (100 Hz), no atmosphere, telemetry once a second, 100 s = 10000 frames, so the
# frame rate measures the transport and the protocol, not the physics.
scenario: dds_light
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
stop: {time_s: 100}
output: {rate_hz: 1}
