# Mars Microprobe (Deep Space 2)-like passive Mars entry on the 45 deg sphere-cone database
# (vehicle.aero model microprobe) down to surface impact.
# Where the numbers come from (Mitcheltree et al., "Aerodynamics of the Mars Microprobe Entry
# Vehicles", JSR 36(3) 1999, the report's reference 5.1.4; Mars Polar Lander entry state):
# aeroshell 0.35 m, nose radius 0.0875 m (rn/rb 0.5), entry mass ~3.6 kg, inertial entry
# ~6.9 km/s at -13.25 deg; cg 0.3 D aft of the nose (the spherical backshell is centred on it).
# Approximations: representative entry point; the engineering 45 deg database; Mars mean
# atmosphere; terrain at the reference ellipsoid (stop at altitude 0).
scenario: microprobe_mars_entry
planet: mars
rotation: true
gravity: {model: zonal}
atmosphere:
  model: mars
vehicle:
  mass_kg: 3.6
  ref_area_m2: 0.096211        # pi/4 * 0.35^2
  ref_length_m: 0.35
  nose_radius_m: 0.0875
  aero: {model: microprobe, xcg_m: 0.105}
initial:
  frame: inertial
  altitude_m: 125000
  latitude_deg: -75.0
  longitude_deg: 195.0
  velocity_mps: 6900
  fpa_deg: -13.25
  azimuth_deg: 180
fsw:
  frame_hz: 50
  guidance: {mode: constant_bank, bank_deg: 0}
  controller: {mode: perfect}
plant: {dt_s: 0.01}
stop: {altitude_m: 0, time_s: 2000}
output: {rate_hz: 10}
events:
  - {name: mach_10, mach_below: 10}
  - {name: mach_5, mach_below: 5}
  - {name: mach_1, mach_below: 1}
