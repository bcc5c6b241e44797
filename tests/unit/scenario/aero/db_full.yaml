# Source: none (test fixture: every database key of vehicle.aero with distinct values).
scenario: db_full
planet: mars
atmosphere: {model: mars}
vehicle:
  mass_kg: 827
  ref_area_m2: 5.5155
  ref_length_m: 2.65
  nose_radius_m: 0.66
  aero:
    model: ellipsled
    xcg_m: 1.5
    ycg_m: -0.01
    zcg_m: 0.02
    xcg_offset_m: 0.25
    drefr_m: 2.0
    drefp_m: 2.1
    drefy_m: 2.2
    lref_m: 2.3
    molecular_weight_kgmol: 0.044
    molecule_diameter_m: 4.5e-10
    body_flap_deg: 12
    speed_brake_deg: 30
    dispersions:
      idisp: 2
      cat_unc1_mult: 0.11
      cat_unc2_add: 0.12
      cnt_unc3_mult: -0.13
      cmt_unc2_mult: 0.14
      cy_unc1_add: 0.15
      cw_unc3_add: -0.16
      cmq_cwr_unc1_add: 0.17
      cmq_cwr_unc2_add: 0.18
      cmq_cwr_unc3_add: 0.19
      cmq_cwr_unc3_mult: 0.2
    trim: {mode: both, alpha_lower_deg: 10, alpha_upper_deg: 70, beta_lower_deg: -5, beta_upper_deg: 5}
initial: {frame: inertial, altitude_m: 125000, latitude_deg: 0, longitude_deg: 0, velocity_mps: 4700, fpa_deg: -11, azimuth_deg: 90}
fsw:
  frame_hz: 50
  guidance: {mode: constant_bank, bank_deg: 30, use_trim: true}
  controller: {mode: perfect}
plant: {dt_s: 0.01}
stop: {time_s: 10}
