/* SPDX-License-Identifier: Apache-2.0
 * frames.h - planet-centred inertial (PCI) and planet-fixed (PCPF) frames, relative
 * velocity and flight-path angles. PCI: z along the spin axis, coincident with PCPF at
 * t = 0; PCPF rotates about +z at the signed rate omega (negative for retrograde
 * bodies such as Venus and Uranus), so the rotation angle is omega * t. Relative
 * velocity is the transport theorem v_rel = v - omega z x r. Embedded rules (docs/design.md §5).
 */
#ifndef EDL_FRAMES_H
#define EDL_FRAMES_H

#include "vec3.h"

/* Below this ratio sqrt(x^2 + y^2) / |r| the position counts as on the spin axis and
 * the pole convention for "north" applies (about 6 um on Earth). */
#define FRAMES_POLE_RATIO 1e-12

/* PCI -> PCPF components: rotation by +rot_angle_rad about z (frame rotation). */
vec3_t frames_pci_to_pcpf(vec3_t r_pci, double rot_angle_rad);

/* PCPF -> PCI components: inverse of frames_pci_to_pcpf. */
vec3_t frames_pcpf_to_pci(vec3_t r_pcpf, double rot_angle_rad);

/* Velocity relative to the rotating atmosphere/surface, in PCI components:
 * v_pci - omega z x r_pci [m/s]. */
vec3_t frames_relative_velocity(vec3_t r_pci, vec3_t v_pci, double omega_radps);

typedef struct {
    double speed_mps;   /* |v| [m/s] */
    double fpa_rad;     /* flight-path angle above the local horizontal [rad], [-pi/2, pi/2] */
    double azimuth_rad; /* heading clockwise from local north toward east [rad], [0, 2 pi) */
} flight_angles_t;

/* Flight angles of v at position r (any frame, same frame for both). The local
 * horizontal is the GEOCENTRIC one (plane normal to r), not the ellipsoid tangent
 * plane. Local basis: up = r/|r|, east = z x up / |z x up|, north = up x east.
 * On the spin axis (ratio < FRAMES_POLE_RATIO) "north" is the projection of the
 * frame's +x axis on the horizontal plane and east = north x up, so the azimuth is
 * measured from +x there. Zero r or zero v gives zero angles (speed still |v|). */
flight_angles_t frames_flight_angles(vec3_t r, vec3_t v);

/* Inverse of frames_flight_angles: the velocity with the given speed, FPA and azimuth
 * at position r, in the frame of r. Zero r gives the zero vector. */
vec3_t frames_velocity_from_angles(vec3_t r, double speed_mps, double fpa_rad, double azimuth_rad);

#endif /* EDL_FRAMES_H */
