# Source: none (test fixture: trim limits out of order, flap on a capsule, idisp not integer).
scenario: bad_trim
planet: mars
atmosphere: {model: mars}
vehicle:
  mass_kg: 827
  ref_area_m2: 5.5155
  ref_length_m: 2.65
  nose_radius_m: 0.66
  aero:
    model: mer
    body_flap_deg: 5
    dispersions: {idisp: 1.5}
    trim: {mode: pitch, alpha_lower_deg: 20, alpha_upper_deg: 10}
initial: {frame: inertial, altitude_m: 125000, latitude_deg: 0, longitude_deg: 0, velocity_mps: 4700, fpa_deg: -11, azimuth_deg: 90}
fsw:
  frame_hz: 50
  guidance: {mode: constant_bank, bank_deg: 30}
  controller: {mode: perfect}
plant: {dt_s: 0.01}
stop: {time_s: 10}
