# Human-class Mars entry (EDL-SA / DRA 5.0 class, report §5.2.2) flown by the numerical
# predictor-corrector through all four segments of the report: guided entry to PC_DALT =
# 2.5 km, then segment 4 (terminal descent) with the engines started by the NPC at PC_ENG_START
# and flown by the plant until the vehicle has slowed to 20 m/s (or reaches the ground). This is
# the report's segment 4 as it is (no touchdown targeting: it misses by 4.6 km);
# mars_human_npc_terminal.yaml flies the same entry to a touchdown on the target.
# Where the numbers come from: mars_human_npc_entry.yaml (vehicle, entry state, target,
#   guidance settings) and the propulsion of mars_human_entry_to_touchdown.yaml (8 LOX/CH4
#   engines of 250 kN, Isp 360 s, 12 t of propellant: PC_GTVAC 2 MN, PC_GISPV 360 s).
# Engineering choices (not published values): PC_ENG_START 3 km of range to go, PC_ENG_MULT
#   0.6 (thrust/weight ~5 at ignition), PC_GALPHA 5 deg over PC_RNG_RES 200 m; thrust along
#   -V_rel (no terminal targeting: the NPC's segment 4 is a heading/range alignment with the
#   engines on, not a soft-landing law: mars_human_npc_terminal.yaml's E-guidance and
#   mars_human_entry_to_touchdown.yaml's gravity turn fly a touchdown).
# Approximations: constant C_L/C_D (so the alpha command of segment 4 does not change the
#   aerodynamics of this vehicle); Mars mean atmosphere; no winds; perfect navigation.
scenario: mars_human_npc_segment4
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
      eng_start_m: 3000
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
  controller: {mode: bank_pc, max_accel_dps2: 5, max_rate_dps: 20, dt_s: 0.01,
               overshoot: normal, direction: shortest}
plant: {dt_s: 0.01}
stop: {altitude_m: 0, velocity_below_mps: 20, time_s: 2000}
output: {rate_hz: 10}
