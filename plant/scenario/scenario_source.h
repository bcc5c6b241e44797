/* SPDX-License-Identifier: Apache-2.0
 *
 * A scenario file read once and loaded many times with values replaced: the Monte Carlo
 * trials and corridor probes (docs/monte-carlo.md). An override names a key by its dotted
 * path ("initial.fpa_deg", "fsw.guidance.npc.bank_nominal_deg", "events[0].mach") and gives
 * the YAML scalar text to put there; the loader then checks the value like any other, and
 * its errors point at the scenario line that holds the nominal.
 */
#ifndef EDL_SCENARIO_SOURCE_H
#define EDL_SCENARIO_SOURCE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "scenario.h"

typedef struct {
    char path[SCENARIO_PATH_MAX];
    unsigned char *text; /* the file's bytes, NUL-terminated */
    size_t len;
    uint32_t digest_crc32; /* CRC-32 of the bytes: scenario_t.digest_crc32 */
} scenario_source_t;

typedef struct {
    const char *path; /* dotted key path */
    const char *text; /* YAML scalar text of the value (with yaml_value: any YAML value) */
    bool add_missing; /* the key may be absent: added to its mapping, which must exist */
    bool yaml_value;  /* text is a YAML value (e.g. "{mode: perfect}") that replaces the
                         key's value, whatever it was */
} scenario_override_t;

/* Reads path (at most 1 MiB). 0, or -1 with a message. */
int scenario_source_read(const char *path, scenario_source_t *src, char *err, size_t err_len);
void scenario_source_free(scenario_source_t *src);

typedef enum {
    SCN_PATH_NONE = 0, /* no such key, and no mapping to add it to */
    SCN_PATH_SCALAR,   /* a value (its text is returned) */
    SCN_PATH_ADDABLE,  /* absent, but its mapping exists */
    SCN_PATH_NOT_VALUE /* a mapping or a list */
} scn_path_kind_t;

/* What path names in src with the n_ov overrides applied; for a value, its text is copied
 * into text (n bytes). 0, or -1 when src is not YAML or an override does not apply
 * (scenario_load_source says why). */
int scenario_source_lookup(const scenario_source_t *src, const scenario_override_t *ov, size_t n_ov,
                           const char *path, scn_path_kind_t *kind, char *text, size_t n);

/* scenario_load() of src with the n overrides applied first. An override that cannot be
 * applied is an error like any other (reported in errs). */
int scenario_load_source(const scenario_source_t *src, const scenario_override_t *ov, size_t n,
                         scenario_t *out, scenario_errors_t *errs);

#endif
