/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl mc`: flies a Monte Carlo campaign in this process (plant/mc), or one of its trials
 * alone with full per-step outputs (--trial K), and reports it (docs/monte-carlo.md).
 */
#define _POSIX_C_SOURCE 200809L

#include "edl_mc.h"

#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "inproc_run.h"
#include "edl_mc_slurm.h"
#include "mc_campaign.h"
#include "mc_merge.h"
#include "mc_runner.h"
#include "run_common.h"

#define ERR_MAX 8192

/* Set by SIGINT/SIGTERM (the only state a signal handler may touch): trials in flight stop,
 * the campaign keeps what is whole and can be resumed. */
static volatile sig_atomic_t interrupted;

static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

static void usage(FILE *f)
{
    fputs("usage: edl mc SCENARIO --dispersions FILE [--trials N] [--seed S] [--jobs J]\n"
          "              [--out DIR] [--resume] [--trial-range A:B] [--quiet]\n"
          "       edl mc SCENARIO --dispersions FILE --trial K [--seed S] [--out DIR]\n"
          "       edl mc SCENARIO --dispersions FILE --trials N --emit-slurm [--shards K]\n"
          "              [--jobs J] [--out DIR]\n"
          "       edl mc --merge DIR\n"
          "  --dispersions FILE  which scenario keys vary and how (docs/monte-carlo.md)\n"
          "  --trials N          trials (or trials: in FILE)\n"
          "  --seed S            campaign seed, 0..4294967295 (or seed: in FILE; default 1)\n"
          "  --jobs J            worker threads (default: the processors online)\n"
          "  --out DIR           campaign folder (default out/mc_<scenario>): manifest.json,\n"
          "                      trials.csv, traj.bin, campaign.json\n"
          "  --resume            go on with the campaign DIR holds (after an interruption)\n"
          "  --trial-range A:B   fly trials A..B-1 only (a shard)\n"
          "  --trial K           fly trial K alone with full outputs (trajectory.csv, ...)\n"
          "  --emit-slurm        write DIR/slurm/{trials,merge}.sbatch and submit.sh: a Slurm\n"
          "                      array of K shards (--shards, default 4), then the merge\n"
          "  --merge DIR         combine the shard folders below DIR into DIR's campaign\n"
          "Exit status: 0 success, 1 failed or interrupted, 2 bad input\n",
          f);
}

typedef struct {
    mc_options_t mc;
    bool have_trial;
    uint32_t trial;
    bool quiet;
    bool emit_slurm;
    uint32_t shards;
    const char *merge_dir;
} cli_t;

static bool parse_u32(const char *s, uint32_t *out)
{
    char *end = NULL;
    unsigned long long v = strtoull(s, &end, 10);
    if (s[0] == '\0' || s[0] == '-' || *end != '\0' || v > 0xFFFFFFFFull) {
        return false;
    }
    *out = (uint32_t)v;
    return true;
}

static bool parse_range(const char *s, uint32_t *a, uint32_t *b)
{
    char first[24];
    const char *colon = strchr(s, ':');
    if (colon == NULL || (size_t)(colon - s) >= sizeof first) {
        return false;
    }
    memcpy(first, s, (size_t)(colon - s));
    first[colon - s] = '\0';
    return parse_u32(first, a) && parse_u32(colon + 1, b);
}

/* Options into cli; 0, or 2 after a usage message. */
static int parse(int argc, char **argv, cli_t *cli)
{
    static const struct option opts[] = {{"dispersions", required_argument, NULL, 'd'},
                                         {"trials", required_argument, NULL, 'n'},
                                         {"seed", required_argument, NULL, 's'},
                                         {"jobs", required_argument, NULL, 'j'},
                                         {"out", required_argument, NULL, 'o'},
                                         {"resume", no_argument, NULL, 'r'},
                                         {"trial-range", required_argument, NULL, 'R'},
                                         {"trial", required_argument, NULL, 'k'},
                                         {"quiet", no_argument, NULL, 'q'},
                                         {"help", no_argument, NULL, 'h'},
                                         {"emit-slurm", no_argument, NULL, 'E'},
                                         {"shards", required_argument, NULL, 'S'},
                                         {"merge", required_argument, NULL, 'M'},
                                         {NULL, 0, NULL, 0}};
    optind = 1;
    for (int c; (c = getopt_long(argc, argv, "d:n:s:j:o:rR:k:qhES:M:", opts, NULL)) != -1;) {
        bool ok = true;
        mc_options_t *m = &cli->mc;
        switch (c) {
        case 'd':
            m->dispersions = optarg;
            break;
        case 'n':
            ok = m->have_trials = parse_u32(optarg, &m->trials) && m->trials > 0u;
            break;
        case 's':
            ok = m->have_seed = parse_u32(optarg, &m->seed);
            break;
        case 'j':
            ok = parse_u32(optarg, &m->jobs) && m->jobs >= 1u && m->jobs <= MC_JOBS_MAX;
            break;
        case 'o':
            m->out_dir = optarg;
            break;
        case 'r':
            m->resume = true;
            break;
        case 'R':
            ok = m->have_range = parse_range(optarg, &m->first, &m->end);
            break;
        case 'k':
            ok = cli->have_trial = parse_u32(optarg, &cli->trial);
            break;
        case 'q':
            cli->quiet = true;
            break;
        case 'E':
            cli->emit_slurm = true;
            break;
        case 'S':
            ok = parse_u32(optarg, &cli->shards) && cli->shards >= 1u && cli->shards <= 4096u;
            break;
        case 'M':
            cli->merge_dir = optarg;
            break;
        case 'h':
            usage(stdout);
            exit(0);
        default:
            ok = false;
            break;
        }
        if (!ok) {
            for (size_t i = 0u; c != '?' && opts[i].name != NULL; i++) {
                if (opts[i].val == c) {
                    fprintf(stderr, "edl mc: --%s: bad value '%s'\n", opts[i].name, optarg);
                }
            }
            usage(stderr);
            return EXIT_BAD_INPUT;
        }
    }
    if (cli->merge_dir != NULL && argc == optind) {
        return 0;
    }
    if (argc - optind != 1 || cli->mc.dispersions == NULL || cli->merge_dir != NULL) {
        usage(stderr);
        return EXIT_BAD_INPUT;
    }
    cli->mc.scenario = argv[optind];
    return 0;
}

/* Trial K alone, with the files a run writes. */
static int fly_one(mc_campaign_t *c, uint32_t k, const char *out_dir, bool quiet)
{
    if (k >= c->trials) {
        fprintf(stderr, "edl mc: --trial %u: the campaign has trials 0..%u\n", k, c->trials - 1u);
        return EXIT_BAD_INPUT;
    }
    mc_worker_t *w = mc_worker_new();
    mc_result_t *r = calloc(1u, sizeof *r);
    const plant_setup_t *ps =
        w != NULL && r != NULL ? mc_trial_load(w, &c->ctx, k, false, r) : NULL;
    int rc = EXIT_RUN_FAILED;
    if (ps == NULL) {
        fprintf(stderr, "edl mc: trial %u: %s\n", k, r != NULL ? r->message : "out of memory");
    } else {
        for (size_t i = 0u; i < c->spec.n; i++) {
            printf("trial %u: %s = %s\n", k, c->spec.disp[i].path, r->draw.text[i]);
        }
        run_files_t files;
        plant_run_options_t opt = {
            run_sink_files(&files, out_dir), "inproc",     k + 1u, run_default_timing(),
            run_progress_wanted(quiet),      &interrupted, NULL};
        plant_result_t res;
        fsw_app_result_t fsw;
        if (inproc_run(ps, &opt, &res, &fsw) == 0) {
            run_print_result(&res, out_dir);
            rc = res.exit_code;
        }
    }
    free(r);
    mc_worker_free(w);
    return rc;
}

/* --merge DIR: the shards combined, then the statistics of the campaign their manifest names
 * (its scenario and dispersion file must be unchanged: the config hash says so). */
static mc_status_t merge(cli_t *cli, mc_campaign_t *c, char *err, size_t len)
{
    mc_manifest_t *m = malloc(sizeof *m);
    if (m == NULL || mc_merge(cli->merge_dir, m, err, len) != 0) {
        free(m);
        return m == NULL ? MC_FAILED : MC_BAD_INPUT;
    }
    cli->mc.scenario = m->scenario;
    cli->mc.dispersions = m->dispersions;
    cli->mc.have_trials = cli->mc.have_seed = true;
    cli->mc.trials = m->trials;
    cli->mc.seed = m->seed;
    mc_status_t st = mc_campaign_prepare(c, &cli->mc, err, len);
    if (st == MC_OK && strcmp(c->config_hash, m->config_hash) != 0) {
        snprintf(err, len,
                 "%s: %s or %s changed since the shards were flown (config hash %s, now "
                 "%s)",
                 cli->merge_dir, m->scenario, m->dispersions, m->config_hash, c->config_hash);
        st = MC_BAD_INPUT;
    }
    if (st == MC_OK && mc_campaign_stats(c, cli->merge_dir, err, len) != 0) {
        st = MC_FAILED;
    }
    if (st == MC_OK) {
        printf("edl mc: %u trials merged in %s (trials.csv, campaign.json)\n", m->trials,
               cli->merge_dir);
    }
    free(m);
    return st;
}

/* The campaign prepared in c: trial K alone, the Slurm scripts, or the campaign. */
static mc_status_t dispatch(const cli_t *cli, mc_campaign_t *c, char *err, size_t len, int *rc)
{
    char *out_dir = c->opt_out_dir;
    if (cli->mc.out_dir != NULL) {
        snprintf(out_dir, sizeof c->opt_out_dir, "%s", cli->mc.out_dir);
    } else if (cli->have_trial) {
        snprintf(out_dir, sizeof c->opt_out_dir, "out/mc_%s_trial%u", c->name, cli->trial);
    } else {
        snprintf(out_dir, sizeof c->opt_out_dir, "out/mc_%s", c->name);
    }
    c->opt.out_dir = out_dir;
    if (cli->have_trial) {
        *rc = fly_one(c, cli->trial, out_dir, cli->quiet);
        return MC_OK;
    }
    if (cli->emit_slurm) {
        if (edl_mc_emit_slurm(c, out_dir, cli->shards > 0u ? cli->shards : 4u, cli->mc.jobs, err,
                              len) != 0) {
            return MC_FAILED;
        }
        printf("edl mc: Slurm scripts in %s/slurm; submit with %s/slurm/submit.sh\n", out_dir,
               out_dir);
        return MC_OK;
    }
    mc_status_t st = mc_campaign_run(c, err, len);
    if (st == MC_OK) {
        printf("edl mc: %u trials in %s (trials.csv, campaign.json)\n", c->end - c->first, out_dir);
    }
    return st;
}

int edl_mc_main(int argc, char **argv, const char *data_dir)
{
    cli_t cli;
    memset(&cli, 0, sizeof cli);
    int rc = parse(argc, argv, &cli);
    if (rc != 0) {
        return rc;
    }
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    cli.mc.jobs = cli.mc.jobs > 0u ? cli.mc.jobs : cpus > 0 ? (uint32_t)cpus : 1u;
    cli.mc.data_dir = data_dir;
    cli.mc.progress = run_progress_wanted(cli.quiet);
    cli.mc.interrupted = &interrupted;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    char *err = calloc(1u, ERR_MAX);
    mc_campaign_t *c = calloc(1u, sizeof *c);
    if (err == NULL || c == NULL) {
        fputs("edl mc: out of memory\n", stderr);
        free(err);
        free(c);
        return EXIT_RUN_FAILED;
    }
    mc_status_t st = MC_OK;
    if (cli.merge_dir != NULL) {
        st = merge(&cli, c, err, ERR_MAX);
    } else if ((st = mc_campaign_prepare(c, &cli.mc, err, ERR_MAX)) == MC_OK) {
        st = dispatch(&cli, c, err, ERR_MAX, &rc);
    }
    if (st != MC_OK) {
        fprintf(stderr, "%s%s", err, err[0] != '\0' && err[strlen(err) - 1u] == '\n' ? "" : "\n");
        if (st == MC_BAD_INPUT) {
            fputs("edl mc: nothing was run\n", stderr);
        }
        rc = st == MC_BAD_INPUT ? EXIT_BAD_INPUT : EXIT_RUN_FAILED;
    }
    mc_campaign_free(c);
    free(c);
    free(err);
    return rc;
}
