# Human-class Mars entry (EDL-SA / DRA 5.0 class, report §5.2.2) flown by the numerical
# predictor-corrector toward its target, then a powered descent to touchdown on that target by
# E-guidance (fsw/guidance/powered_descent/, docs/guidance/powered-descent.md: Cherry 1964, time
# to go after D'Souza 1997).
# Where the numbers come from: mars_human_npc_entry.yaml (vehicle, entry state, target,
#   NPC settings), mars_human_npc_segment4.yaml (the 8 x 250 kN, Isp 360 s LOX/CH4 propulsion of
#   mars_human_entry_to_touchdown.yaml).
# The report's segment 4 as it is (engines along -V_rel, no touchdown targeting):
#   mars_human_npc_segment4.yaml.
# Engineering choices (not published values): PC_ENG_START 0 (the NPC never lights the
#   engines: the terminal slot does, when the thrust E-guidance asks for reaches
#   ignition_fraction of the maximum, tested below 10 km), touchdown at 0.75 m/s straight down on
#   the target; the law's defaults otherwise (time weight 100 m^2/s^4, ignition at 70 %).
# Approximations: constant C_L/C_D; Mars mean atmosphere; no winds; perfect navigation; the
#   plant's ground is the ellipsoid (altitude 0).
scenario: mars_human_npc_terminal
planet: mars
rotation: true
gravity: {model: zonal}
atmosphere:
  model: mars
vehicle:
  mass_kg: 62000
  ref_area_m2: 200
  ref_length_m: 30
  nose_radius_m: 5.0
  aero: {model: constant, cd: 0.80, cl: 0.43}
initial:
  frame: inertial
  altitude_m: 125000
  latitude_deg: 0.0
  longitude_deg: 0.0
  velocity_mps: 4700
  fpa_deg: -10.2
  azimuth_deg: 90
propulsion:
  engines: 8
  thrust_per_engine_n: 250000
  isp_s: 360
  throttle_min: 0.05
  throttle_max: 1.0
  propellant_kg: 12000
fsw:
  frame_hz: 50
  guidance:
    mode: npc
    npc:
      target_latc_deg: 0.3
      target_lon_deg: 22.4
      dalt_m: 2500
      eng_start_m: 0
      bank_nominal_deg: 50
      rng_res_m: 200
      delzt_deg: 1.0
      step_s: 2.0
      iter_max: 4
      maxrate_pc_dps: 20
      maxaccel_pc_dps2: 5
      gtvac_n: 2000000
      gispv_s: 360
      gaexit_m2: 8.0
      eng_mult: 0.6
      galpha_deg: 5
  terminal_guidance:
    mode: e_guidance
    target_latc_deg: 0.3
    target_lon_deg: 22.4
    final_descent_mps: 0.75
    arm_altitude_m: 10000
  controller: {mode: bank_pc, max_accel_dps2: 5, max_rate_dps: 20, dt_s: 0.01,
               overshoot: normal, direction: shortest}
plant: {dt_s: 0.01}
stop: {altitude_m: 0, time_s: 2000}
output: {rate_hz: 10}
