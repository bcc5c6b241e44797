# Every GRAM-style atmosphere key (tests/unit/scenario: test_good_gram).
scenario: gram
planet: titan
atmosphere:
  model: titan
  perturbation: {mode: high1_perturbed, seed: 4242, rpscale: 1.5, corlmin: 0.25}
  winds: perturbed
  fminmax: -0.5
  profile: {file: ../../atmos/fixtures/aux/site.txt, near_deg: 1.5, far_deg: 4}
vehicle:
  mass_kg: 1000
  ref_area_m2: 1
  ref_length_m: 1
  nose_radius_m: 0.5
  aero: {model: constant, cd: 1.5}
initial:
  frame: inertial
  altitude_m: 120000
  latitude_deg: 28.5
  longitude_deg: -80.6
  velocity_mps: 7800
  fpa_deg: -1.5
  azimuth_deg: 90
fsw:
  frame_hz: 40
  guidance: {mode: none}
plant: {dt_s: 0.005}
stop: {time_s: 1000}
