# Every key of the scenario schema (docs/design.md §8) set to a non-default value.
scenario: mars_ballistic-1
planet: mars
rotation: false
gravity: {model: j2}
atmosphere:
  model: exponential
  rho0_kgm3: 0.02
  scale_height_m: 11100
  temperature_k: 210
  perturbation: {mode: mean, seed: 4294967295, rpscale: 0.5}
vehicle:
  mass_kg: 800
  ref_area_m2: 5.52
  ref_length_m: 2.65
  nose_radius_m: 0.66
  aero: {model: constant, ca: 1.68, cn: -0.1}
initial:
  frame: relative
  altitude_m: 125000
  latitude_deg: -45
  longitude_deg: 180
  velocity_mps: 5500
  fpa_deg: -12
  azimuth_deg: 90
fsw:
  frame_hz: 50
  guidance: {mode: constant_bank, bank_deg: 30, alpha_deg: -15}
  controller: {mode: perfect}
plant: {dt_s: 0.004}
stop: {altitude_m: 0, time_s: 3000, mach_below: 1.8, velocity_below_mps: 100, exit_altitude_m: 200000}
output: {rate_hz: 25}
events:
  - {name: parachute_deploy, mach_below: 1.8}
  - name: peak_heating_window
    dynamic_pressure_above_pa: 5000
  - {name: low, altitude_below_m: 10000}
