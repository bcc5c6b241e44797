# MSL-like lifting Mars entry on the 70 deg database, flying the aerodynamic trim (report
# §5.4.2, pitch trim) of a radially offset cg at a constant 60 deg bank.
# Where the numbers come from (published MSL values, rounded): entry mass 3257 kg, 4.5 m
# aeroshell (70 deg sphere-cone, rn/rb 0.5), inertial entry ~6.0 km/s at -15.5 deg, trim
# alpha ~16 deg with L/D ~0.24 from a radial cg offset (Way et al., "Mars Science Laboratory:
# Entry, Descent, and Landing System Performance", IEEE Aerospace 2007; Schoenenberger et al.,
# "Assessment of the Reconstructed Aerodynamics of the MSL Entry Vehicle", AAS 13-306).
# cg: 0.27 D aft of the nose; the radial offset z_cg/D = -0.0275 is the one with which this
# project's engineering database trims near 15.5 deg (negative z: the body trims at negative alpha,
# lift up at bank 0). Parachute deploy near Mach 1.8. Entry geometry representative.
scenario: msl_trim_lifting
planet: mars
rotation: true
gravity: {model: zonal}
atmosphere:
  model: mars
vehicle:
  mass_kg: 3257
  ref_area_m2: 15.904          # pi/4 * 4.5^2
  ref_length_m: 4.5
  nose_radius_m: 1.125
  aero:
    model: mer
    xcg_m: 1.215
    zcg_m: -0.12375
    trim: {mode: pitch, alpha_lower_deg: -30, alpha_upper_deg: 30}
initial:
  frame: inertial
  altitude_m: 125000
  latitude_deg: -4.6
  longitude_deg: 137.4
  velocity_mps: 6000
  fpa_deg: -15.5
  azimuth_deg: 100
fsw:
  frame_hz: 50
  guidance: {mode: constant_bank, bank_deg: 60, use_trim: true}
  controller: {mode: perfect}
plant: {dt_s: 0.01}
stop: {mach_below: 1.8, altitude_m: 0, time_s: 1000}
output: {rate_hz: 10}
