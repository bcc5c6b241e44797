/* SPDX-License-Identifier: Apache-2.0
 *
 * Summary leaves as named metrics (see mc_metrics.h): a depth-first walk of the cJSON tree.
 */
#include "mc_metrics.h"

#include <stdio.h>
#include <string.h>

static const char *const SKIPPED[] = {"scenario", "status",   "stop_reason", "message",
                                      "run",      "lockstep", "can",         NULL};

typedef void (*leaf_fn)(void *ctx, const char *name, const cJSON *leaf);

static bool skipped(const char *key)
{
    for (size_t i = 0u; SKIPPED[i] != NULL; i++) {
        if (strcmp(SKIPPED[i], key) == 0) {
            return true;
        }
    }
    return false;
}

/* The name of child c of node (prefix: node's name); -1 when it does not fit. */
static int child_name(const cJSON *node, const cJSON *c, const char *prefix, size_t index,
                      char *name, size_t n)
{
    const cJSON *label = cJSON_IsArray(node) ? cJSON_GetObjectItemCaseSensitive(c, "name") : NULL;
    int w = cJSON_IsString(label) ? snprintf(name, n, "%s.%s", prefix, label->valuestring)
            : cJSON_IsArray(node) ? snprintf(name, n, "%s[%zu]", prefix, index)
            : prefix[0] == '\0'   ? snprintf(name, n, "%s", c->string)
                                  : snprintf(name, n, "%s.%s", prefix, c->string);
    return w > 0 && (size_t)w < n ? 0 : -1;
}

static void walk(const cJSON *node, const char *prefix, int depth, leaf_fn fn, void *ctx)
{
    size_t index = 0u;
    for (const cJSON *c = node->child; c != NULL && depth < 8; c = c->next, index++) {
        char name[MC_PATH_MAX];
        if ((depth == 0 && skipped(c->string)) ||
            child_name(node, c, prefix, index, name, sizeof name) != 0) {
            continue;
        }
        if (cJSON_IsObject(c) || cJSON_IsArray(c)) {
            walk(c, name, depth + 1, fn, ctx);
        } else if (!(cJSON_IsString(c) && c->string != NULL && strcmp(c->string, "name") == 0)) {
            fn(ctx, name, c);
        }
    }
}

static void add_column(void *ctx, const char *name, const cJSON *leaf)
{
    mc_columns_t *cols = ctx;
    (void)leaf;
    if (cols->n < MC_METRICS_MAX && mc_column_index(cols, name) < 0) {
        snprintf(cols->name[cols->n++], MC_PATH_MAX, "%s", name);
    }
}

void mc_columns_from_summary(const cJSON *summary, mc_columns_t *out)
{
    out->n = 0u;
    walk(summary, "", 0, add_column, out);
}

typedef struct {
    const mc_columns_t *cols;
    mc_value_t *values;
} fill_t;

static void fill(void *ctx, const char *name, const cJSON *leaf)
{
    const fill_t *f = ctx;
    int i = mc_column_index(f->cols, name);
    if (i < 0) {
        return;
    }
    mc_value_t *v = &f->values[i];
    v->present = true;
    v->is_text = cJSON_IsString(leaf);
    if (v->is_text) {
        snprintf(v->text, sizeof v->text, "%s", leaf->valuestring);
    } else {
        v->number = cJSON_IsBool(leaf) ? (cJSON_IsTrue(leaf) ? 1.0 : 0.0) : leaf->valuedouble;
    }
}

void mc_values_from_summary(const cJSON *summary, const mc_columns_t *cols, mc_value_t *values)
{
    memset(values, 0, sizeof(mc_value_t) * cols->n);
    fill_t f = {cols, values};
    walk(summary, "", 0, fill, &f);
}

int mc_column_index(const mc_columns_t *cols, const char *name)
{
    for (size_t i = 0u; i < cols->n; i++) {
        if (strcmp(cols->name[i], name) == 0) {
            return (int)i;
        }
    }
    return -1;
}
