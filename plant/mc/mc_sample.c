/* SPDX-License-Identifier: Apache-2.0
 *
 * Trial draws (see mc_sample.h). Normal: x = sigma z, redrawn while |z| > truncate; uniform:
 * lo + (hi - lo) u; about the nominal the key gets nominal + x (relative: nominal (1 + x));
 * choice: the first value whose cumulative weight exceeds u; list: value (k / every) mod n;
 * correlated: x = L z with L the block's Cholesky factor and z from one stream.
 */
#include "mc_sample.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mc_rng.h"
#include "scenario_yaml.h"

static double about(const mc_dispersion_t *d, double x)
{
    return d->relative ? d->nominal * (1.0 + x) : d->nominal + x;
}

static int draw_normal(const mc_dispersion_t *d, mc_stream_t *st, double *x)
{
    for (uint32_t i = 0u; i < MC_DRAWS_MAX; i++) {
        double z = mc_normal(st);
        if (d->truncate_sigmas <= 0.0 || fabs(z) <= d->truncate_sigmas) {
            *x = d->sigma * z;
            return 0;
        }
    }
    return -1;
}

static size_t pick(const mc_dispersion_t *d, double u)
{
    for (size_t i = 0u; i + 1u < d->n_choices; i++) {
        if (u < d->cum_weight[i]) {
            return i;
        }
    }
    return d->n_choices - 1u;
}

/* Every row of correlated block g at once (its keys are consecutive in disp[]). */
static void draw_group(const mc_spec_t *s, const mc_group_t *g, uint32_t seed, uint32_t trial,
                       mc_draw_t *out)
{
    mc_stream_t st = mc_stream(seed, trial, s->disp[g->first].path);
    double z[MC_GROUP_KEYS_MAX];
    for (size_t i = 0u; i < g->n; i++) {
        z[i] = mc_normal(&st);
    }
    for (size_t i = 0u; i < g->n; i++) {
        double x = 0.0;
        for (size_t j = 0u; j <= i; j++) {
            x += g->chol[i][j] * z[j];
        }
        out->value[g->first + i] = about(&s->disp[g->first + i], x);
    }
}

static int draw_one(const mc_dispersion_t *d, uint32_t seed, uint32_t trial, double *v, char *text,
                    bool *yaml)
{
    mc_stream_t st = mc_stream(seed, trial, d->path);
    double x = 0.0;
    switch (d->kind) {
    case MC_NORMAL:
        if (draw_normal(d, &st, &x) != 0) {
            return -1;
        }
        *v = about(d, x);
        break;
    case MC_UNIFORM:
        x = d->lo + (d->hi - d->lo) * mc_uniform(&st);
        *v = d->about_nominal ? about(d, x) : x;
        break;
    case MC_CHOICE:
    case MC_LIST: {
        size_t k =
            d->kind == MC_LIST ? (trial / d->every) % d->n_choices : pick(d, mc_uniform(&st));
        memcpy(text, d->choices[k], strlen(d->choices[k]) + 1u);
        *yaml = d->choice_is_yaml[k];
        double n = NAN;
        *v = scn_parse_number(text, &n) ? n : NAN;
        return 0;
    }
    case MC_PER_TRIAL:
        *v = (double)(1u + mc_word(&st) % MC_SEED_MAX);
        break;
    default:
        break; /* correlated: drawn by block */
    }
    return 0;
}

int mc_sample(const mc_spec_t *s, uint32_t seed, uint32_t trial, mc_draw_t *out)
{
    mc_stream_t base = mc_stream(seed, trial, "trial");
    out->trial_seed = 1u + mc_word(&base) % MC_SEED_MAX;
    out->n_override = mc_set_overrides(s, out->override);
    for (size_t g = 0u; g < s->n_groups; g++) {
        draw_group(s, &s->group[g], seed, trial, out);
    }
    for (size_t i = 0u; i < s->n; i++) {
        const mc_dispersion_t *d = &s->disp[i];
        bool yaml = false;
        out->text[i][0] = '\0';
        if (d->kind != MC_CORRELATED &&
            draw_one(d, seed, trial, &out->value[i], out->text[i], &yaml) != 0) {
            return -1;
        }
        if (d->kind != MC_CHOICE && d->kind != MC_LIST) {
            snprintf(out->text[i], MC_TEXT_MAX, "%.17g", out->value[i]);
        }
        out->override[out->n_override++] =
            (scenario_override_t){d->path, out->text[i], d->add_missing, yaml};
    }
    return 0;
}
