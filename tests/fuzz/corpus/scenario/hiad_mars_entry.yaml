# Human-class Mars entry of the 23 m HIAD (vehicle.aero model hiad, Apollo-like shape) from a
# 1-sol parking orbit, flying the pitch trim of a radially offset cg at a constant 60 deg bank,
# to the supersonic-retropropulsion start near Mach 2.5.
# Where the numbers come from: the report §5.1.5 (23 m HIAD, L/D 0.3 at ~20 deg total alpha)
# and the EDL Systems Analysis study (Dwyer Cianciolo et al., NASA TM-2010-216720): ~100 t
# entry mass, entry from a 1-sol orbit (inertial ~4.7 km/s at 125 km). cg 0.3 D aft of the
# nose, radial offset z_cg/D = -0.031 (chosen so that this project's engineering database
# trims near -20 deg, lift up at bank 0).
# Approximations: representative entry point and flight-path angle; Mars mean atmosphere.
scenario: hiad_mars_entry
planet: mars
rotation: true
gravity: {model: zonal}
atmosphere:
  model: mars
vehicle:
  mass_kg: 100000
  ref_area_m2: 415.48          # pi/4 * 23^2
  ref_length_m: 23
  nose_radius_m: 27.6          # spherical heat shield R = 1.2 D
  aero:
    model: hiad
    xcg_m: 6.9
    zcg_m: -0.713
    trim: {mode: pitch, alpha_lower_deg: -33, alpha_upper_deg: 0}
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
  guidance: {mode: constant_bank, bank_deg: 60, use_trim: true}
  controller: {mode: perfect}
plant: {dt_s: 0.01}
stop: {mach_below: 2.5, altitude_m: 0, exit_altitude_m: 130000, time_s: 2000}
output: {rate_hz: 10}
