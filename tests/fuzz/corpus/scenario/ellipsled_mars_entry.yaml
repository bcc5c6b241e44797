# Human-class Mars entry of the mid-L/D ellipsled (vehicle.aero model ellipsled) from a 1-sol
# parking orbit, flying its pitch trim near alpha 55 deg at a constant 30 deg bank, to the
# supersonic-retropropulsion start near Mach 2.5.
# Where the numbers come from: the report §5.1.4 (10 x 30 m ellipsled, L/D 0.5 at alpha 55)
# and the EDL Systems Analysis study (Dwyer Cianciolo et al., NASA TM-2010-216720): ~100 t
# entry mass, entry from a 1-sol orbit (inertial ~4.7 km/s at the 125 km interface: vis-viva
# for a 250 x 33,800 km orbit). cg 0.6 L aft of the nose (chosen so that this project's
# engineering database trims near 56 deg; the study's cg is not public). That trim is
# statically unstable in this engineering model (its Newtonian centre of pressure moves forward
# with alpha); a 3-DoF trim trajectory flies it regardless.
# Approximations: representative entry point and flight-path angle; Mars mean atmosphere.
scenario: ellipsled_mars_entry
planet: mars
rotation: true
gravity: {model: zonal}
atmosphere:
  model: mars
vehicle:
  mass_kg: 100000
  ref_area_m2: 300             # 30 m x 10 m
  ref_length_m: 30
  nose_radius_m: 5
  aero:
    model: ellipsled
    xcg_m: 18
    trim: {mode: pitch, alpha_lower_deg: 30, alpha_upper_deg: 80}
initial:
  frame: inertial
  altitude_m: 125000
  latitude_deg: 0.0
  longitude_deg: 0.0
  velocity_mps: 4700
  fpa_deg: -11.0
  azimuth_deg: 90
fsw:
  frame_hz: 50
  guidance: {mode: constant_bank, bank_deg: 30, alpha_deg: 55, use_trim: true}
  controller: {mode: perfect}
plant: {dt_s: 0.01}
stop: {mach_below: 2.5, altitude_m: 0, exit_altitude_m: 130000, time_s: 2000}
output: {rate_hz: 10}
