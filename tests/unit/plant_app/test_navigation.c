/* SPDX-License-Identifier: Apache-2.0
 *
 * Navigation in the loop (issue 18; docs/navigation.md, "Integration"): the plant's sensors
 * (plant/run/run_sensors.c) feeding the FSW's inertial_nav module over the in-process bus,
 * the FSW flying on what it navigates. Each test can fail:
 *   - the scenario keys make the table (imu | imu_radar, plant.sensors units, J2-J4 at set-up);
 *   - the partition never reads the truth fields in an imu mode (NaN there changes nothing);
 *   - error-free IMU and exact initial knowledge: the navigated state follows the truth over
 *     the MSL-like entry within the integration difference (bounds below, measured);
 *   - the radar pulls the human-class descent's altitude error at 1 km down to the sensor's
 *     level, and the chi-square gate rejects a beam that sees a 500 m cliff;
 *   - the MSL-like NPC with IMU errors and exact initial knowledge lands within 1 km;
 *   - filter consistency over 200 seeded short descents with the sensor errors the filter
 *     models: the run-averaged NEES of (position, velocity, attitude) inside its chi-square
 *     95 % interval, and >= 99 % of the normalised radar innovations within +-3.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>
#include <cmocka.h>

#include "frames.h"
#include "fsw_partition.h"
#include "inproc_run.h"
#include "plant_run.h"
#include "quat.h"
#include "run_sensors.h"
#include "run_summary.h"
#include "scenario_source.h"

#define PI  3.14159265358979323846
#define D2R (PI / 180.0)

/* ---- flying a scenario in process, with a look into the FSW's filter ---- */

typedef struct {
    const plant_setup_t *ps;
    const inproc_fsw_t *fsw;
    fsw_telemetry_t tlm; /* the frame's telemetry (the sample of the same frame follows it) */
    int64_t tlm_t_ns;
    /* trajectory rows */
    double max_pos_err_m, max_vel_err_mps;
    double alt_err_at_1km_m, sigma_alt_at_1km_m; /* first row below 1 km */
    bool have_1km;
    double alt_err_at_9km_m; /* first row below 9 km (before the radar) */
    bool have_9km;
    double alt_err_at_100m_m; /* first row below 100 m */
    bool have_100m;
    /* NEES of (r, v, theta) at the samples of the consistency runs */
    bool nees_on;
    double *nees_sum; /* per sample index, summed over runs */
    size_t n_samples, max_samples;
    /* normalised innovations */
    uint32_t innov_n, innov_out;
    uint32_t beam0_updates; /* frames with beam 0 processed */
    double miss_m;          /* summary.json target.miss_distance_m (-1: none) */
} probe_t;

static const inertial_nav_module_t *nav_module(const probe_t *p)
{
    return &p->fsw->app.node.partition.navigation.inertial_nav;
}

/* Solves the n x n system a x = b (Gauss-Jordan, partial pivoting); b holds x after. */
static void solve(int n, double a[9][9], double b[9])
{
    for (int c = 0; c < n; c++) {
        int piv = c;
        for (int r = c + 1; r < n; r++) {
            piv = fabs(a[r][c]) > fabs(a[piv][c]) ? r : piv;
        }
        for (int k = 0; k < n; k++) {
            double t = a[c][k];
            a[c][k] = a[piv][k];
            a[piv][k] = t;
        }
        double t = b[c];
        b[c] = b[piv];
        b[piv] = t;
        for (int r = 0; r < n; r++) {
            if (r != c) {
                double f = a[r][c] / a[c][c];
                for (int k = 0; k < n; k++) {
                    a[r][k] -= f * a[c][k];
                }
                b[r] -= f * b[c];
            }
        }
    }
    for (int r = 0; r < n; r++) {
        b[r] /= a[r][r];
    }
}

/* e^T P^-1 e of the navigation error (r, v, theta: the filter's first nine states). */
static double nees(const probe_t *p, const dyn_aux_t *aux, const dyn_controls_t *u, int64_t t_ns)
{
    const inertial_nav_module_t *m = nav_module(p);
    double angle = p->ps->env.omega_radps * (double)t_ns * 1e-9;
    vec3_t r = frames_pcpf_to_pci(aux->r_pcpf_m, angle);
    vec3_t v = vec3_add(aux->v_rel_pci_mps, vec3_make(-p->ps->env.omega_radps * r.y,
                                                      p->ps->env.omega_radps * r.x, 0.0));
    dyn_state_t st = {r, v, 0.0};
    quat_t q_true = run_sensors_attitude(&st, aux, u);
    vec3_t dth = quat_to_rotvec(quat_mul(q_true, quat_conj(m->sd.q_pci_from_body)));
    vec3_t dr = vec3_sub(r, m->sd.r_pci_m), dv = vec3_sub(v, m->sd.v_pci_mps);
    double e[9] = {dr.x, dr.y, dr.z, dv.x, dv.y, dv.z, dth.x, dth.y, dth.z}, x[9], a[9][9];
    for (int i = 0; i < 9; i++) {
        x[i] = e[i];
        for (int j = 0; j < 9; j++) {
            a[i][j] = m->ekf.p[i][j];
        }
    }
    solve(9, a, x);
    double s = 0.0;
    for (int i = 0; i < 9; i++) {
        s += e[i] * x[i];
    }
    return s;
}

static void probe_sample(void *ctx, int64_t t_ns, const traj_sample_t *row, const dyn_aux_t *aux,
                         const dyn_controls_t *u)
{
    probe_t *p = ctx;
    p->max_pos_err_m = fmax(p->max_pos_err_m, row->nav_position_error_m);
    p->max_vel_err_mps = fmax(p->max_vel_err_mps, row->nav_velocity_error_mps);
    if (p->tlm_t_ns != t_ns) {
        return; /* a stop row between frames */
    }
    double alt_err = p->tlm.nav_altitude_m - row->v[TRAJ_ALTITUDE_M];
    if (!p->have_9km && row->v[TRAJ_ALTITUDE_M] < 9000.0) {
        p->have_9km = true;
        p->alt_err_at_9km_m = alt_err;
    }
    if (!p->have_100m && row->v[TRAJ_ALTITUDE_M] < 100.0) {
        p->have_100m = true;
        p->alt_err_at_100m_m = alt_err;
    }
    if (!p->have_1km && row->v[TRAJ_ALTITUDE_M] < 1000.0) {
        /* the altitude sigma: P's position block projected on the local vertical */
        const inertial_nav_module_t *m = nav_module(p);
        vec3_t up = vec3_unit(m->sd.r_pci_m);
        double u3[3] = {up.x, up.y, up.z}, var = 0.0;
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                var += u3[i] * m->ekf.p[i][j] * u3[j];
            }
        }
        p->have_1km = true;
        p->alt_err_at_1km_m = alt_err;
        p->sigma_alt_at_1km_m = sqrt(var);
    }
    if (p->nees_on && t_ns > 0 && p->n_samples < p->max_samples) {
        p->nees_sum[p->n_samples++] += nees(p, aux, u, t_ns);
    }
}

static void probe_telemetry(void *ctx, int64_t t_ns, const fsw_telemetry_t *tlm)
{
    probe_t *p = ctx;
    p->tlm = *tlm;
    p->tlm_t_ns = t_ns;
    const inertial_nav_module_t *n = nav_module(p); /* the frame just run */
    p->beam0_updates += n->radar_updated_mask & 1u;
    for (int b = 0; b < RADAR_BEAM_COUNT; b++) {
        if ((n->radar_updated_mask & (1u << (unsigned)b)) != 0u) {
            p->innov_n++;
            p->innov_out += fabs(n->range_innov_norm[b]) > 3.0 ? 1u : 0u;
        }
    }
    if (n->radar_updated_mask != 0u) { /* the frame's largest velocity innovation */
        p->innov_n++;
        p->innov_out += n->vel_innov_norm_max > 3.0 ? 1u : 0u;
    }
}

static int probe_summary(void *ctx, const run_summary_t *s, char *err, size_t err_len)
{
    (void)err;
    (void)err_len;
    probe_t *p = ctx;
    cJSON *root = run_summary_json(s);
    const cJSON *miss = cJSON_GetObjectItem(cJSON_GetObjectItem(root, "target"), "miss_distance_m");
    p->miss_m = cJSON_IsNumber(miss) ? miss->valuedouble : -1.0;
    cJSON_Delete(root);
    return 0;
}

/* Loads path with the overrides, sets it up (ps) and flies it in process. */
static void fly(const char *path, const scenario_override_t *ov, size_t n_ov, probe_t *probe,
                plant_setup_t *ps, plant_result_t *res)
{
    static scenario_t scn;
    static scenario_errors_t errs;
    static inproc_fsw_t fsw;
    scenario_source_t src;
    char err[1024];
    assert_int_equal(scenario_source_read(path, &src, err, sizeof err), 0);
    int rc = scenario_load_source(&src, ov, n_ov, &scn, &errs);
    if (rc != 0) {
        fail_msg("%s", errs.text);
    }
    scenario_source_free(&src);
    assert_int_equal(plant_setup(ps, &scn, EDL_SOURCE_DIR "/data", err, sizeof err), 0);
    probe->ps = ps;
    probe->fsw = &fsw;
    probe->tlm_t_ns = -1;
    run_sink_t sink = {probe, NULL, probe_sample, probe_telemetry, NULL, probe_summary};
    plant_run_options_t opt = inproc_memory_options(sink, 1u, NULL);
    bus_t *plant_end, *fsw_end;
    assert_int_equal(bus_inproc_open_pair(&plant_end, &fsw_end), BUS_OK);
    memset(&fsw, 0, sizeof fsw);
    inproc_fsw_attach(&fsw, plant_end, fsw_end, 0u);
    plant_run(ps, plant_end, &opt, res);
    inproc_fsw_pump(&fsw);
    bus_close(plant_end);
    bus_close(fsw_end);
}

#define MSL   EDL_SOURCE_DIR "/scenarios/msl_npc_precision_landing_imu_radar.yaml"
#define HUMAN EDL_SOURCE_DIR "/scenarios/mars_human_entry_to_touchdown_imu_radar.yaml"

/* The sensors without any error, the initial knowledge exact. */
static const char *const PERFECT_SENSORS =
    "{seed: 1, radar: {rate_hz: 25, range_noise_frac: 0, vel_noise_mps: 0},"
    " init_error: {position_3sigma_m: 0, velocity_3sigma_mps: 0, attitude_sigma_deg: 0},"
    " imu: {accel: {bias_mps2: 0, bias_gm_sigma_mps2: 0, scale_factor_ppm: 0,"
    " misalignment_deg: 0, vrw_mps_per_rts: 0, quantization_mps: 0, saturation_mps2: 0},"
    " gyro: {bias_dph: 0, bias_gm_sigma_dph: 0, scale_factor_ppm: 0, misalignment_deg: 0,"
    " arw_deg_per_rth: 0, quantization_rad: 0, saturation_dps: 0}}}";

/* ---- the tests ---- */

static void test_scenario_keys(void **state)
{
    (void)state;
    static scenario_t scn;
    static scenario_errors_t errs;
    static plant_setup_t ps;
    scenario_source_t src;
    char err[1024];
    assert_int_equal(scenario_source_read(MSL, &src, err, sizeof err), 0);
    const scenario_override_t imu[] = {
        {"fsw.navigation", "{mode: imu, gate_chi2: 16, accel_scale_factor_ppm: 250}", false, true},
        {"plant.sensors",
         "{seed: 7, imu: {rate_hz: 50, gyro: {bias_dph: 2, arw_deg_per_rth: 0.1}},"
         " radar: {outlier_beam: 3, outlier_bias_m: -40}}",
         false, true}};
    assert_int_equal(scenario_load_source(&src, imu, 2u, &scn, &errs), 0);
    const inertial_nav_config_t *n = &scn.fsw.table.navigation.inertial_nav;
    assert_int_equal(scn.fsw.table.module[EDL_SLOT_NAVIGATION], EDL_MODULE_INERTIAL_NAV);
    assert_int_equal(n->radar_updates, 0u);
    assert_true(n->gate_chi2 == 16.0 && fabs(n->accel_sf - 250e-6) < 1e-18);
    const scn_sensors_t *s = &scn.plant.sensors;
    assert_int_equal(s->seed, 7u);
    assert_true(s->imu.rate_hz == 50.0);
    assert_true(fabs(s->imu.gyro.bias_radps - 2.0 * D2R / 3600.0) < 1e-20);
    assert_true(fabs(s->imu.gyro.arw_rad_per_rts - 0.1 * D2R / 60.0) < 1e-20);
    assert_true(s->radar_outlier_beam == 3 && s->radar_outlier_bias_m == -40.0);
    /* the untouched keys keep the LN-200S-class defaults */
    imu_config_t ln;
    imu_config_ln200s(&ln);
    assert_true(s->imu.accel.bias_mps2 == ln.accel.bias_mps2);
    /* imu_radar: the mode field; at set-up the planet's zonal terms, referred to R_eq */
    const scenario_override_t radar[] = {{"plant.sensors.seed", "3", false, false}};
    assert_int_equal(scenario_load_source(&src, radar, 1u, &scn, &errs), 0);
    assert_int_equal(scn.fsw.table.navigation.inertial_nav.radar_updates, 1u);
    assert_int_equal(plant_setup(&ps, &scn, EDL_SOURCE_DIR "/data", err, sizeof err), 0);
    const inertial_nav_config_t *c = &ps.scenario.fsw.table.navigation.inertial_nav;
    assert_true(c->gm_m3s2 == ps.planet.gm_m3s2);
    /* data/planets.txt: J_n at 3396.0 km, referred to R_eq = 3396.19 km by (R_n / R_eq)^n */
    const double k = 3396000.0 / 3396190.0;
    assert_true(fabs(c->j2 - 1.9555e-3 * k * k) < 1e-18);
    assert_true(fabs(c->j3 - 3.15e-5 * k * k * k) < 1e-19);
    assert_true(fabs(c->j4 - -1.54e-5 * k * k * k * k) < 1e-19);
    /* a mode that is not one */
    const scenario_override_t bad[] = {{"fsw.navigation.mode", "kalman", false, false}};
    assert_int_not_equal(scenario_load_source(&src, bad, 1u, &scn, &errs), 0);
    assert_non_null(
        strstr(errs.text, "fsw.navigation.mode: expected one of: perfect|imu|imu_radar"));
    scenario_source_free(&src);
}

/* The partition in an imu mode reads pos/vel/q only with NAV_INIT and the IMU increments
 * after: truth fields full of NaN are never looked at (perfect navigation would refuse them),
 * and a free fall with zero increments follows r0 + v0 t + g t^2 / 2 to the third order. */
static void test_truth_never_read(void **state)
{
    (void)state;
    static scenario_t scn;
    static scenario_errors_t errs;
    static plant_setup_t ps;
    static fsw_partition_t part;
    scenario_source_t src;
    char err[1024];
    assert_int_equal(scenario_source_read(MSL, &src, err, sizeof err), 0);
    const scenario_override_t imu[] = {{"fsw.navigation.mode", "imu", false, false}};
    assert_int_equal(scenario_load_source(&src, imu, 1u, &scn, &errs), 0);
    scenario_source_free(&src);
    assert_int_equal(plant_setup(&ps, &scn, EDL_SOURCE_DIR "/data", err, sizeof err), 0);
    fsw_table_t table = ps.scenario.fsw.table;
    assert_int_equal(fsw_init(&part, &table), FSW_OK);
    fsw_sensors_t s;
    memset(&s, 0, sizeof s);
    for (int i = 0; i < 3; i++) {
        s.pos_pcpf_m[i] = s.vel_pcpf_mps[i] = s.sensed_accel_pci_mps2[i] = NAN;
    }
    const vec3_t r0 = {3.5e6, 0.0, 0.0}, v0 = {0.0, 4000.0, 1000.0};
    s.pos_pci_m[0] = r0.x;
    s.vel_pci_mps[1] = v0.y;
    s.vel_pci_mps[2] = v0.z;
    s.q_pci_from_body[0] = 1.0;
    s.mass_kg = 3300.0;
    s.status_flags = FSW_SENSORS_NAV_INIT;
    fsw_commands_t cmd;
    fsw_telemetry_t tlm;
    bool due;
    const int64_t frame_ns = table.core.frame_period_ns;
    assert_int_equal(fsw_step(&part, &s, &cmd, &tlm, &due), FSW_OK);
    assert_int_equal(cmd.health, 0u);
    for (int i = 0; i < 3; i++) {
        s.pos_pci_m[i] = s.vel_pci_mps[i] = NAN; /* no longer read either */
    }
    s.status_flags = FSW_SENSORS_IMU;
    const int frames = 50;
    for (int k = 1; k <= frames; k++) {
        s.t_ns = k * frame_ns;
        assert_int_equal(fsw_step(&part, &s, &cmd, &tlm, &due), FSW_OK);
        assert_int_equal(cmd.health, 0u);
    }
    assert_true(part.nav_ok && part.guidance_ran);
    double t = (double)frames * (double)frame_ns * 1e-9;
    vec3_t g = zonal_gravity_accel(&part.navigation.inertial_nav.ekf_cfg.gravity, r0);
    vec3_t want = vec3_add(vec3_add(r0, vec3_scale(v0, t)), vec3_scale(g, 0.5 * t * t));
    /* third-order term: |dg/dr| |v| t^3 / 6 ~ (2 GM / r^3) 4123 m/s (1 s)^3 / 6 = 1.7 mm */
    assert_true(vec3_norm(vec3_sub(part.nav.pos_pci_m, want)) < 4e-3);
    assert_true(part.nav.sensed_accel_mps2 == 0.0);
}

/* Error-free IMU, exact initial knowledge, no radar error: the navigated state follows the
 * truth over the MSL-like entry (228 s, 11.6 g, the NPC banking all the way) within the
 * integration difference of the plant's RK4 and the strapdown (the trapezoid of the sensed
 * acceleration per plant step, one rotation per frame, the bank controller's attitude change
 * at each frame start in the first IMU sample). */
static void test_error_free_entry(void **state)
{
    (void)state;
    static probe_t probe;
    static plant_setup_t ps;
    plant_result_t res;
    memset(&probe, 0, sizeof probe);
    const scenario_override_t ov[] = {{"fsw.navigation.mode", "imu", false, false},
                                      {"plant.sensors", PERFECT_SENSORS, false, true}};
    fly(MSL, ov, 2u, &probe, &ps, &res);
    assert_int_equal(res.exit_code, 0);
    print_message("error-free entry: max |dr| %.4g m, |dv| %.4g m/s\n", probe.max_pos_err_m,
                  probe.max_vel_err_mps);
    /* measured 14.9 m and 0.167 m/s: the bank ZOH turns the body in one step at each frame
     * while the strapdown rotates the frame's velocity increment at mid-frame; while the bank
     * holds the difference stays at mm and mm/s (docs/navigation.md) */
    assert_true(probe.max_pos_err_m < 30.0);
    assert_true(probe.max_vel_err_mps < 0.35);
}

/* The human-class descent to touchdown with every sensor error: the radar pulls the altitude
 * error at 1 km to the filter's sigma (consistent: within 3 sigma) and under one beam's
 * range noise (2 % of 1 km); before the radar it was hundreds of metres. Touchdown <= 3 m/s. */
static void test_radar_and_gate(void **state)
{
    (void)state;
    static probe_t nominal, cliff;
    static plant_setup_t ps;
    plant_result_t res;
    memset(&nominal, 0, sizeof nominal);
    const scenario_override_t every_frame[] = {{"output.rate_hz", "50", false, false}};
    fly(HUMAN, every_frame, 1u, &nominal, &ps, &res);
    assert_int_equal(res.exit_code, 0);
    print_message("altitude error: %.4g m at 9 km, %.6g m (sigma %.4g m) at 1 km; touchdown "
                  "%.4g m/s; radar accepted %u rejected %u\n",
                  nominal.alt_err_at_9km_m, nominal.alt_err_at_1km_m, nominal.sigma_alt_at_1km_m,
                  res.final_velocity_mps, nominal.tlm.inertial_nav.radar_accepted,
                  nominal.tlm.inertial_nav.radar_rejected);
    assert_true(nominal.have_9km && nominal.have_1km);
    assert_true(fabs(nominal.alt_err_at_9km_m) > 100.0);
    assert_true(fabs(nominal.alt_err_at_1km_m) < 20.0);
    assert_true(fabs(nominal.alt_err_at_1km_m) < 3.0 * nominal.sigma_alt_at_1km_m);
    assert_true(res.final_velocity_mps <= 3.0);
    /* beam 0 (along the axis, so along the velocity: it meets the ground within its 65 deg
     * incidence only in the steep last kilometre, after the other beams have brought the
     * filter down to metres) sees a 500 m cliff: every one of its ranges is rejected (by the
     * gate or, once the cross-beam check has excluded the beam, not used) and the landing
     * does not notice. test_biased_first_beam: a beam biased while it is the only one. */
    memset(&cliff, 0, sizeof cliff);
    const scenario_override_t ov[] = {{"output.rate_hz", "50", false, false},
                                      {"plant.sensors.radar",
                                       "{rate_hz: 25, outlier_beam: 0, outlier_bias_m: 500}", false,
                                       true}};
    fly(HUMAN, ov, 2u, &cliff, &ps, &res);
    assert_int_equal(res.exit_code, 0);
    uint32_t extra =
        cliff.tlm.inertial_nav.radar_rejected - nominal.tlm.inertial_nav.radar_rejected;
    print_message("with the cliff: %u more rejected; altitude error %.6g m at 1 km; touchdown "
                  "%.4g m/s\n",
                  extra, cliff.alt_err_at_1km_m, res.final_velocity_mps);
    /* telemetry every frame here: each beam-1 range is rejected (the nominal run rejected
     * a few of its own, of any beam) */
    print_message("beam 0 measured on %u frames; altitude error %.4g m at 100 m (nominal %.4g m)\n",
                  cliff.beam0_updates, cliff.alt_err_at_100m_m, nominal.alt_err_at_100m_m);
    assert_true(cliff.beam0_updates > 300u);
    assert_true(extra >= cliff.beam0_updates - nominal.tlm.inertial_nav.radar_rejected);
    assert_true(fabs(cliff.alt_err_at_100m_m) < 5.0);
    assert_true(fabs(cliff.alt_err_at_1km_m) < 20.0);
    assert_true(res.final_velocity_mps <= 3.0);
}

/* Beam 1 is the only beam on the ground from 8 km down (525-563 s), and it reads 500 m long
 * from its first range: the filter follows it, as nothing contradicts it. When a third beam is
 * valid (575 s) the cross-beam check (fsw/nav/beam_check.h) excludes it and reopens the
 * position covariance, and the other beams bring the altitude error back to metres: 1.26 m at
 * 100 m, where it is 358 m without the check. That is too late for this landing: the vehicle
 * still reaches the ground at 77 m/s (148 m/s without the check; docs/navigation.md). */
static void test_biased_first_beam(void **state)
{
    (void)state;
    static probe_t probe;
    static plant_setup_t ps;
    plant_result_t res;
    memset(&probe, 0, sizeof probe);
    const scenario_override_t ov[] = {{"output.rate_hz", "50", false, false},
                                      {"plant.sensors.radar",
                                       "{rate_hz: 25, outlier_beam: 1, outlier_bias_m: 500}", false,
                                       true}};
    fly(HUMAN, ov, 2u, &probe, &ps, &res);
    assert_int_equal(res.exit_code, 0);
    print_message("beam 1 +500 m from its first range: altitude error %.4g m at 9 km, %.6g m at "
                  "1 km, %.4g m at 100 m; touchdown %.4g m/s\n",
                  probe.alt_err_at_9km_m, probe.alt_err_at_1km_m, probe.alt_err_at_100m_m,
                  res.final_velocity_mps);
    assert_true(fabs(probe.alt_err_at_100m_m) < 5.0);
    assert_true(probe.alt_err_at_1km_m > 250.0); /* followed beam 1 until the third beam */
}

/* The MSL-like NPC on navigated states with the IMU's errors and exact initial knowledge
 * lands within 1 km of the target (with MSL's initial knowledge error the miss is that error
 * carried to the ground: docs/navigation.md gives the dispersed distribution). */
static void test_msl_lands(void **state)
{
    (void)state;
    static probe_t probe;
    static plant_setup_t ps;
    plant_result_t res;
    memset(&probe, 0, sizeof probe);
    const scenario_override_t ov[] = {
        {"plant.sensors.init_error",
         "{position_3sigma_m: 0, velocity_3sigma_mps: 0, attitude_sigma_deg: 0}", true, true}};
    fly(MSL, ov, 1u, &probe, &ps, &res);
    assert_int_equal(res.exit_code, 0);
    print_message("MSL imu_radar, exact initial knowledge: miss %.4g m; max nav error %.4g m, "
                  "%.4g m/s\n",
                  probe.miss_m, probe.max_pos_err_m, probe.max_vel_err_mps);
    assert_true(probe.miss_m >= 0.0 && probe.miss_m <= 1000.0);
}

/* 200 short descents (seeds 1..200): 7.5 km down at 200 m/s and -50 deg for 10 s, the TDS on
 * from the start, with the sensor errors the filter models (constant biases of its initial
 * sigmas, white noise of its densities, no scale factor, misalignment or quantization). */
#define RUNS    200
#define SAMPLES 100 /* 10 Hz x 10 s, t > 0 */

static void test_consistency(void **state)
{
    (void)state;
    static probe_t probe;
    static plant_setup_t ps;
    static double nees_sum[SAMPLES];
    memset(&probe, 0, sizeof probe);
    memset(nees_sum, 0, sizeof nees_sum);
    char seed[16];
    const char *sensors =
        "{radar: {rate_hz: 25}, imu: {accel: {bias_mps2: 2.98237e-3, bias_gm_sigma_mps2: 0,"
        " scale_factor_ppm: 0, misalignment_deg: 0, vrw_mps_per_rts: 4.903325e-4,"
        " quantization_mps: 0}, gyro: {bias_dph: 1.118034, bias_gm_sigma_dph: 0,"
        " scale_factor_ppm: 0, misalignment_deg: 0, arw_deg_per_rth: 0.07,"
        " quantization_rad: 0}}}";
    const scenario_override_t ov[] = {
        {"plant.sensors", sensors, false, true},
        {"plant.sensors.seed", seed, true, false},
        {"fsw.navigation", "{mode: imu_radar, accel_scale_factor_ppm: 0, gyro_scale_factor_ppm: 0}",
         false, true},
        {"fsw.guidance", "{mode: none}", false, true},
        {"initial",
         "{frame: relative, altitude_m: 7500, latitude_deg: 0.3, longitude_deg: 22.4,"
         " velocity_mps: 200, fpa_deg: -50, azimuth_deg: 90}",
         false, true},
        {"stop", "{altitude_m: 0, time_s: 10}", false, true},
        {"output.rate_hz", "10", false, false}};
    probe.nees_on = true;
    probe.nees_sum = nees_sum;
    probe.max_samples = SAMPLES;
    for (int run = 1; run <= RUNS; run++) {
        plant_result_t res;
        snprintf(seed, sizeof seed, "%d", run);
        probe.n_samples = 0u;
        fly(MSL, ov, sizeof ov / sizeof ov[0], &probe, &ps, &res);
        assert_int_equal(res.exit_code, 0);
        assert_int_equal(probe.n_samples, SAMPLES);
    }
    /* run-averaged NEES at each sample: RUNS x it is chi-square with 9 RUNS dof; its 95 %
     * interval [1681.6, 1918.2] / RUNS (Wilson-Hilferty for 1800 dof) */
    const double lo = 1681.6 / RUNS, hi = 1918.2 / RUNS;
    int inside = 0;
    double mean = 0.0;
    for (size_t k = 0u; k < SAMPLES; k++) {
        double e = nees_sum[k] / RUNS;
        inside += e >= lo && e <= hi ? 1 : 0;
        mean += e / SAMPLES;
    }
    double frac_in = (double)(probe.innov_n - probe.innov_out) / (double)probe.innov_n;
    print_message("NEES: time average %.3f (9 dof), %d of %d samples in [%.3f, %.3f]; "
                  "innovations within 3 sigma: %.4f of %u\n",
                  mean, inside, SAMPLES, lo, hi, frac_in, probe.innov_n);
    assert_true(mean >= lo && mean <= hi);
    assert_true(inside >= (int)(0.90 * SAMPLES));
    assert_true(frac_in >= 0.99);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scenario_keys),     cmocka_unit_test(test_truth_never_read),
        cmocka_unit_test(test_error_free_entry),  cmocka_unit_test(test_radar_and_gate),
        cmocka_unit_test(test_biased_first_beam), cmocka_unit_test(test_msl_lands),
        cmocka_unit_test(test_consistency),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
