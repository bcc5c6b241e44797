/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl mc` / `edl-mc` options (see edl_mc_cli.h).
 */
#define _POSIX_C_SOURCE 200809L

#include "edl_mc_cli.h"

#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mc_runner.h"
#include "run_common.h"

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
          "  --no-report         no DIR/report.html (figures) after the campaign\n"
          "Exit status: 0 success, 1 failed or interrupted, 2 bad input\n",
          f);
}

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

static int parse(int argc, char **argv, edl_mc_cli_t *cli)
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
                                         {"no-report", no_argument, NULL, 'N'},
                                         {NULL, 0, NULL, 0}};
    optind = 1;
    for (int c; (c = getopt_long(argc, argv, "d:n:s:j:o:rR:k:qhES:M:N", opts, NULL)) != -1;) {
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
        case 'N':
            cli->no_report = true;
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

int edl_mc_parse(int argc, char **argv, const char *data_dir, edl_mc_cli_t *cli)
{
    memset(cli, 0, sizeof *cli);
    int rc = parse(argc, argv, cli);
    if (rc != 0) {
        return rc;
    }
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    cli->mc.jobs = cli->mc.jobs > 0u ? cli->mc.jobs : cpus > 0 ? (uint32_t)cpus : 1u;
    cli->mc.data_dir = data_dir;
    cli->mc.progress = run_progress_wanted(cli->quiet);
    cli->mc.interrupted = &interrupted;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    return 0;
}

int edl_mc_report(mc_status_t st, const char *err)
{
    size_t n = strlen(err);
    fprintf(stderr, "%s%s", err, n > 0u && err[n - 1u] == '\n' ? "" : "\n");
    if (st == MC_BAD_INPUT) {
        fputs("edl mc: nothing was run\n", stderr);
    }
    return st == MC_BAD_INPUT ? EXIT_BAD_INPUT : EXIT_RUN_FAILED;
}

const volatile sig_atomic_t *edl_mc_interrupted(void)
{
    return &interrupted;
}
