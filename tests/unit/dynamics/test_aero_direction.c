/* SPDX-License-Identifier: Apache-2.0
 * test_aero_direction.c - direction and size of the aerodynamic acceleration in
 * plant/dynamics (dynamics.h conventions, report §5.1): drag = -q S C_D / m along the
 * planet-relative velocity v_rel = v - omega z x r (the atmosphere turns with the planet),
 * lift = q S C_L / m normal to v_rel, "up" (in the plane of r and v_rel, positive radial
 * component) at bank 0 and to the right of v_rel (v_rel^ x up) at bank +90 deg: south for
 * eastward flight, east for northward flight on the equator. q = rho |v_rel|^2 / 2 with
 * rho from the exponential model at the geodetic altitude. Real (oblate, rotating) Earth.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#define EDL_TEST_WITH_PLANET
#include "edl_test_support.h"

#include "dyn_test_util.h"

#define ALT_M   60000.0
#define SPEED   7000.0
#define FPA_RAD (-5.0 * DYN_TEST_DEG2RAD)
#define MASS_KG 2000.0
#define AREA_M2 12.0
#define NOSE_M  1.5
/* Every expected value is a few vector operations on the same doubles the plant uses:
 * relative errors are a few ulps, so 1e-12 is tight yet safe. */
#define TOL 1e-12

typedef struct {
    planet_t planet;
    atmos_model_t atmos;
    aero_model_t aero;
    dyn_env_t env;
} aero_fixture_t;

static void fixture_init(aero_fixture_t *f, double cd, double cl)
{
    edl_test_load_planet("earth", &f->planet);
    dyn_test_vacuum_env(&f->env, &f->planet, GRAVITY_POINT, &f->atmos, &f->aero);
    dyn_test_exponential_atmos(&f->atmos, 1.225, 7200.0);
    aero_init_constant(&f->aero, AERO_CONSTANT_CDCL, cd, cl);
    f->env.omega_radps = f->planet.omega_radps;
    f->env.ref_area_m2 = AREA_M2;
    f->env.nose_radius_m = NOSE_M;
}

/* On the equator at lon 0 (+x), 60 km up; `heading` is the horizontal unit vector of
 * flight (east = +y, north = +z), descending at 5 deg, inertial speed 7 km/s. */
static dyn_state_t equator_state(const planet_t *p, vec3_t heading)
{
    dyn_state_t s = {vec3_make(p->eq_radius_m + ALT_M, 0.0, 0.0),
                     vec3_add(vec3_scale(vec3_make(1.0, 0.0, 0.0), SPEED * sin(FPA_RAD)),
                              vec3_scale(heading, SPEED * cos(FPA_RAD))),
                     MASS_KG};
    return s;
}

static vec3_t v_relative(const aero_fixture_t *f, const dyn_state_t *s)
{
    vec3_t w_cross_r = vec3_cross(vec3_make(0.0, 0.0, f->planet.omega_radps), s->r_m);
    return vec3_sub(s->v_mps, w_cross_r);
}

/* q S / m from the independent atmosphere evaluation at 60 km (geodetic = geometric on
 * the equator) and |v_rel|. */
static double qs_over_m(const aero_fixture_t *f, const dyn_state_t *s)
{
    atmos_point_t a;
    atmos_eval(&f->atmos, ALT_M, 0.0, 0.0, &a);
    double vr = vec3_norm(v_relative(f, s));
    return 0.5 * a.density_kgm3 * vr * vr * AREA_M2 / MASS_KG;
}

static vec3_t sensed(aero_fixture_t *f, const dyn_state_t *s, double bank_rad, dyn_aux_t *aux)
{
    dyn_controls_t u = {.bank_rad = bank_rad, .alpha_rad = 0.0};
    dyn_deriv_t d;
    assert_int_equal(dyn_eval(&f->env, NULL, 0, s, &u, &d, aux), 0);
    vec3_t expect_dv = vec3_add(aux->gravity_mps2, aux->sensed_accel_mps2);
    assert_true(vec3_norm(vec3_sub(d.dv_mps2, expect_dv)) < TOL * vec3_norm(expect_dv));
    return aux->sensed_accel_mps2;
}

static double vec_err(vec3_t a, vec3_t b)
{
    return vec3_norm(vec3_sub(a, b)) / vec3_norm(b);
}

/* Pure drag (C_D 1.5, C_L 0): equals -q S C_D / m v_rel^ to 1e-12, and differs from a drag
 * along the inertial velocity: omega R = 470 m/s turns v_rel by 0.36 deg (6e-3 rad) and
 * shrinks |v_rel|^2 by 13 %, far above the tolerance. Also g-load and Sutton-Graves use
 * the same q and |v_rel|. */
static void test_drag_opposes_relative_velocity(void **state)
{
    (void)state;
    aero_fixture_t f;
    fixture_init(&f, 1.5, 0.0);
    dyn_state_t s = equator_state(&f.planet, vec3_make(0.0, 1.0, 0.0));
    dyn_aux_t aux;
    vec3_t a = sensed(&f, &s, 0.0, &aux);
    vec3_t vr = v_relative(&f, &s);
    vec3_t expect = vec3_scale(vec3_unit(vr), -qs_over_m(&f, &s) * 1.5);
    assert_true(vec_err(a, expect) < TOL);
    double angle_to_inertial = acos(-vec3_dot(vec3_unit(a), vec3_unit(s.v_mps)));
    assert_true(angle_to_inertial > 5e-3);
    assert_true(fabs(aux.sensed_accel_g - vec3_norm(a) / DYN_G0_MPS2) < TOL * aux.sensed_accel_g);
    double vrn = vec3_norm(vr);
    double heat =
        f.planet.sutton_graves_k_si * sqrt(aux.atmos.density_kgm3 / NOSE_M) * vrn * vrn * vrn;
    assert_true(fabs(aux.heat_rate_wm2 / heat - 1.0) < TOL);
}

/* Pure lift (C_L 0.4) at bank 0: normal to v_rel, in the (r, v_rel) plane, radial
 * component positive, magnitude q S C_L / m. At bank 180 deg it is exactly reversed. */
static void test_lift_up_at_zero_bank(void **state)
{
    (void)state;
    aero_fixture_t f;
    fixture_init(&f, 0.0, 0.4);
    dyn_state_t s = equator_state(&f.planet, vec3_make(0.0, 1.0, 0.0));
    dyn_aux_t aux;
    vec3_t a = sensed(&f, &s, 0.0, &aux);
    vec3_t vr_unit = vec3_unit(v_relative(&f, &s));
    double mag = qs_over_m(&f, &s) * 0.4;
    assert_true(fabs(vec3_norm(a) / mag - 1.0) < TOL);
    assert_true(fabs(vec3_dot(a, vr_unit)) < TOL * mag);
    assert_true(fabs(vec3_dot(a, vec3_unit(vec3_cross(s.r_m, vr_unit)))) < TOL * mag);
    /* Descending at 5 deg, "up" normal to v_rel has radial part cos(5.36 deg) > 0.99. */
    assert_true(vec3_dot(vec3_unit(a), vec3_unit(s.r_m)) > 0.99);
    vec3_t down = sensed(&f, &s, DYN_TEST_PI, &aux);
    assert_true(vec_err(down, vec3_scale(a, -1.0)) < TOL);
}

/* Bank +90 deg: lift to the right of the velocity. Flying east on the equator right is
 * south (-z) exactly (v_rel and up both lie in the equatorial plane); bank -90 deg is north.
 * Flying north, v_rel also carries the -omega R westward term, so right is v_rel^ x up
 * (checked to 1e-12) and points mostly east (+y component of the unit vector > 0.99,
 * the tilt being the 5 deg descent and the 3.9 deg westward drift of v_rel). */
static void test_lift_right_at_positive_bank(void **state)
{
    (void)state;
    aero_fixture_t f;
    fixture_init(&f, 0.0, 0.4);
    dyn_aux_t aux;
    dyn_state_t east = equator_state(&f.planet, vec3_make(0.0, 1.0, 0.0));
    double mag = qs_over_m(&f, &east) * 0.4;
    vec3_t right = sensed(&f, &east, 0.5 * DYN_TEST_PI, &aux);
    assert_true(vec_err(right, vec3_make(0.0, 0.0, -mag)) < TOL);
    vec3_t left = sensed(&f, &east, -0.5 * DYN_TEST_PI, &aux);
    assert_true(vec_err(left, vec3_make(0.0, 0.0, mag)) < TOL);
    dyn_state_t north = equator_state(&f.planet, vec3_make(0.0, 0.0, 1.0));
    vec3_t vr_unit = vec3_unit(v_relative(&f, &north));
    vec3_t r_unit = vec3_unit(north.r_m);
    vec3_t up = vec3_unit(vec3_sub(r_unit, vec3_scale(vr_unit, vec3_dot(r_unit, vr_unit))));
    vec3_t expect = vec3_scale(vec3_cross(vr_unit, up), qs_over_m(&f, &north) * 0.4);
    vec3_t right_n = sensed(&f, &north, 0.5 * DYN_TEST_PI, &aux);
    assert_true(vec_err(right_n, expect) < TOL);
    assert_true(vec3_unit(right_n).y > 0.99);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_drag_opposes_relative_velocity),
        cmocka_unit_test(test_lift_up_at_zero_bank),
        cmocka_unit_test(test_lift_right_at_positive_bank),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
