# The first 40 s of scenarios/mer_ballistic.yaml (2000 FSW frames: entry interface to the
# beginning of the heat pulse): short enough for the transport tests inside the emulated vcan VM.
scenario: mer_short
planet: mars
rotation: true
gravity: {model: zonal}
atmosphere:
  model: mars
vehicle:
  mass_kg: 827
  ref_area_m2: 5.5155          # pi/4 * 2.65^2
  ref_length_m: 2.65
  nose_radius_m: 0.66
  aero: {model: constant, cd: 1.68, cl: 0.0}
initial:
  frame: inertial
  altitude_m: 125000
  latitude_deg: -10.0
  longitude_deg: 160.0
  velocity_mps: 5630
  fpa_deg: -11.49
  azimuth_deg: 95
fsw:
  frame_hz: 50
  guidance: {mode: constant_bank, bank_deg: 0}
  controller: {mode: perfect}
plant: {dt_s: 0.01}
stop: {mach_below: 1.8, altitude_m: 0, time_s: 40}
output: {rate_hz: 10}
events:
  - {name: peak_heating_region, dynamic_pressure_above_pa: 5000}
  - {name: mach_5, mach_below: 5}
