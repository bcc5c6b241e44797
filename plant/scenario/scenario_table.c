/* SPDX-License-Identifier: Apache-2.0
 *
 * The FSW table of a scenario, finished at set-up (docs/design.md §5): the core block from the
 * frame, the output rate and the planet; the defaults each module description takes from the
 * planet (default_from, offset_from); the fields derived from the plant's models
 * (scenario_modules.c); then the partition's own checks (fsw_table_check: the ranges every
 * field's description gives and each module's config_check), reported as
 * "file:line:column: key.path: message" at the key that set the field, and the image.
 */
#include "plant_setup.h"
#include "scenario_modules.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "edl_table.h"
#include "fsw_partition.h"

#define TABLE_ERRORS_MAX 8 /* messages at most, then a count */

static double planet_context(const plant_setup_t *ps, int16_t ctx)
{
    switch (ctx) {
    case EDL_CTX_PLANET_GM_M3S2:
        return ps->planet.gm_m3s2;
    case EDL_CTX_PLANET_EQ_RADIUS_M:
        return ps->planet.eq_radius_m;
    case EDL_CTX_PLANET_POLAR_RADIUS_M:
        return ps->planet.polar_radius_m;
    case EDL_CTX_PLANET_SURFACE_GRAVITY_MPS2:
        return ps->planet.surface_gravity_mps2;
    case EDL_CTX_PLANET_OMEGA_RADPS:
        return ps->env.omega_radps;
    default:
        return NAN;
    }
}

static void fill_core(plant_setup_t *ps)
{
    fsw_core_config_t *c = &ps->scenario.fsw.table.core;
    c->frame_period_ns = ps->scenario.fsw.frame_period_ns;
    c->telemetry_divisor = (uint32_t)ps->scenario.output.frames_per_sample;
    c->eq_radius_m = ps->planet.eq_radius_m;
    c->polar_radius_m = ps->planet.polar_radius_m;
    c->omega_radps = ps->env.omega_radps;
    c->g0_mps2 = DYN_G0_MPS2;
}

/* The planet's defaults and offsets of the module in slot. */
static void fill_planet_fields(plant_setup_t *ps, uint32_t slot)
{
    scenario_slot_t *ss = &ps->scenario.fsw.slot[slot];
    const edl_module_info_t *m = ss->module;
    void *cfg = fsw_table_slot_config_mut(&ps->scenario.fsw.table, (edl_slot_t)slot);
    for (uint16_t i = 0u; i < m->block->n_fields; i++) {
        const edl_key_t *k = &m->keys[i];
        const edl_field_t *f = &m->block->fields[i];
        if (!ss->given[i] && k->default_kind == EDL_DEF_CONTEXT &&
            !isnan(planet_context(ps, k->default_ref))) {
            fsw_field_store(cfg, f, 0u, planet_context(ps, k->default_ref));
        }
        if (ss->given[i] && k->offset_ctx >= 0) {
            fsw_field_store(cfg, f, 0u, planet_context(ps, k->offset_ctx) + ss->key_si[i]);
        }
    }
}

typedef struct {
    char *text;
    size_t len, used;
    int count;
} messages_t;

static void say(messages_t *m, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void say(messages_t *m, const char *fmt, ...)
{
    m->count++;
    if (m->count > TABLE_ERRORS_MAX || m->used >= m->len) {
        return;
    }
    va_list ap;
    va_start(ap, fmt);
    int w = vsnprintf(m->text + m->used, m->len - m->used, fmt, ap);
    va_end(ap);
    m->used += w > 0 ? (size_t)w : 0u;
    m->used = m->used < m->len ? m->used : m->len - 1u;
}

/* "file:line:col: key.path" of field i of the module in slot (the section when not given). */
static void where(const plant_setup_t *ps, uint32_t slot, uint16_t i, char *text, size_t len)
{
    const scenario_slot_t *ss = &ps->scenario.fsw.slot[slot];
    const edl_key_t *k = &ss->module->keys[i];
    scenario_loc_t at = ss->given[i] ? ss->field_at[i] : ss->at;
    snprintf(text, len, "%s:%lu:%lu: %s.%s", ps->scenario.source_path, at.line, at.col, ss->path,
             k->key != NULL ? k->key : k->name);
}

static bool plain_range(double v, const edl_field_t *f)
{
    bool lo_ok = (f->flags & EDL_F_LO_OPEN) != 0u ? v > f->lo : v >= f->lo;
    bool hi_ok = (f->flags & EDL_F_HI_OPEN) != 0u ? v < f->hi : v <= f->hi;
    return isfinite(v) && lo_ok && hi_ok;
}

/* Why field i failed its description's checks, in the key's units. */
static void range_problem(const plant_setup_t *ps, uint32_t slot, uint16_t i, messages_t *m)
{
    const scenario_slot_t *ss = &ps->scenario.fsw.slot[slot];
    const edl_module_info_t *mod = ss->module;
    const edl_field_t *f = &mod->block->fields[i];
    const edl_key_t *k = &mod->keys[i];
    const void *cfg = fsw_table_slot_config(&ps->scenario.fsw.table, (edl_slot_t)slot);
    char at[SCENARIO_PATH_MAX + SCENARIO_KEYPATH_MAX + 64];
    where(ps, slot, i, at, sizeof at);
    double v = fsw_field_element(cfg, f, 0u);
    if (f->count == 1u && plain_range(v, f)) { /* then a >= / <= link failed */
        bool ge = f->ge_field >= 0 &&
                  !(v >= fsw_field_element(cfg, &mod->block->fields[f->ge_field], 0u));
        const edl_key_t *o = &mod->keys[ge ? f->ge_field : f->le_field];
        say(m, "%s: must be %s %s\n", at, ge ? ">=" : "<=", o->key != NULL ? o->key : o->name);
        return;
    }
    double off = k->offset_ctx >= 0 ? planet_context(ps, k->offset_ctx) : 0.0;
    char lo[32], hi[32], got[32];
    snprintf(lo, sizeof lo, "%g", (f->lo - off) / k->scale);
    snprintf(hi, sizeof hi, "%g", (f->hi - off) / k->scale);
    snprintf(got, sizeof got, "%g", (v - off) / k->scale);
    say(m, "%s: must be in %c%s, %s%c%s%s (is %s%s)\n", at,
        (f->flags & EDL_F_LO_OPEN) != 0u ? '(' : '[', lo, hi,
        (f->flags & EDL_F_HI_OPEN) != 0u ? ')' : ']', k->key_unit[0] ? " " : "", k->key_unit, got,
        ss->given[i] ? "" : ", its default");
}

/* Every field of every block in use, then each module's own check. */
static int check_table(const plant_setup_t *ps, messages_t *m)
{
    const fsw_table_t *t = &ps->scenario.fsw.table;
    if (fsw_block_validate(&EDL_BLOCKS[0], &t->core).code != FSW_TABLE_OK) {
        say(m,
            "%s: fsw: the planet's ellipsoid or the frame and output rates are outside the "
            "FSW's limits (data/planets.txt, fsw.frame_hz, output.rate_hz)\n",
            ps->scenario.source_path);
    }
    for (uint32_t slot = 0u; slot < EDL_SLOT_COUNT; slot++) {
        const edl_module_info_t *mod = ps->scenario.fsw.slot[slot].module;
        for (uint16_t i = 0u; mod != NULL && i < mod->block->n_fields; i++) {
            if (!fsw_field_valid(mod->block, fsw_table_slot_config(t, (edl_slot_t)slot), i)) {
                range_problem(ps, slot, i, m);
            }
        }
    }
    fsw_table_status_t s = m->count == 0 ? fsw_table_check(t) : fsw_table_status(FSW_TABLE_OK);
    for (uint32_t slot = 0u; s.code == FSW_TABLE_E_CHECK && slot < EDL_SLOT_COUNT; slot++) {
        const edl_module_info_t *mod = ps->scenario.fsw.slot[slot].module;
        if (mod != NULL && mod->id == s.block_id && s.field >= 0) {
            char at[SCENARIO_PATH_MAX + SCENARIO_KEYPATH_MAX + 64];
            where(ps, slot, (uint16_t)s.field, at, sizeof at);
            const edl_key_t *k = &mod->keys[s.field];
            say(m, "%s: %s\n", at, k->check[0] ? k->check : "refused by the module's own check");
            s = fsw_table_status(FSW_TABLE_OK);
        }
    }
    if (s.code != FSW_TABLE_OK) {
        say(m, "%s: fsw: %s\n", ps->scenario.source_path, fsw_table_strerror(s.code));
    }
    return m->count == 0 ? 0 : -1;
}

int scn_table_build(plant_setup_t *ps, char *err, size_t err_len)
{
    fill_core(ps);
    for (uint32_t slot = 0u; slot < EDL_SLOT_COUNT; slot++) {
        if (ps->scenario.fsw.slot[slot].module != NULL) {
            fill_planet_fields(ps, slot);
        }
    }
    if (scn_modules_setup(ps, err, err_len) != 0) {
        return -1;
    }
    messages_t m = {err, err_len, 0u, 0};
    err[0] = '\0';
    if (check_table(ps, &m) != 0) {
        if (m.count > TABLE_ERRORS_MAX) {
            say(&m, "%s: %d errors in all\n", ps->scenario.source_path, m.count - 1);
        }
        if (m.used > 0u && err[m.used - 1u] == '\n') {
            err[m.used - 1u] = '\0'; /* the caller ends the line */
        }
        return -1;
    }
    ps->fsw_table_len =
        fsw_table_encode(&ps->scenario.fsw.table, ps->fsw_table, sizeof ps->fsw_table);
    if (ps->fsw_table_len == 0u) {
        snprintf(err, err_len, "%s: fsw: the FSW table does not fit its %u-byte image",
                 ps->scenario.source_path, FSW_TABLE_IMAGE_MAX);
        return -1;
    }
    return 0;
}
