/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl aero` (see edl_aero.h). One evaluation per call of aero_db_eval() at the given
 * flight condition; with --trim the angle(s) come from the §5.4.2 trim solver instead.
 * Lengths are per unit shape length (D = 1) unless --ref-length-m is given.
 */
#define _POSIX_C_SOURCE 200809L

#include "edl_aero.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aero_db.h"
#include "aero_trim.h"

#define EXIT_BAD_INPUT 2
#define DEG            (3.14159265358979323846 / 180.0)

static void usage(FILE *f)
{
    fputs("usage: edl aero MODEL --mach M --alpha-deg A [--beta-deg B] [--kn KN]\n"
          "                [--velocity-mps V] [--qbar-pa Q] [--ref-length-m D]\n"
          "                [--xcg-m X] [--zcg-m Z] [--body-flap-deg F] [--speed-brake-deg B]\n"
          "                [--earth] [--trim pitch|yaw|both]\n"
          "       edl aero MODEL --info\n"
          "  MODEL: mer genesis microprobe ellipsled hiad\n"
          "  --kn        Knudsen number (default 1e-6: continuum)\n"
          "  --velocity-mps  planet-relative speed (default Mach x 207.65 m/s, MER's relation)\n"
          "  --qbar-pa   dynamic pressure (ellipsled index; default 1e4 Pa)\n"
          "  --xcg-m, --zcg-m  cg aft of the nose and below the axis (default 0)\n"
          "  --trim      alpha and/or beta from the trim solver (start: --alpha-deg/--beta-deg)\n"
          "Prints a CSV header and one row: nominal and dispersed coefficients (report Table\n"
          "5.1.6.2 names), Knudsen number, XCG_OVER_D, C_D, C_L, L/D, the trim solution's\n"
          "method and static stability, envelope flags.\n",
          f);
}

static void print_info(aero_db_id_t id)
{
    const aero_db_info_t *i = aero_db_info(id);
    printf("model:    %s (data/aero/%s)\nshape:    %s\nranges:   %s\nrules:    %s\n"
           "sources:  %s\nfidelity: %s\n",
           i->name, i->file, i->shape, i->ranges, i->rules, i->sources, i->fidelity);
}

static int number(const char *opt, const char *text, double *out)
{
    char *end = NULL;
    double v = strtod(text, &end);
    if (end == text || *end != '\0' || !isfinite(v)) {
        fprintf(stderr, "edl aero: %s: '%s' is not a number\n", opt, text);
        return -1;
    }
    *out = v;
    return 0;
}

static void print_set(const char *suffix, const aero_set_t *s, const aero_set_t *t, bool header)
{
    if (header) {
        printf("CA_%s,CN_%s,CY_%s,CLL_%s,CM_%s,CW_%s,CMQ_%s,CWR_%s,CLLP_%s,CLLR_%s,CWP_%s,"
               "CAT_%s,CNT_%s,CMT_%s,",
               suffix, suffix, suffix, suffix, suffix, suffix, suffix, suffix, suffix, suffix,
               suffix, suffix, suffix, suffix);
        return;
    }
    printf("%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,", s->ca, s->cn,
           s->cy, s->cll, s->cm, s->cw, s->cmq, s->cwr, s->cllp, s->cllr, s->cwp, t->ca, t->cn,
           t->cm);
}

typedef struct {
    double mach, alpha_deg, beta_deg, kn, velocity, qbar, ref_len, xcg, zcg, flap, brake;
    bool earth, info, have_mach, have_alpha, have_velocity;
    aero_trim_mode_t trim;
} aero_args_t;

static int parse_trim(const char *text, aero_trim_mode_t *mode)
{
    static const char *const modes[] = {"pitch", "yaw", "both"};
    for (int i = 0; i < 3; i++) {
        if (strcmp(text, modes[i]) == 0) {
            *mode = (aero_trim_mode_t)(i + 1);
            return 0;
        }
    }
    fprintf(stderr, "edl aero: --trim: '%s' is not pitch, yaw or both\n", text);
    return -1;
}

static int parse(int argc, char **argv, aero_args_t *a)
{
    /* numeric options: getopt value = index into `values` */
    static const char *const names[] = {"mach",         "alpha-deg",     "beta-deg",       "kn",
                                        "velocity-mps", "qbar-pa",       "ref-length-m",   "xcg-m",
                                        "zcg-m",        "body-flap-deg", "speed-brake-deg"};
    double *values[] = {&a->mach,    &a->alpha_deg, &a->beta_deg, &a->kn,   &a->velocity, &a->qbar,
                        &a->ref_len, &a->xcg,       &a->zcg,      &a->flap, &a->brake};
    bool *seen[] = {&a->have_mach, &a->have_alpha, NULL, NULL, &a->have_velocity, NULL, NULL,
                    NULL,          NULL,           NULL, NULL};
    enum { N_NUM = sizeof names / sizeof names[0], OPT_EARTH = 100, OPT_TRIM, OPT_INFO, OPT_HELP };
    struct option opts[N_NUM + 5];
    for (int i = 0; i < N_NUM; i++) {
        opts[i] = (struct option){names[i], required_argument, NULL, i};
    }
    opts[N_NUM] = (struct option){"earth", no_argument, NULL, OPT_EARTH};
    opts[N_NUM + 1] = (struct option){"trim", required_argument, NULL, OPT_TRIM};
    opts[N_NUM + 2] = (struct option){"info", no_argument, NULL, OPT_INFO};
    opts[N_NUM + 3] = (struct option){"help", no_argument, NULL, OPT_HELP};
    opts[N_NUM + 4] = (struct option){NULL, 0, NULL, 0};
    int c, rc = 0;
    optind = 1;
    while (rc == 0 && (c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        if (c >= 0 && c < N_NUM) {
            char opt[32];
            snprintf(opt, sizeof opt, "--%s", names[c]);
            rc = number(opt, optarg, values[c]);
            if (seen[c] != NULL) {
                *seen[c] = true;
            }
        } else if (c == OPT_EARTH) {
            a->earth = true;
        } else if (c == OPT_TRIM) {
            rc = parse_trim(optarg, &a->trim);
        } else if (c == OPT_INFO) {
            a->info = true;
        } else if (c == OPT_HELP) {
            usage(stdout);
            exit(0);
        } else {
            rc = -1;
        }
    }
    return rc;
}

/* Loads the model into db and prints its row at the flight condition of a; exit status. */
static int evaluate(const char *model, const aero_args_t *a, aero_db_id_t id, const char *data_dir,
                    aero_db_t *db)
{
    aero_db_config_t cfg;
    aero_db_default_config(&cfg, a->ref_len, !a->earth);
    cfg.xcg_m = a->xcg;
    cfg.zcg_m = a->zcg;
    cfg.body_flap_deg = a->flap;
    cfg.speed_brake_deg = a->brake;
    char err[512];
    if (aero_db_load(db, id, data_dir, &cfg, err, sizeof err) != 0) {
        fprintf(stderr, "edl aero: %s\n", err);
        return EXIT_BAD_INPUT;
    }
    aero_db_query_t q = {a->mach,
                         a->have_velocity ? a->velocity : a->mach * 207.65,
                         a->alpha_deg * DEG,
                         a->beta_deg * DEG,
                         a->kn,
                         a->qbar};
    static const char *const methods[] = {"gradient", "bisection", "limit"};
    const char *trim_text = "off";
    char text[48];
    if (a->trim != AERO_TRIM_OFF) {
        aero_trim_config_t tc;
        aero_trim_result_t tr;
        aero_trim_default_config(&tc, a->trim);
        aero_trim_solve(db, &tc, &q, &tr);
        q.alpha_rad = tr.alpha_rad;
        q.beta_rad = tr.beta_rad;
        snprintf(text, sizeof text, "%s %s", methods[tr.method], tr.stable ? "stable" : "unstable");
        trim_text = text;
    }
    aero_db_result_t r;
    unsigned outside = aero_db_check_envelope(db, &q, NULL);
    aero_db_eval_pure(db, &q, &r);
    double ca = r.dis.ca, cn = r.dis.cn, al = q.alpha_rad;
    double cd = ca * cos(al) + cn * sin(al), cl = cn * cos(al) - ca * sin(al);
    printf("model,mach,velocity_mps,alpha_deg,beta_deg,alpha_total_deg,KNUDSEN,XCG_OVER_D,");
    print_set("NOM", NULL, NULL, true);
    print_set("DIS", NULL, NULL, true);
    printf("CD,CL,L_over_D,trim,envelope\n");
    printf("%s,%.6g,%.6g,%.6f,%.6f,%.6f,%.6g,%.6f,", model, q.mach, q.velocity_mps, al / DEG,
           q.beta_rad / DEG, r.alpha_total_rad / DEG, r.knudsen, r.xcg_over_d);
    print_set("NOM", &r.nom, &r.total_nom, false);
    print_set("DIS", &r.dis, &r.total_dis, false);
    printf("%.6f,%.6f,%.6f,%s,", cd, cl, cd != 0.0 ? cl / cd : 0.0, trim_text);
    bool first = true;
    for (int v = 0; v < AERO_ENV_COUNT; v++) {
        if ((outside >> v) & 1u) {
            printf("%s%s", first ? "" : "|", aero_env_var_name((aero_env_var_t)v));
            first = false;
        }
    }
    printf("%s\n", first ? "ok" : "");
    return 0;
}

int edl_aero_main(int argc, char **argv, const char *data_dir)
{
    aero_args_t a = {.kn = 1e-6, .qbar = 1e4, .ref_len = 1.0, .trim = AERO_TRIM_OFF};
    if (argc < 2 || argv[1][0] == '-') {
        usage(stderr);
        return EXIT_BAD_INPUT;
    }
    int id = aero_db_lookup(argv[1]);
    if (id < 0) {
        fprintf(stderr,
                "edl aero: unknown model '%s' (available: mer genesis microprobe "
                "ellipsled hiad)\n",
                argv[1]);
        return EXIT_BAD_INPUT;
    }
    if (parse(argc - 1, argv + 1, &a) != 0 || optind != argc - 1) {
        usage(stderr);
        return EXIT_BAD_INPUT;
    }
    if (a.info) {
        print_info((aero_db_id_t)id);
        return 0;
    }
    if (!a.have_mach || !a.have_alpha || a.mach < 0.0 || a.kn <= 0.0 || a.ref_len <= 0.0) {
        fprintf(stderr, "edl aero: need --mach >= 0 and --alpha-deg (and --kn, --ref-length-m "
                        "> 0)\n");
        return EXIT_BAD_INPUT;
    }
    aero_db_t *db = calloc(1u, sizeof *db); /* about 140 KB of tables */
    if (db == NULL) {
        fputs("edl aero: out of memory\n", stderr);
        return 1;
    }
    int rc = evaluate(argv[1], &a, (aero_db_id_t)id, data_dir, db);
    free(db);
    return rc;
}
