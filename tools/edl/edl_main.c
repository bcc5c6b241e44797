/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl`: the command-line driver (README "Command line"). `edl run` validates the scenario,
 * builds the plant and the FSW table, then runs plant and FSW in lockstep over the chosen
 * transport and writes the outputs; `edl validate` only checks the file. Exit status
 * (DESIGN §9): 0 success, 1 run failed, 2 bad input or usage.
 */
#define _POSIX_C_SOURCE 200809L

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "edl_aero.h"
#include "inproc_run.h"
#include "scenario.h"

#define EXIT_RUN_FAILED 1
#define EXIT_BAD_INPUT  2

static void usage(FILE *f)
{
    fputs("usage: edl run SCENARIO [--out DIR] [--transport inproc] [--quiet]\n"
          "       edl validate SCENARIO\n"
          "       edl aero MODEL --mach M --alpha-deg A [...] | --info   (edl aero --help)\n"
          "       edl --help | --version\n\n"
          "  run       fly the scenario: plant and flight software in lockstep, outputs\n"
          "            trajectory.csv, fsw.csv, summary.json in DIR (default out/<scenario>)\n"
          "  validate  check a scenario file; report every error as file:line:column: key: "
          "message\n\n"
          "  --out DIR         output folder (created; previous run files replaced)\n"
          "  --transport NAME  inproc (plant and FSW partitions in this process, lockstep)\n"
          "  --quiet           no progress line\n\n"
          "Environment: EDL_DATA_DIR  data folder (default: the source tree's data/)\n"
          "Exit status: 0 success, 1 run failed, 2 bad input\n",
          f);
}

static const char *data_dir(void)
{
    const char *d = getenv("EDL_DATA_DIR");
    return d != NULL && d[0] != '\0' ? d : EDL_DEFAULT_DATA_DIR;
}

/* Loads and validates; prints every error. 0 ok, EXIT_BAD_INPUT otherwise. */
static int load(const char *path, scenario_t *scn)
{
    static scenario_errors_t errs;
    memset(&errs, 0, sizeof errs);
    if (scenario_load(path, scn, &errs) != 0) {
        fputs(errs.text, stderr);
        fprintf(stderr, "%s: %zu error%s; nothing was run\n", path, errs.n_errors,
                errs.n_errors == 1u ? "" : "s");
        return EXIT_BAD_INPUT;
    }
    return 0;
}

static int cmd_validate(const char *path)
{
    static scenario_t scn;
    static plant_setup_t ps;
    int rc = load(path, &scn);
    if (rc != 0) {
        return rc;
    }
    char err[512];
    if (plant_setup(&ps, &scn, data_dir(), err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return EXIT_BAD_INPUT;
    }
    printf("%s: ok (scenario %s, planet %s, FSW %.0f Hz, plant dt %.6g s, table %zu bytes)\n", path,
           scn.name, scn.planet, scn.fsw.frame_hz, (double)scn.plant.dt_ns * 1e-9,
           ps.fsw_table_len);
    return 0;
}

static uint32_t new_run_id(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    uint32_t id = (uint32_t)ts.tv_nsec ^ ((uint32_t)ts.tv_sec << 7) ^ ((uint32_t)getpid() << 16);
    return id != 0u ? id : 1u;
}

static void print_result(const plant_result_t *res, const char *out_dir)
{
    FILE *f = res->exit_code == 0 ? stdout : stderr;
    fprintf(f, "%s: %s after %.2f s simulated (%u frames, %.3f s wall)\n",
            res->exit_code == 0 ? "completed" : "FAILED", res->message, res->sim_time_s,
            res->frames, res->wall_time_s);
    fprintf(f, "  final: altitude %.1f m, velocity %.1f m/s, Mach %.3f\n", res->final_altitude_m,
            res->final_velocity_mps, res->final_mach);
    fprintf(f, "  peak: sensed accel %.3f g, dynamic pressure %.1f Pa, heat rate %.4g W/m^2\n",
            res->peak_sensed_accel_g, res->peak_dynamic_pressure_pa, res->peak_heat_rate_wm2);
    fprintf(f, "  outputs: %s/{trajectory.csv,fsw.csv,summary.json}\n", out_dir);
}

static int run_inproc(plant_setup_t *ps, plant_run_options_t *opt)
{
    plant_result_t res;
    fsw_app_result_t fsw;
    if (inproc_run(ps, opt, &res, &fsw) != 0) {
        fputs("edl: cannot open the in-process bus\n", stderr);
        return EXIT_RUN_FAILED;
    }
    print_result(&res, opt->out_dir);
    if (fsw.exit_code != 0 && res.exit_code == 0) {
        fprintf(stderr, "FSW: %s\n", fsw.message);
        return EXIT_RUN_FAILED;
    }
    return res.exit_code;
}

static int cmd_run(const char *path, const char *out_dir, const char *transport, bool quiet)
{
    static scenario_t scn;
    static plant_setup_t ps;
    if (strcmp(transport, "inproc") != 0) {
        fprintf(stderr, "edl: --transport %s: not built into this edl (available: inproc)\n",
                transport);
        return EXIT_BAD_INPUT;
    }
    int rc = load(path, &scn);
    if (rc != 0) {
        return rc;
    }
    char err[512];
    if (plant_setup(&ps, &scn, data_dir(), err, sizeof err) != 0) {
        fprintf(stderr, "%s\nnothing was run\n", err);
        return EXIT_BAD_INPUT;
    }
    char default_out[600];
    if (out_dir == NULL) {
        snprintf(default_out, sizeof default_out, "out/%s", scn.name);
        out_dir = default_out;
    }
    const char *ci = getenv("CI");
    plant_run_options_t opt = {out_dir,
                               "inproc",
                               new_run_id(),
                               {2000000000LL, 2u, 10000000000LL},
                               !quiet && isatty(STDERR_FILENO) && (ci == NULL || ci[0] == '\0')};
    return run_inproc(&ps, &opt);
}

int main(int argc, char **argv)
{
    static const struct option longopts[] = {
        {"help", no_argument, NULL, 'h'},      {"version", no_argument, NULL, 'V'},
        {"out", required_argument, NULL, 'o'}, {"transport", required_argument, NULL, 't'},
        {"quiet", no_argument, NULL, 'q'},     {NULL, 0, NULL, 0}};
    const char *out_dir = NULL, *transport = "inproc";
    bool quiet = false;
    int c;
    if (argc >= 2 && strcmp(argv[1], "aero") == 0) {
        return edl_aero_main(argc - 1, argv + 1, data_dir());
    }
    while ((c = getopt_long(argc, argv, "ho:t:qV", longopts, NULL)) != -1) {
        switch (c) {
        case 'h':
            usage(stdout);
            return 0;
        case 'V':
            printf("edl %s\n", EDL_VERSION);
            return 0;
        case 'o':
            out_dir = optarg;
            break;
        case 't':
            transport = optarg;
            break;
        case 'q':
            quiet = true;
            break;
        default:
            usage(stderr);
            return EXIT_BAD_INPUT;
        }
    }
    if (argc - optind == 2 && strcmp(argv[optind], "run") == 0) {
        return cmd_run(argv[optind + 1], out_dir, transport, quiet);
    }
    if (argc - optind == 2 && strcmp(argv[optind], "validate") == 0) {
        return cmd_validate(argv[optind + 1]);
    }
    usage(stderr);
    return EXIT_BAD_INPUT;
}
