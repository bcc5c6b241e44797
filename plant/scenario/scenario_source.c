/* SPDX-License-Identifier: Apache-2.0
 *
 * Scenario sources (see scenario.h): a scenario file read once, and the key paths into its
 * libyaml document that Monte Carlo trials and corridor probes replace. A path names mapping
 * keys joined by '.', with [i] for an element of a sequence ("initial.fpa_deg",
 * "events[0].mach"). Replacing a scalar keeps its node's position, so a loader error about a
 * replaced value still points at the line of the scenario that holds the nominal.
 */
#define _POSIX_C_SOURCE 200809L

#include "scenario_source.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "crc32.h"
#include "scenario_yaml.h"

#define SCN_FILE_MAX_BYTES (1024L * 1024L)

int scenario_source_read(const char *path, scenario_source_t *src, char *err, size_t err_len)
{
    memset(src, 0, sizeof *src);
    if (strlen(path) >= sizeof src->path) {
        snprintf(err, err_len, "%s: file path is longer than %d characters", path,
                 SCENARIO_PATH_MAX - 1);
        return -1;
    }
    memcpy(src->path, path, strlen(path) + 1);
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        snprintf(err, err_len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    unsigned char *buf = malloc((size_t)SCN_FILE_MAX_BYTES + 1);
    size_t n = buf ? fread(buf, 1, (size_t)SCN_FILE_MAX_BYTES + 1, f) : 0;
    const char *problem = buf == NULL              ? "out of memory"
                          : ferror(f)              ? "read error"
                          : n > SCN_FILE_MAX_BYTES ? "file is larger than 1 MiB"
                                                   : NULL;
    (void)fclose(f);
    if (problem != NULL) {
        snprintf(err, err_len, "%s: cannot read: %s", path, problem);
        free(buf);
        return -1;
    }
    buf[n] = '\0';
    src->text = buf;
    src->len = n;
    src->digest_crc32 = crc32_compute(buf, n);
    return 0;
}

void scenario_source_free(scenario_source_t *src)
{
    free(src->text);
    src->text = NULL;
    src->len = 0;
}

/* The value of key in mapping node, or 0. */
static int map_value(yaml_document_t *doc, const yaml_node_t *map, const char *key, size_t len)
{
    for (const yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        const yaml_node_t *k = yaml_document_get_node(doc, p->key);
        if (k != NULL && k->type == YAML_SCALAR_NODE && k->data.scalar.length == len &&
            memcmp(k->data.scalar.value, key, len) == 0) {
            return p->value;
        }
    }
    return 0;
}

/* Element i of sequence node, or 0. */
static int seq_item(const yaml_node_t *seq, unsigned long i)
{
    size_t n = (size_t)(seq->data.sequence.items.top - seq->data.sequence.items.start);
    return i < n ? seq->data.sequence.items.start[i] : 0;
}

/* One step of a path at *p ("key", "key[2]" or "[2]" after a key): the node it names from
 * node id `at`, or 0 when it names nothing. *p moves past the step. */
static int path_step(yaml_document_t *doc, int at, const char **p)
{
    const char *s = *p;
    size_t len = strcspn(s, ".[");
    yaml_node_t *node = yaml_document_get_node(doc, at);
    if (len > 0u) {
        at = node != NULL && node->type == YAML_MAPPING_NODE ? map_value(doc, node, s, len) : 0;
        s += len;
    }
    while (at != 0 && *s == '[') {
        char *end = NULL;
        unsigned long i = strtoul(s + 1, &end, 10);
        node = yaml_document_get_node(doc, at);
        at = end != s + 1 && *end == ']' && node != NULL && node->type == YAML_SEQUENCE_NODE
                 ? seq_item(node, i)
                 : 0;
        s = at != 0 ? end + 1 : s;
    }
    if (*s == '.') {
        s++;
    }
    *p = s;
    return at;
}

int scenario_path_node(yaml_document_t *doc, const char *path, int *parent)
{
    yaml_node_t *root = yaml_document_get_root_node(doc);
    int at = root != NULL ? 1 : 0; /* libyaml node ids start at 1: the root */
    const char *p = path;
    *parent = 0;
    while (at != 0 && *p != '\0') {
        *parent = at;
        at = path_step(doc, at, &p);
    }
    return at;
}

/* The last key of path (after its last '.'), when it is a plain key with no index. */
static const char *last_key(const char *path)
{
    const char *dot = strrchr(path, '.');
    const char *key = dot != NULL ? dot + 1 : path;
    return key[0] != '\0' && strchr(key, '[') == NULL ? key : NULL;
}

/* The mapping that would hold path's last key, when every earlier step exists. */
static int parent_map(yaml_document_t *doc, const char *path)
{
    const char *key = last_key(path);
    if (key == NULL) {
        return 0;
    }
    if (key == path) {
        yaml_node_t *root = yaml_document_get_root_node(doc);
        return root != NULL && root->type == YAML_MAPPING_NODE ? 1 : 0;
    }
    char head[SCN_KEYPATH_MAX];
    size_t n = (size_t)(key - 1 - path);
    if (n >= sizeof head) {
        return 0;
    }
    memcpy(head, path, n);
    head[n] = '\0';
    int parent = 0;
    int at = scenario_path_node(doc, head, &parent);
    yaml_node_t *node = yaml_document_get_node(doc, at);
    return node != NULL && node->type == YAML_MAPPING_NODE ? at : 0;
}

/* Replaces the scalar at id with text, keeping its position. */
static int set_scalar(yaml_document_t *doc, int id, const char *text)
{
    yaml_node_t *node = yaml_document_get_node(doc, id);
    size_t len = strlen(text);
    yaml_char_t *copy = malloc(len + 1u);
    if (copy == NULL) {
        return -1;
    }
    memcpy(copy, text, len + 1u);
    free(node->data.scalar.value); /* libyaml allocates with malloc and frees with free */
    node->data.scalar.value = copy;
    node->data.scalar.length = len;
    node->data.scalar.style = YAML_PLAIN_SCALAR_STYLE;
    return 0;
}

/* Adds `key: text` to mapping id, the new nodes placed at the mapping's position. */
static int add_pair(yaml_document_t *doc, int map, const char *key, const char *text)
{
    int k = yaml_document_add_scalar(doc, NULL, (yaml_char_t *)key, (int)strlen(key),
                                     YAML_PLAIN_SCALAR_STYLE);
    int v = yaml_document_add_scalar(doc, NULL, (yaml_char_t *)text, (int)strlen(text),
                                     YAML_PLAIN_SCALAR_STYLE);
    if (k == 0 || v == 0 || !yaml_document_append_mapping_pair(doc, map, k, v)) {
        return -1;
    }
    yaml_mark_t at = yaml_document_get_node(doc, map)->start_mark;
    yaml_document_get_node(doc, k)->start_mark = at;
    yaml_document_get_node(doc, v)->start_mark = at;
    return 0;
}

/* Copies node id of src into dst (recursively; a YAML value has a few levels), its nodes
 * placed at `at`; the new node's id, or 0 when out of memory. */
static int copy_node(yaml_document_t *dst, yaml_document_t *src, int id, yaml_mark_t at, int depth)
{
    yaml_node_t *n = yaml_document_get_node(src, id);
    int out = 0;
    if (n == NULL || depth > 16) {
        return 0;
    }
    if (n->type == YAML_SCALAR_NODE) {
        out = yaml_document_add_scalar(dst, NULL, n->data.scalar.value, (int)n->data.scalar.length,
                                       n->data.scalar.style);
    } else if (n->type == YAML_SEQUENCE_NODE) {
        out = yaml_document_add_sequence(dst, NULL, YAML_FLOW_SEQUENCE_STYLE);
        for (yaml_node_item_t *i = n->data.sequence.items.start;
             out != 0 && i < n->data.sequence.items.top; i++) {
            int item = copy_node(dst, src, *i, at, depth + 1);
            out = item != 0 && yaml_document_append_sequence_item(dst, out, item) ? out : 0;
        }
    } else {
        out = yaml_document_add_mapping(dst, NULL, YAML_FLOW_MAPPING_STYLE);
        for (yaml_node_pair_t *p = n->data.mapping.pairs.start;
             out != 0 && p < n->data.mapping.pairs.top; p++) {
            int k = copy_node(dst, src, p->key, at, depth + 1);
            int v = copy_node(dst, src, p->value, at, depth + 1);
            out = k != 0 && v != 0 && yaml_document_append_mapping_pair(dst, out, k, v) ? out : 0;
        }
    }
    if (out != 0) {
        yaml_document_get_node(dst, out)->start_mark = at;
    }
    return out;
}

/* The pair of mapping map whose key is `key`, or NULL. */
static yaml_node_pair_t *pair_of(yaml_document_t *doc, int map, const char *key)
{
    yaml_node_t *m = yaml_document_get_node(doc, map);
    for (yaml_node_pair_t *p = m->data.mapping.pairs.start; p < m->data.mapping.pairs.top; p++) {
        const yaml_node_t *k = yaml_document_get_node(doc, p->key);
        if (k->type == YAML_SCALAR_NODE && strlen(key) == k->data.scalar.length &&
            memcmp(k->data.scalar.value, key, k->data.scalar.length) == 0) {
            return p;
        }
    }
    return NULL;
}

/* A YAML value replacing (or, absent, added as) the key's value. */
static int graft(yaml_document_t *doc, const scenario_override_t *ov, char *err, size_t err_len)
{
    int map = parent_map(doc, ov->path);
    yaml_node_pair_t *pair = map != 0 ? pair_of(doc, map, last_key(ov->path)) : NULL;
    if (map == 0 || (pair == NULL && !ov->add_missing)) {
        snprintf(err, err_len, "%s: not in the scenario", ov->path);
        return -1;
    }
    yaml_parser_t parser;
    yaml_document_t value;
    bool parsed = yaml_parser_initialize(&parser);
    if (parsed) {
        yaml_parser_set_input_string(&parser, (const unsigned char *)ov->text, strlen(ov->text));
        parsed = yaml_parser_load(&parser, &value) && yaml_document_get_root_node(&value) != NULL;
        yaml_parser_delete(&parser);
    }
    if (!parsed) {
        snprintf(err, err_len, "%s: '%s' is not a YAML value", ov->path, ov->text);
        return -1;
    }
    yaml_mark_t at = yaml_document_get_node(doc, pair != NULL ? pair->value : map)->start_mark;
    int id = copy_node(doc, &value, 1, at, 0);
    yaml_document_delete(&value);
    if (id != 0 && pair != NULL) {
        pair_of(doc, map, last_key(ov->path))->value = id; /* adding nodes may move the pairs */
    } else if (id != 0) {
        int k = yaml_document_add_scalar(doc, NULL, (yaml_char_t *)last_key(ov->path),
                                         (int)strlen(last_key(ov->path)), YAML_PLAIN_SCALAR_STYLE);
        id = k != 0 && yaml_document_append_mapping_pair(doc, map, k, id) ? id : 0;
        if (id != 0) {
            yaml_document_get_node(doc, k)->start_mark = at;
        }
    }
    if (id == 0) {
        snprintf(err, err_len, "%s: out of memory", ov->path);
        return -1;
    }
    return 0;
}

int scenario_apply_override(yaml_document_t *doc, const scenario_override_t *ov, char *err,
                            size_t err_len)
{
    if (ov->yaml_value) {
        return graft(doc, ov, err, err_len);
    }
    int parent = 0;
    int at = scenario_path_node(doc, ov->path, &parent);
    yaml_node_t *node = yaml_document_get_node(doc, at);
    if (node != NULL && node->type == YAML_SCALAR_NODE) {
        if (set_scalar(doc, at, ov->text) != 0) {
            snprintf(err, err_len, "%s: out of memory", ov->path);
            return -1;
        }
        return 0;
    }
    if (node != NULL) {
        snprintf(err, err_len, "%s: is a %s in the scenario, not a value", ov->path,
                 node->type == YAML_MAPPING_NODE ? "mapping" : "list");
        return -1;
    }
    int map = ov->add_missing ? parent_map(doc, ov->path) : 0;
    if (map == 0) {
        snprintf(err, err_len, "%s: not in the scenario (give its nominal value there)", ov->path);
        return -1;
    }
    if (add_pair(doc, map, last_key(ov->path), ov->text) != 0) {
        snprintf(err, err_len, "%s: out of memory", ov->path);
        return -1;
    }
    return 0;
}

int scenario_source_lookup(const scenario_source_t *src, const scenario_override_t *ov, size_t n_ov,
                           const char *path, scn_path_kind_t *kind, char *text, size_t n)
{
    yaml_parser_t parser;
    yaml_document_t doc;
    *kind = SCN_PATH_NONE;
    text[0] = '\0';
    if (!yaml_parser_initialize(&parser)) {
        return -1;
    }
    yaml_parser_set_input_string(&parser, src->text, src->len);
    int ok = yaml_parser_load(&parser, &doc);
    yaml_parser_delete(&parser);
    if (!ok) {
        return -1;
    }
    char why[256];
    for (size_t i = 0u; ok && i < n_ov; i++) {
        ok = scenario_apply_override(&doc, &ov[i], why, sizeof why) == 0;
    }
    int parent = 0;
    yaml_node_t *node =
        ok ? yaml_document_get_node(&doc, scenario_path_node(&doc, path, &parent)) : NULL;
    if (node != NULL && node->type == YAML_SCALAR_NODE) {
        *kind = SCN_PATH_SCALAR;
        snprintf(text, n, "%.*s", (int)node->data.scalar.length,
                 (const char *)node->data.scalar.value);
    } else if (node != NULL) {
        *kind = SCN_PATH_NOT_VALUE;
    } else if (ok && parent_map(&doc, path) != 0) {
        *kind = SCN_PATH_ADDABLE;
    }
    yaml_document_delete(&doc);
    return ok ? 0 : -1;
}
