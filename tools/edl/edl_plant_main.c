/* SPDX-License-Identifier: Apache-2.0
 *
 * edl-plant: the plant process. Loads and checks the scenario, builds the models and the FSW
 * configuration table, opens the bus (Cyclone DDS), waits for a flight-software process,
 * then owns time in lockstep (DESIGN §3) and writes trajectory.csv, fsw.csv, summary.json.
 * SIGINT/SIGTERM end the run cleanly at the next frame (outputs complete, summary says why).
 * Exit status: 0 completed, 1 run failed, 2 bad input or usage.
 */
#define _POSIX_C_SOURCE 200809L

#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "bus.h"
#include "cli_args.h"
#include "run_common.h"

static volatile sig_atomic_t interrupted;

static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

static void usage(FILE *f)
{
    fputs("usage: edl-plant SCENARIO [--out DIR] [--transport dds] [--domain N] [--run-id N]\n"
          "                 [--startup-timeout S] [--quiet | --progress]\n\n"
          "  --out DIR            output folder (default out/<scenario>)\n"
          "  --transport NAME     dds (the only bus of this process)\n"
          "  --domain N           DDS domain id (default: $EDL_DDS_DOMAIN, else 0)\n"
          "  --run-id N           this run's id (default: a fresh one)\n"
          "  --startup-timeout S  wait this long for the FSW process (default 30)\n"
          "  --quiet | --progress no progress line | a progress line even off a terminal\n\n"
          "Environment: EDL_DATA_DIR data folder; CYCLONEDDS_URI replaces the built-in\n"
          "loopback-only DDS configuration\n"
          "Exit status: 0 success, 1 run failed, 2 bad input\n",
          f);
}

typedef struct {
    const char *scenario, *out_dir, *domain_arg;
    uint32_t run_id;
    int64_t startup_timeout_ns;
    bool quiet, progress;
} plant_cli_t;

/* 0 to run, 1 after --help, 2 on bad usage. */
static int parse(int argc, char **argv, plant_cli_t *cli)
{
    static const struct option longopts[] = {{"help", no_argument, NULL, 'h'},
                                             {"out", required_argument, NULL, 'o'},
                                             {"transport", required_argument, NULL, 't'},
                                             {"domain", required_argument, NULL, 'd'},
                                             {"run-id", required_argument, NULL, 'r'},
                                             {"startup-timeout", required_argument, NULL, 's'},
                                             {"quiet", no_argument, NULL, 'q'},
                                             {"progress", no_argument, NULL, 'p'},
                                             {NULL, 0, NULL, 0}};
    char err[160] = "";
    int c, rc = 0;
    while (rc == 0 && (c = getopt_long(argc, argv, "ho:", longopts, NULL)) != -1) {
        switch (c) {
        case 'h':
            usage(stdout);
            return 1;
        case 'o':
            cli->out_dir = optarg;
            break;
        case 't':
            if (strcmp(optarg, "dds") != 0) {
                snprintf(err, sizeof err, "--transport %s: edl-plant speaks dds", optarg);
                rc = -1;
            }
            break;
        case 'd':
            cli->domain_arg = optarg;
            break;
        case 'r':
            rc = cli_parse_u32("--run-id", optarg, &cli->run_id, err, sizeof err);
            break;
        case 's':
            rc = cli_parse_seconds("--startup-timeout", optarg, &cli->startup_timeout_ns, err,
                                   sizeof err);
            break;
        case 'q':
            cli->quiet = true;
            break;
        case 'p':
            cli->progress = true;
            break;
        default:
            rc = -1;
            break;
        }
    }
    if (rc == 0 && argc - optind == 1) {
        cli->scenario = argv[optind];
        return 0;
    }
    if (err[0] != '\0') {
        fprintf(stderr, "edl-plant: %s\n", err);
    }
    usage(stderr);
    return 2;
}

int main(int argc, char **argv)
{
    static scenario_t scn;
    static plant_setup_t ps;
    lockstep_timing_t timing = run_default_timing();
    plant_cli_t cli = {NULL, NULL, NULL, 0u, timing.startup_timeout_ns, false, false};
    int rc = parse(argc, argv, &cli);
    if (rc != 0) {
        return rc == 1 ? 0 : EXIT_BAD_INPUT;
    }
    char err[256];
    bus_dds_options_t bus_opt = {BUS_ROLE_PLANT, 0u};
    if (bus_dds_choose_domain(cli.domain_arg, &bus_opt.domain_id, err, sizeof err) != 0) {
        fprintf(stderr, "edl-plant: %s\n", err);
        return EXIT_BAD_INPUT;
    }
    rc = run_load(cli.scenario, &scn, &ps);
    if (rc != 0) {
        return rc;
    }
    char out_dir[600];
    if (cli.out_dir == NULL) {
        run_default_out_dir(&scn, out_dir, sizeof out_dir);
    } else {
        snprintf(out_dir, sizeof out_dir, "%s", cli.out_dir);
    }
    bus_t *bus = NULL;
    if (bus_dds_open(&bus_opt, &bus, err, sizeof err) != BUS_OK) {
        fprintf(stderr, "edl-plant: %s\n", err);
        return EXIT_RUN_FAILED;
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    timing.startup_timeout_ns = cli.startup_timeout_ns;
    plant_run_options_t opt = {out_dir,
                               "dds",
                               cli.run_id != 0u ? cli.run_id : run_new_id(),
                               timing,
                               cli.progress || run_progress_wanted(cli.quiet),
                               &interrupted};
    plant_result_t res;
    plant_run(&ps, bus, &opt, &res);
    bus_close(bus);
    run_print_result(&res, out_dir);
    return res.exit_code;
}
