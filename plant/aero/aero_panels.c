/* SPDX-License-Identifier: Apache-2.0
 *
 * Panel aerodynamics (see aero_panels.h). Equations: Lees' modified Newtonian theory;
 * Schaaf & Chambre free-molecular flow in the hyperthermal limit; Rayleigh pitot formula
 * (NACA Report 1135, eq. 100) for Cp,max.
 */
#include "aero_panels.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

void meridian_start(meridian_t *m, double x, double r)
{
    m->n = 1u;
    m->x[0] = x;
    m->r[0] = r;
}

static void meridian_add(meridian_t *m, double x, double r)
{
    if (m->n < MERIDIAN_MAX) {
        m->x[m->n] = x;
        m->r[m->n] = r;
        m->n++;
    }
}

void meridian_arc(meridian_t *m, double xc, double radius, double phi0, double phi1, int nseg)
{
    for (int i = 1; i <= nseg; i++) {
        double phi = phi0 + (phi1 - phi0) * i / nseg;
        meridian_add(m, xc - radius * cos(phi), radius * sin(phi));
    }
}

void meridian_line(meridian_t *m, double x, double r, int nseg)
{
    double x0 = m->x[m->n - 1u], r0 = m->r[m->n - 1u];
    for (int i = 1; i <= nseg; i++) {
        double t = (double)i / nseg;
        meridian_add(m, x0 + t * (x - x0), r0 + t * (r - r0));
    }
}

void meridian_sphere_cone(meridian_t *m, double rn, double rb, double theta, double back,
                          double back_len, int nseg_per_unit)
{
    double phi_t = PI / 2.0 - theta; /* tangency of the cap and the cone */
    meridian_start(m, 0.0, 0.0);
    meridian_arc(m, rn, rn, 0.0, phi_t, 1 + (int)(nseg_per_unit * rn * phi_t));
    double x_t = m->x[m->n - 1u], r_t = m->r[m->n - 1u];
    double x_sh = x_t + (rb - r_t) / tan(theta);
    meridian_line(m, x_sh, rb, 1 + (int)(nseg_per_unit * (rb - r_t)));
    double r_end = fmax(rb - back_len * tan(back), 0.0);
    meridian_line(m, x_sh + back_len, r_end, 1 + (int)(nseg_per_unit * back_len));
    meridian_line(m, x_sh + back_len, 0.0, 1 + (int)(nseg_per_unit * r_end));
}

static int reserve(panel_set_t *s, size_t more)
{
    if (s->n + more <= s->cap) {
        return 0;
    }
    size_t cap = s->cap > 0u ? s->cap : 1024u;
    while (cap < s->n + more) {
        cap *= 2u;
    }
    panel_t *p = realloc(s->p, cap * sizeof *p);
    if (p == NULL) {
        return -1;
    }
    s->p = p;
    s->cap = cap;
    return 0;
}

int panels_revolution(panel_set_t *s, const meridian_t *m, int n_phi)
{
    if (reserve(s, (m->n - 1u) * (size_t)n_phi) != 0) {
        return -1;
    }
    for (size_t i = 0; i + 1u < m->n; i++) {
        double dx = m->x[i + 1u] - m->x[i], dr = m->r[i + 1u] - m->r[i];
        double len = hypot(dx, dr);
        if (len <= 0.0) {
            continue;
        }
        /* exact frustum strip area; centroid radius of the strip */
        double rm = 0.5 * (m->r[i] + m->r[i + 1u]);
        double xm = 0.5 * (m->x[i] + m->x[i + 1u]);
        double strip = PI * (m->r[i] + m->r[i + 1u]) * len;
        for (int j = 0; j < n_phi; j++) {
            double phi = 2.0 * PI * (j + 0.5) / n_phi;
            panel_t *p = &s->p[s->n++];
            p->p[0] = -xm;
            p->p[1] = rm * sin(phi);
            p->p[2] = rm * cos(phi);
            p->n[0] = dr / len;
            p->n[1] = dx / len * sin(phi);
            p->n[2] = dx / len * cos(phi);
            p->area = strip / n_phi;
        }
    }
    return 0;
}

int panels_quad(panel_set_t *s, const double a[3], const double b[3], const double c[3],
                const double d[3])
{
    if (reserve(s, 1u) != 0) {
        return -1;
    }
    double e1[3], e2[3], nv[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = c[k] - a[k];
        e2[k] = d[k] - b[k];
    }
    nv[0] = e1[1] * e2[2] - e1[2] * e2[1];
    nv[1] = e1[2] * e2[0] - e1[0] * e2[2];
    nv[2] = e1[0] * e2[1] - e1[1] * e2[0];
    double twice = sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
    if (twice <= 0.0) {
        return 0;
    }
    panel_t *p = &s->p[s->n++];
    for (int k = 0; k < 3; k++) {
        p->p[k] = 0.25 * (a[k] + b[k] + c[k] + d[k]);
        p->n[k] = nv[k] / twice;
    }
    p->area = 0.5 * twice;
    return 0;
}

void panels_free(panel_set_t *s)
{
    free(s->p);
    memset(s, 0, sizeof *s);
}

void panels_velocity(double alpha, double beta, double v[3])
{
    v[0] = cos(alpha) * cos(beta);
    v[1] = sin(beta);
    v[2] = sin(alpha) * cos(beta);
}

static void accumulate(const panel_t *p, const double f[3], const double ref[3], double force[3],
                       double moment[3])
{
    double r[3] = {p->p[0] - ref[0], p->p[1] - ref[1], p->p[2] - ref[2]};
    for (int k = 0; k < 3; k++) {
        force[k] += f[k];
    }
    moment[0] += r[1] * f[2] - r[2] * f[1];
    moment[1] += r[2] * f[0] - r[0] * f[2];
    moment[2] += r[0] * f[1] - r[1] * f[0];
}

static void finish(const double force[3], const double moment[3], double s_ref, double l_ref,
                   panel_coeffs_t *out)
{
    out->ca = -force[0] / s_ref;
    out->cy = force[1] / s_ref;
    out->cn = -force[2] / s_ref;
    out->cl = moment[0] / (s_ref * l_ref);
    out->cm = moment[1] / (s_ref * l_ref);
    out->cn_yaw = moment[2] / (s_ref * l_ref);
}

void panels_newtonian(const panel_set_t *s, double cp_max, const double v[3], const double ref[3],
                      double s_ref, double l_ref, panel_coeffs_t *out)
{
    double force[3] = {0.0, 0.0, 0.0}, moment[3] = {0.0, 0.0, 0.0};
    for (size_t i = 0; i < s->n; i++) {
        const panel_t *p = &s->p[i];
        double sn = p->n[0] * v[0] + p->n[1] * v[1] + p->n[2] * v[2];
        if (sn > 0.0) {
            double cp = cp_max * sn * sn * p->area;
            double f[3] = {-cp * p->n[0], -cp * p->n[1], -cp * p->n[2]};
            accumulate(p, f, ref, force, moment);
        }
    }
    finish(force, moment, s_ref, l_ref, out);
}

void panels_free_molecular(const panel_set_t *s, double s_wall, const double v[3],
                           const double ref[3], double s_ref, double l_ref, panel_coeffs_t *out)
{
    double force[3] = {0.0, 0.0, 0.0}, moment[3] = {0.0, 0.0, 0.0};
    for (size_t i = 0; i < s->n; i++) {
        const panel_t *p = &s->p[i];
        double sn = p->n[0] * v[0] + p->n[1] * v[1] + p->n[2] * v[2];
        if (sn <= 0.0) {
            continue;
        }
        double t[3] = {v[0] - sn * p->n[0], v[1] - sn * p->n[1], v[2] - sn * p->n[2]};
        double tl = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        double cs = tl; /* cos(eta) */
        double pn = (2.0 * sn * sn + sqrt(PI) * sn / s_wall) * p->area;
        double tau = tl > 1e-15 ? 2.0 * sn * cs * p->area / tl : 0.0;
        double f[3];
        for (int k = 0; k < 3; k++) {
            f[k] = -pn * p->n[k] - tau * t[k];
        }
        accumulate(p, f, ref, force, moment);
    }
    finish(force, moment, s_ref, l_ref, out);
}

/* C_m about cg of a body pitching at rate qhat = q l / (2 V). */
static double pitching_cm(const panel_set_t *s, double cp_max, double alpha, const double cg[3],
                          double s_ref, double l_ref, double qhat)
{
    double v[3];
    panels_velocity(alpha, 0.0, v);
    double w = 2.0 * qhat / l_ref; /* q / V */
    double force[3] = {0.0, 0.0, 0.0}, moment[3] = {0.0, 0.0, 0.0};
    for (size_t i = 0; i < s->n; i++) {
        const panel_t *p = &s->p[i];
        double r[3] = {p->p[0] - cg[0], p->p[1] - cg[1], p->p[2] - cg[2]};
        /* surface velocity relative to the air: v + omega x r, omega = (0, q, 0) */
        double vl[3] = {v[0] + w * r[2], v[1], v[2] - w * r[0]};
        double sn = p->n[0] * vl[0] + p->n[1] * vl[1] + p->n[2] * vl[2];
        if (sn > 0.0) {
            double cp = cp_max * sn * sn * p->area;
            double f[3] = {-cp * p->n[0], -cp * p->n[1], -cp * p->n[2]};
            accumulate(p, f, cg, force, moment);
        }
    }
    return moment[1] / (s_ref * l_ref);
}

double panels_pitch_damping(const panel_set_t *s, double cp_max, double alpha, const double cg[3],
                            double s_ref, double l_ref)
{
    const double h = 0.01;
    return (pitching_cm(s, cp_max, alpha, cg, s_ref, l_ref, h) -
            pitching_cm(s, cp_max, alpha, cg, s_ref, l_ref, -h)) /
           (2.0 * h);
}

double pitot_cp_max(double gamma, double mach)
{
    double g = gamma, m2 = mach * mach;
    if (mach < 1.0) {
        return 2.0 / (g * m2) * (pow(1.0 + 0.5 * (g - 1.0) * m2, g / (g - 1.0)) - 1.0);
    }
    double a = pow((g + 1.0) * (g + 1.0) * m2 / (4.0 * g * m2 - 2.0 * (g - 1.0)), g / (g - 1.0));
    double b = (1.0 - g + 2.0 * g * m2) / (g + 1.0);
    return 2.0 / (g * m2) * (a * b - 1.0);
}
