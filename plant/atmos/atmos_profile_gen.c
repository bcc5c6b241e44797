/* SPDX-License-Identifier: Apache-2.0
 *
 * Tabulated mean-atmosphere generator (see atmos_profile_gen.h). Inputs are published numbers
 * only (atmos_gen_bodies.c). Method: temperature piecewise linear in altitude through the
 * checkpoints, one extra node at the middle of every checkpoint segment, and the listed
 * temperature nodes above the last checkpoint; each midpoint temperature is solved
 * (bisection) so that hydrostatic integration of dlnP/dh = -g M / (R* T), g = GM/(R+h)^2,
 * carries the checkpoint density at the segment base to the one at its top. P at the first
 * checkpoint is rho R* T / M; rho = P M / (R* T) everywhere (ideal gas, constant M). Below the
 * first checkpoint the first temperature line is continued. Composite Simpson rule, 100 m.
 */
#include "atmos_profile_gen.h"

#include <math.h>
#include <string.h>

#define RSTAR        8314.46 /* J/(kmol K) */
#define MAX_NODES    (2 * GEN_MAX_CHECK + GEN_MAX_TOP + 1)
#define STEP_M       1000.0 /* integration piece */
#define SUBSTEPS     10     /* Simpson intervals per piece (even): 100 m */
#define BISECT_LO_K  10.0
#define BISECT_HI_K  3000.0
#define BISECT_ITERS 80

typedef struct {
    size_t n;
    double alt_m[MAX_NODES];
    double temp_k[MAX_NODES];
} tprofile_t;

/* Nodes: -> row_min on the extension of the first line, checkpoints with the segment
 * midpoints (mid_k) between them, then the top nodes. */
static void build_profile(const gen_body_t *b, const double *mid_k, tprofile_t *p)
{
    size_t n = 1;
    for (size_t s = 0; s + 1 < b->n_check; s++) {
        p->alt_m[n] = b->check[s].alt_km * 1000.0;
        p->temp_k[n++] = b->check[s].temperature_k;
        p->alt_m[n] = 0.5 * (b->check[s].alt_km + b->check[s + 1].alt_km) * 1000.0;
        p->temp_k[n++] = mid_k[s];
    }
    p->alt_m[n] = b->check[b->n_check - 1].alt_km * 1000.0;
    p->temp_k[n++] = b->check[b->n_check - 1].temperature_k;
    for (size_t k = 0; k < b->n_top; k++) {
        p->alt_m[n] = b->top[k].alt_km * 1000.0;
        p->temp_k[n++] = b->top[k].temperature_k;
    }
    p->n = n;
    const double slope = (p->temp_k[2] - p->temp_k[1]) / (p->alt_m[2] - p->alt_m[1]);
    p->alt_m[0] = b->row_min_km * 1000.0;
    p->temp_k[0] = p->temp_k[1] + slope * (p->alt_m[0] - p->alt_m[1]);
}

static double temperature_at(const tprofile_t *p, double h_m)
{
    size_t i = 0;
    while (i + 2 < p->n && h_m > p->alt_m[i + 1]) {
        i++;
    }
    const double u = (h_m - p->alt_m[i]) / (p->alt_m[i + 1] - p->alt_m[i]);
    return p->temp_k[i] + (p->temp_k[i + 1] - p->temp_k[i]) * u;
}

/* ln P(h1) - ln P(h0) = integral of -g M / (R* T) dh (composite Simpson; h1 < h0 allowed). */
static double delta_ln_p(const gen_body_t *b, const tprofile_t *p, double h0_m, double h1_m)
{
    const double h = (h1_m - h0_m) / SUBSTEPS;
    double sum = 0.0;
    for (int k = 0; k <= SUBSTEPS; k++) {
        const double z = h0_m + h * k;
        const double g = b->gm_m3s2 / ((b->radius_m + z) * (b->radius_m + z));
        const double w = (k == 0 || k == SUBSTEPS) ? 1.0 : ((k % 2 != 0) ? 4.0 : 2.0);
        sum += w * (-g * b->mol_weight_kgkmol / (RSTAR * temperature_at(p, z)));
    }
    return sum * h / 3.0;
}

/* ln P(h1) - ln P(h0) in 1 km pieces (h1 - h0 a whole number of km, either sign). */
static double integrate(const gen_body_t *b, const tprofile_t *p, double h0_m, double h1_m)
{
    const double step = h1_m > h0_m ? STEP_M : -STEP_M;
    double d = 0.0;
    for (double h = h0_m; fabs(h1_m - h) > 0.5; h += step) {
        d += delta_ln_p(b, p, h, h + step);
    }
    return d;
}

static double ln_p_first(const gen_body_t *b)
{
    return log(b->check[0].density_kgm3 * RSTAR * b->check[0].temperature_k / b->mol_weight_kgkmol);
}

/* ln(rho at the top of segment s / its checkpoint density) for a trial midpoint temperature. */
static double segment_mismatch(const gen_body_t *b, double *mid_k, size_t s, double trial_k)
{
    tprofile_t p;
    mid_k[s] = trial_k;
    build_profile(b, mid_k, &p);
    const gen_checkpoint_t *lo = &b->check[s];
    const gen_checkpoint_t *hi = &b->check[s + 1];
    const double ln_p = log(lo->density_kgm3 * RSTAR * lo->temperature_k / b->mol_weight_kgkmol) +
                        integrate(b, &p, lo->alt_km * 1000.0, hi->alt_km * 1000.0);
    const double rho_top = exp(ln_p) * b->mol_weight_kgkmol / (RSTAR * hi->temperature_k);
    return log(rho_top / hi->density_kgm3);
}

/* A warmer midpoint means a larger scale height, so the mismatch increases with trial_k. */
static int solve_midpoints(const gen_body_t *b, double *mid_k, FILE *err_out)
{
    for (size_t s = 0; s + 1 < b->n_check; s++) {
        double lo = BISECT_LO_K;
        double hi = BISECT_HI_K;
        if (segment_mismatch(b, mid_k, s, lo) > 0.0 || segment_mismatch(b, mid_k, s, hi) < 0.0) {
            if (err_out != NULL) {
                fprintf(err_out,
                        "gen_atmos: %s segment %zu: no midpoint temperature in [%g, %g] K "
                        "matches the checkpoints\n",
                        b->name, s, BISECT_LO_K, BISECT_HI_K);
            }
            return -1;
        }
        for (int it = 0; it < BISECT_ITERS; it++) {
            const double mid = 0.5 * (lo + hi);
            if (segment_mismatch(b, mid_k, s, mid) < 0.0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        mid_k[s] = 0.5 * (lo + hi);
    }
    return 0;
}

static void write_header(const gen_body_t *b, const double *mid_k, FILE *out)
{
    fprintf(out, "# %s\n%s", b->title, b->source);
    fprintf(out,
            "# Generated by tools/gen/gen_atmos.c (CMake target edl-gen-atmos):\n"
            "#   edl-gen-atmos %s > data/atmos/%s_mean.txt   (do not edit by hand; a unit test\n"
            "#   regenerates it and compares byte for byte).\n",
            b->name, b->name);
    fprintf(out, "# Method: T piecewise linear in altitude; in each checkpoint segment the "
                 "midpoint T is solved so\n"
                 "#   that hydrostatic integration of dlnP/dh = -g M/(R* T), g = GM/(R+h)^2, "
                 "turns the base\n"
                 "#   checkpoint density into the top one; P at the first checkpoint = rho R* T "
                 "/ M; rho = P M/(R* T).\n"
                 "#   Above the last checkpoint T follows the nodes listed below; below the first "
                 "the first\n"
                 "#   temperature line is continued. Simpson rule, 100 m. M is constant.\n");
    fprintf(out,
            "# Constants: GM = %.11g m3/s2, R = %.10g km, M = %.6g kg/kmol, R* = 8314.46 "
            "J/(kmol K).\n",
            b->gm_m3s2, b->radius_m / 1000.0, b->mol_weight_kgkmol);
    fprintf(out, "%s", b->notes);
    fprintf(out, "# Columns: altitude_m (geometric, above the reference surface)  temperature_k  "
                 "pressure_pa  density_kgm3\n");
    fprintf(out, "# Checkpoints (km, K, kg/m3):");
    for (size_t s = 0; s < b->n_check; s++) {
        fprintf(out, " %.0f %.0f %.3g;", b->check[s].alt_km, b->check[s].temperature_k,
                b->check[s].density_kgm3);
    }
    fprintf(out, "\n# Solved midpoint temperatures (km, K):");
    for (size_t s = 0; s + 1 < b->n_check; s++) {
        fprintf(out, " %.0f %.2f;", 0.5 * (b->check[s].alt_km + b->check[s + 1].alt_km), mid_k[s]);
    }
    fprintf(out, "\n# Temperature nodes above the last checkpoint (km, K):");
    for (size_t k = 0; k < b->n_top; k++) {
        fprintf(out, " %.0f %.1f;", b->top[k].alt_km, b->top[k].temperature_k);
    }
    fprintf(out, "\n");
}

static int check_body(const gen_body_t *b, FILE *err_out)
{
    const double first = b->check[0].alt_km;
    const double last = b->n_check > 0 ? b->check[b->n_check - 1].alt_km : 0.0;
    int ok = b->n_check >= 1 && b->n_check <= GEN_MAX_CHECK && b->n_top >= 1 &&
             b->n_top <= GEN_MAX_TOP && b->n_check + b->n_top >= 2 && b->row_step_km > 0 &&
             b->row_min_km < first && b->top[b->n_top - 1].alt_km == b->row_max_km &&
             b->top[0].alt_km > last && (b->row_max_km - b->row_min_km) % b->row_step_km == 0;
    if (!ok && err_out != NULL) {
        fprintf(err_out, "gen_atmos: %s: inconsistent body description\n", b->name);
    }
    return ok ? 0 : -1;
}

int gen_atmos_write(const gen_body_t *b, FILE *out, FILE *err_out)
{
    double mid_k[GEN_MAX_CHECK] = {0};
    tprofile_t p;
    if (check_body(b, err_out) != 0 || solve_midpoints(b, mid_k, err_out) != 0) {
        return -1;
    }
    build_profile(b, mid_k, &p);
    write_header(b, mid_k, out);
    /* ln P at every row, integrated up and down from the first checkpoint (a row). */
    const double h_first = b->check[0].alt_km * 1000.0;
    for (int km = b->row_min_km; km <= b->row_max_km; km += b->row_step_km) {
        const double h = km * 1000.0;
        const double t_k = temperature_at(&p, h);
        const double p_pa = exp(ln_p_first(b) + integrate(b, &p, h_first, h));
        fprintf(out, "%.0f %.3f %.6e %.6e\n", h, t_k, p_pa,
                p_pa * b->mol_weight_kgkmol / (RSTAR * t_k));
    }
    if (ferror(out)) {
        if (err_out != NULL) {
            fprintf(err_out, "gen_atmos: write failed\n");
        }
        return -1;
    }
    return 0;
}

const gen_body_t *gen_atmos_find(const char *name)
{
    for (size_t i = 0; gen_atmos_bodies[i] != NULL; i++) {
        if (strcmp(gen_atmos_bodies[i]->name, name) == 0) {
            return gen_atmos_bodies[i];
        }
    }
    return NULL;
}
