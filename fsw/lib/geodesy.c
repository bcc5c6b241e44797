/* SPDX-License-Identifier: Apache-2.0
 * geodesy.c - geodetic <-> PCPF on an oblate spheroid (see geodesy.h).
 * Inverse problem: in the meridian plane (p = sqrt(x^2+y^2) >= 0, |z|) the foot point
 * on the ellipsoid is Q(t) = (a cos t, b sin t), t the parametric (reduced) latitude.
 * (P - Q) normal to the tangent gives f(t) = (a^2 - b^2) sin t cos t - a p sin t +
 * b |z| cos t = 0, with f(0) = b|z| >= 0 >= f(pi/2) = -a p, so a root is bracketed in
 * [0, pi/2]. Newton from Bowring's start t0 = atan2(a|z|, b p), falling back to
 * bisection whenever a step leaves the bracket; then tan(lat) = (a/b) tan t. That
 * iteration is the fallback: outside the ellipse's evolute (all of flight) Vermeille's
 * closed form is used, several times faster.
 */
#include "geodesy.h"

#include <math.h>
#include <stddef.h>

#define GEODESY_HALF_PI 1.57079632679489661923
#define GEODESY_DBL_EPS 2.220446049250313e-16 /* IEEE 754 binary64 epsilon, 2^-52 */

bool geodesy_ellipsoid_valid(const ellipsoid_t *e)
{
    if (e == NULL) {
        return false;
    }
    return isfinite(e->eq_radius_m) && isfinite(e->polar_radius_m) && e->polar_radius_m > 0.0 &&
           e->polar_radius_m <= e->eq_radius_m;
}

vec3_t geodesy_to_pcpf(const ellipsoid_t *e, const geodetic_t *g)
{
    if (g == NULL || !geodesy_ellipsoid_valid(e)) {
        return vec3_make(0.0, 0.0, 0.0);
    }
    double a = e->eq_radius_m;
    double b2_a2 = (e->polar_radius_m / a) * (e->polar_radius_m / a); /* 1 - e^2 */
    double sin_lat = sin(g->lat_rad);
    double cos_lat = cos(g->lat_rad);
    double n_m = a / sqrt(1.0 - (1.0 - b2_a2) * sin_lat * sin_lat);
    double rho_m = (n_m + g->alt_m) * cos_lat;
    return vec3_make(rho_m * cos(g->lon_rad), rho_m * sin(g->lon_rad),
                     (n_m * b2_a2 + g->alt_m) * sin_lat);
}

/* Newton/bisection on f(t) for p >= 0, z >= 0; returns GEODESY_OK and *t_out. */
static int solve_parametric_lat(double a, double b, double p, double z, double *t_out)
{
    double c = (a * a - b * b);
    /* Size of f's terms: a residual below a few ulps of it is rounding noise. */
    double noise = 8.0 * GEODESY_DBL_EPS * (c + a * p + b * z);
    double lo = 0.0;
    double hi = GEODESY_HALF_PI;
    double t = atan2(a * z, b * p);
    for (int i = 0; i < GEODESY_MAX_ITERS; ++i) {
        double st = sin(t);
        double ct = cos(t);
        double f = c * st * ct - a * p * st + b * z * ct;
        double df = c * (ct * ct - st * st) - a * p * ct - b * z * st;
        if (fabs(f) <= noise) {
            *t_out = t;
            return GEODESY_OK;
        }
        if (f > 0.0) {
            lo = t;
        } else {
            hi = t;
        }
        double t_next = (df < 0.0) ? t - f / df : 0.5 * (lo + hi);
        if (!(t_next > lo && t_next < hi)) {
            t_next = 0.5 * (lo + hi);
        }
        if (fabs(t_next - t) <= 4.0 * GEODESY_DBL_EPS) {
            *t_out = t_next;
            return GEODESY_OK;
        }
        t = t_next;
    }
    return GEODESY_ENOCONV;
}

/* Vermeille's closed form (J. Geodesy 76:451, 2002): exact, no iteration, valid outside the
 * evolute of the ellipse, i.e. whenever r below is positive (everywhere but a small region
 * around the centre, < e^2 a from it: 43 km for Earth). Returns GEODESY_ENOCONV where it
 * does not apply, so the caller falls back to the iteration. Sets lat_rad and alt_m. */
static int closed_form(const ellipsoid_t *e, vec3_t r_m, geodetic_t *out, bool want_lat)
{
    double a = e->eq_radius_m;
    double e2 = 1.0 - (e->polar_radius_m / a) * (e->polar_radius_m / a);
    double e4 = e2 * e2;
    double rho = sqrt(r_m.x * r_m.x + r_m.y * r_m.y);
    double p = rho * rho / (a * a);
    double q = (1.0 - e2) * r_m.z * r_m.z / (a * a);
    double r = (p + q - e4) / 6.0;
    if (!(r > 1.0e-6)) {
        return GEODESY_ENOCONV;
    }
    double s = e4 * p * q / (4.0 * r * r * r);
    double t = cbrt(1.0 + s + sqrt(s * (2.0 + s)));
    double u = r * (1.0 + t + 1.0 / t);
    double v = sqrt(u * u + e4 * q);
    double w = e2 * (u + v - q) / (2.0 * v);
    double k = sqrt(u + v + w * w) - w;
    double d = k * rho / (k + e2);
    double dz = sqrt(d * d + r_m.z * r_m.z);
    out->lat_rad = want_lat ? 2.0 * atan2(r_m.z, d + dz) : 0.0;
    out->alt_m = (k + e2 - 1.0) / k * dz;
    return GEODESY_OK;
}

int geodesy_from_pcpf(const ellipsoid_t *e, vec3_t r_pcpf_m, geodetic_t *out)
{
    if (out == NULL) {
        return GEODESY_EINVAL;
    }
    out->lat_rad = 0.0;
    out->lon_rad = 0.0;
    out->alt_m = 0.0;
    if (!geodesy_ellipsoid_valid(e) || !isfinite(r_pcpf_m.x) || !isfinite(r_pcpf_m.y) ||
        !isfinite(r_pcpf_m.z)) {
        return GEODESY_EINVAL;
    }
    out->lon_rad = atan2(r_pcpf_m.y, r_pcpf_m.x);
    if (closed_form(e, r_pcpf_m, out, true) == GEODESY_OK) {
        return GEODESY_OK;
    }
    double a = e->eq_radius_m;
    double b = e->polar_radius_m;
    double p = sqrt(r_pcpf_m.x * r_pcpf_m.x + r_pcpf_m.y * r_pcpf_m.y);
    double z_abs = fabs(r_pcpf_m.z);
    double t = 0.0;
    int rc = solve_parametric_lat(a, b, p, z_abs, &t);
    if (rc != GEODESY_OK) {
        out->lon_rad = 0.0;
        return rc;
    }
    double st = sin(t);
    double ct = cos(t);
    /* The normal at Q(t) is along (b cos t, a sin t): tan(lat) = a sin t / (b cos t). */
    double hyp = hypot(a * st, b * ct);
    double lat = atan2(a * st, b * ct);
    /* Height: projection of P - Q(t) on the outward normal (cos lat, sin lat). */
    double alt = (p - a * ct) * (b * ct / hyp) + (z_abs - b * st) * (a * st / hyp);
    out->lat_rad = (r_pcpf_m.z < 0.0) ? -lat : lat;
    out->alt_m = alt;
    return GEODESY_OK;
}

int geodesy_altitude_fast_m(const ellipsoid_t *e, vec3_t r_pcpf_m, double *alt_m)
{
    double a = e->eq_radius_m;
    double b = e->polar_radius_m;
    double b_a = b / a;
    double e2 = 1.0 - b_a * b_a;   /* e^2 */
    double ep2 = e2 / (b_a * b_a); /* e'^2 = e^2 / (1 - e^2) */
    double p = sqrt(r_pcpf_m.x * r_pcpf_m.x + r_pcpf_m.y * r_pcpf_m.y);
    double z = r_pcpf_m.z;
    double s = a * z, c = b * p; /* along sin, cos of the parametric latitude theta */
    double n = sqrt(s * s + c * c);
    double st = s / n, ct = c / n;
    double num = z + ep2 * b * st * st * st;
    double den = p - e2 * a * ct * ct * ct;
    double nn = sqrt(num * num + den * den);
    /* den > 0 outside the evolute (all of flight); NaN (a non-finite input) fails it too */
    if (!(b > 0.0 && b <= a && den > 0.0 && nn > 0.0 && n > 0.0)) {
        return geodesy_altitude_m(e, r_pcpf_m, alt_m);
    }
    double sin_lat = num / nn, cos_lat = den / nn;
    *alt_m = p * cos_lat + z * sin_lat - a * sqrt(1.0 - e2 * sin_lat * sin_lat);
    return GEODESY_OK;
}

double geodesy_geocentric_lat_rad(vec3_t r)
{
    double p = sqrt(r.x * r.x + r.y * r.y);
    if (p == 0.0 && r.z == 0.0) {
        return 0.0;
    }
    return atan2(r.z, p);
}

double geodesy_surface_geodetic_lat_rad(const ellipsoid_t *e, double lat_c)
{
    double k = (e->eq_radius_m * e->eq_radius_m) / (e->polar_radius_m * e->polar_radius_m);
    return atan2(k * sin(lat_c), cos(lat_c));
}

int geodesy_altitude_m(const ellipsoid_t *e, vec3_t r_pcpf_m, double *alt_m)
{
    geodetic_t g = {0.0, 0.0, 0.0};
    int rc = geodesy_ellipsoid_valid(e) && isfinite(r_pcpf_m.x + r_pcpf_m.y + r_pcpf_m.z)
                 ? closed_form(e, r_pcpf_m, &g, false)
                 : GEODESY_EINVAL;
    if (rc == GEODESY_ENOCONV) { /* near the centre: the iteration, latitude and all */
        rc = geodesy_from_pcpf(e, r_pcpf_m, &g);
    }
    *alt_m = g.alt_m;
    return rc;
}
