/* SPDX-License-Identifier: Apache-2.0
 *
 * Panel aerodynamics for the database generator (tools/gen/gen_aero.c): a body is a list of
 * flat panels (centre, outward unit normal, area) in body axes (x forward out of the nose,
 * y right, z down; the nose at the origin). Force coefficients (per q S_ref):
 *   modified Newtonian (Lees):      F = -Cp,max sin^2(eta) n A     on panels with n.v > 0
 *   free molecular, hyperthermal, fully diffuse (Schaaf & Chambre 1958, s -> infinity):
 *     F = -[2 sin^2(eta) + sqrt(pi) sin(eta) / s_w] n A - 2 sin(eta) cos(eta) t A
 *   with sin(eta) = n.v, v the unit velocity of the body, t the unit tangential part of v,
 *   s_w the speed ratio V / sqrt(2 R T_wall) of the re-emitted molecules.
 * Pitch damping: Newtonian with the local velocity v + omega x (p - r_cg), differentiated
 * numerically in q d / (2 V). Rayleigh pitot formula for the stagnation Cp,max.
 * Host code (malloc): not part of the flight software.
 */
#ifndef EDL_AERO_PANELS_H
#define EDL_AERO_PANELS_H

#include <stddef.h>

typedef struct {
    double p[3], n[3], area;
} panel_t;

typedef struct {
    size_t n, cap;
    panel_t *p;
} panel_set_t;

/* A meridian (body-of-revolution outline) as points (x aft of the nose, radius r), traced from
 * the nose on the axis over the outer surface. */
#define MERIDIAN_MAX 4096
typedef struct {
    size_t n;
    double x[MERIDIAN_MAX], r[MERIDIAN_MAX];
} meridian_t;

void meridian_start(meridian_t *m, double x, double r);
/* Circular arc about the axis point (xc, 0) of radius R from polar angle phi0 to phi1 (rad,
 * measured from the forward axis), in nseg segments. */
void meridian_arc(meridian_t *m, double xc, double radius, double phi0, double phi1, int nseg);
void meridian_line(meridian_t *m, double x, double r, int nseg);

/* Sphere-cone: nose radius rn, base radius rb, cone half-angle theta (rad); then a conical
 * backshell of half-angle back (rad, converging) over length back_len, closed by a flat base. */
void meridian_sphere_cone(meridian_t *m, double rn, double rb, double theta, double back,
                          double back_len, int nseg_per_unit);

/* Panels of the surface of revolution of m, n_phi around. 0 ok, -1 out of memory. */
int panels_revolution(panel_set_t *s, const meridian_t *m, int n_phi);
/* A flat quadrilateral panel (corners in order; normal by the right-hand rule a->b->c). */
int panels_quad(panel_set_t *s, const double a[3], const double b[3], const double c[3],
                const double d[3]);
void panels_free(panel_set_t *s);

typedef struct {
    double ca, cn, cy, cl, cm, cn_yaw; /* body axes; moments per (S_ref l_ref) about ref */
} panel_coeffs_t;

/* Velocity direction of the body for angle of attack alpha and sideslip beta (rad). */
void panels_velocity(double alpha, double beta, double v[3]);

void panels_newtonian(const panel_set_t *s, double cp_max, const double v[3], const double ref[3],
                      double s_ref, double l_ref, panel_coeffs_t *out);
void panels_free_molecular(const panel_set_t *s, double s_wall, const double v[3],
                           const double ref[3], double s_ref, double l_ref, panel_coeffs_t *out);
/* C_mq about the rotation point cg at angle of attack alpha (rad), central difference. */
double panels_pitch_damping(const panel_set_t *s, double cp_max, double alpha, const double cg[3],
                            double s_ref, double l_ref);

/* Rayleigh pitot-tube stagnation pressure coefficient (subsonic isentropic below Mach 1). */
double pitot_cp_max(double gamma, double mach);

#endif
