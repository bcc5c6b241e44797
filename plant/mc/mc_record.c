/* SPDX-License-Identifier: Apache-2.0
 *
 * trials.csv rows and traj.bin records (see mc_record.h).
 */
#include "mc_record.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define TRAJ_MAGIC   "EDLT"
#define TRAJ_VERSION 1u
#define TRAJ_FIELDS  4u

static bool put(mc_line_t *l, const char *s, size_t n)
{
    if (l->len + n + 2u > l->cap) { /* room for the separator and the final '\n' */
        return false;
    }
    memcpy(l->buf + l->len, s, n);
    l->len += n;
    return true;
}

static bool separator(mc_line_t *l)
{
    return l->fields++ == 0 || put(l, ",", 1u);
}

bool mc_line_text(mc_line_t *l, const char *text)
{
    if (!separator(l)) {
        return false;
    }
    if (strpbrk(text, ",\"\n\r") == NULL) {
        return put(l, text, strlen(text));
    }
    bool ok = put(l, "\"", 1u);
    for (const char *p = text; ok && *p != '\0'; p++) {
        ok = *p == '"' ? put(l, "\"\"", 2u) : put(l, p, 1u);
    }
    return ok && put(l, "\"", 1u);
}

bool mc_line_number(mc_line_t *l, double v, bool present)
{
    char num[32];
    int n = present && !isnan(v) ? snprintf(num, sizeof num, "%.17g", v) : 0;
    return separator(l) && put(l, num, (size_t)n);
}

static size_t finish(mc_line_t *l)
{
    l->buf[l->len++] = '\n';
    l->buf[l->len] = '\0';
    return l->len;
}

size_t mc_header(const mc_spec_t *spec, const mc_columns_t *cols, char *out, size_t n)
{
    mc_line_t l = {out, 0u, n, 0};
    static const char *const lead[] = {"index", "seed", "status", "stop_reason"};
    bool ok = true;
    for (size_t i = 0u; ok && i < 4u; i++) {
        ok = mc_line_text(&l, lead[i]);
    }
    for (size_t i = 0u; ok && i < spec->n; i++) {
        ok = mc_line_text(&l, spec->disp[i].path);
    }
    for (size_t i = 0u; ok && i < cols->n; i++) {
        ok = mc_line_text(&l, cols->name[i]);
    }
    ok = ok && mc_line_text(&l, "message");
    return ok ? finish(&l) : 0u;
}

static void put_u32(uint8_t *p, uint32_t v)
{
    for (int i = 0; i < 4; i++) {
        p[i] = (uint8_t)(v >> (8 * i));
    }
}

static void put_f32(uint8_t *p, float f)
{
    uint32_t v;
    memcpy(&v, &f, sizeof v);
    put_u32(p, v);
}

void mc_traj_header(uint8_t out[MC_TRAJ_HEADER_BYTES])
{
    memcpy(out, TRAJ_MAGIC, 4u);
    put_u32(out + 4, TRAJ_VERSION);
    put_u32(out + 8, MC_TRAJ_POINTS);
    put_u32(out + 12, TRAJ_FIELDS);
}

static void traj_record(const mc_result_t *r, uint8_t *out)
{
    const mc_traj_t *t = &r->traj;
    const float *fields[TRAJ_FIELDS] = {t->time_s, t->altitude_m, t->velocity_mps,
                                        t->sensed_accel_g};
    put_u32(out, r->index);
    put_u32(out + 4, t->n);
    for (uint32_t f = 0u; f < TRAJ_FIELDS; f++) {
        for (uint32_t i = 0u; i < MC_TRAJ_POINTS; i++) {
            put_f32(out + 8u + 4u * (f * MC_TRAJ_POINTS + i), i < t->n ? fields[f][i] : NAN);
        }
    }
}

int mc_record_make(const mc_spec_t *spec, const mc_columns_t *cols, const mc_result_t *r,
                   mc_record_t *out)
{
    mc_line_t l = {out->row, 0u, sizeof out->row, 0};
    char num[16];
    bool ran = strcmp(r->status, "error") != 0;
    snprintf(num, sizeof num, "%u", r->index);
    bool ok = mc_line_text(&l, num);
    snprintf(num, sizeof num, "%u", r->draw.trial_seed);
    ok = ok && mc_line_text(&l, num) && mc_line_text(&l, r->status) &&
         mc_line_text(&l, r->stop_reason);
    for (size_t i = 0u; ok && i < spec->n; i++) {
        ok = mc_line_text(&l, r->draw.text[i]);
    }
    for (size_t i = 0u; ok && i < cols->n; i++) {
        const mc_value_t *v = &r->metrics[i];
        ok = v->is_text ? mc_line_text(&l, v->text)
                        : mc_line_number(&l, v->number, ran && v->present);
    }
    ok = ok && mc_line_text(&l, r->message);
    if (!ok) {
        return -1;
    }
    out->index = r->index;
    out->completed = strcmp(r->status, "completed") == 0;
    out->row_len = (uint32_t)finish(&l);
    traj_record(r, out->traj);
    return 0;
}
