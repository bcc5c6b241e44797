/* SPDX-License-Identifier: Apache-2.0
 *
 * Shard merging (see mc_merge.h). Each shard is checked whole (its rows and trajectory
 * records are exactly its range) before anything is written; the merged files are written
 * to temporary names and renamed.
 */
#define _POSIX_C_SOURCE 200809L

#include "mc_merge.h"

#include <dirent.h>
#include <stdbool.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

typedef struct {
    char dir[768];
    char config_hash[9];
    uint32_t trials, first, end;
    bool same_header; /* as the first shard found */
} shard_t;

static int by_first(const void *a, const void *b)
{
    const shard_t *x = a, *y = b;
    return (x->first > y->first) - (x->first < y->first);
}

/* The shard folders below dir (those with a manifest); *first receives the manifest of the
 * first one found. */
static size_t find_shards(const char *dir, shard_t *out, size_t cap, mc_manifest_t *first,
                          mc_manifest_t *scratch)
{
    DIR *d = opendir(dir);
    size_t n = 0u;
    for (struct dirent *e = d != NULL ? readdir(d) : NULL; e != NULL && n < cap; e = readdir(d)) {
        shard_t *s = &out[n];
        snprintf(s->dir, sizeof s->dir, "%s/%s", dir, e->d_name);
        mc_manifest_t *m = n == 0u ? first : scratch;
        if (e->d_name[0] == '.' || mc_manifest_read(s->dir, m) != 0) {
            continue;
        }
        memcpy(s->config_hash, m->config_hash, sizeof s->config_hash);
        s->trials = m->trials;
        s->first = m->first;
        s->end = m->end;
        s->same_header = strcmp(m->header, first->header) == 0;
        n++;
    }
    if (d != NULL) {
        closedir(d);
    }
    qsort(out, n, sizeof *out, by_first);
    return n;
}

static long file_size(const char *dir, const char *name)
{
    char path[800];
    struct stat st;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return stat(path, &st) == 0 ? (long)st.st_size : -1L;
}

/* Lines of dir/trials.csv (the header included), or -1. */
static long lines_of(const char *dir)
{
    char path[800];
    snprintf(path, sizeof path, "%s/trials.csv", dir);
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        return -1L;
    }
    long n = 0L;
    for (int c = fgetc(f); c != EOF; c = fgetc(f)) {
        n += c == '\n' ? 1L : 0L;
    }
    fclose(f);
    return n;
}

/* Every shard of one campaign, complete, the ranges covering 0..trials in order. */
static int check_shards(const shard_t *s, size_t n, char *err, size_t len)
{
    uint32_t next = 0u;
    for (size_t i = 0u; i < n; i++) {
        const shard_t *m = &s[i];
        uint32_t rows = m->end - m->first;
        long traj = file_size(s[i].dir, "traj.bin");
        if (strcmp(m->config_hash, s[0].config_hash) != 0 || !m->same_header ||
            m->trials != s[0].trials) {
            snprintf(err, len, "%s: another campaign than %s (config hash %s, not %s)", s[i].dir,
                     s[0].dir, m->config_hash, s[0].config_hash);
            return -1;
        }
        if (m->first != next) {
            snprintf(err, len, "%s: trials %u..%u, but the shards before end at %u (%s)", s[i].dir,
                     m->first, m->end - 1u, next, m->first > next ? "a gap" : "an overlap");
            return -1;
        }
        if (lines_of(s[i].dir) != (long)rows + 1L ||
            traj != (long)(MC_TRAJ_HEADER_BYTES + (size_t)rows * MC_TRAJ_RECORD_BYTES)) {
            snprintf(err, len, "%s: incomplete (trials %u..%u not all flown): --resume it first",
                     s[i].dir, m->first, m->end - 1u);
            return -1;
        }
        next = m->end;
    }
    if (n == 0u || next != s[0].trials) {
        snprintf(err, len, "the shards cover trials 0..%u of %u", next, n > 0u ? s[0].trials : 0u);
        return -1;
    }
    return 0;
}

/* Copies from byte `skip` of src/name to the end onto out. */
static bool copy_tail(const char *src, const char *name, long skip, FILE *out)
{
    char path[800], buf[65536];
    snprintf(path, sizeof path, "%s/%s", src, name);
    FILE *in = fopen(path, "rb");
    bool ok = in != NULL && fseek(in, skip, SEEK_SET) == 0;
    for (size_t k; ok && (k = fread(buf, 1, sizeof buf, in)) > 0u;) {
        ok = fwrite(buf, 1, k, out) == k;
    }
    if (in != NULL) {
        fclose(in);
    }
    return ok;
}

/* dir/name from the shards' files after their first `skip` bytes, behind `skip` bytes of the
 * first shard (the header). */
static int concatenate(const char *dir, const char *name, const shard_t *s, size_t n, long skip,
                       char *err, size_t len)
{
    char path[800], tmp[820];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *out = fopen(tmp, "wb");
    bool ok = out != NULL && copy_tail(s[0].dir, name, 0L, out);
    for (size_t i = 1u; ok && i < n; i++) {
        ok = copy_tail(s[i].dir, name, skip, out);
    }
    ok = (out != NULL && fclose(out) == 0) && ok && rename(tmp, path) == 0;
    if (!ok) {
        snprintf(err, len, "%s: cannot write: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

int mc_merge(const char *dir, mc_manifest_t *whole, char *err, size_t len)
{
    shard_t *s = calloc(MC_SHARDS_MAX, sizeof *s);
    mc_manifest_t *scratch = malloc(sizeof *scratch);
    if (s == NULL || scratch == NULL) {
        free(s);
        free(scratch);
        snprintf(err, len, "out of memory");
        return -1;
    }
    size_t n = find_shards(dir, s, MC_SHARDS_MAX, whole, scratch);
    int rc = check_shards(s, n, err, len);
    if (rc == 0) {
        whole->first = 0u;
        whole->end = whole->trials;
        mc_store_info_t info = {
            {0},           {0}, whole->scenario, whole->dispersions, whole->seed,
            whole->trials, 0u,  whole->trials,   whole->header};
        snprintf(info.dir, sizeof info.dir, "%s", dir);
        memcpy(info.config_hash, whole->config_hash, sizeof info.config_hash);
        rc = concatenate(dir, "trials.csv", s, n, (long)strlen(whole->header), err, len);
        rc =
            rc == 0 ? concatenate(dir, "traj.bin", s, n, (long)MC_TRAJ_HEADER_BYTES, err, len) : rc;
        rc = rc == 0 ? mc_manifest_write(&info, err, len) : rc;
    }
    free(s);
    free(scratch);
    return rc;
}
