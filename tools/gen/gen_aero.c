/* SPDX-License-Identifier: Apache-2.0
 *
 * edl-gen-aero OUTDIR: writes OUTDIR/{mer,genesis,microprobe,ellipsled,hiad}.txt, the five
 * engineering aerodynamic databases shipped in data/aero/ (format and rules: plant/aero/
 * aero_db.h). Every number comes from the panel methods of aero_panels.c and the trends
 * stated below; tests/integration/test_aero_gen.sh checks the shipped files equal this output.
 *
 * Trends (engineering approximations, stated in each file header):
 *  - continuum: modified Newtonian, Cp,max from the Rayleigh pitot formula at the query Mach
 *    with an effective gamma (air 1.4; CO2 1.29 falling linearly to 1.20 between Mach 5
 *    and 25 for real-gas effects); microprobe hypersonic set Cp,max = 1.9 (report §5.1.3);
 *  - base pressure on the projected base area: Cp_b = -0.4 / M^2 (M >= 1),
 *    -(0.25 + 0.15 M^2) below (continuous at Mach 1; base drag vanishes hypersonically);
 *  - free molecular: hyperthermal fully diffuse panels, wall speed ratio from V_ref and a
 *    300 K wall;
 *  - pitch damping: Newtonian C_mq about the design cg at alpha 0 plus a low-supersonic
 *    dynamic-instability trend dC_mq = A min(1, max(0, (3 - M) / 1.5)) (blunt capsules
 *    are dynamically unstable below Mach ~2.5 in ballistic-range data);
 *  - ellipsled skin friction: flat plate, laminar 1.328 / sqrt(Re) or turbulent
 *    0.074 / Re^0.2 above Re 5e5, capped at 0.1, Re = 2 q L / (V mu), V = M * 230 m/s,
 *    mu = 1.3e-5 Pa s (Mars), times wetted area / S_ref.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aero_panels.h"

#define PI       3.14159265358979323846
#define DEG      (PI / 180.0)
#define NELEM(a) (sizeof(a) / sizeof((a)[0]))

typedef struct {
    panel_set_t body;
    panel_set_t flap_at[8], brake_at[8]; /* ellipsled components per deflection */
    double s_ref, l_ref;
    double cg[3];         /* design cg for damping, body axes */
    int co2;              /* gas: 1 CO2 (Mars), 0 air */
    double cp_max_fixed;  /* > 0: fixed Cp,max (microprobe Newtonian set) */
    double s_wall;        /* free-molecular wall speed ratio */
    double base_ratio;    /* projected base area / S_ref */
    double damping_trend; /* A of the dynamic-instability trend */
    double wetted_area;
} shape_t;

typedef void (*grid_fn_t)(const shape_t *sh, double x, double y, double *c);

static double gamma_eff(int co2, double mach)
{
    if (!co2) {
        return 1.4;
    }
    double t = fmin(1.0, fmax(0.0, (mach - 5.0) / 20.0));
    return 1.29 - 0.09 * t;
}

static double cp_max_at(const shape_t *sh, double mach)
{
    return sh->cp_max_fixed > 0.0 ? sh->cp_max_fixed : pitot_cp_max(gamma_eff(sh->co2, mach), mach);
}

static double base_cp(double mach)
{
    return mach >= 1.0 ? -0.4 / (mach * mach) : -(0.25 + 0.15 * mach * mach);
}

static void newtonian_at(const panel_set_t *s, const shape_t *sh, double cp_max, double alpha_deg,
                         double *c)
{
    double v[3], ref[3] = {0.0, 0.0, 0.0};
    panel_coeffs_t pc;
    panels_velocity(alpha_deg * DEG, 0.0, v);
    panels_newtonian(s, cp_max, v, ref, sh->s_ref, sh->l_ref, &pc);
    c[0] = pc.ca;
    c[1] = pc.cn;
    c[2] = pc.cm;
}

/* Continuum static set at (Mach, alpha): Newtonian plus base pressure. */
static void static_mach(const shape_t *sh, double mach, double alpha_deg, double *c)
{
    newtonian_at(&sh->body, sh, cp_max_at(sh, mach), alpha_deg, c);
    if (sh->cp_max_fixed <= 0.0) {
        c[0] -= base_cp(mach) * sh->base_ratio;
    }
}

/* MER velocity-indexed set: the Mach of the MER trajectory at that speed (a = 207.65 m/s,
 * Mach 26.65 at 5534 m/s, report §5.1.1). */
static void static_vel(const shape_t *sh, double v_mps, double alpha_deg, double *c)
{
    static_mach(sh, v_mps / 207.65, alpha_deg, c);
}

static void free_molecular(const shape_t *sh, double x, double alpha_deg, double *c)
{
    (void)x;
    double v[3], ref[3] = {0.0, 0.0, 0.0};
    panel_coeffs_t pc;
    panels_velocity(alpha_deg * DEG, 0.0, v);
    panels_free_molecular(&sh->body, sh->s_wall, v, ref, sh->s_ref, sh->l_ref, &pc);
    c[0] = pc.ca;
    c[1] = pc.cn;
    c[2] = pc.cm;
}

static double instability(double a, double mach)
{
    return a * fmin(1.0, fmax(0.0, (3.0 - mach) / 1.5));
}

static void damping(const shape_t *sh, double mach, double y, double *c)
{
    (void)y;
    c[0] = panels_pitch_damping(&sh->body, cp_max_at(sh, mach), 0.0, sh->cg, sh->s_ref, sh->l_ref) +
           instability(sh->damping_trend, mach);
}

static void viscous(const shape_t *sh, double mach, double log10_qbar_bar, double *c)
{
    double q = pow(10.0, log10_qbar_bar) * 1e5, v = mach * 230.0;
    double re = 2.0 * q * sh->l_ref / (v * 1.3e-5);
    double cf = re < 5e5 ? 1.328 / sqrt(re) : 0.074 / pow(re, 0.2);
    c[0] = fmin(cf, 0.1) * sh->wetted_area / sh->s_ref;
}

/* Component (flap or brake) contribution: Newtonian on its plates at the hypersonic Cp,max. */
static void component(const panel_set_t *set, const double *defl, size_t n, const shape_t *sh,
                      double d, double alpha_deg, double *c)
{
    for (size_t i = 0; i < n; i++) {
        if (defl[i] == d) {
            newtonian_at(&set[i], sh, cp_max_at(sh, 20.0), alpha_deg, c);
            return;
        }
    }
    c[0] = c[1] = c[2] = 0.0;
}

static const double flap_deg[] = {-10, 0, 10, 20, 30, 40, 50};
static const double brake_deg[] = {0, 15, 30, 45, 60};

static void flap(const shape_t *sh, double d, double a, double *c)
{
    component(sh->flap_at, flap_deg, NELEM(flap_deg), sh, d, a, c);
}

static void brake(const shape_t *sh, double d, double a, double *c)
{
    component(sh->brake_at, brake_deg, NELEM(brake_deg), sh, d, a, c);
}

static void write_grid(FILE *f, const char *name, const shape_t *sh, const double *x, size_t nx,
                       const double *y, size_t ny, size_t nc, grid_fn_t fn)
{
    fprintf(f, "grid %s %zu %zu %zu\n", name, nx, ny, nc);
    for (size_t i = 0; i < nx; i++) {
        for (size_t j = 0; j < ny; j++) {
            double c[3] = {0.0, 0.0, 0.0};
            fn(sh, x[i], y[j], c);
            fprintf(f, "%.6g %.6g", x[i], y[j]);
            for (size_t k = 0; k < nc; k++) {
                fprintf(f, " %.6f", fabs(c[k]) < 5e-7 ? 0.0 : c[k]);
            }
            fputc('\n', f);
        }
    }
}

static size_t alpha_steps(double *a, double step, double max)
{
    size_t n = 0;
    for (double v = 0.0; v <= max + 1e-9; v += step) {
        a[n++] = v;
    }
    return n;
}

static const char common_header[] =
    "# Generated by tools/gen/gen_aero.c (edl-gen-aero); do not edit: regenerate.\n"
    "# NOT a NASA database (those are not public): an engineering model built from\n"
    "# modified-Newtonian and free-molecular panel integration over the shape below and the\n"
    "# trends stated in gen_aero.c (Rayleigh-pitot Cp,max with an effective gamma, base\n"
    "# pressure Cp_b = -0.4/M^2, hyperthermal diffuse free-molecular panels, Newtonian pitch\n"
    "# damping plus a low-supersonic instability trend).\n"
    "# Format: 'model NAME', then grids 'grid NAME NX NY NC' followed by NX*NY rows\n"
    "# 'x y c1..cNC' (x-major). Static and fm grids: C_A C_N C_m (total-alpha plane, moment\n"
    "# about the nose, per S_ref and the shape length); damping grids: C_mq (y unused).\n"
    "# Body axes: x forward, z down; C_N > 0 up, C_m > 0 nose up.\n";

static FILE *open_model(const char *dir, const char *name, const char *desc)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.txt", dir, name);
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        perror(path);
        return NULL;
    }
    fputs(common_header, f);
    fputs(desc, f);
    fprintf(f, "model %s\n", name);
    return f;
}

static int axisym(shape_t *sh, const meridian_t *m, double cg_x, int co2, double v_ref)
{
    memset(sh, 0, sizeof *sh);
    sh->s_ref = PI * 0.25; /* D = 1 */
    sh->l_ref = 1.0;
    sh->cg[0] = -cg_x;
    sh->co2 = co2;
    sh->s_wall = v_ref / sqrt(2.0 * (co2 ? 188.92 : 287.05) * 300.0);
    sh->base_ratio = 1.0;
    return panels_revolution(&sh->body, m, 180);
}

static int write_mer(const char *dir)
{
    static meridian_t m;
    shape_t sh;
    meridian_sphere_cone(&m, 0.25, 0.5, 70.0 * DEG, 46.63 * DEG, 0.35, 400);
    if (axisym(&sh, &m, 0.27, 1, 5500.0) != 0) {
        return -1;
    }
    sh.damping_trend = 0.35;
    FILE *f = open_model(dir, "mer",
                         "# Shape: 70 deg sphere-cone, rn/rb 0.5, 46.63 deg backshell; D = 1, "
                         "S_ref = pi/4. Gas CO2. Damping about x_cg/D 0.27.\n"
                         "# static_mach: x Mach (floor 1.48), static_vel: x velocity m/s; "
                         "y total alpha deg.\n");
    if (f == NULL) {
        return -1;
    }
    double mach[] = {1.48, 1.75, 2, 2.5, 3, 4, 5, 6, 8, 10, 12};
    double vel[] = {1600, 2000, 2500, 3000, 3500, 4000, 4500, 5000, 5534};
    double dmach[] = {1.0, 1.25, 1.5, 2, 2.5, 3, 4, 6, 10, 26.65};
    double a[40], afm[40], zero = 0.0;
    size_t na = alpha_steps(a, 2.0, 30.0), nfm = alpha_steps(afm, 5.0, 90.0);
    write_grid(f, "static_mach", &sh, mach, NELEM(mach), a, na, 3, static_mach);
    write_grid(f, "static_vel", &sh, vel, NELEM(vel), a, na, 3, static_vel);
    write_grid(f, "fm", &sh, &zero, 1, afm, nfm, 3, free_molecular);
    write_grid(f, "damping", &sh, dmach, NELEM(dmach), &zero, 1, 1, damping);
    panels_free(&sh.body);
    return fclose(f);
}

static int write_genesis(const char *dir)
{
    static meridian_t m;
    shape_t sh;
    meridian_sphere_cone(&m, 0.286, 0.5, 60.0 * DEG, 30.0 * DEG, 0.52, 400);
    if (axisym(&sh, &m, 0.26, 0, 11000.0) != 0) {
        return -1;
    }
    sh.damping_trend = 0.5;
    FILE *f = open_model(dir, "genesis",
                         "# Shape: 60 deg sphere-cone, rn/rb 0.572, 30 deg backshell; D = 1, "
                         "S_ref = pi/4. Gas air. Damping about x_cg/D 0.26.\n"
                         "# static_mach: x Mach (above 12: the Mach-12 Newtonian data); "
                         "y total alpha deg.\n");
    if (f == NULL) {
        return -1;
    }
    double mach[] = {0.2, 0.5, 0.8, 0.95, 1.05, 1.2, 1.5, 2, 3, 5, 8, 12};
    double a[40], afm[40], zero = 0.0;
    size_t na = alpha_steps(a, 5.0, 45.0), nfm = alpha_steps(afm, 5.0, 90.0);
    write_grid(f, "static_mach", &sh, mach, NELEM(mach), a, na, 3, static_mach);
    write_grid(f, "fm", &sh, &zero, 1, afm, nfm, 3, free_molecular);
    write_grid(f, "damping", &sh, mach, NELEM(mach), &zero, 1, 1, damping);
    panels_free(&sh.body);
    return fclose(f);
}

static int write_microprobe(const char *dir)
{
    static meridian_t m;
    shape_t sh;
    /* forebody 45 deg sphere-cone rn/rb 0.5; backshell: sphere centred on the cg (x/D 0.3)
     * through the shoulder, closed on the axis */
    const double rn = 0.25, rb = 0.5, th = 45.0 * DEG, xcg = 0.3;
    meridian_start(&m, 0.0, 0.0);
    meridian_arc(&m, rn, rn, 0.0, PI / 2 - th, 120);
    double x_sh = m.x[m.n - 1] + (rb - m.r[m.n - 1]) / tan(th);
    meridian_line(&m, x_sh, rb, 200);
    double rad = hypot(x_sh - xcg, rb), phi0 = PI - atan2(rb, x_sh - xcg);
    meridian_arc(&m, xcg, rad, phi0, PI, 200);
    if (axisym(&sh, &m, xcg, 1, 6900.0) != 0) {
        return -1;
    }
    FILE *f =
        open_model(dir, "microprobe",
                   "# Shape: 45 deg sphere-cone, rn/rb 0.5, spherical backshell centred on "
                   "x_cg/D 0.3; D = 1, S_ref = pi/4.\n"
                   "# static_low: Mach 0.2-5, Newtonian with the air pitot Cp,max (stands "
                   "in for the wind-tunnel data); static_newt: Cp,max 1.9.\n"
                   "# damping_viking (trend A 0.35) and damping_pv (trend A 0.15): x Mach.\n");
    if (f == NULL) {
        return -1;
    }
    double low[] = {0.2, 0.5, 0.65, 0.8, 0.9, 1.0, 1.1, 1.2, 1.5, 2, 3, 4, 5};
    double newt = 10.0, zero = 0.0;
    double dv[] = {1.24, 1.4, 2, 3, 5, 10, 30};
    double dpv[] = {0.2, 0.5, 0.8, 1.0, 1.24, 1.4};
    double a[40], afull[40];
    size_t na = alpha_steps(a, 2.5, 20.0), nfull = alpha_steps(afull, 5.0, 180.0);
    sh.co2 = 0; /* low-speed set: air (wind tunnel) */
    write_grid(f, "static_low", &sh, low, NELEM(low), a, na, 3, static_mach);
    sh.cp_max_fixed = 1.9;
    write_grid(f, "static_newt", &sh, &newt, 1, afull, nfull, 3, static_mach);
    sh.cp_max_fixed = 0.0;
    sh.co2 = 1;
    write_grid(f, "fm", &sh, &zero, 1, afull, nfull, 3, free_molecular);
    sh.damping_trend = 0.35;
    write_grid(f, "damping_viking", &sh, dv, NELEM(dv), &zero, 1, 1, damping);
    sh.damping_trend = 0.15;
    write_grid(f, "damping_pv", &sh, dpv, NELEM(dpv), &zero, 1, 1, damping);
    panels_free(&sh.body);
    return fclose(f);
}

/* Ellipsled: 30 m long, half-width 5 m, half-height 3 m, ellipsoidal nose over 7.5 m. */
#define ES_L  30.0
#define ES_A  5.0
#define ES_B  3.0
#define ES_LN 7.5

static void sled_point(double x, double th, double *p)
{
    double t = x < ES_LN ? 1.0 - x / ES_LN : 0.0;
    double f = sqrt(fmax(0.0, 1.0 - t * t));
    p[0] = -x;
    p[1] = ES_A * f * sin(th);
    p[2] = ES_B * f * cos(th);
}

static int sled_body(panel_set_t *s, double *wetted)
{
    const int nx = 160, nt = 96;
    int rc = 0;
    for (int i = 0; i < nx && rc == 0; i++) {
        /* stations clustered at the nose: x = L_n (u^2) on the nose, then uniform */
        double u0 = (double)i / nx, u1 = (double)(i + 1) / nx;
        double x0 = u0 < 0.5 ? ES_LN * 4.0 * u0 * u0 : ES_LN + (ES_L - ES_LN) * (u0 - 0.5) * 2.0;
        double x1 = u1 < 0.5 ? ES_LN * 4.0 * u1 * u1 : ES_LN + (ES_L - ES_LN) * (u1 - 0.5) * 2.0;
        for (int j = 0; j < nt && rc == 0; j++) {
            double t0 = 2.0 * PI * j / nt, t1 = 2.0 * PI * (j + 1) / nt;
            double a[3], b[3], c[3], d[3];
            sled_point(x0, t0, a);
            sled_point(x1, t0, b);
            sled_point(x1, t1, c);
            sled_point(x0, t1, d);
            rc = panels_quad(s, a, b, c, d);
        }
    }
    *wetted = 0.0;
    for (size_t i = 0; i < s->n; i++) {
        *wetted += s->p[i].area;
    }
    /* flat base at x = L, facing aft */
    for (int j = 0; j < nt && rc == 0; j++) {
        double t0 = 2.0 * PI * j / nt, t1 = 2.0 * PI * (j + 1) / nt;
        double o[3] = {-ES_L, 0.0, 0.0}, a[3], b[3];
        sled_point(ES_L, t0, a);
        sled_point(ES_L, t1, b);
        rc = panels_quad(s, o, b, a, o);
    }
    return rc;
}

/* Both faces of a flat plate hinged along a-b (points), chord vector e. */
static int plate(panel_set_t *s, const double a[3], const double b[3], const double e[3])
{
    double c[3] = {b[0] + e[0], b[1] + e[1], b[2] + e[2]};
    double d[3] = {a[0] + e[0], a[1] + e[1], a[2] + e[2]};
    return panels_quad(s, a, b, c, d) != 0 || panels_quad(s, a, d, c, b) != 0 ? -1 : 0;
}

static int sled_controls(shape_t *sh)
{
    const double chord = 3.0, half_span = 3.0, brake_chord = 3.0, brake_half_h = 1.5;
    for (size_t i = 0; i < NELEM(flap_deg); i++) {
        double d = flap_deg[i] * DEG;
        double a[3] = {-ES_L, -half_span, ES_B}, b[3] = {-ES_L, half_span, ES_B};
        double e[3] = {-chord * cos(d), 0.0, chord * sin(d)};
        if (plate(&sh->flap_at[i], a, b, e) != 0) {
            return -1;
        }
    }
    for (size_t i = 0; i < NELEM(brake_deg); i++) {
        double d = brake_deg[i] * DEG;
        for (int side = -1; side <= 1; side += 2) {
            double a[3] = {-ES_L, side * ES_A, -brake_half_h},
                   b[3] = {-ES_L, side * ES_A, brake_half_h};
            double e[3] = {-brake_chord * cos(d), side * brake_chord * sin(d), 0.0};
            if (plate(&sh->brake_at[i], a, b, e) != 0) {
                return -1;
            }
        }
    }
    return 0;
}

static int write_ellipsled(const char *dir)
{
    static shape_t sh;
    memset(&sh, 0, sizeof sh);
    sh.s_ref = ES_L * 2.0 * ES_A; /* 300 m^2: length x width */
    sh.l_ref = ES_L;
    sh.cg[0] = -0.55 * ES_L;
    sh.co2 = 1;
    sh.s_wall = 6000.0 / sqrt(2.0 * 188.92 * 300.0);
    sh.base_ratio = PI * ES_A * ES_B / sh.s_ref;
    if (sled_body(&sh.body, &sh.wetted_area) != 0 || sled_controls(&sh) != 0) {
        return -1;
    }
    FILE *f =
        open_model(dir, "ellipsled",
                   "# Shape: elliptic-section sled 30 m x 10 m x 6 m, ellipsoidal nose "
                   "7.5 m, flat base; S_ref 300 m^2 (length x width), lengths per 30 m.\n"
                   "# Body flap 6 x 3 m on the lower base edge, speed brakes 3 x 3 m on the "
                   "sides. Gas CO2. Damping about x_cg/L 0.55.\n"
                   "# static: x Mach, y alpha deg; viscous: x Mach, y log10(q / 1 bar), "
                   "dC_A; flap, brake: x deflection deg, y alpha deg, component C_A C_N C_m.\n");
    if (f == NULL) {
        return -1;
    }
    double mach[] = {1.3, 2, 3, 5, 10, 20, 50};
    double lq[] = {-7, -5, -3, -2, -1, log10(0.75)};
    double a[40], zero = 0.0;
    size_t na = alpha_steps(a, 5.0, 90.0);
    write_grid(f, "static", &sh, mach, NELEM(mach), a, na, 3, static_mach);
    write_grid(f, "viscous", &sh, mach, NELEM(mach), lq, NELEM(lq), 1, viscous);
    write_grid(f, "fm", &sh, &zero, 1, a, na, 3, free_molecular);
    write_grid(f, "flap", &sh, flap_deg, NELEM(flap_deg), a, na, 3, flap);
    write_grid(f, "brake", &sh, brake_deg, NELEM(brake_deg), a, na, 3, brake);
    write_grid(f, "damping", &sh, mach, NELEM(mach), &zero, 1, 1, damping);
    panels_free(&sh.body);
    for (size_t i = 0; i < NELEM(flap_deg); i++) {
        panels_free(&sh.flap_at[i]);
    }
    for (size_t i = 0; i < NELEM(brake_deg); i++) {
        panels_free(&sh.brake_at[i]);
    }
    return fclose(f);
}

static int write_hiad(const char *dir)
{
    static meridian_t m;
    shape_t sh;
    const double radius = 1.2, rb = 0.5, back = 33.0 * DEG, r_end = 0.15;
    meridian_start(&m, 0.0, 0.0);
    meridian_arc(&m, radius, radius, 0.0, asin(rb / radius), 400);
    double x_sh = m.x[m.n - 1];
    double len = (rb - r_end) / tan(back);
    meridian_line(&m, x_sh + len, r_end, 200);
    meridian_line(&m, x_sh + len, 0.0, 60);
    if (axisym(&sh, &m, 0.3, 1, 6000.0) != 0) {
        return -1;
    }
    sh.damping_trend = 0.25;
    FILE *f = open_model(dir, "hiad",
                         "# Shape: Apollo-like spherical-segment heat shield R/D 1.2, sharp "
                         "shoulder, 33 deg backshell to r/D 0.15; D = 1 (23 m), S_ref = pi/4.\n"
                         "# Gas CO2. static_low: Mach 0.3-0.95; static_high: Mach 1.3-50; "
                         "y total alpha deg. Damping about x_cg/D 0.3.\n");
    if (f == NULL) {
        return -1;
    }
    double low[] = {0.3, 0.8, 0.95};
    double high[] = {1.3, 1.5, 2, 3, 5, 10, 20, 50};
    double dm[] = {0.3, 0.8, 0.95, 1.3, 1.5, 2, 3, 5, 10, 20, 50};
    double a[40], afm[40], zero = 0.0;
    size_t na = alpha_steps(a, 3.0, 33.0), nfm = alpha_steps(afm, 5.0, 90.0);
    write_grid(f, "static_low", &sh, low, NELEM(low), a, na, 3, static_mach);
    write_grid(f, "static_high", &sh, high, NELEM(high), a, na, 3, static_mach);
    write_grid(f, "fm", &sh, &zero, 1, afm, nfm, 3, free_molecular);
    write_grid(f, "damping", &sh, dm, NELEM(dm), &zero, 1, 1, damping);
    panels_free(&sh.body);
    return fclose(f);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: edl-gen-aero OUTDIR   (writes OUTDIR/<model>.txt)\n");
        return 2;
    }
    const char *dir = argv[1];
    if (write_mer(dir) != 0 || write_genesis(dir) != 0 || write_microprobe(dir) != 0 ||
        write_ellipsled(dir) != 0 || write_hiad(dir) != 0) {
        fprintf(stderr, "edl-gen-aero: failed writing to %s\n", dir);
        return 1;
    }
    return 0;
}
